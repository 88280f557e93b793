#pragma once
// Reads a YAML configuration and collects every error as
// "file:line: field: message" (the style of team_config.cpp): unknown keys
// with the closest valid key, wrong types with the expected one, values out
// of range with the range. Also expands ${NAME} and ${NAME:-default} from
// the environment in strings (systemd's $CREDENTIALS_DIRECTORY,
// $STATE_DIRECTORY).
#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

namespace dvlc::onboard {

// A closed or open interval, printed as "[0, 10]" or "(0, 10]".
struct Range {
  double lo = -1e300, hi = 1e300;
  bool lo_open = false, hi_open = false;
  bool contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  std::string text() const;
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Range open_closed(double lo, double hi) { return {lo, hi, true, false}; }
  static Range open(double lo, double hi) { return {lo, hi, true, true}; }
};

// The valid key closest to `key` by edit distance ("" when none is close).
std::string closest_key(const std::string& key, const std::vector<std::string>& valid);

class ConfigReader {
 public:
  ConfigReader(std::string file, std::vector<std::string>& errors, std::vector<std::string>& notes)
      : file_(std::move(file)), errors_(errors), notes_(notes) {}

  const std::string& file() const { return file_; }
  static int line_of(const YAML::Node& n) { return n.IsDefined() ? n.Mark().line + 1 : 0; }
  void error(const YAML::Node& at, const std::string& field, const std::string& msg);
  void error_at(int line, const std::string& field, const std::string& msg);
  void note(const YAML::Node& at, const std::string& field, const std::string& msg);
  size_t error_count() const { return errors_.size(); }

  // "" for the root; "a.b." below it.
  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

  // False (and an error) unless `n` is a mapping.
  bool expect_map(const YAML::Node& n, const std::string& path);
  // Every key of the mapping `n` must be in `valid`.
  void check_keys(const YAML::Node& n, const std::string& path, const std::vector<std::string>& valid);

  // Each reads parent[key] when present (returns false when absent or wrong;
  // `out` keeps its default then). `required` reports a missing key.
  bool get_double(const YAML::Node& parent, const std::string& key, const std::string& path, double& out,
                  const Range& range, const std::string& unit = "", bool required = false);
  bool get_int(const YAML::Node& parent, const std::string& key, const std::string& path, int& out,
               const Range& range, bool required = false);
  bool get_bool(const YAML::Node& parent, const std::string& key, const std::string& path, bool& out);
  bool get_string(const YAML::Node& parent, const std::string& key, const std::string& path, std::string& out,
                  bool required = false);
  bool get_enum(const YAML::Node& parent, const std::string& key, const std::string& path, std::string& out,
                const std::vector<std::string>& options, bool required = false);

  // ${NAME} / ${NAME:-default} expansion. An unset variable without a
  // default is an error when `require` holds, else a note; `resolved` says
  // whether the result is complete (file checks are skipped otherwise).
  std::string expand(const std::string& value, const YAML::Node& at, const std::string& field, bool require,
                     bool& resolved);

 private:
  std::string file_;
  std::vector<std::string>& errors_;
  std::vector<std::string>& notes_;
};

}  // namespace dvlc::onboard
