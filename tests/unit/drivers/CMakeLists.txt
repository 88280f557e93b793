dvlc_test(NAME test_vlp16 SOURCES test_vlp16.cpp DEPS dvlc_drivers_lidar)
