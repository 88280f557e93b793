file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(dvlc-world ${_srcs})
target_link_libraries(dvlc-world PRIVATE dvlc_runner dvlc_sim_server dvlc_sim_hal dvlc_onboard_daemon
  dvlc_onboard_reasoning CLI11::CLI11 fmt::fmt)
install(TARGETS dvlc-world RUNTIME DESTINATION bin)
