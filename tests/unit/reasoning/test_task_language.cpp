#include <gtest/gtest.h>

#include "onboard/reasoning/mission_evidence.hpp"
#include "onboard/reasoning/task_language.hpp"

using namespace dvlc::onboard;

namespace {
const TaskTarget* target(const TaskSpec& s, const std::string& key) {
  for (const auto& t : s.targets)
    if (t.object_class == key && t.kind != TargetKind::Room) return &t;
  for (const auto& t : s.targets)
    if (t.room_type == key && t.kind == TargetKind::Room) return &t;
  if (key == "door")
    for (const auto& t : s.targets)
      if (t.kind == TargetKind::Door) return &t;
  return nullptr;
}
}  // namespace

TEST(Morphology, Singular) {
  EXPECT_EQ(singular("survivors"), "survivor");
  EXPECT_EQ(singular("casualties"), "casualty");
  EXPECT_EQ(singular("people"), "person");
  EXPECT_EQ(singular("boxes"), "box");
  EXPECT_EQ(singular("couches"), "couch");
  EXPECT_EQ(singular("glass"), "glass");
  EXPECT_EQ(singular("clock"), "clock");
  EXPECT_EQ(singular("shelves"), "shelf");
  EXPECT_EQ(plural_noun("person"), "people");
  EXPECT_EQ(plural_noun("bookshelf"), "bookshelves");
  EXPECT_EQ(plural_noun("casualty"), "casualties");
  EXPECT_EQ(plural_noun("box"), "boxes");
}

TEST(Vocabulary, SynonymsMapToClassesAndRooms) {
  struct Row {
    const char* phrase;
    const char* cls;
  };
  for (auto [p, c] : std::initializer_list<Row>{{"survivor", "person"},     {"victims", "person"},
                                                {"injured people", "person"}, {"casualty", "person"},
                                                {"television", "tv"},        {"TV", "tv"},
                                                {"couch", "sofa"},           {"fridge", "refrigerator"},
                                                {"gurney", "stretcher"},     {"hospital bed", "hospital_bed"},
                                                {"washing machine", "washing_machine"}, {"washer", "washing_machine"},
                                                {"IV stand", "iv_stand"},    {"fire extinguisher", "fire_extinguisher"},
                                                {"toilet", "toilet"},        {"bike", "bicycle"}}) {
    auto cls = object_class_of(p);
    ASSERT_TRUE(cls.has_value()) << p;
    EXPECT_EQ(*cls, c) << p;
  }
  struct RoomRow {
    const char* phrase;
    const char* type;
  };
  for (auto [p, t] : std::initializer_list<RoomRow>{{"restroom", "Toilet"},     {"washroom", "Toilet"},
                                                    {"lavatory", "Toilet"},     {"WC", "Toilet"},
                                                    {"loo", "Toilet"},          {"lounge", "Living Room"},
                                                    {"living room", "Living Room"}, {"car park", "Garage"},
                                                    {"carport", "Garage"},      {"garage", "Garage"},
                                                    {"conference room", "Meeting Room"}, {"hallway", "Corridor"},
                                                    {"ward", "Ward"},           {"storeroom", "Storage Room"},
                                                    {"bedroom", "Bedroom"},     {"Kitchen", "Kitchen"},
                                                    {"laundry room", "Laundry Room"}, {"laundry", "Laundry Room"},
                                                    {"dining room", "Dining Room"}, {"dining area", "Dining Room"},
                                                    {"waiting area", "Waiting Room"}, {"lobby", "Reception"},
                                                    {"reception", "Reception"}}) {
    auto type = room_type_of(p);
    ASSERT_TRUE(type.has_value()) << p;
    EXPECT_EQ(*type, t) << p;
  }
  EXPECT_FALSE(object_class_of("spaceship").has_value());
  EXPECT_FALSE(room_type_of("hospital").has_value());
  // Longest phrase wins: "car park" is a room, not a car.
  auto m = find_mentions("check the car park");
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].kind, TargetKind::Room);
}

