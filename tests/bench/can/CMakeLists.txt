# UDP CAN bus between two processes: frames/s and p99 latency (label bench).
add_executable(bench_udp_can_bus bench_udp_can_bus.cpp)
target_link_libraries(bench_udp_can_bus PRIVATE dvlc_drivers_can)
add_test(NAME bench_udp_can_bus COMMAND bench_udp_can_bus)
set_tests_properties(bench_udp_can_bus PROPERTIES LABELS bench TIMEOUT 120 RUN_SERIAL TRUE)
