dvlc_bench(NAME bench_decision_cycle SOURCES bench_decision_cycle.cpp
  DEPS dvlc_sim_hal dvlc_onboard_mapping dvlc_onboard_exploration dvlc_onboard_planning dvlc_runner ${OpenCV_LIBS})
