# dvlcd's resident memory over a 2-hour sim mission (label bench: not in make test).
dvlc_test(NAME bench_dvlcd_memory
  SOURCES bench_dvlcd_memory.cpp
          ${PROJECT_SOURCE_DIR}/tools/dvlc/launch_plan.cpp
          ${PROJECT_SOURCE_DIR}/tools/dvlc/process_group.cpp
          ${PROJECT_SOURCE_DIR}/tools/dvlc/operator_link.cpp
  DEPS dvlc_runner dvlc_onboard_daemon dvlc_onboard_team dvlc_drivers_can fmt::fmt yaml-cpp
  LABELS bench TIMEOUT 7200)
target_compile_definitions(bench_dvlcd_memory PRIVATE DVLC_BIN_DIR="$<TARGET_FILE_DIR:dvlc>" DVLC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(bench_dvlcd_memory dvlc dvlcd dvlc-world)