TEST(ParseInstruction, CountsTheTaskNames) {
  for (const auto& [text, n] : std::vector<std::pair<std::string, int>>{{"Search for all 2 victims", 2},
                                                                      {"Find the three survivors", 3},
                                                                      {"Find both chairs", 2},
                                                                      {"Look for 4 people in the ruins", 4},
                                                                      {"Search the ruins for victims", 0},
                                                                      {"Find all the survivors", 0},
                                                                      {"Find the clock", 0}}) {
    const auto s = parse_instruction(text);
    ASSERT_EQ(s.targets.size(), 1u) << text;
    EXPECT_EQ(s.targets[0].count, n) << text;
  }
}

TEST(ParseInstruction, TableOfInstructions) {
  {
    auto s = parse_instruction("Find the clock and check the garage.");
    ASSERT_EQ(s.targets.size(), 2u);
    EXPECT_EQ(s.targets[0].object_class, "clock");
    EXPECT_FALSE(s.targets[0].plural);
    EXPECT_FALSE(s.targets[0].operate());
    EXPECT_EQ(s.targets[1].kind, TargetKind::Room);
    EXPECT_EQ(s.targets[1].room_type, "Garage");
    EXPECT_NE(std::find(s.verbs.begin(), s.verbs.end(), "check"), s.verbs.end());
  }
  {
    auto s = parse_instruction("Locate the television and inspect the kitchen");
    ASSERT_EQ(s.targets.size(), 2u);
    EXPECT_EQ(s.targets[0].object_class, "tv");
    EXPECT_EQ(s.targets[1].room_type, "Kitchen");
  }
  {
    // Seen in a generated home: the laundry room was not a word of ours, the
    // mug was found and the mission ended with the room unchecked.
    auto s = parse_instruction("Track down the mug and check the laundry room.");
    ASSERT_EQ(s.targets.size(), 2u);
    EXPECT_EQ(s.targets[0].object_class, "cup");
    EXPECT_EQ(s.targets[1].kind, TargetKind::Room);
    EXPECT_EQ(s.targets[1].room_type, "Laundry Room");
  }
  {
    auto s = parse_instruction("Search the ruins for victims");
    ASSERT_EQ(s.targets.size(), 1u);
    EXPECT_EQ(s.targets[0].object_class, "person");
    EXPECT_TRUE(s.targets[0].plural);
  }
  {
    auto s = parse_instruction("Is there a wheelchair in the hospital?");
    ASSERT_EQ(s.targets.size(), 1u);
    EXPECT_EQ(s.targets[0].object_class, "wheelchair");
    EXPECT_FALSE(s.targets[0].plural);
  }
  {
    auto s = parse_instruction("Pick up the red cup and bring it to the kitchen");
    auto* cup = target(s, "cup");
    ASSERT_NE(cup, nullptr);
    EXPECT_EQ(cup->operation, "pick_up");
    EXPECT_EQ(cup->colour, "red");
    EXPECT_NE(target(s, "Kitchen"), nullptr);
  }
  {
    auto s = parse_instruction("Find the backpack and pick it up, then look for the restroom");
    auto* bag = target(s, "backpack");
    ASSERT_NE(bag, nullptr);
    EXPECT_EQ(bag->operation, "pick_up");
    auto* wc = target(s, "Toilet");
    ASSERT_NE(wc, nullptr);
    EXPECT_EQ(wc->object_class, "toilet") << "a toilet stands for the restroom";
  }
  {
    auto s = parse_instruction("Find all survivors and every stretcher");
    ASSERT_EQ(s.targets.size(), 2u);
    EXPECT_TRUE(s.targets[0].plural);
    EXPECT_TRUE(s.targets[1].plural);
  }
  {
    auto s = parse_instruction("Open the garage door and grab the toolbox");
    auto* door = target(s, "door");
    ASSERT_NE(door, nullptr);
    EXPECT_EQ(door->operation, "open_door");
    EXPECT_EQ(target(s, "Garage"), nullptr) << "garage qualifies the door";
    auto* tb = target(s, "toolbox");
    ASSERT_NE(tb, nullptr);
    EXPECT_EQ(tb->operation, "pick_up");
  }
  {
    auto s = parse_instruction("Find the couch, the TV and the fridge in the lounge");
    ASSERT_EQ(s.targets.size(), 4u);
    EXPECT_EQ(s.targets[0].object_class, "sofa");
    EXPECT_EQ(s.targets[1].object_class, "tv");
    EXPECT_EQ(s.targets[2].object_class, "refrigerator");
    EXPECT_EQ(s.targets[3].room_type, "Living Room");
  }
  EXPECT_TRUE(parse_instruction("Have a nice day").empty());
}

