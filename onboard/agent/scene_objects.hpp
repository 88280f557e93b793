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

// A room check's panorama statement reduced to what the room itself holds:
// each object class once (one object seen by two cameras is one object);
// where the sentences without a door name at least two objects that tell a
// room type, only what those sentences name (a view through a doorway shows
// the next room). As a statement of class labels ("Seen: bed, lamp.").
std::string own_view(const std::string& statement);

// The sentences of a statement that say what is seen (observed_sentences),
// without those about the photos listed in `drop`: a sentence that starts
// "Photo <i>" (any case) is photo i's.
std::string without_photos(const std::string& statement, const std::vector<int>& drop);

}  // namespace dvlc::onboard
