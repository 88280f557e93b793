# dvlc_library(NAME <target> [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# One library per folder: every *.cpp in the calling folder is a source.
# A folder with no sources yet becomes an INTERFACE library.
function(dvlc_library)
  cmake_parse_arguments(A "" "NAME" "PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
  if(_srcs)
    add_library(${A_NAME} STATIC ${_srcs})
    target_include_directories(${A_NAME} PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(${A_NAME} PUBLIC ${A_PUBLIC_DEPS} PRIVATE ${A_PRIVATE_DEPS})
  else()
    add_library(${A_NAME} INTERFACE)
    target_include_directories(${A_NAME} INTERFACE ${PROJECT_SOURCE_DIR})
    target_link_libraries(${A_NAME} INTERFACE ${A_PUBLIC_DEPS})
  endif()
endfunction()

# dvlc_test(NAME <exe> SOURCES ... DEPS ... [LABELS ...] [TIMEOUT s])
# A GoogleTest executable; each TEST becomes a ctest case with the labels.
include(GoogleTest)
function(dvlc_test)
  cmake_parse_arguments(A "" "NAME;TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  if(NOT A_LABELS)
    set(A_LABELS unit)
  endif()
  if(NOT A_TIMEOUT)
    set(A_TIMEOUT 120)
  endif()
  add_executable(${A_NAME} ${A_SOURCES})
  target_link_libraries(${A_NAME} PRIVATE ${A_DEPS} GTest::gtest GTest::gtest_main GTest::gmock Threads::Threads)
  # Labels and timeout are set after discovery, from an include file ctest
  # reads after the discovered list: passed through gtest_discover_tests'
  # PROPERTIES, a list of labels loses all but its first element and the
  # properties after it (TIMEOUT).
  gtest_discover_tests(${A_NAME}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    TEST_LIST ${A_NAME}_TESTS
    DISCOVERY_TIMEOUT 60)
  set(_inc "${CMAKE_CURRENT_BINARY_DIR}/${A_NAME}_properties.cmake")
  file(WRITE "${_inc}"
    "if(${A_NAME}_TESTS)\n"
    "  set_tests_properties(\${${A_NAME}_TESTS} PROPERTIES LABELS \"${A_LABELS}\" TIMEOUT ${A_TIMEOUT})\n"
    "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${_inc}")
endfunction()

# dvlc_bench(NAME <exe> SOURCES ... DEPS ...): Google Benchmark, label bench.
function(dvlc_bench)
  cmake_parse_arguments(A "" "NAME" "SOURCES;DEPS" ${ARGN})
  add_executable(${A_NAME} ${A_SOURCES})
  target_link_libraries(${A_NAME} PRIVATE ${A_DEPS} benchmark::benchmark Threads::Threads)
  add_test(NAME ${A_NAME} COMMAND ${A_NAME} --benchmark_min_time=0.2)
  set_tests_properties(${A_NAME} PROPERTIES LABELS bench WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()
