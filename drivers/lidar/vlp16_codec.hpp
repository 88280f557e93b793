#pragma once
// Velodyne VLP-16 data packets (single return mode), as a pure codec.
//
// The 1206-byte UDP payload (port 2368 by default):
//   12 data blocks of 100 bytes:
//     flag 0xFFEE: bytes FF EE in wire order (0xEEFF read as a little-endian uint16)
//     uint16 LE azimuth in 0.01 degree, 0..35999
//     32 returns: uint16 LE distance in 2 mm units (0 = no return), uint8 reflectivity
//       returns 0..15 are the first firing sequence (lasers 0..15), 16..31 the second
//   uint32 LE timestamp: microseconds past the top of the hour
//   uint8 return mode (0x37 strongest, 0x38 last, 0x39 dual), uint8 product id (0x22 VLP-16)
//
// Laser vertical angles (laser id 0..15): -15,1,-13,3,-11,5,-9,7,-7,9,-5,11,-3,13,-1,15 deg.
// The second firing sequence of a block is half-way to the next block's
// azimuth (for the last block, the gap of the previous pair); the 2.304 us
// spacing of lasers inside a sequence is not modelled.
//
// Frames: the Velodyne azimuth turns clockwise seen from above, 0 along the
// sensor's forward axis. Points come out in the dvlc sensor frame (x forward,
// y left, z up): x = r cos(w) cos(a), y = -r cos(w) sin(a), z = r sin(w).
// `ring` is the laser's index by elevation (0 = -15 deg .. 15 = +15 deg), as
// the simulated LiDAR numbers its rings.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace dvlc::drivers::vlp16 {

constexpr size_t kPacketSize = 1206;
constexpr int kBlocks = 12;
constexpr int kBlockSize = 100;
constexpr int kLasers = 16;
constexpr int kReturnsPerBlock = 32;
constexpr uint8_t kFlagByte0 = 0xFF, kFlagByte1 = 0xEE;  // wire order
constexpr double kDistanceUnit = 0.002;  // m per count
constexpr uint8_t kReturnModeStrongest = 0x37;
constexpr uint8_t kProductVlp16 = 0x22;
constexpr uint16_t kDefaultPort = 2368;
constexpr std::array<int, kLasers> kLaserElevationDeg{-15, 1, -13, 3, -11, 5, -9, 7, -7, 9, -5, 11, -3, 13, -1, 15};

// Laser id <-> ring (index by elevation).
constexpr int laser_to_ring(int laser) { return (kLaserElevationDeg[laser] + 15) / 2; }
constexpr int ring_to_laser(int ring) { return ring < 8 ? 2 * ring : 2 * (ring - 8) + 1; }

struct Return {
  uint16_t distance = 0;  // 2 mm units, 0 = none
  uint8_t reflectivity = 0;
};

struct Block {
  uint16_t azimuth = 0;  // 0.01 deg
  std::array<Return, kReturnsPerBlock> returns{};
};

// A packet as fields (what encode writes and decode reads back).
struct Packet {
  std::array<Block, kBlocks> blocks{};
  uint32_t timestamp_us = 0;
  uint8_t return_mode = kReturnModeStrongest;
  uint8_t product_id = kProductVlp16;
};

// One return as a point.
struct Point {
  float x = 0, y = 0, z = 0;
  float distance = 0;        // m
  float azimuth_deg = 0;     // Velodyne azimuth of the firing (interpolated), 0..360
  uint8_t ring = 0;
  uint8_t laser = 0;
  uint8_t reflectivity = 0;
  uint8_t block = 0;
  uint8_t sequence = 0;      // 0 or 1 within the block
};

enum class DecodeResult { Ok, WrongSize, BadFlag, BadAzimuth };
const char* decode_result_name(DecodeResult r);

DecodeResult decode_packet(std::span<const uint8_t> bytes, Packet& out);
std::array<uint8_t, kPacketSize> encode_packet(const Packet& p);

// Azimuth (0.01 deg) of firing sequence `seq` of block `b`.
uint16_t firing_azimuth(const Packet& p, int block, int seq);
// One return to a point (distance 0 -> false).
bool to_point(const Packet& p, int block, int ret, Point& out);
// Every return of a packet with a distance, appended to `out`.
void packet_points(const Packet& p, std::vector<Point>& out);

}  // namespace dvlc::drivers::vlp16
