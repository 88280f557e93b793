dvlc_test(NAME test_sim_sensors
  SOURCES test_ray_caster.cpp test_bodies_doors.cpp test_camera.cpp test_sim_robot.cpp
  DEPS dvlc_sim_hal)
