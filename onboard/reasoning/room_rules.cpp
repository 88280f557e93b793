#include "onboard/reasoning/room_rules.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

#include "hal/object_vocabulary.hpp"
#include "onboard/reasoning/reply_validator.hpp"
#include "onboard/reasoning/task_language.hpp"

namespace dvlc::onboard {

namespace {

struct Extra {
  std::string_view cls;
  std::vector<std::pair<std::string_view, int>> types;
};
// Where the hal room_hint alone says too much or too little.
const std::vector<Extra>& extras() {
  static const std::vector<Extra> kExtras = {
      {"sink", {{"Bathroom", 1}, {"Toilet", 1}, {"Kitchen", 1}}},
      {"toilet", {{"Toilet", 2}, {"Bathroom", 1}}},
      {"washing_machine", {{"Laundry Room", 3}, {"Bathroom", 2}, {"Storage Room", 1}, {"Kitchen", 1}}},
      {"cup", {{"Kitchen", 2}, {"Office", 1}, {"Living Room", 1}, {"Meeting Room", 1}}},
      {"desk", {{"Office", 2}, {"Bedroom", 1}, {"Reception", 1}}},
      {"bookshelf", {{"Office", 2}, {"Living Room", 1}}},
      {"tv", {{"Living Room", 2}, {"Bedroom", 1}}},
      {"whiteboard", {{"Meeting Room", 2}, {"Office", 1}}},
      {"cabinet", {{"Storage Room", 2}, {"Office", 1}, {"Kitchen", 1}, {"Laundry Room", 1}}},
      {"crate", {{"Storage Room", 2}, {"Garage", 1}}},
      {"toolbox", {{"Garage", 2}, {"Storage Room", 1}}},
      {"barrel", {{"Storage Room", 1}, {"Garage", 1}}},
  };
  return kExtras;
}

std::string count_word(int n) {
  static const char* kWords[] = {"no", "a", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten"};
  return n <= 10 ? kWords[n] : std::to_string(n);
}

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

std::vector<std::pair<std::string, int>> room_evidence(std::string_view object_class) {
  for (const auto& e : extras())
    if (e.cls == object_class) {
      std::vector<std::pair<std::string, int>> v;
      for (const auto& [t, w] : e.types) v.emplace_back(std::string(t), w);
      return v;
    }
  const std::string hint = room_hint(object_class);
  if (hint.empty()) return {};
  return {{hint, 2}};
}

std::pair<std::string, std::string> parse_area_object(const std::string& entry) {
  const auto comma = entry.find(',');
  std::string name = entry.substr(0, comma);
  while (!name.empty() && name.back() == ' ') name.pop_back();
  while (!name.empty() && name.front() == ' ') name.erase(name.begin());
  std::string cls;
  if (auto c = object_class_of(name)) cls = *c;
  return {cls, name};
}

std::string classify_objects(const std::vector<std::string>& classes, double width, double height) {
  const int n = static_cast<int>(classes.size());
  const double lo = std::min(width, height), hi = std::max(width, height);
  // A long and narrow area is a passage, unless a motor vehicle stands in it
  // (the vocabulary's vehicles taller than a bicycle): a garage a car fills
  // but for a strip along it.
  bool vehicle = false;
  for (const auto& c : classes)
    if (const hal::ObjectClass* oc = hal::find_object_class(c))
      vehicle = vehicle || (oc->kind == hal::ObjectKind::Vehicle && oc->extent > 1.2);
  if (lo > 0 && hi >= kCorridorAspect * lo && n <= kCorridorMaxObjects && !vehicle) return "Corridor";
  if (n == 0) return "Unknown";

  std::map<std::string, int> score;
  std::vector<std::set<std::string>> compat;  // one set per indicative object
  int chairs = 0;
  bool table = false, computer = false, whiteboard = false, plant = false, desk = false, shelves = false;
  // A washer beside a toilet or a bath is the bathroom's, not a laundry's.
  const bool sanitary = std::any_of(classes.begin(), classes.end(), [](const auto& c) {
    return c == "toilet" || c == "bathtub";
  });
  for (const auto& c : classes) {
    chairs += c == "chair";
    table = table || c == "table";
    computer = computer || c == "computer" || c == "laptop";
    whiteboard = whiteboard || c == "whiteboard";
    plant = plant || c == "plant";
    desk = desk || c == "desk";
    shelves = shelves || c == "bookshelf" || c == "cabinet";
    const auto ev = room_evidence(c);
    if (ev.empty()) continue;
    std::set<std::string> s;
    for (const auto& [t, w] : ev) {
      if (sanitary && t == "Laundry Room") continue;
      score[t] += w;
      s.insert(t);
    }
    compat.push_back(std::move(s));
  }
  // Seats for a group without personal devices: a whiteboard makes it a
  // meeting room; a row of chairs with a plant, a waiting room; three or
  // more at a table, a meeting room still; one or two at a table, a dining
  // room (a kitchen's appliances outweigh it; one photo names a class once,
  // so a table and a chair are what a dining room's photo shows).
  if (!computer && whiteboard && table && chairs >= 2) {
    score["Meeting Room"] += 3;
    compat.push_back({"Meeting Room", "Office"});
  } else if (!computer && chairs >= 3 && plant) {
    score["Waiting Room"] += 4;
    compat.push_back({"Waiting Room", "Meeting Room", "Living Room"});
  } else if (!computer && table && chairs >= 3) {
    score["Meeting Room"] += 3;
    compat.push_back({"Meeting Room", "Kitchen", "Living Room", "Dining Room"});
  } else if (!computer && table && chairs >= 1) {
    score["Dining Room"] += 3;
    compat.push_back({"Dining Room", "Kitchen", "Meeting Room", "Living Room"});
  }
  // A desk with a plant and a seat but nothing to file or read: a front desk.
  if (desk && plant && chairs >= 1 && !shelves && !computer) {
    score["Reception"] += 3;
    compat.push_back({"Reception", "Office"});
  }
  if (score.empty()) return "Unknown";

  std::set<std::string> allowed;
  if (n <= kSparseMaxObjects) {  // high confidence: every indicative object agrees
    allowed = compat.front();
    for (const auto& s : compat) {
      std::set<std::string> keep;
      std::set_intersection(allowed.begin(), allowed.end(), s.begin(), s.end(), std::inserter(keep, keep.end()));
      allowed = std::move(keep);
    }
    if (allowed.empty()) {
      // One stray object (a cart in the corridor, seen through the door)
      // against several that agree: the type that at least two indicative
      // objects and twice as many as the rest point to wins; otherwise
      // there is no telling.
      std::string top;
      int top_k = 0, top_w = 0;
      for (auto type : room_types()) {  // fixed order: deterministic
        const std::string t(type);
        int k = 0;
        for (const auto& c : compat) k += static_cast<int>(c.count(t));
        const int w = score.count(t) ? score[t] : 0;
        if (k > top_k || (k == top_k && w > top_w)) top = t, top_k = k, top_w = w;
      }
      const int rest = static_cast<int>(compat.size()) - top_k;
      if (top_k >= 2 && top_k >= 2 * rest) return top;
      return "Unknown";
    }
  } else {
    for (const auto& [t, w] : score) allowed.insert(t);
  }
  std::string best;
  int best_w = -1;
  bool tie = false;
  for (auto type : room_types()) {  // fixed order: deterministic tie-break in dense areas
    const std::string t(type);
    if (!allowed.count(t) || !score.count(t)) continue;
    if (score[t] > best_w) {
      best = t;
      best_w = score[t];
      tie = false;
    } else if (score[t] == best_w) {
      tie = true;
    }
  }
  if (best.empty() || (tie && n <= kSparseMaxObjects)) return "Unknown";
  return best;
}

std::string describe_area(const AreaObservation& area, const std::string& area_type) {
  const double lo = std::min(area.width, area.height), hi = std::max(area.width, area.height);
  std::string shape = "An area";
  if (lo > 0) {
    if (hi >= kCorridorAspect * lo) shape = "A long and narrow area";
    else if (hi <= 1.25 * lo) shape = "A square-shaped area";
    else shape = "A rectangular area";
    char dims[64];
    std::snprintf(dims, sizeof dims, " of about %.1f by %.1f m", area.width, area.height);
    shape += dims;
  }
  std::vector<std::pair<std::string, int>> counts;  // label, count, in order of first sight
  for (const auto& o : area.objects) {
    auto [cls, name] = parse_area_object(o);
    const std::string label = cls.empty() ? lower(name) : class_label(cls);
    if (label.empty()) continue;
    auto it = std::find_if(counts.begin(), counts.end(), [&](const auto& p) { return p.first == label; });
    if (it == counts.end()) counts.emplace_back(label, 1);
    else ++it->second;
  }
  std::string text = shape;
  if (counts.empty()) {
    text += " with no objects seen.";
  } else {
    text += " containing ";
    for (size_t i = 0; i < counts.size(); ++i) {
      const auto& [label, k] = counts[i];
      if (i) text += i + 1 == counts.size() ? " and " : ", ";
      if (k == 1) text += (std::string_view("aeiou").find(label[0]) != std::string::npos ? "an " : "a ") + label;
      else text += count_word(k) + " " + plural_noun(label);
    }
    text += ".";
  }
  if (area_type != "Unknown" && !area_type.empty()) text += " It looks like a " + lower(area_type) + ".";
  if (text.size() > kMaxStatementChars) text.resize(kMaxStatementChars);
  return text;
}

RoomResult classify_area(const AreaObservation& area) {
  std::vector<std::string> classes;
  for (const auto& o : area.objects) {
    auto [cls, name] = parse_area_object(o);
    classes.push_back(cls.empty() ? lower(name) : cls);
  }
  RoomResult r;
  r.id = area.id;
  r.area_type = classify_objects(classes, area.width, area.height);
  r.description = describe_area(area, r.area_type);
  return r;
}

}  // namespace dvlc::onboard
