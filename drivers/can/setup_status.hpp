#pragma once
// The result of a set-up step (open a bus, configure a drive): ok, or a
// message a person can act on ("interface vcan0 not found: create it with ...").
#include <string>
#include <utility>

namespace dvlc::drivers {

struct SetupStatus {
  bool ok = true;
  std::string message;

  static SetupStatus success() { return {}; }
  static SetupStatus failure(std::string msg) { return {false, std::move(msg)}; }
  explicit operator bool() const { return ok; }
};

}  // namespace dvlc::drivers
