# dvlc-world and one dvlcd per robot as separate processes (DDS on loopback,
# then across network namespaces): the mission, a robot killed and restarted,
# team bandwidth. Each test uses DDS domains of its own (40..49).
dvlc_test(NAME test_multiprocess_mission
  SOURCES test_multiprocess_mission.cpp
          ${PROJECT_SOURCE_DIR}/tools/dvlc/launch_plan.cpp
          ${PROJECT_SOURCE_DIR}/tools/dvlc/process_group.cpp
          ${PROJECT_SOURCE_DIR}/tools/dvlc/operator_link.cpp
  DEPS dvlc_runner dvlc_onboard_daemon dvlc_onboard_team dvlc_drivers_can fmt::fmt
  LABELS multiprocess TIMEOUT 300)
target_compile_definitions(test_multiprocess_mission PRIVATE DVLC_BIN_DIR="$<TARGET_FILE_DIR:dvlc>")
add_dependencies(test_multiprocess_mission dvlc dvlcd dvlc-world)
# The whole-mission runs (loopback, namespaces) are part of `make test` again
# since opened doors lead somewhere (the garage was the home mission's failure
# under load). Labels set after discovery (see dvlc_test).
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/multiprocess_labels.cmake
     "set_tests_properties(MultiprocessMission.KilledDroneIsNoticedWithin3sAndRejoinsAfterRestart\n"
     "  MultiprocessMission.HomeAsFourProcessesOnLoopback\n"
     "  MultiprocessMission.HomeAcrossNetworkNamespaces\n"
     "  PROPERTIES LABELS \"integration;multiprocess\" TIMEOUT 300)\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/multiprocess_labels.cmake)

# The simulator link's codecs and remote actuators (pure, no DDS).
dvlc_test(NAME test_sim_wire SOURCES test_sim_wire.cpp DEPS dvlc_sim_server LABELS unit)

# dvlcd's SIGTERM/SIGINT and restart against a real dvlc-world (drive trace),
# and `dvlc status --once` on a small running team. Domains 50..55.
foreach(_t test_daemon_signals test_dvlc_status)
  dvlc_test(NAME ${_t}
    SOURCES ${_t}.cpp
            ${PROJECT_SOURCE_DIR}/tools/dvlc/launch_plan.cpp
            ${PROJECT_SOURCE_DIR}/tools/dvlc/process_group.cpp
            ${PROJECT_SOURCE_DIR}/tools/dvlc/operator_link.cpp
    DEPS dvlc_runner dvlc_onboard_daemon dvlc_onboard_team dvlc_drivers_can fmt::fmt
    LABELS "integration;multiprocess" TIMEOUT 400)
  target_compile_definitions(${_t} PRIVATE DVLC_BIN_DIR="$<TARGET_FILE_DIR:dvlc>" DVLC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${_t} dvlc dvlcd dvlc-world)
endforeach()
# Two labels do not survive gtest_discover_tests' PROPERTIES here (the second
# label and the TIMEOUT are lost): set them after discovery, as above.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/daemon_labels.cmake
     "set_tests_properties(DaemonSignals.SigtermStopsWheelsTellsTeamAndStateIsRestored\n"
     "  DaemonSignals.SigintStopsWheelsTellsTeamAndStateIsRestored\n"
     "  DvlcStatus.OnceShowsARowPerRobotWithModeAndRecentMessage\n"
     "  PROPERTIES LABELS \"integration;multiprocess\" TIMEOUT 400)\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/daemon_labels.cmake)

# dvlcd with the HTTP backend against a VLM server in the test: the robot
# YAML's client settings and the report's per-robot tokens and retries.
# Domains 60, 61.
dvlc_test(NAME test_dvlcd_http_reasoner
  SOURCES test_dvlcd_http_reasoner.cpp
          ${PROJECT_SOURCE_DIR}/tools/dvlc/launch_plan.cpp
          ${PROJECT_SOURCE_DIR}/tools/dvlc/process_group.cpp
          ${PROJECT_SOURCE_DIR}/tools/dvlc/operator_link.cpp
  DEPS dvlc_runner dvlc_onboard_daemon dvlc_onboard_team dvlc_onboard_reasoning dvlc_drivers_can fmt::fmt
  LABELS "integration;multiprocess" TIMEOUT 400)
target_compile_definitions(test_dvlcd_http_reasoner PRIVATE DVLC_BIN_DIR="$<TARGET_FILE_DIR:dvlc>"
                           DVLC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_dvlcd_http_reasoner dvlc dvlcd dvlc-world)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/dvlcd_http_labels.cmake
     "set_tests_properties(DvlcdHttpReasoner.YamlClientSettingsAndVlmFiguresReachTheReport\n"
     "  PROPERTIES LABELS \"integration;multiprocess\" TIMEOUT 400)\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/dvlcd_http_labels.cmake)
