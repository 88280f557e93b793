# The daemon's pieces: team and robot configuration, lifecycle, systemd
# notify/watchdog, state store. It may wire concrete drivers (DESIGN.md).
dvlc_library(NAME dvlc_onboard_daemon
  PUBLIC_DEPS dvlc_onboard_agent dvlc_drivers_canopen dvlc_drivers_can yaml-cpp nlohmann_json::nlohmann_json
  PRIVATE_DEPS spdlog::spdlog fmt::fmt Threads::Threads)
