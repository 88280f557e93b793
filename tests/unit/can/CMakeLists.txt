dvlc_test(NAME test_can
  SOURCES test_can_frame_codecs.cpp test_canopen_codec.cpp test_cia402.cpp test_sdo_client.cpp
          test_memory_can_bus.cpp test_udp_can_bus.cpp test_master_sim_drive.cpp test_can_arm.cpp test_can_base_kinematics.cpp test_can_actuators.cpp
  DEPS dvlc_drivers_can dvlc_drivers_canopen dvlc_drivers_base dvlc_drivers_arm dvlc_sim_devices)
