# The HTTP backend against a real vlm_server on loopback (label integration).
dvlc_test(NAME test_http_backend
  SOURCES test_http_backend.cpp
  DEPS dvlc_onboard_reasoning
  LABELS integration TIMEOUT 120)
