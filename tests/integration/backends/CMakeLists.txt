# The HTTP backend against a real vlm_server on loopback (label integration).
dvlc_test(NAME test_http_backend
  SOURCES test_http_backend.cpp
  DEPS dvlc_onboard_reasoning
  LABELS integration TIMEOUT 120)

# The whole home mission over HTTP against `dvlc vlm-serve`, then replayed
# from its transcript; once clean, once with 10 % malformed + 10 % out-of-range
# replies. The live run uses the modelled HTTP latency (2 s of sim time per
# reply), so its outcome does not depend on the machine's load and the replay
# must reproduce it exactly; part of `make test` (label integration). The
# budget (400 sim s, success still required) bounds a failing run's wall time.
# Needs the dvlc binary (built with the runner).
if(TARGET dvlc)
  add_test(NAME backends_e2e_home_http
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e_home_http.sh $<TARGET_FILE:dvlc> ${CMAKE_CURRENT_BINARY_DIR}/e2e_clean
            --http-latency 2 --budget 400)
  add_test(NAME backends_e2e_home_http_faults
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e_home_http.sh $<TARGET_FILE:dvlc> ${CMAKE_CURRENT_BINARY_DIR}/e2e_faults
            --http-latency 2 --budget 400 --fault-malformed 0.1 --fault-out-of-range 0.1 --seed 7)
  set_tests_properties(backends_e2e_home_http backends_e2e_home_http_faults PROPERTIES
    LABELS integration TIMEOUT 600 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()
