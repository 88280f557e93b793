#pragma once
// Every numeric and boolean field of AgentConfig that a robot YAML may set
// under `agent:`, with the same names ("candidates.g_min",
// "perception_period_s"), its type and its valid range. One table drives
// validation (unknown keys, types, ranges) and application
// (to_agent_config), so a field added to AgentConfig is added here once.
#include <functional>
#include <string>
#include <vector>

#include "onboard/agent/agent_config.hpp"
#include "onboard/daemon/config_reader.hpp"

namespace dvlc::onboard {

enum class AgentFieldType { Double, Int, Bool };

struct AgentField {
  std::string group;  // "" for top-level fields, else grid, mapper, rooms, ...
  std::string name;   // the field's name in its struct
  AgentFieldType type = AgentFieldType::Double;
  Range range;
  std::string unit;
  std::function<void(AgentConfig&, double)> set;
  std::function<double(const AgentConfig&)> get;
  std::string path() const { return group.empty() ? name : group + "." + name; }
};

const std::vector<AgentField>& agent_fields();
const AgentField* find_agent_field(const std::string& path);
// Group names (grid, mapper, ...) and the field names of one group.
std::vector<std::string> agent_groups();
std::vector<std::string> agent_field_names(const std::string& group);

}  // namespace dvlc::onboard
