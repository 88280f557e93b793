dvlc_library(NAME dvlc_onboard_team PUBLIC_DEPS dvlc_hal nlohmann_json::nlohmann_json PRIVATE_DEPS ZLIB::ZLIB OpenSSL::Crypto)
