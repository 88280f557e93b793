dvlc_test(NAME test_bench_determinism
  SOURCES test_bench_determinism.cpp
  DEPS dvlc_bench_lib fmt::fmt
  LABELS integration
  TIMEOUT 600)
