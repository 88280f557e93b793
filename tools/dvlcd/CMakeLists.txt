file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(dvlcd ${_srcs})
target_link_libraries(dvlcd PRIVATE dvlc_onboard_daemon dvlc_drivers_can CLI11::CLI11 spdlog::spdlog fmt::fmt)
install(TARGETS dvlcd RUNTIME DESTINATION bin)
