# Missions on generated buildings the agent once failed, kept as fixtures.
dvlc_test(NAME test_unseen_buildings
  SOURCES test_unseen_buildings.cpp
  DEPS dvlc_bench_lib fmt::fmt
  LABELS integration
  TIMEOUT 600)
