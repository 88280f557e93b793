#include "onboard/reasoning/task_language.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdlib>
#include <map>

#include "hal/object_vocabulary.hpp"

namespace dvlc::onboard {

namespace {

// The paper's ten types, the hospital's ward, and rooms that homes and
// hospitals commonly have besides (a mission may ask for any of them).
constexpr std::array<std::string_view, 15> kRoomTypes = {
    "Living Room", "Office",   "Meeting Room", "Storage Room", "Toilet",       "Bathroom",     "Garage",   "Bedroom",
    "Kitchen",     "Corridor", "Ward",         "Dining Room",  "Laundry Room", "Waiting Room", "Reception"};

struct Entry {
  std::vector<std::string> tokens;  // singular forms
  TargetKind kind;
  std::string cls;   // object class (Object, or the alternate of a Room)
  std::string room;  // room type (Room, or the alternate of an Object)
};

// Synonyms beyond the class names and labels of the vocabulary.
struct Syn {
  std::string_view phrase, cls;
};
constexpr Syn kObjectSynonyms[] = {
    {"survivor", "person"},      {"victim", "person"},         {"casualty", "person"},
    {"injured person", "person"}, {"injured", "person"},        {"wounded", "person"},
    {"human", "person"},         {"man", "person"},            {"woman", "person"},
    {"child", "person"},         {"kid", "person"},            {"patient", "person"},
    {"resident", "person"},      {"occupant", "person"},       {"civilian", "person"},
    {"someone", "person"},       {"somebody", "person"},       {"anyone", "person"},
    {"television", "tv"},        {"telly", "tv"},              {"tv set", "tv"},
    {"couch", "sofa"},           {"settee", "sofa"},           {"fridge", "refrigerator"},
    {"gurney", "stretcher"},     {"wall clock", "clock"},      {"timepiece", "clock"},
    {"mug", "cup"},              {"cooker", "stove"},          {"oven", "stove"},
    {"hob", "stove"},            {"basin", "sink"},            {"washbasin", "sink"},
    {"tub", "bathtub"},          {"bath", "bathtub"},          {"bath tub", "bathtub"},
    {"closet", "wardrobe"},      {"armoire", "wardrobe"},      {"bike", "bicycle"},
    {"vehicle", "car"},          {"automobile", "car"},        {"tool box", "toolbox"},
    {"tool", "toolbox"},         {"tool kit", "toolbox"},      {"houseplant", "plant"},
    {"potted plant", "plant"},   {"flower", "plant"},          {"notebook computer", "laptop"},
    {"pc", "computer"},          {"desktop", "computer"},      {"desktop computer", "computer"},
    {"white board", "whiteboard"}, {"blackboard", "whiteboard"}, {"cupboard", "cabinet"},
    {"file cabinet", "cabinet"}, {"filing cabinet", "cabinet"}, {"washing machine", "washing_machine"},
    {"patient bed", "hospital_bed"}, {"medical bed", "hospital_bed"}, {"wheel chair", "wheelchair"},
    {"cart", "medical_cart"},    {"trolley", "medical_cart"},  {"iv pole", "iv_stand"},
    {"drip stand", "iv_stand"},  {"drip", "iv_stand"},         {"extinguisher", "fire_extinguisher"},
    {"bag", "backpack"},         {"rucksack", "backpack"},     {"knapsack", "backpack"},
    {"box", "crate"},            {"drum", "barrel"},           {"debris", "rubble"},
    {"screen", "monitor"},       {"display", "monitor"},       {"bookcase", "bookshelf"},
    {"shelf", "bookshelf"},      {"book shelf", "bookshelf"},  {"seat", "chair"},
    {"stool", "chair"},          {"dining table", "table"},    {"floor lamp", "lamp"},
};
struct RoomSyn {
  std::string_view phrase, room, alt_cls;
};
constexpr RoomSyn kRoomSynonyms[] = {
    {"living room", "Living Room", ""}, {"lounge", "Living Room", ""},     {"sitting room", "Living Room", ""},
    {"family room", "Living Room", ""}, {"den", "Living Room", ""},        {"parlour", "Living Room", ""},
    {"parlor", "Living Room", ""},      {"office", "Office", ""},          {"study", "Office", ""},
    {"workspace", "Office", ""},        {"meeting room", "Meeting Room", ""}, {"conference room", "Meeting Room", ""},
    {"boardroom", "Meeting Room", ""},  {"board room", "Meeting Room", ""}, {"storage room", "Storage Room", ""},
    {"storage", "Storage Room", ""},    {"storeroom", "Storage Room", ""}, {"store room", "Storage Room", ""},
    {"pantry", "Storage Room", ""},     {"warehouse", "Storage Room", ""},
    {"dining room", "Dining Room", ""}, {"dining area", "Dining Room", ""}, {"dining hall", "Dining Room", ""},
    {"dinette", "Dining Room", ""},     {"eating area", "Dining Room", ""}, {"laundry room", "Laundry Room", ""},
    {"laundry", "Laundry Room", ""},    {"utility room", "Laundry Room", ""},
    {"waiting room", "Waiting Room", ""}, {"waiting area", "Waiting Room", ""}, {"waiting lounge", "Waiting Room", ""},
    {"reception", "Reception", ""},     {"reception area", "Reception", ""}, {"front desk", "Reception", ""},
    {"lobby", "Reception", ""},         {"foyer", "Reception", ""},         {"entrance hall", "Reception", ""},
    {"restroom", "Toilet", "toilet"},   {"washroom", "Toilet", "toilet"},  {"lavatory", "Toilet", "toilet"},
    {"wc", "Toilet", "toilet"},         {"loo", "Toilet", "toilet"},       {"water closet", "Toilet", "toilet"},
    {"toilet room", "Toilet", "toilet"}, {"bathroom", "Bathroom", "toilet"}, {"shower room", "Bathroom", ""},
    {"garage", "Garage", ""},           {"car park", "Garage", ""},        {"carport", "Garage", ""},
    {"parking", "Garage", ""},          {"parking lot", "Garage", ""},     {"parking garage", "Garage", ""},
    {"bedroom", "Bedroom", ""},         {"bed room", "Bedroom", ""},       {"sleeping room", "Bedroom", ""},
    {"dormitory", "Bedroom", ""},       {"kitchen", "Kitchen", ""},        {"kitchenette", "Kitchen", ""},
    {"galley", "Kitchen", ""},          {"corridor", "Corridor", ""},      {"hallway", "Corridor", ""},
    {"hall", "Corridor", ""},           {"passage", "Corridor", ""},       {"passageway", "Corridor", ""},
    {"aisle", "Corridor", ""},          {"ward", "Ward", ""},              {"patient room", "Ward", ""},
    {"hospital room", "Ward", ""},      {"sickroom", "Ward", ""},          {"infirmary", "Ward", ""},
};
constexpr std::string_view kDoorWords[] = {"door", "doorway", "door panel", "closed door", "blocked door"};

constexpr std::string_view kColours[] = {"red",   "green", "blue",  "yellow", "orange", "purple", "pink",
                                         "brown", "black", "white", "grey",   "gray",   "silver", "gold",
                                         "golden", "beige", "cyan", "violet", "dark",   "light"};

std::vector<std::string> singular_tokens(std::string_view phrase) {
  auto t = tokenize(phrase);
  for (auto& w : t) w = singular(w);
  return t;
}

const std::vector<Entry>& lexicon() {
  static const std::vector<Entry> lex = [] {
    std::vector<Entry> v;
    auto add_obj = [&](std::string_view phrase, std::string_view cls) {
      const auto* c = hal::find_object_class(cls);
      std::string alt;
      if (c && c->room_hint == "Toilet" && cls == "toilet") alt = "Toilet";
      v.push_back({singular_tokens(phrase), TargetKind::Object, std::string(cls), alt});
    };
    for (const auto& c : hal::object_classes()) {
      std::string n(c.name);
      std::replace(n.begin(), n.end(), '_', ' ');
      add_obj(n, c.name);
      if (c.label != n) add_obj(c.label, c.name);
    }
    for (const auto& s : kObjectSynonyms) add_obj(s.phrase, s.cls);
    for (const auto& s : kRoomSynonyms)
      v.push_back({singular_tokens(s.phrase), TargetKind::Room, std::string(s.alt_cls), std::string(s.room)});
    for (auto d : kDoorWords) v.push_back({singular_tokens(d), TargetKind::Door, "door", ""});
    // Longest phrases first so that "car park" wins over "car", "living room" over nothing.
    std::stable_sort(v.begin(), v.end(), [](const Entry& a, const Entry& b) { return a.tokens.size() > b.tokens.size(); });
    return v;
  }();
  return lex;
}

bool is_quantifier_all(std::string_view w) { return w == "all" || w == "every" || w == "each"; }
// "two" .. "ten", "both", or digits: how many a quantifier says (0: none).
int quantity(std::string_view w) {
  static constexpr std::string_view kWords[] = {"two", "three", "four", "five", "six", "seven", "eight", "nine", "ten"};
  for (size_t i = 0; i < std::size(kWords); ++i)
    if (w == kWords[i]) return static_cast<int>(i) + 2;
  if (w == "both") return 2;
  if (w.empty() || w.size() > 3 || !std::all_of(w.begin(), w.end(), ::isdigit)) return 0;
  return std::atoi(std::string(w).c_str());
}

bool is_quantifier_many(std::string_view w) {
  static constexpr std::string_view kMany[] = {"several", "many", "multiple", "some"};
  if (std::find(std::begin(kMany), std::end(kMany), w) != std::end(kMany) || quantity(w) >= 2) return true;
  return !w.empty() && std::all_of(w.begin(), w.end(), ::isdigit) && w != "0" && w != "1";
}

bool is_relation_word(std::string_view w) { return w == "on" || w == "from" || w == "off" || w == "atop"; }
bool is_article(std::string_view w) { return w == "the" || w == "a" || w == "an" || w == "that" || w == "this"; }

struct VerbInfo {
  std::string_view canonical, operation;
};
std::optional<VerbInfo> verb_of(const std::vector<std::string>& t, size_t i, size_t& len) {
  const std::string& w = t[i];
  const std::string next = i + 1 < t.size() ? t[i + 1] : "";
  len = 1;
  if ((w == "look" || w == "search" || w == "hunt") && next == "for") return len = 2, VerbInfo{"search", ""};
  if (w == "pick" || w == "grab" || w == "bring" || w == "fetch" || w == "retrieve" || w == "carry" ||
      w == "collect" || w == "take" || w == "get" || w == "deliver" || w == "lift" || w == "acquire" ||
      w == "grasp" || w == "obtain") {
    if (w == "pick" && next == "up") len = 2;
    return VerbInfo{"pick_up", "pick_up"};
  }
  if (w == "open" || w == "unlock") return VerbInfo{"open", "open_door"};
  if (w == "place" || w == "put" || w == "drop" || w == "leave") return VerbInfo{"place", ""};
  static constexpr std::pair<std::string_view, std::string_view> kFind[] = {
      {"find", "find"},       {"locate", "locate"},   {"search", "search"},   {"seek", "search"},
      {"check", "check"},     {"inspect", "inspect"}, {"examine", "inspect"}, {"explore", "explore"},
      {"identify", "find"},   {"detect", "find"},     {"spot", "find"},       {"visit", "check"},
      {"reach", "check"},     {"rescue", "find"},     {"count", "find"},      {"look", "search"},
      {"scan", "search"},     {"survey", "search"},   {"go", "check"},        {"discover", "find"}};
  for (const auto& [k, c] : kFind)
    if (w == k) return VerbInfo{c, ""};
  if ((w == "is" || w == "are") && next == "there") return len = 2, VerbInfo{"find", ""};
  return std::nullopt;
}

// "make sure someone checks the garage": an indefinite pronoun that acts (an
// action verb, plain or with -s/-es, or a modal right after it) is who does
// the task, not whom it seeks ("find anyone inside", "if anyone is trapped"
// stay targets).
bool acting_subject(const std::vector<std::string>& t, size_t pronoun, size_t next) {
  static constexpr std::string_view kPronouns[] = {"someone", "somebody", "anyone", "anybody", "everyone", "everybody"};
  if (std::find(std::begin(kPronouns), std::end(kPronouns), t[pronoun]) == std::end(kPronouns)) return false;
  if (next >= t.size()) return false;
  static constexpr std::string_view kModals[] = {"should", "must", "will", "shall", "needs", "has", "could", "would"};
  if (std::find(std::begin(kModals), std::end(kModals), t[next]) != std::end(kModals)) return true;
  std::vector<std::string> v{t[next]};
  const std::string& w = t[next];
  if (w.size() > 3 && w.back() == 's') {
    v.push_back(w.substr(0, w.size() - 1));
    if (w.size() > 4 && w[w.size() - 2] == 'e') v.push_back(w.substr(0, w.size() - 2));
  }
  size_t len = 1;
  for (size_t k = 0; k < v.size(); ++k) {
    std::vector<std::string> one{v[k]};
    if (verb_of(one, 0, len)) return true;
  }
  return false;
}

// "a bathroom the patients can use", "a room that the staff will need": a
// mention right after another one (articles, "that", "which" between) and
// followed by a modal or a verb of use is the subject of a clause about
// that one; "used by visitors" names who, not what to find.
bool describes_previous(const std::vector<std::string>& t, size_t prev_end, size_t token, size_t next) {
  static constexpr std::string_view kGap[] = {"the", "a", "an", "that", "which", "whom", "our", "their", "its"};
  static constexpr std::string_view kAfter[] = {"can", "could", "may", "might", "will", "would", "should", "must",
                                                "use", "uses", "need", "needs", "share", "shares"};
  if (token > 0 && t[token - 1] == "by") return true;
  if (prev_end > token) return false;
  for (size_t k = prev_end; k < token; ++k)
    if (std::find(std::begin(kGap), std::end(kGap), t[k]) == std::end(kGap)) return false;
  return next < t.size() && std::find(std::begin(kAfter), std::end(kAfter), t[next]) != std::end(kAfter);
}

}  // namespace

std::span<const std::string_view> room_types() { return kRoomTypes; }

bool is_room_type(std::string_view type) {
  return std::find(kRoomTypes.begin(), kRoomTypes.end(), type) != kRoomTypes.end();
}

bool is_colour_word(std::string_view w) { return std::find(std::begin(kColours), std::end(kColours), w) != std::end(kColours); }

std::vector<std::string> tokenize(std::string_view text) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : text) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (std::isalnum(c)) {
      cur.push_back(static_cast<char>(std::tolower(c)));
    } else if (!cur.empty()) {
      out.push_back(std::move(cur));
      cur.clear();
    }
  }
  if (!cur.empty()) out.push_back(std::move(cur));
  return out;
}

