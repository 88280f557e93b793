#pragma once
// How a robot talks to its team. Implementations: the in-memory link of the
// in-process runner (latency and loss injectable), and Cyclone DDS.
#include <map>
#include <optional>
#include <string>

#include "onboard/team/messages.hpp"

namespace dvlc::onboard {

struct LinkStats {
  uint64_t sent = 0, received = 0, dropped = 0, rejected = 0;
  uint64_t bytes_sent = 0, bytes_received = 0;
  std::map<std::string, uint64_t> bytes_sent_by_kind;
};

class TeamLink {
 public:
  virtual ~TeamLink() = default;
  virtual int self_id() const = 0;
  // Broadcast to every teammate.
  virtual void publish(const TeamMessage& msg) = 0;
  // Next message that has arrived, or nothing.
  virtual std::optional<Envelope> receive() = 0;
  virtual const LinkStats& stats() const = 0;
};

// Size in bytes of a message as it would go on the wire (the codec's size).
size_t encoded_size(const TeamMessage& msg);

}  // namespace dvlc::onboard
