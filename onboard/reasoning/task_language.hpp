#pragma once
// The language side of the built-in reasoner: a vocabulary of words and
// phrases for the object classes of hal/object_vocabulary.hpp and for the room
// types of the contracts, simple morphology (plurals), and the parse of a
// mission instruction into targets. Generic by construction: every class name
// and label of the vocabulary is a word, plus common synonyms ("survivor",
// "victim" -> person; "restroom", "loo" -> toilet; "couch" -> sofa).
#include <optional>
#include <span>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace dvlc::onboard {

// The predefined room types of the room-classification contract, plus Ward.
std::span<const std::string_view> room_types();
bool is_room_type(std::string_view type);

enum class TargetKind { Object, Room, Door };

// One mention of a known thing in a text.
struct Mention {
  TargetKind kind = TargetKind::Object;
  std::string object_class;  // Object: class name; Room: the object that also stands for it ("" none)
  std::string room_type;     // Room: its type; Object: a room type that also stands for it ("" none)
  std::string word;          // the words as written (singular form)
  bool plural = false;       // written in the plural
  std::string colour;        // colour word just before it ("" none)
  size_t token = 0, length = 1;  // position in tokenize(text)
};

struct TaskTarget {
  TargetKind kind = TargetKind::Object;
  std::string object_class;  // see Mention
  std::string room_type;
  std::string word;          // "survivor", "garage", "television"
  bool plural = false;       // plural noun or "all/every/each/several/N": more than one may exist
  int count = 0;             // "the 2 victims", "both chairs": how many there are (0: not said)
  std::string colour;
  std::string operation;     // "" (locate only) | "pick_up" | "open_door" | "place"
  std::string support;       // "the book on the table": the class it rests on ("" any)
  bool read_time = false;    // "what time does the clock show?": its time must be read
  bool operate() const { return !operation.empty(); }
  // Short name for messages: class label, room type or "door".
  std::string name() const;
};

struct TaskSpec {
  std::vector<TaskTarget> targets;  // in order of the instruction, de-duplicated
  std::vector<std::string> verbs;   // canonical: find, check, locate, search, inspect, explore, open, pick_up, place
  bool empty() const { return targets.empty(); }
  std::vector<std::string> operations() const;  // distinct operations of the targets
};

TaskSpec parse_instruction(std::string_view text);

// Lower-case alphanumeric tokens ("Living-Room's TV" -> living room s tv).
std::vector<std::string> tokenize(std::string_view text);
// Singular of an English noun by simple rules (survivors, casualties, boxes, people).
std::string singular(std::string_view word);
// Plural of a noun or label ("person" -> people, "bookshelf" -> bookshelves).
std::string plural_noun(const std::string& noun);
// Every mention of an object class, room type or door in a text, longest
// phrases first, left to right.
std::vector<Mention> find_mentions(std::string_view text);
// The class a word or phrase names ("fridge" -> refrigerator), if any.
std::optional<std::string> object_class_of(std::string_view phrase);
// The room type a word or phrase names ("lounge" -> Living Room), if any.
std::optional<std::string> room_type_of(std::string_view phrase);
// The label a class is written with on images and in messages ("hospital bed").
std::string class_label(std::string_view object_class);
// The room type an object class most indicates ("" if none).
std::string room_hint(std::string_view object_class);

// The sentences of a scene statement that say what is seen: a sentence on
// the task's progress ("Still to do: the laptop.", "The task is not yet
// done.") or a
// teammate's report ("Robot 1: found a cup at (2.0, 3.1).") names objects
// that are not in view, and is dropped. Sentences end at '.', '!', '?' or
// ';' followed by a space or the end (decimals stay whole) or at a newline.
std::vector<std::string> observed_sentences(std::string_view statement);
// The same sentences joined by spaces.
std::string observed_text(std::string_view statement);

// Whether a place of type `found` is what a target of room type `wanted`
// asks for: the same type, or a bathroom and a toilet room for each other
// ("a bathroom the patients can use" is a restroom; a home's bathroom has a
// toilet).
bool room_type_satisfies(std::string_view wanted, std::string_view found);
// Whether a room seen as `a` may well be `b` seen in part: types whose rooms
// hold the same furniture and often run into each other (a kitchen's table
// and chairs without its appliances in view look like a dining room; a
// dining room's table by a sofa, like a living room).
bool room_types_confusable(std::string_view a, std::string_view b);
// Whether any of `found` satisfies `wanted`.
bool any_room_type_satisfies(std::string_view wanted, const std::set<std::string>& found);

// True when a word is a colour adjective.
bool is_colour_word(std::string_view w);

}  // namespace dvlc::onboard
