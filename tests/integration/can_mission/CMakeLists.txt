# The mission's manipulator on CAN (issue 5): a short mission where it opens a
# door through the CANopen master and simulated drives; bring-up, halt and
# fault injection of the composition.
dvlc_test(NAME test_can_mission
  SOURCES test_can_mission.cpp
  DEPS dvlc_runner
  LABELS integration
  TIMEOUT 300)
