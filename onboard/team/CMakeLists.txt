dvlc_library(NAME dvlc_onboard_team PUBLIC_DEPS dvlc_hal dvlc_onboard_mapping nlohmann_json::nlohmann_json PRIVATE_DEPS ZLIB::ZLIB OpenSSL::Crypto)
