dvlc_test(NAME test_reasoning
  SOURCES test_contracts.cpp test_reply_validator.cpp test_task_language.cpp test_room_rules.cpp
          test_builtin_reasoner.cpp test_builtin_vision.cpp test_reasoner_wrappers.cpp
  DEPS dvlc_onboard_reasoning)
