// Fuzz target: everything a model's reply text goes through before the agent
// sees it. extract_json_object on the raw text, then every parse_* and
// validate_reply against one request of each prompt type, the bbox
// conversions, and the chat-completion reader. Nothing may crash, hang or
// throw; an accepted reply must satisfy the invariants the agent relies on.
//
// Built as a libFuzzer target with clang (tests/fuzz/run_libfuzzer.sh) and as
// a plain executable with any compiler (corpus_main.cpp replays the corpus
// and mutates it for a while).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <set>
#include <string>

#include "onboard/reasoning/bbox_format.hpp"
#include "onboard/reasoning/chat_protocol.hpp"
#include "onboard/reasoning/reply_validator.hpp"
#include "onboard/reasoning/request_reader.hpp"
#include "tests/unit/backends/backend_test_helpers.hpp"

using namespace dvlc::onboard;

namespace {

#define FUZZ_CHECK(cond)                                         \
  do {                                                           \
    if (!(cond)) {                                               \
      std::fprintf(stderr, "fuzz invariant failed: %s\n", #cond); \
      std::abort();                                              \
    }                                                            \
  } while (0)

const std::vector<ReasonerRequest>& requests() {
  static const std::vector<ReasonerRequest> r = backend_test::sample_requests();
  return r;
}

void check_box(const BoundingBox& b, int w, int h, bool zero_ok) {
  if (zero_ok && b.x_min == 0 && b.y_min == 0 && b.x_max == 0 && b.y_max == 0) return;
  FUZZ_CHECK(0 <= b.x_min && b.x_min < b.x_max && b.x_max <= w);
  FUZZ_CHECK(0 <= b.y_min && b.y_min < b.y_max && b.y_max <= h);
}

void run_parsers(const Json& j) {
  const std::set<int> team = {0, 1, 2};
  for (const auto& q : requests()) {
    const std::string err = validate_reply(q, j, team);
    (void)err;
    const Json converted = convert_reply_boxes(q.type, j, 640, 480, BboxFormat::Norm1000, ResizePolicy{});
    (void)validate_reply(q, converted, team);
  }
  const auto& rq = requests();
  if (auto p = parse_room_classification(j, read_room_classification(rq[0])); p.ok())
    for (const auto& r : p.value->results) FUZZ_CHECK(r.id == "1" || r.id == "2");
  if (auto p = parse_place_selection(j, read_place_selection(rq[1])); p.ok())
    FUZZ_CHECK((p.value->action == 1 && p.value->id == 0) || (p.value->action == 2 && p.value->id == 5) ||
               p.value->action == -1);
  if (auto p = parse_leader(j); p.ok()) FUZZ_CHECK(p.value->task_assign.size() <= kMaxStatementChars);
  if (auto p = parse_follower(j); p.ok()) FUZZ_CHECK(p.value->feedback.size() <= kMaxShortChars);
  if (auto p = parse_exploration(j, read_exploration(rq[5])); p.ok())
    FUZZ_CHECK(p.value->explore_area_id == 3 || p.value->explore_area_id == 4);
  if (auto p = parse_grounding(j, 640, 480); p.ok()) check_box(p.value->box, 640, 480, false);
  if (auto p = parse_verification(j, 2); p.ok())
    for (int k : p.value->in_which_photo) FUZZ_CHECK(k == 0 || k == 1);
  if (auto p = parse_blocked_door(j, team, 640, 480); p.ok()) {
    if (p.value->need_operate) FUZZ_CHECK(p.value->operation_robot_id && team.count(*p.value->operation_robot_id));
    check_box(p.value->box, 640, 480, !p.value->need_operate);
  }
  if (auto p = parse_task_summary(j); p.ok()) FUZZ_CHECK(p.value->statement.size() <= kMaxStatementChars);
  if (auto p = parse_termination(j); p.ok()) FUZZ_CHECK(p.value->reason.size() <= kMaxShortChars);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto obj = extract_json_object(text);
  if (obj.ok()) {
    FUZZ_CHECK(obj.value->is_object());
    run_parsers(*obj.value);
  }
  const Json any = Json::parse(text, nullptr, false);
  if (!any.is_discarded() && !any.is_object()) run_parsers(any);  // arrays, strings, numbers as replies
  const ChatCompletion c = parse_chat_completion(text);
  if (c.ok) {
    const auto inner = extract_json_object(c.content);
    if (inner.ok()) run_parsers(*inner.value);
  }
  return 0;
}
