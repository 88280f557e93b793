# SocketCAN tests. On a kernel without AF_CAN or without vcan0 they skip with
# the reason (label unit); the qemu runner boots a Debian kernel
# with vcan and runs the same binary inside it (label vcan).
dvlc_test(NAME test_can_socketcan
  SOURCES test_socketcan_bus.cpp test_socketcan_master.cpp
  DEPS dvlc_drivers_can dvlc_drivers_base dvlc_drivers_arm dvlc_sim_devices
  LABELS unit)  # one label: dvlc_test passes LABELS unquoted to gtest_discover_tests

add_test(NAME vcan_qemu_socketcan
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_in_qemu.sh
          --cache ${CMAKE_BINARY_DIR}/vcan-cache --timeout 240
          -- $<TARGET_FILE:test_can_socketcan> --gtest_color=no)
set_tests_properties(vcan_qemu_socketcan PROPERTIES
  LABELS vcan SKIP_RETURN_CODE 77 TIMEOUT 420 RUN_SERIAL TRUE)
