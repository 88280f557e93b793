#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <set>

#include "hal/object_vocabulary.hpp"

using namespace dvlc::hal;

TEST(ObjectVocabulary, HasAtLeastThirtyUniqueClasses) {
  std::set<std::string_view> names;
  for (const auto& c : object_classes()) names.insert(c.name);
  EXPECT_GE(names.size(), 30u);
  EXPECT_EQ(names.size(), object_classes().size());
  for (auto n : {"clock", "sofa", "tv", "bed", "toilet", "sink", "car", "person", "stretcher"})
    EXPECT_NE(find_object_class(n), nullptr) << n;
}

TEST(ObjectVocabulary, ColoursAreReservedAndDistinct) {
  std::vector<Rgb> all;
  for (const auto& c : object_classes()) all.push_back(c.colour);
  all.push_back(kClosedDoorColour);
  all.push_back(kDoorHandleColour);
  all.push_back(kOpenDoorColour);
  for (size_t i = 0; i < all.size(); ++i) {
    EXPECT_TRUE(is_reserved_colour(all[i])) << i;
    for (size_t j = i + 1; j < all.size(); ++j) {
      const int d = std::max({std::abs(all[i].r - all[j].r), std::abs(all[i].g - all[j].g), std::abs(all[i].b - all[j].b)});
      EXPECT_GT(d, 2 * 10) << i << " vs " << j;
    }
  }
}

TEST(ObjectVocabulary, ColourLookupFindsTheClassAndRejectsGreys) {
  const auto* clock = find_object_class("clock");
  ASSERT_NE(clock, nullptr);
  EXPECT_EQ(object_class_by_colour(clock->colour), clock);
  EXPECT_EQ(object_class_by_colour(Rgb{250, 3, 5}), clock);
  EXPECT_EQ(object_class_by_colour(Rgb{128, 128, 128}), nullptr);
  EXPECT_FALSE(is_reserved_colour(Rgb{180, 170, 150}));  // a wall tint
}
