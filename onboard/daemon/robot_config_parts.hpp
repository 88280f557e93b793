#pragma once
// Internal to robot_config*.cpp: the pieces of the robot YAML loader that
// live in their own source file.
#include <optional>
#include <string>

#include "drivers/canopen/can_config.hpp"
#include "onboard/daemon/config_reader.hpp"
#include "onboard/daemon/robot_config.hpp"

namespace dvlc::onboard {

// "" when the URI can be opened by drivers/can's open_can_bus() in a daemon
// (hal: hardware needs socketcan), else what is wrong and what would be valid.
std::string check_can_bus_uri(const std::string& uri, bool hardware);

// Checks and reads `can:`; `out` is set only when the section is valid.
void parse_can_section(ConfigReader& r, const YAML::Node& can, bool hardware, const std::string& robot_type,
                       std::optional<drivers::canopen::CanConfig>& out);

// Checks and reads `flight:` (robot_config_flight.cpp), after `sensors:` (its
// port against theirs); `out` is set only when the section is valid.
void parse_flight_section(ConfigReader& r, const YAML::Node& flight, bool hardware, const std::string& robot_type,
                          const SensorSettings& sensors, std::optional<FlightSettings>& out);

}  // namespace dvlc::onboard
