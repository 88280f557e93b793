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