TEST(Statements, ParseHistoryWordings) {
  auto f = parse_statement("found clock at (3.1, 4.0)");
  EXPECT_EQ(f.kind, StatementKind::Found);
  ASSERT_TRUE(f.position.has_value());
  EXPECT_DOUBLE_EQ(f.position->x, 3.1);
  EXPECT_DOUBLE_EQ(f.position->y, 4.0);
  EXPECT_EQ(parse_statement("the clock was found").kind, StatementKind::Found);
  EXPECT_EQ(parse_statement("located a survivor").kind, StatementKind::Found);
  EXPECT_EQ(parse_statement("opened door at (8.0, 6.7)").kind, StatementKind::Opened);
  EXPECT_EQ(parse_statement("requested open_door at (8.0, 6.7)").kind, StatementKind::Requested);
  EXPECT_EQ(parse_statement("did not find the garage").kind, StatementKind::None);
  EXPECT_EQ(parse_statement("no clock here").kind, StatementKind::None);
  auto inf = parse_statement("unable to pick up cup: no robot can");
  EXPECT_EQ(inf.kind, StatementKind::Infeasible);
  EXPECT_EQ(inf.operation, "pick_up");

  auto ev = read_evidence({{0, "found clock at (3.1, 4.0)"},
                           {1, "found room Garage at (2.0, 3.0)"},
                           {2, "requested open_door at (8.0, 6.7)"},
                           {0, "located two survivors"},
                           {1, "spotted the washroom"}});
  EXPECT_TRUE(ev.object_found("clock"));
  EXPECT_TRUE(ev.object_found("person"));
  EXPECT_TRUE(ev.rooms_found.count("Garage"));
  EXPECT_TRUE(ev.rooms_found.count("Toilet"));
  EXPECT_EQ(ev.doors_opened, 0);
  auto spec = parse_instruction("Find the clock, the garage and open the door");
  EXPECT_TRUE(target_satisfied(*target(spec, "clock"), ev));
  EXPECT_TRUE(target_satisfied(*target(spec, "Garage"), ev));
  EXPECT_FALSE(target_satisfied(*target(spec, "door"), ev));
  ev = read_evidence({{2, "opened door at (8.0, 6.7)"}});
  EXPECT_TRUE(target_satisfied(*target(spec, "door"), ev));
  // A bathroom and a toilet room stand for each other; other types do not.
  const auto bath = parse_instruction("Search for a bathroom the patients can use.");
  ASSERT_TRUE(target(bath, "Bathroom"));
  EXPECT_TRUE(target_satisfied(*target(bath, "Bathroom"), read_evidence({{1, "found room Toilet at (2.0, 3.0)"}})));
  EXPECT_FALSE(target_satisfied(*target(bath, "Bathroom"), read_evidence({{1, "found room Kitchen at (2.0, 3.0)"}})));
  // "Find a toilet": the toilet stands for its room, found with it.
  const auto toilet = parse_instruction("Find a toilet.");
  ASSERT_TRUE(target(toilet, "toilet"));
  EXPECT_FALSE(target_satisfied(*target(toilet, "toilet"), read_evidence({{0, "found toilet at (3.0, 2.0)"}})));
  EXPECT_TRUE(target_satisfied(*target(toilet, "toilet"),
                               read_evidence({{0, "found toilet at (3.0, 2.0)"}, {0, "found room Toilet at (3.2, 2.5)"}})));
  EXPECT_TRUE(target_satisfied(*target(spec, "clock"), read_evidence({{0, "found clock at (3.1, 4.0)"}})))
      << "other objects need no room";
  EXPECT_TRUE(room_type_satisfies("Toilet", "Bathroom"));
  EXPECT_FALSE(room_type_satisfies("Bathroom", "Bedroom"));
  EXPECT_FALSE(room_type_satisfies("", ""));
}

