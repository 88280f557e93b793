// Reading appearance, relations and clock dials off rendered camera images.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "capability_scene.hpp"
#include "onboard/perception/image_analysis.hpp"
#include "onboard/perception/object_attributes.hpp"
#include "onboard/reasoning/builtin_reasoner.hpp"
#include "onboard/reasoning/mission_evidence.hpp"
#include "onboard/reasoning/scene_text.hpp"
#include "onboard/reasoning/task_language.hpp"
#include "sim_hal/sensors/object_painter.hpp"

using namespace dvlc;
using onboard::BoundingBox;
using onboard::ColourBlob;

namespace {

std::vector<ColourBlob> blobs_of(const hal::Image& img, const std::string& cls) {
  std::vector<ColourBlob> out;
  for (const auto& b : onboard::find_colour_blobs(img))
    if (b.cls && b.cls->name == cls) out.push_back(b);
  return out;
}

std::string clock_yaml(const std::string& time) {
  return "  - {name: clock, class: clock, position: [3.0, 5.85], size: [0.4, 0.1], height: 1.8, shows: \"" + time + "\"}";
}

}  // namespace

TEST(ClockDial, PainterDrawsLongMinuteAndShortHourHands) {
  const hal::ClockTime t{3, 0};  // minute hand up, hour hand right
  EXPECT_EQ(sim::dial_pixel(t, 0.0, 0.8), sim::kHandColour);   // minute hand, far out
  EXPECT_EQ(sim::dial_pixel(t, 0.4, 0.0), sim::kHandColour);   // hour hand, near
  EXPECT_EQ(sim::dial_pixel(t, 0.8, 0.0), sim::kDialColour);   // beyond the hour hand
  EXPECT_EQ(sim::dial_pixel(t, -0.5, -0.5), sim::kDialColour);
}

class ClockReading : public ::testing::TestWithParam<const char*> {};

TEST_P(ClockReading, ReadsTheRenderedTimeFromTheFrontAndObliquely) {
  const auto shown = *hal::parse_clock_time(GetParam());
  test::Scene scene(clock_yaml(GetParam()));
  struct View {
    double x, y, z;
    int tolerance;  // minutes
  };
  // Straight on at 1.3 m, obliquely, and from 2.5 m (a smaller dial).
  for (const View& v : {View{3.0, 4.55, 1.6, 1}, View{2.3, 4.6, 1.5, 2}, View{3.0, 3.35, 1.5, 5}}) {
    const auto& img = scene.look(v.x, v.y, v.z, std::atan2(5.8 - v.y, 3.0 - v.x));
    const auto clocks = blobs_of(img, "clock");
    ASSERT_EQ(clocks.size(), 1u) << "the dial's ring keeps the class colour";
    const auto read = onboard::read_clock(img, clocks[0].box);
    ASSERT_TRUE(read) << GetParam() << " from (" << v.x << ", " << v.y << ")";
    EXPECT_LE(hal::dial_difference(*read, shown), v.tolerance)
        << "shows " << GetParam() << ", read " << hal::to_string(*read) << " from (" << v.x << ", " << v.y << ")";
  }
}

INSTANTIATE_TEST_SUITE_P(Times, ClockReading,
                         ::testing::Values("3:40", "12:00", "6:15", "9:05", "10:10", "1:55", "7:32", "11:48"));

TEST(ClockReadingLimits, TooFarOrNoDialGivesNothing) {
  test::Scene far(clock_yaml("3:40"));
  const auto& img = far.look(3.0, 0.6, 1.5, M_PI / 2);  // 5.2 m away
  const auto clocks = blobs_of(img, "clock");
  ASSERT_EQ(clocks.size(), 1u);
  EXPECT_FALSE(onboard::read_clock(img, clocks[0].box));
  // 3.6 m: the dial is seen, but too small to tell the hour (refused, not misread).
  const auto& mid = far.look(3.0, 2.2, 1.5, M_PI / 2);
  const auto mid_clocks = blobs_of(mid, "clock");
  ASSERT_EQ(mid_clocks.size(), 1u);
  EXPECT_FALSE(onboard::read_clock(mid, mid_clocks[0].box));
  test::Scene plain("  - {name: clock, class: clock, position: [3.0, 5.85], size: [0.4, 0.1], height: 1.8}");
  const auto& img2 = plain.look(3.0, 4.55, 1.6, M_PI / 2);
  const auto c2 = blobs_of(img2, "clock");
  ASSERT_EQ(c2.size(), 1u);
  EXPECT_FALSE(onboard::read_clock(img2, c2[0].box));
}

