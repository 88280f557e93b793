#include <gtest/gtest.h>

#include <set>

#include "sim_hal/world/scenario_loader.hpp"
#include "sim_hal/world/scenario_writer.hpp"
#include "sim_hal/world/world_generator.hpp"

using namespace dvlc::sim;

namespace {

constexpr int kSeeds = 100;

// Over many seeds: every scenario writes, reloads clean, is reachable, and
// layouts differ between seeds.
void check_kind(WorldKind kind) {
  std::set<std::string> layouts;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const Scenario s = generate_scenario(kind, seed);
    const std::string yaml = write_scenario_yaml(s);
    const LoadResult r = load_scenario_text(yaml, std::string(world_kind_name(kind)) + ".yaml");
    ASSERT_TRUE(r.ok()) << "seed " << seed << "\n" << r.error_text() << yaml;
    // A coarse re-check (0.15 m cells, a slightly slimmer robot) keeps 300 seeds fast;
    // the generator itself checked at 0.1 m with the full radius.
    const auto problems = reachability_problems(r.scenario, 0.15, 0.3);
    ASSERT_TRUE(problems.empty()) << "seed " << seed << ": " << problems.front() << "\n" << yaml;
    EXPECT_EQ(s.robots.size(), 3u);
    EXPECT_FALSE(s.mission.success.objects.empty());
    EXPECT_GE(s.mission.budget_s, 900);
    EXPECT_LE(s.mission.budget_s, 1500);
    // The layout part of the file (walls) differs per seed.
    layouts.insert(yaml.substr(yaml.find("walls:"), yaml.find("rooms:") - yaml.find("walls:")));
  }
  EXPECT_GE(layouts.size(), static_cast<size_t>(kSeeds * 95 / 100));
}

}  // namespace

TEST(WorldGenerator, HomesAreValidConnectedAndDiffer) { check_kind(WorldKind::Home); }
TEST(WorldGenerator, HospitalsAreValidConnectedAndDiffer) { check_kind(WorldKind::Hospital); }
TEST(WorldGenerator, RuinsAreValidConnectedAndDiffer) { check_kind(WorldKind::Ruins); }

TEST(WorldGenerator, SameSeedSameFile) {
  for (auto kind : {WorldKind::Home, WorldKind::Hospital, WorldKind::Ruins})
    for (uint64_t seed : {1u, 7u, 12345u})
      EXPECT_EQ(write_scenario_yaml(generate_scenario(kind, seed)), write_scenario_yaml(generate_scenario(kind, seed)));
}

TEST(WorldGenerator, SizesAndTargetsFollowTheKind) {
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const Scenario h = generate_scenario(WorldKind::Home, seed);
    EXPECT_GE(h.size.x, 20);
    EXPECT_LE(h.size.x, 28);
    EXPECT_GE(h.size.y, 14);
    EXPECT_LE(h.size.y, 20);
    const Scenario p = generate_scenario(WorldKind::Hospital, seed);
    EXPECT_GE(p.size.x, 36);
    EXPECT_LE(p.size.x, 50);
    int toilets = 0;
    for (const auto& o : p.objects) toilets += o.cls == "toilet";
    EXPECT_GE(toilets, 1);
    const Scenario r = generate_scenario(WorldKind::Ruins, seed);
    EXPECT_GE(r.size.x, 28);
    EXPECT_LE(r.size.x, 36);
    EXPECT_GE(r.mission.success.objects.size(), 2u);
    for (const auto& n : r.mission.success.objects) EXPECT_EQ(r.find_object(n)->cls, "person");
  }
}

TEST(WorldGenerator, InstructionsVary) {
  std::set<std::string> words;
  for (uint64_t seed = 1; seed <= 20; ++seed)
    for (auto kind : {WorldKind::Home, WorldKind::Hospital, WorldKind::Ruins})
      words.insert(generate_scenario(kind, seed).mission.instruction);
  EXPECT_GE(words.size(), 15u);
}
