#include "onboard/agent/scene_objects.hpp"

#include <algorithm>
#include <cctype>

#include "hal/object_vocabulary.hpp"
#include "onboard/reasoning/task_language.hpp"

namespace dvlc::onboard {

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

}  // namespace dvlc::onboard
