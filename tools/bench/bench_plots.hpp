#pragma once
// Bar charts of a bench table, as SVG (text labels without a font library)
// and as PNG (OpenCV): completion time per group and policy (with the std as
// a whisker), success rate, and steps per robot.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace dvlc::tools {

struct PlotBar {
  std::string group, series;
  double value = 0, whisker = 0;
};

struct PlotSpec {
  std::string stem;  // file name without extension
  std::string title, unit;
  std::vector<PlotBar> bars;
};

// The three charts of a table: plot_completion_time, plot_success_rate,
// plot_steps_per_robot.
std::vector<PlotSpec> bench_plot_specs(const nlohmann::json& table);

// Writes DIR/<stem>.svg and DIR/<stem>.png for each chart; false when a file
// cannot be written.
bool write_bench_plots(const nlohmann::json& table, const std::string& dir);

}  // namespace dvlc::tools
