dvlc_test(NAME test_bench_determinism
  SOURCES test_bench_determinism.cpp
  DEPS dvlc_bench_lib fmt::fmt
  LABELS integration
  TIMEOUT 600)
# The report of `dvlc run` does not depend on the threads the robots tick on.
dvlc_test(NAME test_run_threads
  SOURCES test_run_threads.cpp
  DEPS dvlc_runner
  LABELS integration
  TIMEOUT 300)
# `dvlc run --scenario gen:KIND:N` (a generated building, written next to
# the report).
if(TARGET dvlc)
  add_test(NAME dvlc_run_generated_building
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_generated.sh $<TARGET_FILE:dvlc> ${CMAKE_CURRENT_BINARY_DIR}/run_generated)
  set_tests_properties(dvlc_run_generated_building PROPERTIES
    LABELS integration TIMEOUT 300 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()