TEST(Statements, RoomTypesOftenTakenForEachOther) {
  EXPECT_TRUE(room_types_confusable("Dining Room", "Kitchen"));
  EXPECT_TRUE(room_types_confusable("Kitchen", "Dining Room"));
  EXPECT_TRUE(room_types_confusable("Living Room", "Dining Room"));
  EXPECT_FALSE(room_types_confusable("Kitchen", "Living Room"));
  EXPECT_FALSE(room_types_confusable("Garage", "Corridor"));
  EXPECT_FALSE(room_types_confusable("Bedroom", "Kitchen"));
}

TEST(Statements, ExplorationCompletePhrases) {
  EXPECT_TRUE(exploration_complete("In the hall; no candidates left."));
  EXPECT_TRUE(exploration_complete("I have explored everything"));
  EXPECT_TRUE(exploration_complete("Exploration complete"));
  EXPECT_FALSE(exploration_complete("3 candidates, heading to 2"));
}

TEST(Instruction, AnIndefinitePronounThatActsIsTheDoerNotATarget) {
  const auto a = parse_instruction("Look for the wall clock and make sure someone checks the garage.");
  EXPECT_TRUE(target(a, "clock"));
  EXPECT_TRUE(target(a, "Garage"));
  EXPECT_FALSE(target(a, "person"));
  EXPECT_EQ(a.targets.size(), 2u);
  EXPECT_FALSE(target(parse_instruction("Somebody should inspect the kitchen."), "person"));
  EXPECT_FALSE(target(parse_instruction("Make sure anybody searches the office."), "person"));
  // Sought, not acting: still a person to find.
  EXPECT_TRUE(target(parse_instruction("Find anyone still inside the building."), "person"));
  EXPECT_TRUE(target(parse_instruction("Check whether anyone is trapped in the ruins."), "person"));
  EXPECT_TRUE(target(parse_instruction("Search for someone in the garage."), "person"));
}

TEST(Instruction, WhoUsesAPlaceDescribesItAndIsNoTarget) {
  const auto a = parse_instruction("Search for a bathroom the patients can use.");
  EXPECT_TRUE(target(a, "Bathroom")) << "the bathroom is the target";
  EXPECT_FALSE(target(a, "person")) << "the patients only say which bathroom";
  EXPECT_EQ(a.targets.size(), 1u);
  EXPECT_FALSE(target(parse_instruction("Find the toilet used by patients."), "person"));
  EXPECT_FALSE(target(parse_instruction("Locate a kitchen that the people will need."), "person"));
  // Sought: still people to find.
  EXPECT_TRUE(target(parse_instruction("Find the patients."), "person"));
  EXPECT_TRUE(target(parse_instruction("Find the patients that need help."), "person"));
  EXPECT_TRUE(target(parse_instruction("Check the ward and the patients."), "person"));
}

TEST(ObservedText, KeepsWhatIsSeenAndDropsProgressAndReports) {
  EXPECT_EQ(observed_text("Still to do: notebook computer, garage. Robot 1: found laptop at (5.8, 1.3). "
                          "Photo 0: open door, tv. Photo 1: sofa."),
            "Photo 0: open door, tv. Photo 1: sofa.");
  EXPECT_EQ(observed_text("No concrete target in the task. Photo 0: bed."), "Photo 0: bed.");
  EXPECT_EQ(observed_text("I see a cup at 1.5 m; the laptop is not yet found!\nA chair by the desk"),
            "I see a cup at 1.5 m; A chair by the desk");
  EXPECT_EQ(observed_text("The robot faces a wardrobe and no target objects."),
            "The robot faces a wardrobe and no target objects.")
      << "\"the robot\" is the speaker, and what it sees of the targets stays";
  EXPECT_EQ(observed_text(""), "");
}