const char* kCups = R"(  - {name: table, class: table, position: [3.0, 4.0], size: [1.8, 0.8], height: 0.75}
  - {name: green_cup, class: cup, position: [2.4, 3.75], size: [0.16, 0.16], height: 0.87, color: green}
  - {name: red_cup, class: cup, position: [3.0, 3.75], size: [0.16, 0.16], height: 0.87, color: red}
  - {name: blue_cup, class: cup, position: [3.6, 3.75], size: [0.16, 0.16], height: 0.87, color: blue})";

TEST(AppearanceGrasp, TheRedBlobAmongCupsIsTheRedCup) {
  test::Scene scene(kCups);
  for (double z : {1.5, 1.0}) {  // a drone's and a manipulator's camera height
    const auto& img = scene.look(3.0, 2.0, z, M_PI / 2);
    const auto cups = blobs_of(img, "cup");
    ASSERT_EQ(cups.size(), 3u);
    std::set<std::string> colours;
    for (const auto& c : cups) {
      const auto colour = onboard::colour_attribute(img, c.box);
      ASSERT_TRUE(colour);
      colours.insert(*colour);
      EXPECT_EQ(scene.owner(c.box.x_min, c.box.y_min, c.box.x_max, c.box.y_max), *colour + "_cup");
      // The band never turns the cup into another class.
      EXPECT_EQ(hal::object_class_by_colour(hal::find_attribute_colour(*colour)->shade), nullptr);
    }
    EXPECT_EQ(colours, (std::set<std::string>{"red", "green", "blue"}));
    // The built-in reasoner grounds the red one and knows it is to be picked.
    const auto g = onboard::builtin_grounding({{"red cup", "Pick up the red cup."}, 0, img});
    EXPECT_EQ(g.action_type, 1);
    EXPECT_EQ(scene.owner(g.box.x_min, g.box.y_min, g.box.x_max, g.box.y_max), "red_cup");
    const auto v = onboard::builtin_verification({0, "Pick up the red cup.", {}, {img}});
    EXPECT_TRUE(v.found);
    EXPECT_EQ(v.object, "red cup");
    const auto none = onboard::builtin_verification({0, "Pick up the yellow cup.", {}, {img}});
    EXPECT_FALSE(none.found);
  }
}

const char* kBooks = R"(  - {name: table, class: table, position: [2.0, 4.0], size: [1.2, 0.8], height: 0.75}
  - {name: table_book, class: book, position: [2.0, 3.75], size: [0.26, 0.2], height: 0.85}
  - {name: bookshelf, class: bookshelf, position: [4.2, 4.6], size: [1.2, 0.4], height: 1.9}
  - {name: shelf_book, class: book, position: [4.2, 4.33], size: [0.26, 0.14], height: 1.25})";

TEST(RelationGrasp, OnlyTheBookOnTheTableRestsOnIt) {
  test::Scene scene(kBooks);
  for (double z : {1.5, 1.0}) {
    const auto& img = scene.look(3.1, 1.6, z, M_PI / 2);
    const auto books = blobs_of(img, "book");
    ASSERT_EQ(books.size(), 2u);
    int on_table = 0;
    for (const auto& b : books) {
      const std::string who = scene.owner(b.box.x_min, b.box.y_min, b.box.x_max, b.box.y_max);
      const bool on = onboard::rests_on(img, b.box, "table");
      EXPECT_EQ(on, who == "table_book") << who << " support fraction " << onboard::support_fraction(img, b.box, "table");
      EXPECT_EQ(onboard::rests_on(img, b.box, "bookshelf"), who == "shelf_book") << who;
      on_table += on;
    }
    EXPECT_EQ(on_table, 1);
    const auto g = onboard::builtin_grounding({{"book on the table", "Pick up the book on the table."}, 0, img});
    EXPECT_EQ(g.action_type, 1);
    EXPECT_EQ(scene.owner(g.box.x_min, g.box.y_min, g.box.x_max, g.box.y_max), "table_book");
    const auto v = onboard::builtin_verification({0, "Pick up the book on the table.", {}, {img}});
    EXPECT_TRUE(v.found);
    EXPECT_EQ(v.object, "book on the table");
  }
}

