// The reasoner factory (tools/runner/reasoner_factory.hpp): what a robot's
// YAML (dvlcd) and `dvlc run`'s options give the HTTP client that runs.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "hal/manual_clock.hpp"
#include "onboard/daemon/robot_config.hpp"
#include "onboard/reasoning/http_reasoner.hpp"
#include "onboard/reasoning/validating_reasoner.hpp"
#include "tools/runner/reasoner_factory.hpp"

using namespace dvlc;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

namespace {

// A prompts folder of its own (a copy of prompts/), so that the one the YAML
// names can be told from the default search's.
struct TempPrompts {
  TempPrompts() {
    dir = fs::temp_directory_path() / ("dvlc_factory_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    fs::copy("prompts", dir / "my_prompts", fs::copy_options::recursive);
  }
  ~TempPrompts() { fs::remove_all(dir); }
  fs::path dir;
};

std::string robot_yaml(const fs::path& prompts, const std::string& reasoner) {
  return "id: 0\nhal: sim\nteam: {file: " + fs::absolute("config/team.yaml").string() +
         ", dds_domain: 0}\nsim: {dds_domain: 1}\nstate_dir: " + (prompts.parent_path() / "state").string() +
         "\nprompts_dir: " + prompts.string() + "\n" + reasoner;
}

const onboard::HttpReasoner& http_of(const onboard::Reasoner& r) {
  const auto* v = dynamic_cast<const onboard::ValidatingReasoner*>(&r);
  if (!v) throw std::runtime_error("not a ValidatingReasoner: " + r.name());
  const auto* h = dynamic_cast<const onboard::HttpReasoner*>(&v->primary());
  if (!h) throw std::runtime_error("the validator's primary is not the HTTP client: " + v->primary().name());
  return *h;
}

}  // namespace

TEST(ReasonerFactory, RobotYamlSettingsReachTheHttpClient) {
  TempPrompts tp;
  const auto r = onboard::parse_robot_config(
      robot_yaml(tp.dir / "my_prompts",
                 "reasoner: {backend: http, base_url: 'http://127.0.0.1:9/v1', model: Qwen/Qwen2.5-VL-7B-Instruct,\n"
                 "           connect_timeout_ms: 1234, total_timeout_ms: 4321, max_retries: 7, max_concurrency: 3,\n"
                 "           temperature: 0.4, max_tokens: 555, image_format: jpeg, bbox_format: norm1000,\n"
                 "           structured_output: false}\n"),
      (tp.dir / "robot.yaml").string());
  ASSERT_TRUE(r.ok()) << r.errors.front();
  hal::ManualClock clock;
  const auto reasoner = tools::make_reasoner(tools::reasoner_options(r.config), r.config.id, clock);
  const onboard::HttpReasoner& http = http_of(*reasoner);
  const onboard::HttpReasonerConfig& c = http.config();
  EXPECT_EQ(c.base_url, "http://127.0.0.1:9/v1");
  EXPECT_EQ(c.model, "Qwen/Qwen2.5-VL-7B-Instruct");
  EXPECT_EQ(c.connect_timeout, 1234ms);
  EXPECT_EQ(c.total_timeout, 4321ms);
  EXPECT_EQ(c.max_retries, 7);
  EXPECT_EQ(c.max_concurrency, 3);
  EXPECT_DOUBLE_EQ(c.temperature, 0.4);
  EXPECT_EQ(c.max_tokens, 555);
  EXPECT_EQ(c.image_format, onboard::ImageFormat::Jpeg);
  EXPECT_EQ(c.bbox_format, onboard::BboxFormat::Norm1000);
  EXPECT_FALSE(c.structured_output);
  EXPECT_TRUE(c.virtual_clock);  // hal: sim, the world's clock
  // The prompts come from the YAML's prompts_dir, not from the default search.
  EXPECT_EQ(fs::path(http.prompts().dir()), tp.dir / "my_prompts");
  // The same as the robot config's own mapping.
  const auto direct = onboard::to_http_reasoner_config(r.config);
  EXPECT_EQ(direct.total_timeout, c.total_timeout);
  EXPECT_EQ(direct.max_retries, c.max_retries);
  EXPECT_EQ(direct.image_format, c.image_format);

  // On hardware replies are handed out as they arrive.
  onboard::RobotConfig hw = r.config;
  hw.hal = onboard::HalBackend::Hardware;
  EXPECT_FALSE(tools::reasoner_options(hw).vlm_virtual_clock);
}

TEST(ReasonerFactory, RunOptionDefaultsAreTheClientDefaults) {
  tools::RunOptions o;
  o.vlm_url = "http://127.0.0.1:9/v1";
  const onboard::HttpReasonerConfig c = tools::http_reasoner_config(o);
  const onboard::HttpReasonerConfig d;
  EXPECT_EQ(c.connect_timeout, d.connect_timeout);
  EXPECT_EQ(c.total_timeout, d.total_timeout);
  EXPECT_EQ(c.max_retries, d.max_retries);
  EXPECT_EQ(c.max_concurrency, d.max_concurrency);
  EXPECT_EQ(c.temperature, d.temperature);
  EXPECT_EQ(c.max_tokens, d.max_tokens);
  EXPECT_EQ(c.structured_output, d.structured_output);
  EXPECT_EQ(c.image_format, onboard::ImageFormat::Png);
  EXPECT_EQ(c.model, "dvlc-builtin");
  EXPECT_TRUE(c.virtual_clock);  // dvlc run: the in-process sim clock
  o.image_format = "webp";
  try {
    tools::http_reasoner_config(o);
    ADD_FAILURE() << "webp accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("--vlm-image-format must be png or jpeg"), std::string::npos) << e.what();
  }
}

TEST(ReasonerFactory, AMissingPromptsFolderIsAnErrorNamingIt) {
  tools::RunOptions o;
  o.reasoner = "http";
  o.vlm_url = "http://127.0.0.1:9/v1";
  o.prompts_dir = "/nonexistent/dvlc_prompts";
  hal::ManualClock clock;
  try {
    tools::make_reasoner(o, 0, clock);
    ADD_FAILURE() << "no error for a missing prompts folder";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dvlc_prompts"), std::string::npos) << e.what();
  }
}
