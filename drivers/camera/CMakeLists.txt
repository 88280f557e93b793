dvlc_library(NAME dvlc_drivers_camera PUBLIC_DEPS dvlc_hal PRIVATE_DEPS ${OpenCV_LIBS})
