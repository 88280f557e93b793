# The failsafe test: master and simulated drives in two processes on the UDP bus.
foreach(_helper failsafe_master failsafe_drives)
  add_executable(can_${_helper} ${_helper}.cpp)
  target_link_libraries(can_${_helper} PRIVATE dvlc_drivers_base dvlc_sim_devices)
endforeach()
dvlc_test(NAME test_can_failsafe SOURCES test_failsafe.cpp DEPS dvlc_drivers_can LABELS failsafe TIMEOUT 60)
target_compile_definitions(test_can_failsafe PRIVATE
  CAN_FAILSAFE_MASTER="$<TARGET_FILE:can_failsafe_master>"
  CAN_FAILSAFE_DRIVES="$<TARGET_FILE:can_failsafe_drives>"
  CAN_FAILSAFE_REPORT="${CMAKE_BINARY_DIR}/failsafe_stop_time.txt")
add_dependencies(test_can_failsafe can_failsafe_master can_failsafe_drives)
