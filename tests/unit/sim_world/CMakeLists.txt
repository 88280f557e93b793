dvlc_test(NAME test_sim_world
  SOURCES test_geometry.cpp test_scenario_loader.cpp test_occupancy_raster.cpp test_shipped_scenarios.cpp test_world_generator.cpp
  DEPS dvlc_sim_world yaml-cpp fmt::fmt
  LABELS unit)
