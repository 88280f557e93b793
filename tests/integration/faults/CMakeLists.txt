# Missions under faults (issue 9): the expected behaviour of each, checked on
# the home scenario with the built-in reasoner (one ctest per fault).
if(TARGET dvlc_runner)
  dvlc_test(NAME test_fault_missions
    SOURCES test_fault_missions.cpp
    DEPS dvlc_runner
    LABELS integration
    TIMEOUT 240)
endif()
