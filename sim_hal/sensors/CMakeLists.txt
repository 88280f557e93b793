dvlc_library(NAME dvlc_sim_sensors PUBLIC_DEPS dvlc_sim_world PRIVATE_DEPS ${OpenCV_LIBS})
