#include "drivers/canopen/sdo_client.hpp"

#include <chrono>
#include <cstdio>

namespace dvlc::drivers::canopen {

SdoClient::SdoClient(hal::CanBus& bus, hal::Duration timeout, hal::Duration send_deadline)
    : bus_(bus), timeout_(timeout), send_deadline_(send_deadline) {}

void SdoClient::write(uint8_t node, uint16_t index, uint8_t sub, uint32_t value, uint8_t size, SdoCallback cb) {
  Transfer t;
  t.write = true;
  t.node = node;
  t.index = index;
  t.sub = sub;
  t.value = value;
  t.size = size;
  t.cb = std::move(cb);
  queues_[node].push_back(std::move(t));
  ++stats_.requests;
}

void SdoClient::read(uint8_t node, uint16_t index, uint8_t sub, SdoCallback cb) {
  Transfer t;
  t.node = node;
  t.index = index;
  t.sub = sub;
  t.cb = std::move(cb);
  queues_[node].push_back(std::move(t));
  ++stats_.requests;
}

std::string SdoClient::describe(const Transfer& t) const {
  char buf[64];
  std::snprintf(buf, sizeof buf, "node %u SDO %s 0x%04X:%02X", t.node, t.write ? "write" : "read", t.index, t.sub);
  return buf;
}

void SdoClient::finish(uint8_t node, SdoResult r) {
  auto it = queues_.find(node);
  if (it == queues_.end() || it->second.empty()) return;
  Transfer t = std::move(it->second.front());
  it->second.pop_front();
  if (r.ok) ++stats_.completed;
  if (t.cb) t.cb(r);
}

bool SdoClient::handle(const hal::CanFrame& f, hal::Time now) {
  if (f.id <= kSdoTxBase || f.id > kSdoTxBase + 127) return false;
  const auto m = decode_sdo(f);
  if (!m) return true;  // an SDO response we cannot read (segmented): ignore
  auto it = queues_.find(m->node);
  if (it == queues_.end() || it->second.empty() || !it->second.front().sent_at) return true;
  const Transfer& t = it->second.front();
  if (m->index != t.index || m->subindex != t.sub) return true;  // stale answer
  SdoResult r;
  if (m->kind == SdoKind::Abort) {
    ++stats_.aborted;
    r.abort_code = m->value;
    r.error = describe(t) + ": aborted by the drive: " + sdo_abort_text(m->value);
  } else if (t.write && m->kind == SdoKind::DownloadResponse) {
    r.ok = true;
  } else if (!t.write && m->kind == SdoKind::UploadResponse) {
    r.ok = true;
    r.value = m->value;
  } else {
    return true;
  }
  finish(m->node, std::move(r));
  poll(now);  // start the next transfer of that node without waiting
  return true;
}

void SdoClient::poll(hal::Time now) {
  for (auto& [node, q] : queues_) {
    if (q.empty()) continue;
    Transfer& t = q.front();
    if (t.sent_at && now - *t.sent_at >= timeout_) {
      ++stats_.timeouts;
      bus_.send(encode_sdo_abort(node, t.index, t.sub, sdo_abort::kTimeout, false), send_deadline_);
      SdoResult r;
      r.abort_code = sdo_abort::kTimeout;
      r.error = describe(t) + ": no answer within " +
                std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(timeout_).count()) +
                " ms, abort 0x05040000 sent (is node " + std::to_string(node) + " powered and on the bus?)";
      const uint8_t n = node;
      finish(n, std::move(r));
      if (q.empty()) continue;
    }
    Transfer& next = q.front();
    if (!next.sent_at) {
      const auto frame = next.write ? encode_sdo_download_request(node, next.index, next.sub, next.value, next.size)
                                    : encode_sdo_upload_request(node, next.index, next.sub);
      if (bus_.send(frame, send_deadline_) == hal::IoResult::Ok)
        next.sent_at = now;
      else
        ++stats_.send_failures;  // retried at the next poll
    }
  }
}

bool SdoClient::idle(uint8_t node) const {
  auto it = queues_.find(node);
  return it == queues_.end() || it->second.empty();
}

void SdoClient::cancel(uint8_t node) {
  auto it = queues_.find(node);
  if (it != queues_.end()) it->second.clear();  // never erase: poll() may be iterating
}

}  // namespace dvlc::drivers::canopen
