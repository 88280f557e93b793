# The HTTP backend against a real vlm_server on loopback (label integration).
dvlc_test(NAME test_http_backend
  SOURCES test_http_backend.cpp
  DEPS dvlc_onboard_reasoning
  LABELS integration TIMEOUT 120)

# The whole home mission over HTTP against `dvlc vlm-serve`, then replayed
# from its transcript; once clean, once with 10 % malformed + 10 % out-of-range
# replies and 5 % HTTP 500 (retried). The live run uses the modelled HTTP
# latency (2 s of sim time per reply), so its outcome does not depend on the
# machine's load and the replay must reproduce it exactly; part of `make test` (label integration). The
# budget (400 sim s, success still required) bounds a failing run's wall time.
# Needs the dvlc binary (built with the runner).
if(TARGET dvlc)
  add_test(NAME backends_e2e_home_http
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e_home_http.sh $<TARGET_FILE:dvlc> ${CMAKE_CURRENT_BINARY_DIR}/e2e_clean
            --http-latency 2 --budget 400)
  add_test(NAME backends_e2e_home_http_faults
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e_home_http.sh $<TARGET_FILE:dvlc> ${CMAKE_CURRENT_BINARY_DIR}/e2e_faults
            --http-latency 2 --budget 400 --fault-malformed 0.1 --fault-out-of-range 0.1 --fault-http500 0.05 --seed 7)
  set_tests_properties(backends_e2e_home_http backends_e2e_home_http_faults PROPERTIES
    LABELS integration TIMEOUT 600 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

  # The issue's "Checked by", exactly as written: `dvlc vlm-serve --port P`,
  # the home mission over HTTP with the measured latency (no --http-latency,
  # no --budget), recorded, replayed; same success, completion time and
  # steps; per-robot tokens and retries equal to the transcript's; the
  # server stopped. About 20 s of wall time (the scripts' own timeouts end
  # them before ctest's).
  add_test(NAME backends_checked_by_home_http
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checked_by_home_http.sh $<TARGET_FILE:dvlc> ${CMAKE_CURRENT_BINARY_DIR}/checked_by)
  # --vlm-total-timeout-ms against a server delaying every answer by 2 s.
  add_test(NAME backends_http_client_timeout
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/http_client_timeout.sh $<TARGET_FILE:dvlc> ${CMAKE_CURRENT_BINARY_DIR}/client_timeout)
  set_tests_properties(backends_checked_by_home_http backends_http_client_timeout PROPERTIES
    LABELS integration TIMEOUT 600 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()