bool room_type_satisfies(std::string_view wanted, std::string_view found) {
  if (wanted.empty() || found.empty()) return false;
  if (wanted == found) return true;
  return (wanted == "Bathroom" && found == "Toilet") || (wanted == "Toilet" && found == "Bathroom");
}

bool room_types_confusable(std::string_view a, std::string_view b) {
  static constexpr std::pair<std::string_view, std::string_view> kPairs[] = {
      {"Kitchen", "Dining Room"}, {"Dining Room", "Living Room"}};
  if (a == b) return true;
  return std::any_of(std::begin(kPairs), std::end(kPairs), [&](const auto& p) {
    return (p.first == a && p.second == b) || (p.first == b && p.second == a);
  });
}

bool any_room_type_satisfies(std::string_view wanted, const std::set<std::string>& found) {
  return std::any_of(found.begin(), found.end(), [&](const std::string& f) { return room_type_satisfies(wanted, f); });
}

std::vector<std::string> observed_sentences(std::string_view statement) {
  // Word sequences of sentences about the task rather than the view.
  static const std::vector<std::vector<std::string_view>> kProgress = {
      {"to", "do"},      {"not", "yet"},     {"yet", "to"},        {"remaining"},       {"remain"},
      {"remains"},       {"left", "to"},     {"need", "to"},       {"needs", "to"},     {"still", "need"},
      {"looking", "for"}, {"searching", "for"}, {"search", "for"}, {"task"},            {"mission"},
      {"subtask"}};
  auto about_task = [](const std::vector<std::string>& t) {
    for (size_t i = 0; i < t.size(); ++i) {
      if (t[i] == "robot" && i + 1 < t.size() && std::isdigit(static_cast<unsigned char>(t[i + 1][0])))
        return true;  // a teammate's report
      for (const auto& phrase : kProgress) {
        if (i + phrase.size() > t.size()) continue;
        bool match = true;
        for (size_t k = 0; k < phrase.size() && match; ++k) match = t[i + k] == phrase[k];
        if (match) return true;
      }
    }
    return false;
  };
  std::vector<std::string> out;
  size_t start = 0;
  for (size_t i = 0; i <= statement.size(); ++i) {
    const bool end = i == statement.size() || statement[i] == '\n' ||
                     ((statement[i] == '.' || statement[i] == '!' || statement[i] == '?' || statement[i] == ';') &&
                      (i + 1 == statement.size() || std::isspace(static_cast<unsigned char>(statement[i + 1]))));
    if (!end) continue;
    const std::string_view sentence = statement.substr(start, std::min(i + 1, statement.size()) - start);
    start = i + 1;
    const auto tokens = tokenize(sentence);
    if (tokens.empty() || about_task(tokens)) continue;
    size_t a = 0;
    while (a < sentence.size() && std::isspace(static_cast<unsigned char>(sentence[a]))) ++a;
    out.emplace_back(sentence.substr(a));
  }
  return out;
}

