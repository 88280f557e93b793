dvlc_test(NAME test_sim_world
  SOURCES test_geometry.cpp test_scenario_loader.cpp test_occupancy_raster.cpp
  DEPS dvlc_sim_world yaml-cpp fmt::fmt
  LABELS unit)
