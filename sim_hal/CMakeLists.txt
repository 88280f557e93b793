add_subdirectory(world)
add_subdirectory(sensors)
add_subdirectory(kinematics)
add_subdirectory(devices)
# The simulated implementations of the hal/ interfaces and the world stepper.
dvlc_library(NAME dvlc_sim_hal PUBLIC_DEPS dvlc_sim_world dvlc_sim_sensors dvlc_sim_kinematics dvlc_sim_devices PRIVATE_DEPS yaml-cpp)
add_subdirectory(server)
