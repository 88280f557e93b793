dvlc_library(NAME dvlc_onboard_mapping PUBLIC_DEPS dvlc_hal PRIVATE_DEPS dvlc_octomap ${OpenCV_LIBS})
