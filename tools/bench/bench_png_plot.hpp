#pragma once
// One bar chart of a bench as a PNG image (drawn and written with OpenCV).
#include <string>

#include "tools/bench/bench_plots.hpp"

namespace dvlc::tools {

// Grouped bars (one colour per series, legend on the right, whiskers when
// given); false when the file cannot be written.
bool write_png_bar_chart(const PlotSpec& spec, const std::string& path);

}  // namespace dvlc::tools
