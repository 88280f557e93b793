// Bench policy names (the ablation rows) and the PNG charts.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "tools/bench/bench_plots.hpp"
#include "tools/bench/bench_png_plot.hpp"
#include "tools/bench/bench_policy.hpp"

using namespace dvlc::tools;
namespace fs = std::filesystem;
using nlohmann::json;

TEST(BenchPolicy, NamesMapToPolicyAndAblations) {
  const auto g = parse_bench_policy("greedy");
  ASSERT_TRUE(g);
  EXPECT_EQ(g->policy, dvlc::onboard::Policy::Greedy);
  EXPECT_FALSE(g->ablations.no_capability_awareness || g->ablations.text_only);
  const auto d = parse_bench_policy("dvlc");
  ASSERT_TRUE(d);
  EXPECT_EQ(d->policy, dvlc::onboard::Policy::Dvlc);
  EXPECT_FALSE(d->ablations.no_capability_awareness || d->ablations.text_only);
  const auto nc = parse_bench_policy("dvlc-nocap");
  ASSERT_TRUE(nc);
  EXPECT_EQ(nc->policy, dvlc::onboard::Policy::Dvlc);
  EXPECT_TRUE(nc->ablations.no_capability_awareness);
  EXPECT_FALSE(nc->ablations.text_only);
  const auto to = parse_bench_policy("dvlc-textonly");
  ASSERT_TRUE(to);
  EXPECT_TRUE(to->ablations.text_only);
  EXPECT_FALSE(to->ablations.no_capability_awareness);
  EXPECT_FALSE(parse_bench_policy("random"));
  EXPECT_FALSE(parse_bench_policy(""));
}

TEST(BenchPolicy, AblationsAddTheMissingRowsOnce) {
  EXPECT_EQ(with_ablations({"greedy", "dvlc"}), (std::vector<std::string>{"greedy", "dvlc", "dvlc-nocap", "dvlc-textonly"}));
  EXPECT_EQ(with_ablations({"dvlc-textonly"}), (std::vector<std::string>{"dvlc-textonly", "dvlc-nocap"}));
}

TEST(BenchPlots, PngBarHeightsFollowTheValues) {
  const fs::path dir = fs::temp_directory_path() / "dvlc_bench_png_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  PlotSpec spec{"p", "t", "s", {{"home", "greedy", 100, 0}, {"home", "dvlc", 50, 0}}};
  const std::string path = (dir / "p.png").string();
  ASSERT_TRUE(write_png_bar_chart(spec, path));
  const cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  // Count the pixels of each series' colour (BGR of the SVG palette's first two).
  auto count = [&](cv::Vec3b c) {
    int n = 0;
    for (int y = 0; y < img.rows; ++y)
      for (int x = 0; x < img.cols; ++x) n += img.at<cv::Vec3b>(y, x) == c;
    return n;
  };
  const int greedy = count({140, 140, 140}) - 144, dvlc = count({180, 119, 31}) - 144;  // minus the legend squares
  EXPECT_GT(greedy, 0);
  EXPECT_NEAR(static_cast<double>(dvlc) / greedy, 0.5, 0.03);
  EXPECT_FALSE(write_png_bar_chart(spec, (dir / "missing" / "p.png").string()));
  fs::remove_all(dir);
}

TEST(BenchPlots, TableGivesThreeChartsWithSvgAndPng) {
  const json table = json::array({{{"group", "home"}, {"policy", "greedy"}, {"ct_mean_s", 120.0}, {"ct_std_s", 10.0},
                                   {"sr_pct", 80.0}, {"sn", {{"0", 5.0}, {"1", 4.0}}}},
                                  {{"group", "home"}, {"policy", "dvlc"}, {"ct_mean_s", nullptr}, {"ct_std_s", nullptr},
                                   {"sr_pct", 0.0}, {"sn", json::object()}}});
  const auto specs = bench_plot_specs(table);
  ASSERT_EQ(specs.size(), 3u);
  EXPECT_EQ(specs[0].bars.size(), 1u);  // no CT bar without successes
  EXPECT_EQ(specs[1].bars.size(), 2u);
  EXPECT_EQ(specs[2].bars.size(), 2u);
  const fs::path dir = fs::temp_directory_path() / "dvlc_bench_plots_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  ASSERT_TRUE(write_bench_plots(table, dir.string()));
  for (const char* stem : {"plot_completion_time", "plot_success_rate", "plot_steps_per_robot"}) {
    EXPECT_TRUE(fs::exists(dir / (std::string(stem) + ".svg"))) << stem;
    EXPECT_TRUE(fs::exists(dir / (std::string(stem) + ".png"))) << stem;
  }
  fs::remove_all(dir);
}
