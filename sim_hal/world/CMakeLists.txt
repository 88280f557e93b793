dvlc_library(NAME dvlc_sim_world PUBLIC_DEPS dvlc_hal PRIVATE_DEPS yaml-cpp fmt::fmt)
