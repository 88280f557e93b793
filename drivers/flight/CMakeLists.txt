# Flight controllers: MAVLink 2 over UDP to a PX4 / ArduPilot autopilot
# (codec, frame parser, ENU -> NED setpoints, the hal::Flight driver).
dvlc_library(NAME dvlc_drivers_flight PUBLIC_DEPS dvlc_hal)
