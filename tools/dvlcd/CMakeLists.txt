file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(dvlcd ${_srcs})
target_link_libraries(dvlcd PRIVATE dvlc_runner dvlc_onboard_daemon dvlc_onboard_team dvlc_sim_server dvlc_drivers_can
  dvlc_drivers_arm dvlc_drivers_lidar dvlc_drivers_camera dvlc_drivers_odometry dvlc_drivers_flight CLI11::CLI11 spdlog::spdlog fmt::fmt)
install(TARGETS dvlcd RUNTIME DESTINATION bin)
