# The agent loop on scripted reasoner replies in a small simulated world.
dvlc_test(NAME test_agent_loop
  SOURCES test_agent_loop.cpp scripted_reasoner.cpp
  DEPS dvlc_onboard_agent dvlc_sim_hal
  LABELS unit
  TIMEOUT 120)
# What one decision cycle's compute sample is made of (report.json decision_cycle_ms).
dvlc_test(NAME test_decision_cycle_meter
  SOURCES test_decision_cycle_meter.cpp
  DEPS dvlc_onboard_agent
  LABELS unit
  TIMEOUT 60)
# Stall detection: commanded to move, not moving (the contact's side).
dvlc_test(NAME test_stall_detector
  SOURCES test_stall_detector.cpp
  DEPS dvlc_onboard_agent
  LABELS unit
  TIMEOUT 30)
# How lossy a teammate's state link is, and the silence that then means lost.
dvlc_test(NAME test_link_loss_estimator
  SOURCES test_link_loss_estimator.cpp
  DEPS dvlc_onboard_agent
  LABELS unit
  TIMEOUT 30)
# What one LiDAR sweep says about a doorway: closed, open or unknown (the door job's check).
dvlc_test(NAME test_doorway_view
  SOURCES test_doorway_view.cpp
  DEPS dvlc_onboard_agent
  LABELS unit
  TIMEOUT 30)
# The found-target records: repeated sightings, and a far fix corrected by a near one.
dvlc_test(NAME test_task_history
  SOURCES test_task_history.cpp
  DEPS dvlc_onboard_agent
  LABELS unit
  TIMEOUT 30)
# What a scene statement names, and what a room check counts of it.
dvlc_test(NAME test_scene_objects
  SOURCES test_scene_objects.cpp
  DEPS dvlc_onboard_agent
  LABELS unit
  TIMEOUT 30)
