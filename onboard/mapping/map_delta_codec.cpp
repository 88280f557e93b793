// The run-length codec of MapDeltaMsg.
//
// Wire form: starting at first_index, a sequence of runs, each a LEB128
// varint length followed by one value byte: 0 = skip (cells unchanged),
// 1 = free, 2 = occupied. cell_count is the number of changed cells (the
// sum of the non-skip runs). Changes to Unknown carry no information for a
// receiver and are not encoded.
#include <algorithm>

#include "onboard/mapping/occupancy_mapper.hpp"

namespace dvlc::onboard {
namespace {

void put_varint(std::vector<uint8_t>& out, uint32_t v) {
  while (v >= 0x80) {
    out.push_back(static_cast<uint8_t>(v | 0x80));
    v >>= 7;
  }
  out.push_back(static_cast<uint8_t>(v));
}

bool get_varint(const std::vector<uint8_t>& in, size_t& pos, uint32_t& v) {
  v = 0;
  for (int shift = 0; shift < 35; shift += 7) {
    if (pos >= in.size()) return false;
    const uint8_t b = in[pos++];
    v |= static_cast<uint32_t>(b & 0x7F) << shift;
    if (!(b & 0x80)) return true;
  }
  return false;  // over-long varint
}

void put_run(std::vector<uint8_t>& out, uint32_t len, uint8_t value) {
  put_varint(out, len);
  out.push_back(value);
}

}  // namespace

MapDeltaMsg encode_delta(const std::vector<std::pair<uint32_t, Cell>>& changes) {
  // Sorted by index, the last change of an index wins, Unknown dropped.
  std::vector<std::pair<uint32_t, Cell>> c(changes);
  std::stable_sort(c.begin(), c.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::pair<uint32_t, Cell>> u;
  u.reserve(c.size());
  for (const auto& e : c) {
    if (!u.empty() && u.back().first == e.first)
      u.back() = e;
    else
      u.push_back(e);
  }
  std::erase_if(u, [](const auto& e) { return e.second == Cell::Unknown; });

  MapDeltaMsg msg;
  if (u.empty()) return msg;
  msg.first_index = u.front().first;
  msg.cell_count = static_cast<uint32_t>(u.size());
  uint32_t next = msg.first_index;  // first index not yet covered
  size_t i = 0;
  while (i < u.size()) {
    if (u[i].first > next) put_run(msg.rle, u[i].first - next, 0);
    const Cell v = u[i].second;
    uint32_t len = 1;
    while (i + len < u.size() && u[i + len].first == u[i].first + len && u[i + len].second == v) ++len;
    put_run(msg.rle, len, static_cast<uint8_t>(v));
    next = u[i].first + len;
    i += len;
  }
  return msg;
}

std::vector<std::pair<uint32_t, Cell>> decode_delta(const MapDeltaMsg& msg) {
  std::vector<std::pair<uint32_t, Cell>> out;
  // A hostile cell_count must not make us reserve gigabytes.
  out.reserve(std::min<uint32_t>(msg.cell_count, 1u << 20));
  uint64_t idx = msg.first_index;
  size_t pos = 0;
  while (pos < msg.rle.size()) {
    uint32_t len = 0;
    if (!get_varint(msg.rle, pos, len) || pos >= msg.rle.size()) break;  // truncated: keep what was whole
    const uint8_t value = msg.rle[pos++];
    if (value > 2 || len == 0) break;  // malformed
    if (idx + len > (uint64_t{1} << 32)) break;
    if (value != 0) {
      if (out.size() + len > (size_t{1} << 24)) break;  // far beyond any grid
      for (uint32_t k = 0; k < len; ++k) out.emplace_back(static_cast<uint32_t>(idx + k), static_cast<Cell>(value));
    }
    idx += len;
  }
  return out;
}

}  // namespace dvlc::onboard
