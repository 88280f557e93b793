#include "onboard/agent/scene_objects.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <string_view>

#include "hal/object_vocabulary.hpp"
#include "onboard/reasoning/room_rules.hpp"
#include "onboard/reasoning/task_language.hpp"

namespace dvlc::onboard {

namespace {
constexpr int kOwnViewTellingObjects = 2;  // telling objects in door-less photos for them alone to count

bool mentions_door(const std::string& sentence) {
  for (const auto& w : tokenize(sentence))
    if (w == "door" || w == "doors" || w == "doorway" || w == "doorways") return true;
  return false;
}

}  // namespace

std::vector<std::string> mentioned_objects(const std::string& text) {
  // Longest labels first, each match blanked out, whole words only: "hospital
  // bed" is not also a bed, "medical cart" not a car.
  std::vector<const hal::ObjectClass*> classes;
  for (const auto& c : hal::object_classes()) classes.push_back(&c);
  std::sort(classes.begin(), classes.end(), [](auto* a, auto* b) { return a->label.size() > b->label.size(); });
  std::string low = observed_text(text);  // not the task's progress, not teammates' reports
  std::transform(low.begin(), low.end(), low.begin(), [](unsigned char c) { return std::tolower(c); });
  auto boundary = [&](size_t i) { return i >= low.size() || !std::isalpha(static_cast<unsigned char>(low[i])); };
  std::vector<std::string> out;
  for (const auto* c : classes) {
    const std::string label(c->label);
    for (size_t at = low.find(label); at != std::string::npos; at = low.find(label, at + 1)) {
      const size_t end = at + label.size();
      // Plurals count ("two chairs").
      const size_t word_end = (end < low.size() && low[end] == 's') ? end + 1 : end;
      if ((at == 0 || boundary(at - 1)) && boundary(word_end)) {
        out.emplace_back(c->name);
        std::fill(low.begin() + at, low.begin() + end, ' ');
      }
    }
  }
  return out;
}

std::string without_photos(const std::string& statement, const std::vector<int>& drop) {
  std::string out;
  for (const auto& sentence : observed_sentences(statement)) {
    const auto t = tokenize(sentence);
    const bool dropped = t.size() >= 2 && t[0] == "photo" && !t[1].empty() &&
                         std::all_of(t[1].begin(), t[1].end(), [](unsigned char c) { return std::isdigit(c); }) &&
                         std::find(drop.begin(), drop.end(), std::atoi(t[1].c_str())) != drop.end();
    if (dropped) continue;
    std::string_view s = sentence;
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
    out += (out.empty() ? "" : " ") + std::string(s);
  }
  return out;
}

// What the check's panorama says the room holds: each object once (one seen
// by two cameras is one object), and where the views without a door show
// enough of the room on their own (two objects that tell a room type), only
// what they show: a view through a door shows the next room (seen: a
// bedroom checked as the bathroom, its bathtub seen through the door; the
// bathroom checked as a bedroom, its wardrobe counted twice).
std::string own_view(const std::string& statement) {
  std::vector<std::string> all, doorless;
  int telling = 0, telling_anywhere = 0, doorless_photos = 0;
  for (const auto& sentence : observed_sentences(statement)) {
    const bool door = mentions_door(sentence);
    doorless_photos += !door;
    for (const auto& cls : mentioned_objects(sentence)) telling_anywhere += !room_evidence(cls).empty();
    for (const auto& cls : mentioned_objects(sentence)) {
      if (std::find(all.begin(), all.end(), cls) == all.end()) all.push_back(cls);
      if (door || std::find(doorless.begin(), doorless.end(), cls) != doorless.end()) continue;
      doorless.push_back(cls);
      telling += !room_evidence(cls).empty();
    }
  }
  // Views without a door that show nothing telling, while what tells a room
  // is only seen through doors: a passage looking into rooms (a corridor
  // checked as the garage for the cars beyond its door). Only those views.
  const bool looking_out = telling == 0 && telling_anywhere > 0 && doorless_photos > 0;
  const auto& keep = telling >= kOwnViewTellingObjects || looking_out ? doorless : all;
  std::string text = "Seen:";
  for (size_t i = 0; i < keep.size(); ++i) {
    const hal::ObjectClass* c = hal::find_object_class(keep[i]);
    text += (i ? ", " : " ") + std::string(c ? c->label : keep[i]);
  }
  return text + ".";
}

}  // namespace dvlc::onboard
