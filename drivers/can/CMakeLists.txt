dvlc_library(NAME dvlc_drivers_can PUBLIC_DEPS dvlc_hal Threads::Threads)
