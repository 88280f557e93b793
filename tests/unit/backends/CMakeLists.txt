dvlc_test(NAME test_backends
  SOURCES test_prompt_library.cpp test_chat_protocol.cpp test_bbox_and_schemas.cpp test_record_replay.cpp
  DEPS dvlc_onboard_reasoning)
