dvlc_test(NAME test_vlp16 SOURCES test_vlp16.cpp DEPS dvlc_drivers_lidar)
dvlc_test(NAME test_udp_odometry SOURCES test_udp_odometry.cpp DEPS dvlc_drivers_odometry)
