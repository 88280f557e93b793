#pragma once
// Bar charts of a bench table as SVG (text labels without a font library):
// completion time per group and policy (with the std as a whisker), success
// rate, and steps per robot. PNG is left for later.
#include <string>

#include <nlohmann/json.hpp>

namespace dvlc::tools {

// Writes DIR/plot_completion_time.svg, plot_success_rate.svg,
// plot_steps_per_robot.svg; false when a file cannot be written.
bool write_bench_plots(const nlohmann::json& table, const std::string& dir);

}  // namespace dvlc::tools
