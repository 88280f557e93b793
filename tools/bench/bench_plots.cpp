#include "tools/bench/bench_plots.hpp"

#include "tools/bench/bench_png_plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <vector>

namespace dvlc::tools {

namespace {

using json = nlohmann::json;

using Bar = PlotBar;

const char* kColours[] = {"#8c8c8c", "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd"};

std::string bar_chart(const std::string& title, const std::string& unit, const std::vector<Bar>& bars) {
  std::vector<std::string> groups, series;
  double top = 1e-9;
  for (const auto& b : bars) {
    if (std::find(groups.begin(), groups.end(), b.group) == groups.end()) groups.push_back(b.group);
    if (std::find(series.begin(), series.end(), b.series) == series.end()) series.push_back(b.series);
    top = std::max(top, b.value + b.whisker);
  }
  constexpr double kBarW = 28, kGap = 30, kLeft = 60, kTop = 40, kH = 240;
  const double group_w = kBarW * static_cast<double>(series.size()) + kGap;
  const double width = kLeft + group_w * static_cast<double>(groups.size()) + 140;
  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" font-family=\"sans-serif\" font-size=\"11\">\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<text x=\"{}\" y=\"20\" font-size=\"14\">{}</text>\n",
      width, kTop + kH + 50, kLeft, title);
  for (int k = 0; k <= 4; ++k) {
    const double v = top * k / 4, y = kTop + kH - kH * k / 4;
    s += fmt::format("<line x1=\"{}\" x2=\"{:.0f}\" y1=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"#ddd\"/>"
                     "<text x=\"{}\" y=\"{:.1f}\" text-anchor=\"end\">{:.0f}</text>\n",
                     kLeft, width - 140, y, y, kLeft - 4, y + 4, v);
  }
  s += fmt::format("<text x=\"12\" y=\"{:.0f}\" transform=\"rotate(-90 12 {:.0f})\">{}</text>\n", kTop + kH / 2,
                   kTop + kH / 2, unit);
  for (size_t g = 0; g < groups.size(); ++g) {
    const double x0 = kLeft + kGap / 2 + group_w * static_cast<double>(g);
    s += fmt::format("<text x=\"{:.1f}\" y=\"{:.0f}\" text-anchor=\"middle\">{}</text>\n",
                     x0 + kBarW * static_cast<double>(series.size()) / 2, kTop + kH + 16, groups[g]);
    for (const auto& b : bars) {
      if (b.group != groups[g]) continue;
      const size_t k = std::find(series.begin(), series.end(), b.series) - series.begin();
      const double x = x0 + kBarW * static_cast<double>(k), h = kH * b.value / top, y = kTop + kH - h;
      s += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"{}\"/>\n", x, y,
                       kBarW - 3, h, kColours[k % 6]);
      if (b.whisker > 0) {
        const double y1 = kTop + kH - kH * (b.value + b.whisker) / top, y2 = kTop + kH - kH * std::max(0.0, b.value - b.whisker) / top;
        s += fmt::format("<line x1=\"{0:.1f}\" x2=\"{0:.1f}\" y1=\"{1:.1f}\" y2=\"{2:.1f}\" stroke=\"black\"/>\n",
                         x + (kBarW - 3) / 2, y1, y2);
      }
    }
  }
  for (size_t k = 0; k < series.size(); ++k)
    s += fmt::format("<rect x=\"{:.0f}\" y=\"{:.0f}\" width=\"12\" height=\"12\" fill=\"{}\"/><text x=\"{:.0f}\" y=\"{:.0f}\">{}</text>\n",
                     width - 130, kTop + 18.0 * static_cast<double>(k), kColours[k % 6], width - 112,
                     kTop + 10 + 18.0 * static_cast<double>(k), series[k]);
  return s + "</svg>\n";
}

bool write(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
  return static_cast<bool>(out);
}

}  // namespace

std::vector<PlotSpec> bench_plot_specs(const json& table) {
  std::vector<Bar> ct, sr, steps;
  for (const auto& r : table) {
    const std::string g = r["group"].get<std::string>(), p = r["policy"].get<std::string>();
    if (!r["ct_mean_s"].is_null()) ct.push_back({g, p, r["ct_mean_s"].get<double>(), r["ct_std_s"].get<double>()});
    sr.push_back({g, p, r["sr_pct"].get<double>(), 0});
    for (const auto& [id, n] : r["sn"].items()) steps.push_back({g + " " + p, "SN" + id, n.get<double>(), 0});
  }
  return {{"plot_completion_time", "Completion time (successful trials, mean +- std)", "sim s", ct},
          {"plot_success_rate", "Success rate", "%", sr},
          {"plot_steps_per_robot", "High-level steps per robot (successful trials)", "steps", steps}};
}

bool write_bench_plots(const json& table, const std::string& dir) {
  const std::filesystem::path d(dir);
  bool ok = true;
  for (const auto& spec : bench_plot_specs(table)) {
    ok = write(d / (spec.stem + ".svg"), bar_chart(spec.title, spec.unit, spec.bars)) && ok;
    ok = write_png_bar_chart(spec, (d / (spec.stem + ".png")).string()) && ok;
  }
  return ok;
}

}  // namespace dvlc::tools
