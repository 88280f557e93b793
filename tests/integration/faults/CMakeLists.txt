# Missions under faults (issue 9): the expected behaviour of each, checked on
# the home scenario with the built-in reasoner (one ctest per fault).
if(TARGET dvlc_runner)
  dvlc_test(NAME test_fault_missions
    SOURCES test_fault_missions.cpp
    DEPS dvlc_runner
    LABELS integration
    TIMEOUT 240)
endif()

# Actuator faults (CAN bus-off, a drive faulting mid-motion) and LiDAR dropout
# against real agents in a small building, the manipulator on CAN (issue 9).
if(TARGET dvlc_runner)
  dvlc_test(NAME test_actuator_faults
    SOURCES test_actuator_faults.cpp
    DEPS dvlc_runner dvlc_security_world
    LABELS "integration;failsafe"
    TIMEOUT 240)
endif()
# A helper asked again for the door job it is doing (its requester presumed
# it lost) claims it again (issue 9, message loss).
dvlc_test(NAME test_loss_recovery
  SOURCES test_loss_recovery.cpp
  DEPS dvlc_security_world
  LABELS integration
  TIMEOUT 120)
# A door job from a rough fix (either end of the door, off its plane) opens
# the door, and a job reported done left the door open in the world.
dvlc_test(NAME test_door_job
  SOURCES test_door_job.cpp
  DEPS dvlc_security_world
  LABELS integration
  TIMEOUT 240)
dvlc_test(NAME test_lidar_dropout
  SOURCES test_lidar_dropout.cpp
  DEPS dvlc_security_world
  LABELS "integration;failsafe"
  TIMEOUT 180)
# dvlc_test's second label does not reach the discovered tests (it is read as
# a property name): the labels and timeouts set again, as in multiprocess/.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/failsafe_labels.cmake
     "set_tests_properties(ActuatorFaults.BusOffStopsTheManipulatorReleasesItsJobAndItRejoinsAfterRecovery\n"
     "  ActuatorFaults.DriveFaultMidMotionStopsEverythingAndTheJobIsGivenBack\n"
     "  PROPERTIES LABELS \"integration;failsafe\" TIMEOUT 240)\n"
     "set_tests_properties(LidarDropout.SilentLidarHoldsTheRobotAndNothingEntersTheMap\n"
     "  LidarDropout.EmptyRepeatedAndLateSweepsAreNotFused\n"
     "  PROPERTIES LABELS \"integration;failsafe\" TIMEOUT 180)\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/failsafe_labels.cmake)
