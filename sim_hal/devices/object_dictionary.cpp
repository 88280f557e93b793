#include "sim_hal/devices/object_dictionary.hpp"

#include "drivers/canopen/canopen_codec.hpp"

namespace dvlc::sim {

namespace abort = drivers::canopen::sdo_abort;

void ObjectDictionary::add(uint16_t index, uint8_t sub, uint32_t value, uint8_t size, bool writable) {
  entries_[key(index, sub)] = Entry{value, size, writable};
}

bool ObjectDictionary::has_index(uint16_t index) const {
  auto it = entries_.lower_bound(key(index, 0));
  return it != entries_.end() && (it->first >> 8) == index;
}

const ObjectDictionary::Entry* ObjectDictionary::find(uint16_t index, uint8_t sub) const {
  auto it = entries_.find(key(index, sub));
  return it == entries_.end() ? nullptr : &it->second;
}

uint32_t ObjectDictionary::get(uint16_t index, uint8_t sub) const {
  const Entry* e = find(index, sub);
  return e ? e->value : 0;
}

int32_t ObjectDictionary::get_signed(uint16_t index, uint8_t sub) const {
  const Entry* e = find(index, sub);
  return e ? drivers::canopen::sign_extend(e->value, static_cast<uint8_t>(8 * e->size)) : 0;
}

void ObjectDictionary::set(uint16_t index, uint8_t sub, uint32_t value) {
  auto it = entries_.find(key(index, sub));
  if (it == entries_.end()) return;
  const uint8_t s = it->second.size;
  it->second.value = s >= 4 ? value : value & ((1u << (8 * s)) - 1);
}

uint32_t ObjectDictionary::sdo_read(uint16_t index, uint8_t sub, uint32_t& value, uint8_t& size) const {
  const Entry* e = find(index, sub);
  if (!e) return has_index(index) ? abort::kNoSubindex : abort::kNoObject;
  value = e->value;
  size = e->size;
  return 0;
}

uint32_t ObjectDictionary::sdo_check_write(uint16_t index, uint8_t sub, uint8_t size) const {
  const Entry* e = find(index, sub);
  if (!e) return has_index(index) ? abort::kNoSubindex : abort::kNoObject;
  if (!e->writable) return abort::kReadOnly;
  if (size != 0 && size != e->size) return size > e->size ? abort::kLengthTooHigh : abort::kLengthTooLow;
  return 0;
}

}  // namespace dvlc::sim