std::string observed_text(std::string_view statement) {
  std::string out;
  for (const auto& s : observed_sentences(statement)) {
    if (!out.empty()) out += ' ';
    out += s;
  }
  return out;
}

std::string singular(std::string_view word) {
  static const std::map<std::string_view, std::string_view> kIrregular = {
      {"people", "person"}, {"persons", "person"}, {"men", "man"},         {"women", "woman"},
      {"children", "child"}, {"shelves", "shelf"}, {"knives", "knife"},    {"casualties", "casualty"},
      {"buses", "bus"},     {"glasses", "glass"},  {"wc", "wc"},           {"gas", "gas"},
      {"series", "series"}, {"debris", "debris"},  {"bus", "bus"},         {"ruins", "ruin"}};
  std::string w(word);
  if (auto it = kIrregular.find(w); it != kIrregular.end()) return std::string(it->second);
  auto ends = [&](std::string_view s) { return w.size() > s.size() + 1 && w.ends_with(s); };
  if (ends("ies")) return w.substr(0, w.size() - 3) + "y";
  if (ends("ches") || ends("shes") || ends("sses") || ends("xes") || ends("zes")) return w.substr(0, w.size() - 2);
  if (ends("s") && !ends("ss") && !ends("us") && !ends("is")) return w.substr(0, w.size() - 1);
  return w;
}

