# Fuzz targets of issue 9 (label fuzz, run briefly by `make test`, longer by
# `make fuzz`). Harnesses in tests/fuzz/<name>_fuzz.cpp, seed corpora (and
# kept crash inputs) in tests/fuzz/corpus/<name>/.
#  - Always: <name>_fuzz_replay, the target linked with corpus_main.cpp (any
#    compiler): replays the corpus, then mutates it for 3 s.
#  - When clang++ is installed: <name>_libfuzzer, built by run_libfuzzer.sh
#    with clang, ASan and UBSan outside this build, run for 10 s.
set(_fuzz ${CMAKE_CURRENT_SOURCE_DIR}/..)
find_program(DVLC_CLANGXX NAMES clang++ clang++-19 clang++-16 clang++-14)
set(DVLC_FUZZ_SECONDS 10 CACHE STRING "seconds each libFuzzer target runs in make test")

function(dvlc_fuzz_target NAME)
  cmake_parse_arguments(A "" "" "DEPS;DEFS" ${ARGN})
  add_executable(${NAME}_fuzz_replay ${_fuzz}/${NAME}_fuzz.cpp ${_fuzz}/corpus_main.cpp)
  target_include_directories(${NAME}_fuzz_replay PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${NAME}_fuzz_replay PRIVATE ${A_DEPS})
  if(A_DEFS)
    target_compile_definitions(${NAME}_fuzz_replay PRIVATE ${A_DEFS})
  endif()
  add_test(NAME ${NAME}_fuzz_replay COMMAND ${NAME}_fuzz_replay --seconds 3 --seed 1 ${_fuzz}/corpus/${NAME})
  set_tests_properties(${NAME}_fuzz_replay PROPERTIES LABELS fuzz TIMEOUT 120)
  if(DVLC_CLANGXX)
    add_test(NAME ${NAME}_libfuzzer
      COMMAND ${_fuzz}/run_libfuzzer.sh ${DVLC_CLANGXX} ${PROJECT_SOURCE_DIR}
              ${CMAKE_CURRENT_BINARY_DIR}/libfuzzer/${NAME} ${DVLC_FUZZ_SECONDS} ${NAME})
    set_tests_properties(${NAME}_libfuzzer PROPERTIES LABELS fuzz TIMEOUT 900)
  endif()
endfunction()

dvlc_fuzz_target(team_codec DEPS dvlc_onboard_team)
dvlc_fuzz_target(auth_envelope DEPS dvlc_onboard_team)
dvlc_fuzz_target(cannelloni DEPS dvlc_drivers_can)
dvlc_fuzz_target(canopen DEPS dvlc_drivers_canopen)
dvlc_fuzz_target(vlp16 DEPS dvlc_drivers_lidar)
dvlc_fuzz_target(scenario_loader DEPS dvlc_sim_world)
dvlc_fuzz_target(robot_config DEPS dvlc_onboard_daemon DEFS DVLC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
