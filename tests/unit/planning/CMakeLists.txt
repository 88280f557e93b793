dvlc_test(NAME test_planning
  SOURCES test_astar.cpp test_astar_order.cpp test_distance_field.cpp test_base_follower.cpp test_drone_planner.cpp test_arm_planner.cpp
  DEPS dvlc_onboard_planning)
