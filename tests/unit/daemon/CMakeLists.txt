dvlc_test(NAME test_daemon_notify SOURCES test_sd_notify.cpp DEPS dvlc_onboard_daemon dvlc_drivers_can)
dvlc_test(NAME test_daemon_lifecycle SOURCES test_lifecycle.cpp DEPS dvlc_onboard_daemon)
dvlc_test(NAME test_robot_config SOURCES test_robot_config.cpp DEPS dvlc_onboard_daemon)
dvlc_test(NAME test_motion_limits SOURCES test_motion_limits.cpp DEPS dvlc_onboard_daemon dvlc_onboard_agent)
dvlc_test(NAME test_saved_agent_state SOURCES test_saved_agent_state.cpp DEPS dvlc_onboard_daemon)
dvlc_test(NAME test_dvlcd_process SOURCES test_dvlcd_process.cpp DEPS nlohmann_json::nlohmann_json LABELS "unit;sigterm" TIMEOUT 60)
target_compile_definitions(test_dvlcd_process PRIVATE DVLCD_BINARY="$<TARGET_FILE:dvlcd>")
target_include_directories(test_dvlcd_process PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(test_dvlcd_process dvlcd)
dvlc_test(NAME test_dvlc_world_process SOURCES test_dvlc_world_process.cpp LABELS "unit;sigterm" TIMEOUT 60)
target_compile_definitions(test_dvlc_world_process PRIVATE DVLC_WORLD_BINARY="$<TARGET_FILE:dvlc-world>")
target_include_directories(test_dvlc_world_process PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(test_dvlc_world_process dvlc-world)

# dvlcd --check-config on every YAML shipped in config/ (robot files, the team
# file, the scenarios), and on broken ones of each kind.
file(GLOB_RECURSE _configs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/config/*.yaml)
foreach(_cfg ${_configs})
  get_filename_component(_n ${_cfg} NAME_WE)
  add_test(NAME dvlcd_check_config_${_n} COMMAND dvlcd --check-config ${_cfg})
  set_tests_properties(dvlcd_check_config_${_n} PROPERTIES LABELS unit)
endforeach()
add_test(NAME dvlcd_check_config_broken
  COMMAND sh -c "$<TARGET_FILE:dvlcd> --check-config ${CMAKE_CURRENT_SOURCE_DIR}/data/broken_robot.yaml > broken.out; rc=$?; cat broken.out; [ $rc -eq 1 ] && grep -q 'broken_robot.yaml:[0-9]*: can.arm.nodes\\[2\\]: node id 12' broken.out")
add_test(NAME dvlcd_check_config_broken_team
  COMMAND sh -c "$<TARGET_FILE:dvlcd> --check-config ${CMAKE_CURRENT_SOURCE_DIR}/data/broken_team.yaml > broken_team.out; rc=$?; cat broken_team.out; [ $rc -eq 1 ] && grep -q 'broken_team.yaml:9: robots\\[1\\].id: duplicate' broken_team.out && grep -q 'broken_team.yaml:13: robots\\[1\\].max_speed' broken_team.out")
add_test(NAME dvlcd_check_config_broken_scenario
  COMMAND sh -c "$<TARGET_FILE:dvlcd> --check-config ${CMAKE_CURRENT_SOURCE_DIR}/data/broken_scenario.yaml > broken_scenario.out; rc=$?; cat broken_scenario.out; [ $rc -eq 1 ] && grep -q 'broken_scenario.yaml:10: objects\\[0\\].position: .*outside' broken_scenario.out && grep -q 'broken_scenario.yaml:16: mission.success.found: unknown key' broken_scenario.out")
set_tests_properties(dvlcd_check_config_broken dvlcd_check_config_broken_team dvlcd_check_config_broken_scenario
  PROPERTIES LABELS unit)

# make install into a temporary DESTDIR, and systemd-analyze verify on the units.
add_test(NAME install_layout COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_install_layout.sh ${PROJECT_BINARY_DIR})
set_tests_properties(install_layout PROPERTIES LABELS "unit;install" TIMEOUT 120)
