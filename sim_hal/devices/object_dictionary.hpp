#pragma once
// The object dictionary of a simulated CANopen device: (index, sub-index)
// entries of 1, 2 or 4 bytes, read-only or read-write, with SDO semantics
// (the abort code a bad access earns).
#include <cstdint>
#include <map>
#include <optional>

namespace dvlc::sim {

class ObjectDictionary {
 public:
  struct Entry {
    uint32_t value = 0;
    uint8_t size = 4;
    bool writable = true;
  };

  void add(uint16_t index, uint8_t sub, uint32_t value, uint8_t size, bool writable = true);
  bool has(uint16_t index, uint8_t sub) const { return entries_.count(key(index, sub)) != 0; }
  bool has_index(uint16_t index) const;
  uint32_t get(uint16_t index, uint8_t sub) const;
  int32_t get_signed(uint16_t index, uint8_t sub) const;
  // Internal update (no access check).
  void set(uint16_t index, uint8_t sub, uint32_t value);
  const Entry* find(uint16_t index, uint8_t sub) const;

  // SDO access: 0 on success, or the CiA 301 abort code.
  uint32_t sdo_read(uint16_t index, uint8_t sub, uint32_t& value, uint8_t& size) const;
  // size 0 = not indicated by the client.
  uint32_t sdo_check_write(uint16_t index, uint8_t sub, uint8_t size) const;

 private:
  static uint32_t key(uint16_t index, uint8_t sub) { return (uint32_t(index) << 8) | sub; }
  std::map<uint32_t, Entry> entries_;
};

}  // namespace dvlc::sim
