dvlc_library(NAME dvlc_onboard_reasoning
  PUBLIC_DEPS dvlc_hal dvlc_onboard_perception dvlc_onboard_mapping nlohmann_json::nlohmann_json
  PRIVATE_DEPS CURL::libcurl OpenSSL::Crypto PNG::PNG httplib::httplib Threads::Threads)
