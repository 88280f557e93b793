#include "tools/bench/bench_png_plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace dvlc::tools {

namespace {

// The SVG charts' colours (BGR here).
const cv::Scalar kColours[] = {{140, 140, 140}, {180, 119, 31}, {14, 127, 255},
                               {44, 160, 44},   {40, 39, 214},  {189, 103, 148}};
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kSmall = 0.4, kTitle = 0.55;
constexpr int kBarW = 28, kGap = 30, kLeft = 60, kTop = 40, kH = 240, kLegendW = 150, kBottom = 60;

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale, bool centre = false, bool right = false) {
  int base = 0;
  const cv::Size sz = cv::getTextSize(s, kFont, scale, 1, &base);
  if (centre) at.x -= sz.width / 2;
  if (right) at.x -= sz.width;
  cv::putText(img, s, at, kFont, scale, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
}

}  // namespace

bool write_png_bar_chart(const PlotSpec& spec, const std::string& path) {
  std::vector<std::string> groups, series;
  double top = 1e-9;
  for (const auto& b : spec.bars) {
    if (std::find(groups.begin(), groups.end(), b.group) == groups.end()) groups.push_back(b.group);
    if (std::find(series.begin(), series.end(), b.series) == series.end()) series.push_back(b.series);
    top = std::max(top, b.value + b.whisker);
  }
  const int group_w = kBarW * static_cast<int>(std::max<size_t>(1, series.size())) + kGap;
  const int width = kLeft + group_w * static_cast<int>(std::max<size_t>(1, groups.size())) + kLegendW;
  cv::Mat img(kTop + kH + kBottom, width, CV_8UC3, cv::Scalar(255, 255, 255));
  text(img, spec.title, {kLeft, 22}, kTitle);
  for (int k = 0; k <= 4; ++k) {
    const int y = kTop + kH - kH * k / 4;
    cv::line(img, {kLeft, y}, {width - kLegendW, y}, cv::Scalar(221, 221, 221), 1);
    text(img, fmt::format("{:.0f}", top * k / 4), {kLeft - 4, y + 4}, kSmall, false, true);
  }
  text(img, spec.unit, {4, kTop - 8}, kSmall);
  for (size_t g = 0; g < groups.size(); ++g) {
    const int x0 = kLeft + kGap / 2 + group_w * static_cast<int>(g);
    // Long group names are written on two lines at the first space.
    const std::string& name = groups[g];
    const int cx = x0 + kBarW * static_cast<int>(series.size()) / 2;
    const auto sp = name.find(' ');
    if (sp == std::string::npos) {
      text(img, name, {cx, kTop + kH + 16}, kSmall, true);
    } else {
      text(img, name.substr(0, sp), {cx, kTop + kH + 16}, kSmall, true);
      text(img, name.substr(sp + 1), {cx, kTop + kH + 30}, kSmall, true);
    }
    for (const auto& b : spec.bars) {
      if (b.group != groups[g]) continue;
      const size_t k = std::find(series.begin(), series.end(), b.series) - series.begin();
      const int x = x0 + kBarW * static_cast<int>(k);
      const int h = static_cast<int>(std::lround(kH * b.value / top));
      cv::rectangle(img, cv::Rect(x, kTop + kH - h, kBarW - 3, std::max(h, 0)), kColours[k % 6], cv::FILLED);
      if (b.whisker > 0) {
        const int y1 = kTop + kH - static_cast<int>(std::lround(kH * (b.value + b.whisker) / top));
        const int y2 = kTop + kH - static_cast<int>(std::lround(kH * std::max(0.0, b.value - b.whisker) / top));
        const int xm = x + (kBarW - 3) / 2;
        cv::line(img, {xm, y1}, {xm, y2}, cv::Scalar(0, 0, 0), 1);
        cv::line(img, {xm - 4, y1}, {xm + 4, y1}, cv::Scalar(0, 0, 0), 1);
      }
    }
  }
  for (size_t k = 0; k < series.size(); ++k) {
    const int y = kTop + 18 * static_cast<int>(k);
    cv::rectangle(img, cv::Rect(width - kLegendW + 10, y, 12, 12), kColours[k % 6], cv::FILLED);
    text(img, series[k], {width - kLegendW + 28, y + 10}, kSmall);
  }
  try {
    return cv::imwrite(path, img);
  } catch (const cv::Exception&) {
    return false;
  }
}

}  // namespace dvlc::tools
