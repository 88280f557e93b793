dvlc_library(NAME dvlc_sim_world PUBLIC_DEPS dvlc_hal PRIVATE_DEPS yaml-cpp fmt::fmt)
# Lets resolve_scenario() find config/scenarios of the source tree from anywhere.
target_compile_definitions(dvlc_sim_world PRIVATE DVLC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
