# The capability tasks (paper, Table 3): what the camera paints (colour bands,
# clock dials), what the built-in reasoner reads from it, the scenario keys
# and the scorer's checks, the world's pick rule.
dvlc_test(NAME test_capability
  SOURCES test_object_attributes.cpp test_capability_scenarios.cpp
  DEPS dvlc_sim_hal dvlc_onboard_reasoning fmt::fmt
  LABELS unit)
target_compile_definitions(test_capability PRIVATE DVLC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
