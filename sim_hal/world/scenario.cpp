#include "sim_hal/world/scenario.hpp"

namespace dvlc::sim {

namespace {
template <class T, class F>
const T* find_by(const std::vector<T>& v, F&& key_matches) {
  for (const auto& e : v)
    if (key_matches(e)) return &e;
  return nullptr;
}
}  // namespace

const Door* Scenario::find_door(const std::string& id) const {
  return find_by(doors, [&](const Door& d) { return d.id == id; });
}
const Room* Scenario::find_room(const std::string& n) const {
  return find_by(rooms, [&](const Room& r) { return r.name == n; });
}
const Object* Scenario::find_object(const std::string& n) const {
  return find_by(objects, [&](const Object& o) { return o.name == n; });
}

}  // namespace dvlc::sim
