# The DDS team link against real Cyclone DDS on loopback (config/cyclonedds.xml).
# Each test uses a domain id of its own (69..79, 91, 92) so that ctest -j cannot mix them.
set(_dds_xml DVLC_CYCLONEDDS_XML="${PROJECT_SOURCE_DIR}/config/cyclonedds.xml")

add_executable(dds_teammate dds_teammate.cpp)
target_link_libraries(dds_teammate PRIVATE dvlc_onboard_team)
target_compile_definitions(dds_teammate PRIVATE ${_dds_xml})

dvlc_test(NAME test_dds_team_link SOURCES test_dds_team_link.cpp DEPS dvlc_onboard_team dvlc_team_idl LABELS integration TIMEOUT 60)
target_compile_definitions(test_dds_team_link PRIVATE ${_dds_xml})

# The bus's packet-loss model against Cyclone's XmitLossiness (domains 86/87, one on the wire).
dvlc_test(NAME test_dds_packet_loss SOURCES test_dds_packet_loss.cpp DEPS dvlc_onboard_team LABELS integration TIMEOUT 60)
target_compile_definitions(test_dds_packet_loss PRIVATE ${_dds_xml})

dvlc_test(NAME test_dds_multiprocess SOURCES test_dds_multiprocess.cpp DEPS dvlc_onboard_team
          LABELS multiprocess TIMEOUT 90)
target_compile_definitions(test_dds_multiprocess PRIVATE ${_dds_xml} DDS_TEAMMATE_BIN="$<TARGET_FILE:dds_teammate>")
add_dependencies(test_dds_multiprocess dds_teammate)
# gtest_discover_tests splits a label list into separate properties, so the
# second label is set after discovery (keep the names in step with the TESTs).
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/dds_multiprocess_labels.cmake
     "set_tests_properties(DdsMultiprocess.KilledTeammateIsLostWithin3sAndCatchesUpAfterRestart\n"
     "  DdsMultiprocess.FastRestartIsReportedAsJoinedAgain\n"
     "  DdsMultiprocess.XmitLossinessThinsBestEffortStateButReliableStatementsAllArrive\n"
     "  PROPERTIES LABELS \"integration;multiprocess\")\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/dds_multiprocess_labels.cmake)

# A synthetic minute of team traffic (three robots), per-topic bytes printed.
add_executable(dds_traffic_minute dds_traffic_minute.cpp)
target_link_libraries(dds_traffic_minute PRIVATE dvlc_onboard_team)
target_compile_definitions(dds_traffic_minute PRIVATE ${_dds_xml})
add_test(NAME dds_traffic_minute COMMAND dds_traffic_minute)
set_tests_properties(dds_traffic_minute PROPERTIES LABELS "integration;bench" TIMEOUT 60)