TEST(ClockTask, VerificationReportsTheTimeOnceReadable) {
  test::Scene scene(clock_yaml("3:40"));
  const std::string task = "What time does the clock show?";
  // Far: the clock is found, the dial too small to read.
  const hal::Image far = scene.look(3.0, 1.2, 1.5, M_PI / 2);
  auto v = onboard::builtin_verification({0, task, {}, {far}});
  EXPECT_TRUE(v.found);
  EXPECT_EQ(v.object, "clock");
  // Found before and still unread: nothing new from far away...
  const std::vector<onboard::HistoryEntry> seen{{0, "found clock at (3.0, 5.8)"}};
  EXPECT_FALSE(onboard::builtin_verification({0, task, seen, {far}}).found);
  // ...and the time from near.
  const hal::Image near = scene.look(3.0, 4.6, 1.5, M_PI / 2);
  v = onboard::builtin_verification({0, task, seen, {near}});
  EXPECT_TRUE(v.found);
  EXPECT_EQ(v.object, "clock showing 3:40");
  // Read: the termination judgement sees the task done; a mere sighting is not.
  const std::vector<onboard::HistoryEntry> read{{0, "found clock showing 3:40 at (3.0, 5.8)"}};
  EXPECT_FALSE(onboard::builtin_termination({0, task, seen, "at (1, 1)"}).task_over);
  EXPECT_TRUE(onboard::builtin_termination({0, task, read, "at (1, 1)"}).task_over);
  // Text only (no images): nothing to read.
  EXPECT_FALSE(onboard::builtin_verification({0, task, seen, {hal::Image{}}}).found);
}

TEST(TaskLanguageCapability, RelationsColoursAndTimeQuestions) {
  auto s = onboard::parse_instruction("Pick up the book on the table.");
  ASSERT_EQ(s.targets.size(), 1u);
  EXPECT_EQ(s.targets[0].object_class, "book");
  EXPECT_EQ(s.targets[0].support, "table");
  EXPECT_EQ(s.targets[0].operation, "pick_up");
  s = onboard::parse_instruction("Fetch the cup from the top of nothing and the laptop on top of the desk");
  bool laptop = false;
  for (const auto& t : s.targets)
    if (t.object_class == "laptop") laptop = t.support == "desk";
  EXPECT_TRUE(laptop);
  s = onboard::parse_instruction("Pick up the red cup.");
  ASSERT_EQ(s.targets.size(), 1u);
  EXPECT_EQ(s.targets[0].colour, "red");
  EXPECT_TRUE(s.targets[0].support.empty());
  s = onboard::parse_instruction("What time does the clock show?");
  ASSERT_EQ(s.targets.size(), 1u);
  EXPECT_TRUE(s.targets[0].read_time);
  s = onboard::parse_instruction("Find the clock and the garage.");
  ASSERT_EQ(s.targets.size(), 2u);
  EXPECT_FALSE(s.targets[0].read_time);
  const auto ev = onboard::read_evidence({{1, "found clock showing 10:05 at (3.0, 5.8)"}});
  EXPECT_EQ(ev.readings.at("clock"), "10:05");
  EXPECT_TRUE(ev.object_found("clock"));
}

TEST(TextOnly, DetectionsKeepColourAndSupportButNotTheDial) {
  test::Scene cups(kCups);
  const hal::Image cup_img = cups.look(3.0, 2.0, 1.5, M_PI / 2);
  onboard::ReasonerRequest q = onboard::make_request(0, onboard::VerificationRequest{0, "Pick up the red cup.", {}, {cup_img}});
  onboard::make_text_only(q);
  EXPECT_TRUE(q.images.empty());
  ASSERT_TRUE(q.user.contains("image_descriptions"));
  EXPECT_NE(q.user["image_descriptions"].dump().find("\"red\""), std::string::npos);
  onboard::BuiltinReasoner reasoner;
  auto reply = reasoner.answer(q);
  EXPECT_TRUE(reply.reply.value("found", false)) << reply.reply.dump();
  EXPECT_EQ(reply.reply.value("object", ""), "red cup");

  test::Scene books(kBooks);
  const hal::Image book_img = books.look(3.1, 1.6, 1.5, M_PI / 2);
  auto imagined = onboard::imagine_images(onboard::Json::array({onboard::describe_image(book_img)}));
  ASSERT_EQ(imagined.size(), 1u);
  const auto g = onboard::builtin_grounding({{"book on the table", "Pick up the book on the table."}, 0, imagined[0]});
  EXPECT_EQ(books.owner(g.box.x_min, g.box.y_min, g.box.x_max, g.box.y_max), "table_book");

  test::Scene clock(clock_yaml("3:40"));
  const hal::Image clock_img = clock.look(3.0, 4.6, 1.5, M_PI / 2);
  const std::vector<onboard::HistoryEntry> seen{{0, "found clock at (3.0, 5.8)"}};
  ASSERT_TRUE(onboard::builtin_verification({0, "What time does the clock show?", seen, {clock_img}}).found);
  auto text = onboard::imagine_images(onboard::Json::array({onboard::describe_image(clock_img)}));
  EXPECT_FALSE(onboard::builtin_verification({0, "What time does the clock show?", seen, text}).found);
}
