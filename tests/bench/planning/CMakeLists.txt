dvlc_bench(NAME bench_planning SOURCES bench_planning.cpp DEPS dvlc_onboard_planning)
