# External odometry input (a LiDAR-inertial odometry process) over UDP.
dvlc_library(NAME dvlc_drivers_odometry PUBLIC_DEPS dvlc_hal)
