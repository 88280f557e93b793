# The three capability tasks end to end with full D-VLC (each must succeed),
# and the ablations' failures that come from their mechanism.
dvlc_test(NAME test_capability_missions
  SOURCES test_capability_missions.cpp
  DEPS dvlc_bench_lib fmt::fmt
  LABELS integration
  TIMEOUT 600)
