# Issue 9, security: forged team messages against real agents (in-process and
# over Cyclone DDS) and adversarial model replies.
add_library(dvlc_security_world STATIC security_world.cpp)
target_include_directories(dvlc_security_world PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dvlc_security_world PUBLIC dvlc_sim_hal dvlc_onboard_agent dvlc_onboard_daemon dvlc_onboard_team)
target_compile_definitions(dvlc_security_world PRIVATE DVLC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

dvlc_test(NAME test_forged_messages SOURCES test_forged_messages.cpp DEPS dvlc_security_world
          LABELS integration TIMEOUT 300)

dvlc_test(NAME test_adversarial_replies SOURCES test_adversarial_replies.cpp adversarial_reasoner.cpp
          DEPS dvlc_security_world LABELS integration TIMEOUT 600)

# Also against a running dvlcd (and its dvlc-world) started by the test, DDS domains 83..85.
dvlc_test(NAME test_dds_forged_publisher
          SOURCES test_dds_forged_publisher.cpp
                  ${PROJECT_SOURCE_DIR}/tools/dvlc/launch_plan.cpp
                  ${PROJECT_SOURCE_DIR}/tools/dvlc/process_group.cpp
          DEPS dvlc_runner dvlc_onboard_daemon dvlc_onboard_team dvlc_team_idl fmt::fmt
          LABELS "integration;multiprocess" TIMEOUT 180)
target_compile_definitions(test_dds_forged_publisher PRIVATE DVLC_CYCLONEDDS_XML="${PROJECT_SOURCE_DIR}/config/cyclonedds.xml"
                           DVLC_BIN_DIR="$<TARGET_FILE_DIR:dvlcd>" DVLC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_dds_forged_publisher dvlcd dvlc-world)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/dds_forged_labels.cmake
     "set_tests_properties(DdsForgedPublisher.ForgedMessagesAreRejectedAndCountedGenuineOnesArrive\n"
     "  DdsForgedPublisher.RunningDaemonRejectsAndCountsForgedAndReplayedMessages\n"
     "  PROPERTIES LABELS \"integration;multiprocess\" TIMEOUT 180)\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/dds_forged_labels.cmake)

dvlc_test(NAME test_fleet_key_config SOURCES test_fleet_key_config.cpp DEPS dvlc_onboard_daemon LABELS unit)
target_compile_definitions(test_fleet_key_config PRIVATE DVLC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# dvlc mission / dvlc status with --fleet-key against running dvlcd started
# by the test (an authenticated team), DDS domains 88..90.
dvlc_test(NAME test_operator_fleet_key
          SOURCES test_operator_fleet_key.cpp
                  ${PROJECT_SOURCE_DIR}/tools/dvlc/launch_plan.cpp
                  ${PROJECT_SOURCE_DIR}/tools/dvlc/process_group.cpp
          DEPS dvlc_runner dvlc_onboard_daemon dvlc_onboard_team fmt::fmt
          LABELS "integration;multiprocess" TIMEOUT 300)
target_compile_definitions(test_operator_fleet_key PRIVATE DVLC_BIN_DIR="$<TARGET_FILE_DIR:dvlc>" DVLC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_operator_fleet_key dvlc dvlcd dvlc-world)
