# Velodyne VLP-16: packet codec, sweep assembler, UDP receiver (hal::Lidar),
# and the encoder + sender the simulator uses to emit the same packets.
dvlc_library(NAME dvlc_drivers_lidar PUBLIC_DEPS dvlc_hal)