std::string plural_noun(const std::string& noun) {
  if (noun == "person") return "people";
  if (noun == "man") return "men";
  if (noun == "woman") return "women";
  if (noun == "child") return "children";
  auto ends = [&](std::string_view s) { return noun.ends_with(s); };
  if (ends("s") || ends("x") || ends("z") || ends("ch") || ends("sh")) return noun + "es";
  if (ends("f")) return noun.substr(0, noun.size() - 1) + "ves";
  if (noun.size() > 1 && ends("y") && std::string_view("aeiou").find(noun[noun.size() - 2]) == std::string::npos)
    return noun.substr(0, noun.size() - 1) + "ies";
  return noun + "s";
}

std::vector<Mention> find_mentions(std::string_view text) {
  const auto raw = tokenize(text);
  std::vector<std::string> sing(raw.size());
  for (size_t i = 0; i < raw.size(); ++i) sing[i] = singular(raw[i]);
  std::vector<Mention> out;
  for (size_t i = 0; i < raw.size();) {
    const Entry* hit = nullptr;
    for (const auto& e : lexicon()) {
      const size_t n = e.tokens.size();
      if (i + n > raw.size()) continue;
      bool ok = true;
      for (size_t k = 0; k < n && ok; ++k) ok = e.tokens[k] == sing[i + k] || e.tokens[k] == raw[i + k];
      if (ok) {
        hit = &e;
        break;
      }
    }
    if (!hit) {
      ++i;
      continue;
    }
    Mention m;
    m.kind = hit->kind;
    m.object_class = hit->cls;
    m.room_type = hit->room;
    m.token = i;
    m.length = hit->tokens.size();
    const std::string& last = raw[i + m.length - 1];
    m.plural = last != sing[i + m.length - 1] && last != hit->tokens.back();
    for (size_t k = 0; k < m.length; ++k) m.word += (k ? " " : "") + sing[i + k];
    for (size_t back = 1; back <= 2 && back <= i; ++back)
      if (is_colour_word(raw[i - back])) {
        m.colour = raw[i - back];
        break;
      }
    out.push_back(std::move(m));
    i += hit->tokens.size();
  }
  return out;
}

