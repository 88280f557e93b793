#pragma once
// The vocabulary objects a scene statement names, for the room classifier's
// object lists.
#include <string>
#include <vector>

namespace dvlc::onboard {

// Class names, longest labels matched first, whole words, plurals counted
// ("two chairs" is a chair; "hospital bed" is not also a bed). Only the
// sentences that say what is seen (observed_text): "Still to do: laptop" and
// "Robot 1: found a cup" name objects that are elsewhere.
std::vector<std::string> mentioned_objects(const std::string& text);

}  // namespace dvlc::onboard
