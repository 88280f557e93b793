dvlc_library(NAME dvlc_hal)
