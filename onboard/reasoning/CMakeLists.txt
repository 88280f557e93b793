dvlc_library(NAME dvlc_onboard_reasoning PUBLIC_DEPS dvlc_hal nlohmann_json::nlohmann_json PRIVATE_DEPS CURL::libcurl OpenSSL::Crypto PNG::PNG)
