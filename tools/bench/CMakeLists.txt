# dvlc bench: trials in worker processes, the known-map lower bound, the table.
file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(dvlc_bench_lib STATIC ${_srcs})
target_include_directories(dvlc_bench_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dvlc_bench_lib PUBLIC dvlc_runner PRIVATE fmt::fmt ${OpenCV_LIBS})
