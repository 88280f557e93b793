# The reply-parser fuzz target (label fuzz, run by `make test`). Sources in
# tests/fuzz/ (tests/CMakeLists.txt adds one folder per group: this one).
#  - With clang and -DDVLC_FUZZ=ON: a libFuzzer executable in this build.
#  - Always: reply_parser_fuzz_replay, the same target linked with a plain
#    main() that replays tests/fuzz/corpus/reply/ and mutates it for 10 s.
#  - When clang++ is installed: reply_parser_libfuzzer, built by
#    run_libfuzzer.sh with clang outside this (possibly gcc) build, 20 s.
set(_fuzz ${CMAKE_CURRENT_SOURCE_DIR}/..)
set(_corpus ${_fuzz}/corpus/reply)
if(DVLC_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES Clang)
  add_executable(reply_parser_fuzz ${_fuzz}/reply_parser_fuzz.cpp)
  target_link_libraries(reply_parser_fuzz PRIVATE dvlc_onboard_reasoning)
  target_compile_options(reply_parser_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(reply_parser_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  add_test(NAME reply_parser_fuzz COMMAND reply_parser_fuzz -max_total_time=20 ${_corpus})
  set_tests_properties(reply_parser_fuzz PROPERTIES LABELS fuzz TIMEOUT 120)
endif()

add_executable(reply_parser_fuzz_replay ${_fuzz}/reply_parser_fuzz.cpp ${_fuzz}/corpus_main.cpp)
target_link_libraries(reply_parser_fuzz_replay PRIVATE dvlc_onboard_reasoning)
add_test(NAME reply_parser_fuzz_replay COMMAND reply_parser_fuzz_replay --seconds 10 --seed 1 ${_corpus})
set_tests_properties(reply_parser_fuzz_replay PROPERTIES LABELS fuzz TIMEOUT 120)

find_program(DVLC_CLANGXX NAMES clang++ clang++-19 clang++-16 clang++-14)
if(DVLC_CLANGXX AND NOT (DVLC_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES Clang))
  add_test(NAME reply_parser_libfuzzer
    COMMAND ${_fuzz}/run_libfuzzer.sh ${DVLC_CLANGXX} ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/libfuzzer 20)
  set_tests_properties(reply_parser_libfuzzer PROPERTIES LABELS fuzz TIMEOUT 900)
endif()
