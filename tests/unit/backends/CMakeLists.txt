dvlc_test(NAME test_backends
  SOURCES test_prompt_library.cpp test_chat_protocol.cpp test_bbox_and_schemas.cpp test_record_replay.cpp
  DEPS dvlc_onboard_reasoning)
# The reasoner factory: the robot YAML's and dvlc run's settings in the HTTP client that runs.
dvlc_test(NAME test_reasoner_factory SOURCES test_reasoner_factory.cpp DEPS dvlc_runner)
