# Cameras over OpenCV's VideoCapture (V4L2 devices, stream URLs, files).
dvlc_library(NAME dvlc_drivers_camera PUBLIC_DEPS dvlc_hal Threads::Threads PRIVATE_DEPS ${OpenCV_LIBS})
