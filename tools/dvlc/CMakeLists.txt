file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(dvlc ${_srcs})
target_link_libraries(dvlc PRIVATE dvlc_runner dvlc_bench_lib dvlc_faults_lib CLI11::CLI11 fmt::fmt OpenSSL::Crypto)
install(TARGETS dvlc RUNTIME DESTINATION bin)
