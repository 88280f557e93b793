dvlc_test(NAME test_vlp16 SOURCES test_vlp16.cpp DEPS dvlc_drivers_lidar)
dvlc_test(NAME test_udp_odometry SOURCES test_udp_odometry.cpp DEPS dvlc_drivers_odometry)
dvlc_test(NAME test_video_capture_camera SOURCES test_video_capture_camera.cpp DEPS dvlc_drivers_camera ${OpenCV_LIBS})
