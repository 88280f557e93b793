dvlc_test(NAME test_bench
  SOURCES test_lower_bound.cpp test_bench_plan.cpp test_bench_table.cpp test_trial_pool.cpp test_bench_policy.cpp test_tick_pool.cpp test_ahead_answerer.cpp
  DEPS dvlc_bench_lib fmt::fmt ${OpenCV_LIBS}
  LABELS unit)
