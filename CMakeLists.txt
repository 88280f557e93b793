cmake_minimum_required(VERSION 3.25)
project(dvlc VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(DVLC_ASAN "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DVLC_FUZZ "Build libFuzzer targets (needs clang)" OFF)
if(DVLC_ASAN)
  # -O1, as ASan's documentation advises: at -O0 the whole missions ran two
  # to three times slower and two of them went over their timeouts. Line
  # tables (-g1) are all its reports need.
  set(CMAKE_C_FLAGS_DEBUG "-O1 -g1")
  set(CMAKE_CXX_FLAGS_DEBUG "-O1 -g1")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Eigen turns its glibc-malloc-is-aligned assumption off under ASan and
  # allocates matrices with its own offset ("handmade") aligned malloc; the
  # Debian OMPL/PCL/Ceres libraries, built without ASan, free such matrices
  # with plain free() (ASan: bad-free in ~RealVectorRandomLinearProjectionEvaluator).
  # Keep the assumption those libraries were built with.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

add_compile_options(-Wall -Wextra -Wno-unused-parameter -Wno-missing-field-initializers)

include(cmake/Dependencies.cmake)
include(cmake/DvlcTargets.cmake)

enable_testing()

add_subdirectory(hal)
add_subdirectory(drivers)
add_subdirectory(sim_hal)
add_subdirectory(onboard)
add_subdirectory(tools)
add_subdirectory(tests)

# make install: binaries (each tools/*/CMakeLists.txt), prompts, example
# configuration and the systemd units (ExecStart follows the install prefix).
install(DIRECTORY prompts/ DESTINATION share/dvlc/prompts)
install(DIRECTORY config/ DESTINATION share/dvlc/config)
install(CODE "set(DVLC_SOURCE_DIR \"${PROJECT_SOURCE_DIR}\")\nset(DVLC_BINARY_DIR \"${PROJECT_BINARY_DIR}\")")
install(SCRIPT systemd/install_units.cmake)
