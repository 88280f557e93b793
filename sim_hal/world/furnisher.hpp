#pragma once
// Places objects into a generated scenario without overlapping walls, other
// objects, doorways or robot starts. Used by the world generator.
#include <optional>
#include <string>
#include <vector>

#include "sim_hal/world/generator_rng.hpp"
#include "sim_hal/world/geometry.hpp"
#include "sim_hal/world/scenario.hpp"

namespace dvlc::sim {

// An axis-aligned room between wall centre lines.
struct RectRoom {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double w() const { return x1 - x0; }
  double h() const { return y1 - y0; }
  Vec2 centre() const { return {(x0 + x1) / 2, (y0 + y1) / 2}; }
  std::vector<Vec2> polygon() const { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }
};

struct ObjectSpec {
  std::string cls;
  double w = 0.5, d = 0.5;  // along the wall, away from the wall (free: x, y)
  double height = 0.5;
};

class Furnisher {
 public:
  Furnisher(Scenario& s, GeneratorRng& rng) : s_(s), rng_(rng) { refresh(); }

  // Re-reads walls and doors after the layout changed.
  void refresh();
  // Nothing is placed within `radius` of p (robot starts, spots kept free).
  void keep_clear(Vec2 p, double radius) { keep_.push_back({p, radius}); }
  // Name of the next object of a class: sofa, sofa_2, ...
  std::string fresh_name(const std::string& base) const;

  // Against a wall of the room (side 0 south, 1 east, 2 north, 3 west, -1
  // any), its back `gap` metres off the wall face; the wall must be real
  // there (not a doorway). Returns the index of the new object.
  std::optional<size_t> against_wall(const RectRoom& r, const ObjectSpec& spec, int side = -1, const std::string& name = "",
                                     int tries = 30);
  // Anywhere in the room, at least `margin` from its walls, turned by a
  // multiple of 90 degrees or by `yaw` when given.
  std::optional<size_t> free_standing(const RectRoom& r, const ObjectSpec& spec, double margin,
                                      const std::string& name = "", int tries = 30, std::optional<double> yaw = {});
  // At a given spot; checked like the others.
  std::optional<size_t> at(Vec2 p, double yaw, const ObjectSpec& spec, const std::string& name, double object_gap);
  // Inside an arbitrary polygon region (ruins), random yaw.
  std::optional<size_t> in_region(const Box& box, const ObjectSpec& spec, double wall_gap, double object_gap,
                                  const std::string& name, int tries = 40, bool random_yaw = true);

  // True when the footprint keeps `wall_gap` beyond wall faces, `object_gap`
  // from other objects, 0.9 m from doorways and out of the kept-clear discs.
  bool fits(const std::array<Vec2, 4>& fp, double wall_gap, double object_gap) const;

 private:
  std::optional<size_t> add(const std::string& name, const ObjectSpec& spec, Vec2 p, Vec2 size, double yaw);

  struct Disc {
    Vec2 c;
    double r;
  };
  Scenario& s_;
  GeneratorRng& rng_;
  std::vector<Segment> walls_;
  std::vector<Disc> keep_;
};

}  // namespace dvlc::sim
