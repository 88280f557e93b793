# The in-process mission runner, shared by `dvlc run`, `dvlc demo`, `dvlc bench`
# and the integration tests.
file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(dvlc_runner STATIC ${_srcs})
target_include_directories(dvlc_runner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dvlc_runner PUBLIC dvlc_sim_hal dvlc_onboard_agent dvlc_onboard_daemon dvlc_drivers_arm dvlc_drivers_lidar
  PRIVATE GIF::GIF fmt::fmt)
