# Rooms the segmentation must still see as rooms (narrow, cluttered).
dvlc_test(NAME test_narrow_rooms
  SOURCES test_narrow_rooms.cpp
  DEPS dvlc_bench_lib fmt::fmt
  LABELS integration
  TIMEOUT 600)
