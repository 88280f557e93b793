#include "sim_hal/world/scenario_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <fstream>

namespace dvlc::sim {

namespace {

std::string num(double v) {
  if (v == 0) v = 0;  // no "-0"
  return fmt::format("{}", v);
}

std::string pt(Vec2 p) { return "[" + num(p.x) + ", " + num(p.y) + "]"; }

std::string pts(const std::vector<Vec2>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + pt(v[i]);
  return s + "]";
}

bool plain_ok(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  std::string l = s;
  std::transform(l.begin(), l.end(), l.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const char* kw : {"true", "false", "null", "yes", "no", "on", "off", "y", "n", "nan", "inf"})
    if (l == kw) return false;
  return true;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\', out += c;
    else if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (static_cast<unsigned char>(c) < 0x20) out += fmt::format("\\x{:02x}", static_cast<unsigned char>(c));
    else out += c;
  }
  return out + "\"";
}

std::string str(const std::string& s) { return plain_ok(s) ? s : quoted(s); }

std::string names(const std::vector<std::string>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + str(v[i]);
  return s + "]";
}

}  // namespace

std::string write_scenario_yaml(const Scenario& s) {
  std::string y;
  y += "name: " + str(s.name) + "\n";
  y += "size: " + pt(s.size) + "\n";
  y += "walls:\n";
  for (const auto& w : s.walls) y += "  - " + pts(w.points) + "\n";
  y += s.doors.empty() ? "doors: []\n" : "doors:\n";
  for (const auto& d : s.doors)
    y += fmt::format("  - {{id: {}, segment: [{}, {}], state: {}}}\n", str(d.id), pt(d.a), pt(d.b),
                     d.state == DoorState::Open ? "open" : "closed");
  y += s.rooms.empty() ? "rooms: []\n" : "rooms:\n";
  for (const auto& r : s.rooms)
    y += fmt::format("  - {{name: {}, type: {}, polygon: {}}}\n", str(r.name), str(r.type), pts(r.polygon));
  y += s.objects.empty() ? "objects: []\n" : "objects:\n";
  for (const auto& o : s.objects) {
    y += fmt::format("  - {{name: {}, class: {}, position: {}, size: {}, height: {}", str(o.name), str(o.cls),
                     pt(o.position), pt(o.size), num(o.height));
    if (o.yaw != 0) y += ", yaw: " + num(o.yaw);
    if (!o.color.empty()) y += ", color: " + str(o.color);
    if (!o.shows.empty()) y += ", shows: " + quoted(o.shows);
    y += "}\n";
  }
  y += "robots:\n";
  for (const auto& r : s.robots)
    y += fmt::format("  - {{id: {}, start: [{}, {}, {}]}}\n", r.id, num(r.x), num(r.y), num(r.yaw));
  y += "mission:\n";
  y += "  instruction: " + quoted(s.mission.instruction) + "\n";
  y += "  success:\n";
  y += "    objects: " + names(s.mission.success.objects) + "\n";
  y += "    rooms: " + names(s.mission.success.rooms) + "\n";
  y += "    doors_opened: " + names(s.mission.success.doors_opened) + "\n";
  if (!s.mission.success.picked.empty()) y += "    picked: " + names(s.mission.success.picked) + "\n";
  if (!s.mission.success.report_time.empty()) y += "    report_time: " + names(s.mission.success.report_time) + "\n";
  y += "  budget_s: " + num(s.mission.budget_s) + "\n";
  return y;
}

bool write_scenario_file(const Scenario& s, const std::string& path, std::string* why) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) {
    if (why) *why = "cannot open " + path + " for writing";
    return false;
  }
  out << write_scenario_yaml(s);
  out.close();
  if (!out) {
    if (why) *why = "writing " + path + " failed";
    return false;
  }
  return true;
}

}  // namespace dvlc::sim
