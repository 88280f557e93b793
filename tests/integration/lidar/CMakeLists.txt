# The simulated LiDAR through the real VLP-16 path (issue 8): the loopback
# composition's conversion, and the home mission with `--lidar vlp16`.
if(TARGET dvlc_runner)
  dvlc_test(NAME test_vlp16_mission
    SOURCES test_vlp16_mission.cpp
    DEPS dvlc_runner
    LABELS integration
    TIMEOUT 400)
endif()