std::optional<std::string> object_class_of(std::string_view phrase) {
  const auto ms = find_mentions(phrase);
  for (const auto& m : ms)
    if (m.kind == TargetKind::Object) return m.object_class;
  return std::nullopt;
}

std::optional<std::string> room_type_of(std::string_view phrase) {
  if (is_room_type(phrase)) return std::string(phrase);
  for (const auto& m : find_mentions(phrase))
    if (m.kind == TargetKind::Room) return m.room_type;
  return std::nullopt;
}

std::string class_label(std::string_view object_class) {
  if (const auto* c = hal::find_object_class(object_class)) return std::string(c->label);
  return std::string(object_class);
}

std::string room_hint(std::string_view object_class) {
  if (const auto* c = hal::find_object_class(object_class)) return std::string(c->room_hint);
  return {};
}

std::string TaskTarget::name() const {
  switch (kind) {
    case TargetKind::Object: return class_label(object_class);
    case TargetKind::Room: return room_type;
    case TargetKind::Door: return "door";
  }
  return word;
}

std::vector<std::string> TaskSpec::operations() const {
  std::vector<std::string> out;
  for (const auto& t : targets)
    if (t.operate() && std::find(out.begin(), out.end(), t.operation) == out.end()) out.push_back(t.operation);
  return out;
}

