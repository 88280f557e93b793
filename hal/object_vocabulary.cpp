#include "hal/object_vocabulary.hpp"

#include <algorithm>
#include <cstdlib>

namespace dvlc::hal {

namespace {
using K = ObjectKind;
// Colours are saturated and at least ~40 apart on some channel from each other.
constexpr std::array kClasses = {
    ObjectClass{"clock", "clock", {255, 0, 0}, 1.8, 0.4, true, K::Fixture, ""},
    ObjectClass{"sofa", "sofa", {0, 200, 0}, 0.9, 0.9, false, K::Furniture, "Living Room"},
    ObjectClass{"tv", "tv", {0, 0, 255}, 1.5, 0.6, true, K::Fixture, "Living Room"},
    ObjectClass{"bed", "bed", {255, 0, 255}, 0.6, 0.6, false, K::Furniture, "Bedroom"},
    ObjectClass{"table", "table", {200, 100, 0}, 0.75, 0.75, false, K::Furniture, ""},
    ObjectClass{"chair", "chair", {255, 128, 0}, 0.9, 0.9, false, K::Furniture, ""},
    ObjectClass{"desk", "desk", {128, 0, 255}, 0.75, 0.75, false, K::Furniture, "Office"},
    ObjectClass{"bookshelf", "bookshelf", {128, 0, 64}, 1.9, 1.9, false, K::Furniture, "Office"},
    ObjectClass{"book", "book", {255, 0, 128}, 0.95, 0.1, true, K::Item, ""},
    ObjectClass{"cup", "cup", {0, 255, 255}, 0.85, 0.12, true, K::Item, "Kitchen"},
    ObjectClass{"refrigerator", "fridge", {0, 128, 255}, 1.8, 1.8, false, K::Furniture, "Kitchen"},
    ObjectClass{"stove", "stove", {255, 64, 64}, 0.9, 0.9, false, K::Furniture, "Kitchen"},
    ObjectClass{"sink", "sink", {0, 255, 128}, 0.9, 0.9, false, K::Fixture, ""},
    ObjectClass{"toilet", "toilet", {255, 255, 0}, 0.45, 0.45, false, K::Fixture, "Toilet"},
    ObjectClass{"bathtub", "bathtub", {0, 160, 160}, 0.55, 0.55, false, K::Fixture, "Bathroom"},
    ObjectClass{"wardrobe", "wardrobe", {160, 0, 160}, 2.0, 2.0, false, K::Furniture, "Bedroom"},
    ObjectClass{"car", "car", {255, 0, 64}, 1.4, 1.4, false, K::Vehicle, "Garage"},
    ObjectClass{"bicycle", "bicycle", {64, 255, 0}, 1.0, 1.0, false, K::Vehicle, "Garage"},
    ObjectClass{"toolbox", "toolbox", {192, 192, 0}, 0.4, 0.4, false, K::Item, "Garage"},
    ObjectClass{"plant", "plant", {0, 128, 0}, 1.2, 1.2, false, K::Furniture, ""},
    ObjectClass{"lamp", "lamp", {255, 100, 255}, 1.6, 1.6, false, K::Furniture, ""},
    ObjectClass{"laptop", "laptop", {0, 64, 200}, 0.8, 0.05, true, K::Item, "Office"},
    ObjectClass{"computer", "computer", {64, 0, 200}, 1.2, 0.5, true, K::Item, "Office"},
    ObjectClass{"whiteboard", "whiteboard", {0, 200, 200}, 2.0, 1.0, true, K::Fixture, "Meeting Room"},
    ObjectClass{"cabinet", "cabinet", {200, 0, 100}, 1.0, 1.0, false, K::Furniture, "Storage Room"},
    ObjectClass{"washing_machine", "washer", {100, 0, 200}, 0.9, 0.9, false, K::Furniture, "Bathroom"},
    ObjectClass{"hospital_bed", "hospital bed", {255, 100, 200}, 0.8, 0.8, false, K::Furniture, "Ward"},
    ObjectClass{"stretcher", "stretcher", {255, 200, 0}, 0.9, 0.9, false, K::Furniture, "Ward"},
    ObjectClass{"wheelchair", "wheelchair", {0, 100, 100}, 0.9, 0.9, false, K::Furniture, "Ward"},
    ObjectClass{"medical_cart", "medical cart", {200, 255, 0}, 1.0, 1.0, false, K::Furniture, "Ward"},
    ObjectClass{"iv_stand", "iv stand", {100, 200, 255}, 1.8, 1.8, false, K::Furniture, "Ward"},
    ObjectClass{"monitor", "monitor", {0, 255, 64}, 1.4, 0.4, true, K::Item, ""},
    ObjectClass{"person", "person", {255, 90, 0}, 1.7, 1.7, false, K::Person, ""},
    ObjectClass{"rubble", "rubble", {130, 90, 40}, 0.8, 0.8, false, K::Obstacle, ""},
    ObjectClass{"barrel", "barrel", {0, 90, 160}, 1.0, 1.0, false, K::Obstacle, ""},
    ObjectClass{"crate", "crate", {170, 110, 0}, 0.8, 0.8, false, K::Obstacle, "Storage Room"},
    ObjectClass{"fire_extinguisher", "extinguisher", {220, 0, 0}, 0.6, 0.6, false, K::Item, ""},
    ObjectClass{"backpack", "backpack", {90, 0, 130}, 0.5, 0.5, false, K::Item, ""},
};
}  // namespace

std::span<const ObjectClass> object_classes() { return kClasses; }

const ObjectClass* find_object_class(std::string_view name) {
  for (const auto& c : kClasses)
    if (c.name == name) return &c;
  return nullptr;
}

const ObjectClass* object_class_by_colour(Rgb c, int tol) {
  const ObjectClass* best = nullptr;
  int best_d = tol + 1;
  for (const auto& k : kClasses) {
    const int d = std::max({std::abs(k.colour.r - c.r), std::abs(k.colour.g - c.g), std::abs(k.colour.b - c.b)});
    if (d < best_d) {
      best_d = d;
      best = &k;
    }
  }
  return best;
}

bool is_reserved_colour(Rgb c) {
  const int mx = std::max({c.r, c.g, c.b}), mn = std::min({c.r, c.g, c.b});
  return mx > 0 && (mx - mn) * 100 / mx >= 55 && mx >= 90;
}

}  // namespace dvlc::hal
