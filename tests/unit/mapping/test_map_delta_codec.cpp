#include <gtest/gtest.h>

#include <random>

#include "onboard/mapping/occupancy_mapper.hpp"

namespace dvlc::onboard {
namespace {

using Changes = std::vector<std::pair<uint32_t, Cell>>;

TEST(MapDeltaCodec, ByteExact) {
  const Changes c{{10, Cell::Free}, {11, Cell::Free}, {12, Cell::Occupied}, {300, Cell::Free}};
  const MapDeltaMsg m = encode_delta(c);
  EXPECT_EQ(m.first_index, 10u);
  EXPECT_EQ(m.cell_count, 4u);
  // runs: 2 free, 1 occupied, skip 287 (varint 0x9F 0x02), 1 free
  const std::vector<uint8_t> want{2, 1, 1, 2, 0x9F, 0x02, 0, 1, 1};
  EXPECT_EQ(m.rle, want);
  EXPECT_EQ(decode_delta(m), c);
}

TEST(MapDeltaCodec, EmptyUnsortedDuplicatesAndUnknown) {
  EXPECT_TRUE(encode_delta({}).rle.empty());
  EXPECT_TRUE(decode_delta(MapDeltaMsg{}).empty());
  const Changes c{{7, Cell::Occupied}, {5, Cell::Free}, {7, Cell::Free}, {6, Cell::Unknown}};
  const Changes want{{5, Cell::Free}, {7, Cell::Free}};  // sorted, last wins, unknown dropped
  const MapDeltaMsg m = encode_delta(c);
  EXPECT_EQ(m.cell_count, 2u);
  EXPECT_EQ(decode_delta(m), want);
}

TEST(MapDeltaCodec, RandomRoundTrip) {
  std::mt19937 rng(42);
  for (int trial = 0; trial < 50; ++trial) {
    Changes c;
    uint32_t idx = rng() % 1000;
    const int n = 1 + static_cast<int>(rng() % 400);
    for (int k = 0; k < n; ++k) {
      idx += 1 + (rng() % 3 == 0 ? rng() % 50000 : 0);
      c.emplace_back(idx, rng() % 2 ? Cell::Free : Cell::Occupied);
    }
    const MapDeltaMsg m = encode_delta(c);
    EXPECT_EQ(m.cell_count, c.size());
    EXPECT_EQ(decode_delta(m), c);
    EXPECT_LT(m.rle.size(), c.size() * 5 + 8);
  }
}

TEST(MapDeltaCodec, MalformedInputIsSafe) {
  MapDeltaMsg m;
  m.cell_count = 0xFFFFFFFFu;
  m.rle = {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};  // endless varint
  EXPECT_TRUE(decode_delta(m).empty());
  m.rle = {3, 1, 2};  // truncated second run
  EXPECT_EQ(decode_delta(m).size(), 3u);
  m.rle = {3, 7};  // bad value
  EXPECT_TRUE(decode_delta(m).empty());
  m.first_index = 0xFFFFFFF0u;
  m.rle = {0x80, 0x80, 0x04, 1};  // would run past 2^32
  EXPECT_TRUE(decode_delta(m).empty());
}

}  // namespace
}  // namespace dvlc::onboard
