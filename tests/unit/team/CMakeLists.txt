dvlc_test(NAME test_team SOURCES test_team_codec.cpp test_memory_team_link.cpp DEPS dvlc_onboard_team)
