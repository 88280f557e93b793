#include "onboard/team/team_codec.hpp"

#include <zlib.h>

#include <nlohmann/json.hpp>

#include "onboard/team/team_link.hpp"

namespace dvlc::onboard {

using nlohmann::json;

namespace {

constexpr size_t kMaxDeltaBytes = 8u << 20;

json vec(hal::Vec2 v) { return json::array({v.x, v.y}); }
hal::Vec2 vec_from(const json& j) { return {j.at(0).get<double>(), j.at(1).get<double>()}; }

json map_json(uint32_t first_index, uint32_t cell_count, std::vector<uint8_t> zlib) {
  return {{"k", "map"}, {"f", first_index}, {"c", cell_count}, {"z", json::binary(std::move(zlib))}};
}

struct Encoder {
  json operator()(const MissionMsg& m) const { return {{"k", "mission"}, {"i", m.instruction}, {"l", m.leader}}; }
  json operator()(const AllocationProposal& m) const { return {{"k", "proposal"}, {"r", m.round}, {"t", m.task_assign}}; }
  json operator()(const AllocationReview& m) const {
    return {{"k", "review"}, {"r", m.round}, {"d", m.task_done}, {"f", m.feedback}};
  }
  json operator()(const AllocationAccepted& m) const {
    return {{"k", "accepted"}, {"t", m.task_assign}, {"s", m.subtasks}};
  }
  json operator()(const RobotStateMsg& m) const {
    return {{"k", "state"}, {"p", {m.pose.x, m.pose.y, m.pose.z, m.pose.yaw}}, {"m", m.mode},
            {"g", m.has_goal ? vec(m.goal) : json()}, {"n", m.steps}};
  }
  json operator()(const MapDeltaMsg& m) const {
    return map_json(m.first_index, m.cell_count, zlib_compress(m.rle));
  }
  json operator()(const CandidatesMsg& m) const {
    json a = json::array();
    for (const auto& c : m.candidates) a.push_back({vec(c.position), c.semantic, c.label});
    return {{"k", "cand"}, {"c", a}};
  }
  json operator()(const GoalMsg& m) const { return {{"k", "goal"}, {"a", m.active}, {"g", vec(m.goal)}}; }
  json operator()(const SceneMsg& m) const {
    json j = {{"k", "scene"}, {"p", vec(m.position)}, {"d", m.description}, {"o", m.objects}};
    if (!m.photo_bearings.empty()) j["b"] = m.photo_bearings;  // absent when unknown (as before the field)
    return j;
  }
  json operator()(const DiscoveryMsg& m) const {
    return {{"k", "found"}, {"s", m.statement}, {"t", m.target}, {"r", m.is_room}, {"p", vec(m.position)}};
  }
  json operator()(const AssistRequestMsg& m) const {
    return {{"k", "assist"}, {"id", m.request_id}, {"t", m.target}, {"p", vec(m.position)},
            {"a", vec(m.approach)}, {"c", m.capability}, {"r", m.preferred_robot}};
  }
  json operator()(const AssistAcceptMsg& m) const { return {{"k", "accept"}, {"id", m.request_id}, {"q", m.requester}}; }
  json operator()(const AssistDoneMsg& m) const {
    json j = {{"k", "done"}, {"id", m.request_id}, {"q", m.requester}, {"s", m.success}};
    if (m.has_doorway) j["w"] = json::array({vec(m.doorway_a), vec(m.doorway_b)});
    return j;
  }
  json operator()(const TerminationMsg& m) const { return {{"k", "over"}, {"r", m.reason}}; }
  json operator()(const SealedMsg& m) const { return {{"k", "sealed"}, {"n", m.kind}, {"b", json::binary(m.bytes)}}; }
};

TeamMessage decode_json(const json& j) {
  const std::string k = j.at("k").get<std::string>();
  if (k == "mission") return MissionMsg{j.at("i").get<std::string>(), j.at("l").get<int>()};
  if (k == "proposal") return AllocationProposal{j.at("r").get<int>(), j.at("t").get<std::string>()};
  if (k == "review") return AllocationReview{j.at("r").get<int>(), j.at("d").get<bool>(), j.at("f").get<std::string>()};
  if (k == "accepted")
    return AllocationAccepted{j.at("t").get<std::string>(), j.at("s").get<std::vector<std::string>>()};
  if (k == "state") {
    RobotStateMsg m;
    const auto& p = j.at("p");
    m.pose = {p.at(0).get<double>(), p.at(1).get<double>(), p.at(2).get<double>(), p.at(3).get<double>()};
    m.mode = j.at("m").get<std::string>();
    m.has_goal = !j.at("g").is_null();
    if (m.has_goal) m.goal = vec_from(j.at("g"));
    m.steps = j.at("n").get<int>();
    return m;
  }
  if (k == "map") {
    MapDeltaMsg m;
    m.first_index = j.at("f").get<uint32_t>();
    m.cell_count = j.at("c").get<uint32_t>();
    auto raw = zlib_decompress(j.at("z").get_binary(), kMaxDeltaBytes);
    if (!raw) throw std::runtime_error("map delta: bad zlib stream");
    m.rle = std::move(*raw);
    return m;
  }
  if (k == "cand") {
    CandidatesMsg m;
    for (const auto& c : j.at("c"))
      m.candidates.push_back({vec_from(c.at(0)), c.at(1).get<bool>(), c.at(2).get<std::string>()});
    return m;
  }
  if (k == "goal") return GoalMsg{j.at("a").get<bool>(), vec_from(j.at("g"))};
  if (k == "scene")
    return SceneMsg{vec_from(j.at("p")), j.at("d").get<std::string>(), j.at("o").get<std::vector<std::string>>(),
                    j.value("b", std::vector<double>{})};
  if (k == "found")
    return DiscoveryMsg{j.at("s").get<std::string>(), j.at("t").get<std::string>(), j.at("r").get<bool>(),
                        vec_from(j.at("p"))};
  if (k == "assist")
    return AssistRequestMsg{j.at("id").get<uint32_t>(), j.at("t").get<std::string>(), vec_from(j.at("p")),
                            vec_from(j.at("a")), j.at("c").get<std::string>(), j.at("r").get<int>()};
  if (k == "accept") return AssistAcceptMsg{j.at("id").get<uint32_t>(), j.at("q").get<int>()};
  if (k == "done") {
    AssistDoneMsg m{j.at("id").get<uint32_t>(), j.at("q").get<int>(), j.at("s").get<bool>()};
    if (const auto w = j.find("w"); w != j.end()) {
      m.has_doorway = true;
      m.doorway_a = vec_from(w->at(0));
      m.doorway_b = vec_from(w->at(1));
    }
    return m;
  }
  if (k == "over") return TerminationMsg{j.at("r").get<std::string>()};
  if (k == "sealed") {
    const auto kind = j.at("n").get<uint32_t>();
    if (kind >= TeamMessage(SealedMsg{}).index()) throw std::runtime_error("sealed: inner kind out of range");
    return SealedMsg{static_cast<uint8_t>(kind), j.at("b").get_binary()};
  }
  throw std::runtime_error("unknown message kind '" + k + "'");
}

}  // namespace

std::vector<uint8_t> encode_message(const TeamMessage& msg) { return json::to_cbor(std::visit(Encoder{}, msg)); }

std::optional<TeamMessage> decode_message(const std::vector<uint8_t>& bytes, std::string* error) {
  try {
    const json j = json::from_cbor(bytes);
    if (!j.is_object()) throw std::runtime_error("not a CBOR map");
    return decode_json(j);
  } catch (const std::exception& e) {
    if (error) *error = e.what();
    return std::nullopt;
  }
}

std::vector<uint8_t> encode_compressed_map_delta(const CompressedMapDelta& d) {
  return json::to_cbor(map_json(d.first_index, d.cell_count, d.zlib));
}

std::optional<CompressedMapDelta> decode_compressed_map_delta(const std::vector<uint8_t>& bytes, std::string* error) {
  try {
    const json j = json::from_cbor(bytes);
    if (!j.is_object() || j.at("k") != "map") throw std::runtime_error("not a map delta");
    return CompressedMapDelta{j.at("f").get<uint32_t>(), j.at("c").get<uint32_t>(), j.at("z").get_binary()};
  } catch (const std::exception& e) {
    if (error) *error = e.what();
    return std::nullopt;
  }
}

std::vector<uint8_t> zlib_compress(const std::vector<uint8_t>& in) {
  uLongf n = compressBound(static_cast<uLong>(in.size()));
  std::vector<uint8_t> out(n);
  if (compress2(out.data(), &n, in.data(), static_cast<uLong>(in.size()), 6) != Z_OK) return {};
  out.resize(n);
  return out;
}

std::optional<std::vector<uint8_t>> zlib_decompress(const std::vector<uint8_t>& in, size_t max_out) {
  if (in.empty()) return std::vector<uint8_t>{};
  z_stream s{};
  if (inflateInit(&s) != Z_OK) return std::nullopt;
  std::vector<uint8_t> out;
  uint8_t buf[16384];
  s.next_in = const_cast<Bytef*>(in.data());
  s.avail_in = static_cast<uInt>(in.size());
  int rc = Z_OK;
  while (rc == Z_OK) {
    s.next_out = buf;
    s.avail_out = sizeof(buf);
    rc = inflate(&s, Z_NO_FLUSH);
    if (rc != Z_OK && rc != Z_STREAM_END) break;
    out.insert(out.end(), buf, buf + (sizeof(buf) - s.avail_out));
    if (out.size() > max_out) {
      rc = Z_BUF_ERROR;
      break;
    }
  }
  inflateEnd(&s);
  if (rc != Z_STREAM_END) return std::nullopt;
  return out;
}

size_t encoded_size(const TeamMessage& msg) { return encode_message(msg).size(); }

const char* message_kind(const TeamMessage& m) {
  static constexpr const char* kNames[] = {"mission", "proposal", "review",  "accepted", "state",
                                           "map",     "candidates", "goal",  "scene",    "discovery",
                                           "assist_request", "assist_accept", "assist_done", "termination", "sealed"};
  return kNames[m.index()];
}

}  // namespace dvlc::onboard
