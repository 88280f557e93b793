# dvlc faults: missions under each fault of the matrix (issue 9), the table.
file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(dvlc_faults_lib STATIC ${_srcs})
target_include_directories(dvlc_faults_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dvlc_faults_lib PUBLIC dvlc_bench_lib dvlc_runner PRIVATE fmt::fmt)