TaskSpec parse_instruction(std::string_view text) {
  TaskSpec spec;
  const auto tokens = tokenize(text);
  const auto mentions = find_mentions(text);
  // The verb in force at each token, and pronoun objects of operation verbs.
  std::vector<std::string_view> op_at(tokens.size());
  std::string_view op;
  std::vector<std::pair<size_t, std::string_view>> pronoun_ops;  // token of "it"/"them", operation
  for (size_t i = 0; i < tokens.size();) {
    size_t len = 1;
    if (auto v = verb_of(tokens, i, len)) {
      if (std::find(spec.verbs.begin(), spec.verbs.end(), v->canonical) == spec.verbs.end())
        spec.verbs.emplace_back(v->canonical);
      op = v->operation;
      for (size_t k = i + len; k < tokens.size() && k <= i + len + 1; ++k)
        if (tokens[k] == "it" || tokens[k] == "them" || tokens[k] == "this" || tokens[k] == "those")
          pronoun_ops.emplace_back(k, op);
    }
    for (size_t k = 0; k < len && i + k < tokens.size(); ++k) op_at[i + k] = op;
    i += len;
  }
  auto add = [&](TaskTarget t) {
    for (auto& e : spec.targets)
      if (e.kind == t.kind && e.object_class == t.object_class && e.room_type == t.room_type) {
        e.plural = e.plural || t.plural;
        if (e.operation.empty()) e.operation = t.operation;
        if (e.colour.empty()) e.colour = t.colour;
        if (e.support.empty()) e.support = t.support;
        e.read_time = e.read_time || t.read_time;
        return;
      }
    spec.targets.push_back(std::move(t));
  };
  // "the book on the table", "the cup from the shelf": an object right after
  // a relation word qualifies the object before it; it is no target itself.
  std::vector<std::string> support_of(mentions.size());
  std::vector<bool> qualifier(mentions.size(), false);
  for (size_t mi = 0; mi + 1 < mentions.size(); ++mi) {
    const Mention &a = mentions[mi], &b = mentions[mi + 1];
    if (a.kind != TargetKind::Object || b.kind != TargetKind::Object) continue;
    size_t k = a.token + a.length;
    if (k >= b.token || !is_relation_word(tokens[k])) continue;
    const bool on_top = tokens[k] == "on" && k + 2 < tokens.size() && tokens[k + 1] == "top" && tokens[k + 2] == "of";
    k += on_top ? 3 : 1;
    while (k < b.token && is_article(tokens[k])) ++k;
    if (k != b.token) continue;
    support_of[mi] = b.object_class;
    qualifier[mi + 1] = true;
  }
  const bool asks_time = std::find(tokens.begin(), tokens.end(), "time") != tokens.end() ||
                         std::find(tokens.begin(), tokens.end(), "read") != tokens.end();
  for (size_t mi = 0; mi < mentions.size(); ++mi) {
    const Mention& m = mentions[mi];
    if (qualifier[mi]) continue;
    if (m.kind == TargetKind::Object && m.length == 1 && acting_subject(tokens, m.token, m.token + 1)) continue;
    if (mi > 0 && m.kind == TargetKind::Object &&
        describes_previous(tokens, mentions[mi - 1].token + mentions[mi - 1].length, m.token, m.token + m.length))
      continue;
    // "garage door": a room word right before a door word qualifies the door.
    if (m.kind == TargetKind::Room && mi + 1 < mentions.size() && mentions[mi + 1].kind == TargetKind::Door &&
        mentions[mi + 1].token == m.token + m.length)
      continue;
    TaskTarget t;
    t.kind = m.kind;
    t.object_class = m.object_class;
    t.room_type = m.room_type;
    t.word = m.word;
    t.colour = m.colour;
    t.plural = m.plural;
    t.support = support_of[mi];
    t.read_time = asks_time && m.kind == TargetKind::Object && m.object_class == "clock";
    for (size_t back = 1; back <= 3 && back <= m.token; ++back) {
      const std::string& w = tokens[m.token - back];
      if (is_quantifier_all(w) || is_quantifier_many(w)) t.plural = true;
      if (t.count == 0) t.count = quantity(w);
      if (w == "a" || w == "an" || w == "and" || w == "or") break;
    }
    const std::string_view o = op_at[m.token];
    if (m.kind == TargetKind::Door && o == "open_door") t.operation = "open_door";
    if (m.kind == TargetKind::Object && o == "pick_up") t.operation = "pick_up";
    add(std::move(t));
  }
  // "find the clock and pick it up": the pronoun takes the last object before it.
  for (const auto& [tok, pop] : pronoun_ops) {
    if (pop.empty()) continue;
    const Mention* last = nullptr;
    for (const auto& m : mentions)
      if (m.token < tok && (m.kind == TargetKind::Object || m.kind == TargetKind::Door)) last = &m;
    if (!last) continue;
    for (auto& t : spec.targets)
      if (t.kind == last->kind && t.object_class == last->object_class && t.operation.empty()) {
        if (t.kind == TargetKind::Door && pop == "open_door") t.operation = "open_door";
        if (t.kind == TargetKind::Object && pop == "pick_up") t.operation = "pick_up";
      }
  }
  return spec;
}

}  // namespace dvlc::onboard
