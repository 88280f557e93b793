dvlc_test(NAME test_sim_sensors
  SOURCES test_ray_caster.cpp test_bodies_doors.cpp test_camera.cpp
  DEPS dvlc_sim_world dvlc_sim_sensors dvlc_sim_kinematics)
