#include <gtest/gtest.h>

#include "onboard/reasoning/room_rules.hpp"

using namespace dvlc::onboard;

namespace {
std::string type_of(double w, double h, std::vector<std::string> objs) {
  return classify_area({"a", w, h, std::move(objs)}).area_type;
}
}  // namespace

TEST(RoomRules, SparseNeedsUnambiguousEvidence) {
  EXPECT_EQ(type_of(3, 3, {"toilet,1,1"}), "Toilet");
  EXPECT_EQ(type_of(3, 3, {"toilet,1,1", "sink,2,1"}), "Toilet");
  EXPECT_EQ(type_of(3, 3, {"bathtub,1,1", "sink,2,1"}), "Bathroom");
  EXPECT_EQ(type_of(4, 4, {"sink,1,1"}), "Unknown") << "a sink alone is ambiguous";
  EXPECT_EQ(type_of(4, 4, {"bed,1,1", "stove,2,2"}), "Unknown") << "conflicting evidence";
  EXPECT_EQ(type_of(4, 4, {"toilet,1,1", "sink,2,1", "medical_cart,3,3"}), "Toilet")
      << "two that agree outweigh one stray (a cart seen through the door)";
  EXPECT_EQ(type_of(4, 4, {"bed,1,1", "stove,2,2", "medical_cart,3,3"}), "Unknown") << "no two agree";
  EXPECT_EQ(type_of(4, 4, {"chair,1,1", "plant,2,2"}), "Unknown") << "neutral objects only";
  EXPECT_EQ(type_of(4, 4, {}), "Unknown");
  EXPECT_EQ(type_of(6, 5, {"car,3,2", "toolbox,1,1"}), "Garage");
  EXPECT_EQ(type_of(5, 5, {"sink,1,1", "stove,2,1", "fridge,3,1"}), "Kitchen") << "labels read as classes";
}

TEST(RoomRules, CorridorByShape) {
  EXPECT_EQ(type_of(12, 2, {}), "Corridor");
  EXPECT_EQ(type_of(2, 9, {"plant,1,1", "sofa,1,5"}), "Corridor") << "shape dominates a sparse long area";
  EXPECT_EQ(type_of(12, 2, {"bed,1,1", "bed,3,1", "wardrobe,5,1", "lamp,7,1", "bed,9,1"}), "Bedroom")
      << "a long area with five objects goes by its contents";
  EXPECT_EQ(type_of(5, 2, {}), "Unknown") << "aspect below 3";
  // A garage a car fills but for a strip along it is long and narrow too.
  EXPECT_EQ(type_of(7.8, 1.2, {"car,3,1", "toolbox,1,1"}), "Garage");
  EXPECT_EQ(type_of(7.8, 1.2, {"bicycle,3,1", "plant,1,1"}), "Corridor") << "a bicycle does stand in a hallway";
}

TEST(RoomRules, DenseDominantFunction) {
  EXPECT_EQ(type_of(6, 5, {"sofa,1,1", "tv,2,1", "lamp,3,3", "plant,1,4", "table,2,2", "cup,2,2", "book,1,1"}),
            "Living Room");
  EXPECT_EQ(type_of(6, 5, {"stove,1,1", "refrigerator,2,1", "sink,3,1", "table,2,3", "chair,1,3", "chair,3,3"}),
            "Kitchen");
}

TEST(RoomRules, OfficeVersusMeetingRoom) {
  std::vector<std::string> meeting{"table,3,3", "chair,2,2", "chair,4,2", "chair,2,4", "chair,4,4", "whiteboard,0,3"};
  EXPECT_EQ(type_of(6, 6, meeting), "Meeting Room");
  meeting.push_back("laptop,3,3");
  EXPECT_EQ(type_of(6, 6, meeting), "Office") << "a personal device makes it a workspace";
  EXPECT_EQ(type_of(4, 4, {"desk,1,1", "computer,1,1", "chair,1,2"}), "Office");
  EXPECT_EQ(type_of(4, 4, {"table,2,2", "chair,1,1", "chair,3,1", "chair,2,3"}), "Meeting Room");
}

