#pragma once
// Reading a dvlcd log's authentication counters in the security tests.
#include <cstdlib>
#include <string>

namespace dvlc::testing {

// The counter `name=N` of the last "AUTH rejected" line of a daemon log (-1: none).
inline long auth_counter(const std::string& log, const std::string& name) {
  const auto line = log.rfind("AUTH rejected");
  if (line == std::string::npos) return -1;
  const auto at = log.find(" " + name + "=", line);
  if (at == std::string::npos) return -1;
  return std::strtol(log.c_str() + at + name.size() + 2, nullptr, 10);
}

}  // namespace dvlc::testing
