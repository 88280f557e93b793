// SavedAgentState: history.json + map.bin as the daemon writes them, read
// back field for field; files that do not fit together are refused.
#include <gtest/gtest.h>

#include "onboard/daemon/saved_agent_state.hpp"

namespace dvlc::onboard {
namespace {

SavedAgentState sample() {
  SavedAgentState s;
  s.steps = 41;
  s.entries = {{2, "task plan accepted: explore the west"}, {0, "found clock at (3.1, 4.0)"}};
  s.found = {{"clock", false, {3.1, 4.0}, 0}, {"Garage", true, {2.0, 2.5}, 2}};
  GridSpec g;
  g.origin_x = -0.5;
  g.origin_y = -0.25;
  g.resolution = 0.1;
  g.width = 7;
  g.height = 3;
  s.spec = g;
  s.cells.assign(21, Cell::Unknown);
  s.cells[3] = Cell::Free;
  s.cells[4] = Cell::Occupied;
  s.cells[20] = Cell::Free;
  return s;
}

TEST(SavedAgentState, RoundTripsThroughTheStoreFormat) {
  const auto s = sample();
  const auto h = s.history_json();
  EXPECT_EQ(h["map"]["known"], 3);
  EXPECT_EQ(h["map"]["occupied"], 1);
  const auto bytes = s.map_bytes();
  ASSERT_EQ(bytes.size(), 21u);
  EXPECT_EQ(bytes[4], 2);
  EXPECT_EQ(h["map"]["fnv1a"], SavedAgentState::fnv1a(bytes));
  std::string err;
  const auto back = SavedAgentState::parse(nlohmann::json::parse(h.dump()), bytes, &err);
  ASSERT_TRUE(back) << err;
  EXPECT_EQ(back->steps, 41);
  ASSERT_EQ(back->entries.size(), 2u);
  EXPECT_EQ(back->entries[1].action_robot_id, 0);
  EXPECT_EQ(back->entries[1].statement, "found clock at (3.1, 4.0)");
  ASSERT_EQ(back->found.size(), 2u);
  EXPECT_EQ(back->found[1].target, "Garage");
  EXPECT_TRUE(back->found[1].is_room);
  EXPECT_DOUBLE_EQ(back->found[1].position.y, 2.5);
  EXPECT_EQ(back->found[1].by, 2);
  ASSERT_TRUE(back->spec);
  EXPECT_EQ(back->spec->width, 7);
  EXPECT_DOUBLE_EQ(back->spec->origin_y, -0.25);
  EXPECT_EQ(back->cells, s.cells);
  EXPECT_EQ(back->summary(), s.summary());
  EXPECT_NE(s.summary().find("steps=41 entries=2 found=2 map_known=3 map_occupied=1"), std::string::npos) << s.summary();
}

TEST(SavedAgentState, RefusesAMapThatDoesNotFitItsHistory) {
  const auto s = sample();
  std::string err;
  auto bytes = s.map_bytes();
  bytes.pop_back();
  EXPECT_FALSE(SavedAgentState::parse(s.history_json(), bytes, &err));
  EXPECT_NE(err.find("20 bytes"), std::string::npos) << err;
  bytes = s.map_bytes();
  bytes[0] = 7;
  err.clear();
  EXPECT_FALSE(SavedAgentState::parse(s.history_json(), bytes, &err));
  EXPECT_NE(err.find("cell value 7"), std::string::npos) << err;
  err.clear();
  auto h = s.history_json();
  h["entries"][0].erase("statement");
  EXPECT_FALSE(SavedAgentState::parse(h, s.map_bytes(), &err));
  EXPECT_NE(err.find("history.json"), std::string::npos) << err;
}

TEST(SavedAgentState, HistoryWithoutMapRestoresNoCells) {
  const auto s = sample();
  std::string err;
  const auto back = SavedAgentState::parse(s.history_json(), std::nullopt, &err);
  ASSERT_TRUE(back) << err;
  EXPECT_FALSE(back->spec);
  EXPECT_TRUE(back->cells.empty());
  EXPECT_EQ(back->steps, 41);
}

}  // namespace
}  // namespace dvlc::onboard
