# Debian's libcpp-httplib-dev is the compiled flavour of cpp-httplib (a shared
# library with its build's defines): use its pkg-config file when present,
# the header-only target of cmake/Dependencies.cmake otherwise.
pkg_check_modules(CPP_HTTPLIB QUIET IMPORTED_TARGET cpp-httplib)
if(CPP_HTTPLIB_FOUND)
  set(_dvlc_httplib PkgConfig::CPP_HTTPLIB)
else()
  set(_dvlc_httplib httplib::httplib)
endif()
dvlc_library(NAME dvlc_onboard_reasoning
  PUBLIC_DEPS dvlc_hal dvlc_onboard_perception dvlc_onboard_mapping nlohmann_json::nlohmann_json
  PRIVATE_DEPS CURL::libcurl OpenSSL::Crypto PNG::PNG ${OpenCV_LIBS} ${_dvlc_httplib} Threads::Threads)
