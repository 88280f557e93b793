# Fault matrix pieces (issue 9): parser, table, model/sensor fault wrappers, sticky door.
if(TARGET dvlc_faults_lib)
  dvlc_test(NAME test_fault_plan
    SOURCES test_fault_plan.cpp
    DEPS dvlc_faults_lib dvlc_runner
    LABELS unit)
endif()