// Rooms a home or a hospital has beyond the paper's ten types: a mission may
// ask for them ("check the laundry room"), so they must be told apart.
TEST(RoomRules, DiningLaundryWaitingAndReception) {
  EXPECT_EQ(type_of(4, 4, {"washing_machine,1,1", "cabinet,3,1"}), "Laundry Room");
  EXPECT_EQ(type_of(4, 4, {"washer,1,1"}), "Laundry Room");
  EXPECT_EQ(type_of(4, 4, {"toilet,1,1", "sink,2,1", "washing_machine,3,1"}), "Bathroom")
      << "a washer beside a toilet is a bathroom's";
  // Seen in a generated home: a bathroom with a second washer seen through
  // its door, and what the next rooms hold, was checked as the laundry room.
  EXPECT_EQ(type_of(3.2, 3.6,
                    {"washer,1,1", "bed,3,3", "washer,2,1", "sink,1,2", "toilet,1,3", "cabinet,3,1", "chair,2,3",
                     "desk,3,2"}),
            "Bathroom");
  EXPECT_EQ(type_of(4, 4, {"cabinet,1,1", "crate,2,2", "crate,3,3"}), "Storage Room");
  EXPECT_EQ(type_of(5, 4, {"table,2,2", "chair,1,2", "chair,3,2", "plant,0,0"}), "Dining Room");
  // Seen in a generated home (gen home_57): a photo names a class once, so
  // a dining room's table with its two chairs, and its plant, read as one
  // chair; the dining room was never found.
  EXPECT_EQ(type_of(3.2, 5.5, {"table,19,6", "chair,19,5", "plant,19,0"}), "Dining Room");
  EXPECT_EQ(type_of(4, 4, {"table,2,2", "chair,1,2", "refrigerator,0,0"}), "Kitchen")
      << "with an appliance in view it is the kitchen's table";
  EXPECT_EQ(type_of(4, 4, {"table,2,2", "chair,1,2", "sofa,0,0"}), "Living Room");
  EXPECT_EQ(type_of(6, 5, {"stove,1,1", "refrigerator,2,1", "sink,3,1", "table,2,3", "chair,1,3", "chair,3,3"}),
            "Kitchen")
      << "a kitchen's appliances outweigh its table and chairs";
  EXPECT_EQ(type_of(5, 5, {"chair,1,1", "chair,2,1", "chair,3,1", "plant,4,4", "table,2,3"}), "Waiting Room");
  EXPECT_EQ(type_of(5, 5, {"table,2,2", "chair,1,1", "chair,3,1", "chair,2,3", "whiteboard,0,2"}), "Meeting Room")
      << "a whiteboard makes the group a meeting";
  EXPECT_EQ(type_of(5, 5, {"desk,1,1", "plant,3,3", "chair,1,2"}), "Reception");
  EXPECT_EQ(type_of(5, 5, {"desk,1,1", "chair,1,2", "bookshelf,0,3", "cabinet,4,0"}), "Office")
      << "shelves to file and read make a desk an office";
}

TEST(RoomRules, DescriptionListsEveryObjectWithoutCoordinates) {
  auto r = classify_area({"7", 4, 4, {"toilet,1.25,2.5", "sink,3.75,0.5", "chair,1,1", "chair,2,2"}});
  EXPECT_EQ(r.id, "7");
  EXPECT_NE(r.description.find("square"), std::string::npos) << r.description;
  EXPECT_NE(r.description.find("toilet"), std::string::npos);
  EXPECT_NE(r.description.find("sink"), std::string::npos);
  EXPECT_NE(r.description.find("two chairs"), std::string::npos) << r.description;
  EXPECT_EQ(r.description.find("1.25"), std::string::npos);
  EXPECT_EQ(r.description.find("3.75"), std::string::npos);
  auto c = classify_area({"8", 12, 2, {}});
  EXPECT_NE(c.description.find("long and narrow"), std::string::npos);
}
