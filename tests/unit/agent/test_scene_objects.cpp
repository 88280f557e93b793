// Scene statements to object lists: what a room classifier is told, and the
// room check's own view of the room (each object once; views through a door
// left out where the other views tell the room on their own).
#include <gtest/gtest.h>

#include <algorithm>

#include "onboard/agent/scene_objects.hpp"

using namespace dvlc::onboard;

namespace {
size_t count(const std::vector<std::string>& v, const std::string& s) {
  return static_cast<size_t>(std::count(v.begin(), v.end(), s));
}
}  // namespace

TEST(SceneObjects, MentionedObjectsSkipProgressAndReports) {
  const auto o = mentioned_objects(
      "Still to do: laptop, bathroom. Robot 1: found cup at (1.0, 2.0). Photo 0: two chairs, hospital bed. Photo 1: washer.");
  EXPECT_EQ(count(o, "laptop"), 0u);
  EXPECT_EQ(count(o, "cup"), 0u);
  EXPECT_EQ(count(o, "chair"), 1u);
  EXPECT_EQ(count(o, "hospital_bed"), 1u);
  EXPECT_EQ(count(o, "bed"), 0u) << "a hospital bed is not also a bed";
  EXPECT_EQ(count(o, "washing_machine"), 1u);
}

// Seen in a generated home: from the bedroom, the bathtub through the door
// made the check say bathroom; from inside the bathroom, its wardrobe seen by
// two cameras outweighed the bathtub.
TEST(SceneObjects, OwnViewOfARoomCheck) {
  const std::string bedroom =
      "Still to do: laptop, bathroom. Photo 0: nothing notable. Photo 1: open door, sink, bathtub, washer. "
      "Photo 2: wardrobe, bed, lamp. Photo 3: bed, open door, sofa, plant.";
  const auto b = mentioned_objects(own_view(bedroom));
  EXPECT_EQ(count(b, "wardrobe"), 1u);
  EXPECT_EQ(count(b, "bed"), 1u);
  EXPECT_EQ(count(b, "lamp"), 1u);
  EXPECT_EQ(count(b, "bathtub"), 0u) << "seen through the door";
  EXPECT_EQ(count(b, "sofa"), 0u);
  EXPECT_EQ(b.size(), 3u);

  const std::string bathroom =
      "Still to do: laptop, bathroom. Photo 0: open door. Photo 1: bathtub, open door, washer. "
      "Photo 2: open door, wardrobe, toilet, lamp. Photo 3: open door, wardrobe, bed.";
  const auto a = mentioned_objects(own_view(bathroom));
  EXPECT_EQ(count(a, "wardrobe"), 1u) << "one wardrobe seen by two cameras";
  EXPECT_EQ(count(a, "bathtub"), 1u) << "every view shows a door: all of them count";
  EXPECT_EQ(count(a, "toilet"), 1u);
  EXPECT_EQ(a.size(), 6u);

  // A corridor beside an open garage door: the cars and the extinguisher are
  // only in views through doors, the view along the corridor shows nothing.
  const auto corridor = mentioned_objects(own_view(
      "Still to do: clock, garage. Photo 0: nothing notable. Photo 1: open door, extinguisher. "
      "Photo 2: open door, car. Photo 3: open door."));
  EXPECT_EQ(count(corridor, "car"), 0u) << "seen through the door";
  EXPECT_TRUE(corridor.empty());

  // One telling object without a door is not enough to drop the rest.
  const auto c = mentioned_objects(own_view("Photo 0: plant, sink. Photo 1: open door, toilet."));
  EXPECT_EQ(count(c, "toilet"), 1u);
  EXPECT_EQ(count(c, "sink"), 1u);
}

// A panorama from a garage's doorway (gen home_17): photos 0 and 1 show the
// car, photo 3 looks back into the bedroom. Without photo 3 the statement
// names only what the garage holds; nothing else is touched.
TEST(SceneObjects, WithoutPhotosLeavesOutTheListedPhotos) {
  const std::string doorway =
      "Still to do: clock, garage. Photo 0: car, open door. Photo 1: car, open door. Photo 2: open door. "
      "Photo 3: bed, open door, wardrobe, lamp.";
  const std::string garage = without_photos(doorway, {3});
  EXPECT_EQ(garage, "Photo 0: car, open door. Photo 1: car, open door. Photo 2: open door.");
  const auto g = mentioned_objects(garage);
  EXPECT_EQ(count(g, "car"), 2u);
  EXPECT_EQ(count(g, "bed"), 0u);
  EXPECT_EQ(count(g, "wardrobe"), 0u);
  const auto both = mentioned_objects(without_photos(doorway, {}));
  EXPECT_EQ(count(both, "bed"), 1u) << "nothing listed, nothing left out";
  const auto bedroom = mentioned_objects(without_photos(doorway, {0, 1}));
  EXPECT_EQ(count(bedroom, "car"), 0u);
  EXPECT_EQ(count(bedroom, "wardrobe"), 1u);
  // Photo 10 is not photo 1; a sentence that only mentions a photo stays.
  EXPECT_EQ(without_photos("Photo 10: sink. The photo 1 view is dark.", {1}), "Photo 10: sink. The photo 1 view is dark.");
}
