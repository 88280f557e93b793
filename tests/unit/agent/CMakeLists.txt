# The agent loop on scripted reasoner replies in a small simulated world.
dvlc_test(NAME test_agent_loop
  SOURCES test_agent_loop.cpp scripted_reasoner.cpp
  DEPS dvlc_onboard_agent dvlc_sim_hal
  LABELS unit
  TIMEOUT 120)
