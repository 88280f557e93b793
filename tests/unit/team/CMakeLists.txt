dvlc_test(NAME test_team SOURCES test_team_codec.cpp test_memory_team_link.cpp test_packet_loss_model.cpp DEPS dvlc_onboard_team)
dvlc_test(NAME test_team_auth SOURCES test_auth_envelope.cpp test_authenticated_team_link.cpp DEPS dvlc_onboard_team)
dvlc_test(NAME test_fleet_clock_follower
          SOURCES test_fleet_clock_follower.cpp ${PROJECT_SOURCE_DIR}/tools/dvlc/fleet_clock_follower.cpp
          DEPS dvlc_onboard_team OpenSSL::Crypto)
dvlc_test(NAME test_dds_message_mapping SOURCES test_dds_message_mapping.cpp DEPS dvlc_onboard_team dvlc_team_idl)
