#include "onboard/daemon/config_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace dvlc::onboard {

namespace {

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string fmt_num(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

std::string list(const std::vector<std::string>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
  return s;
}

}  // namespace

std::string Range::text() const {
  return std::string(lo_open ? "(" : "[") + fmt_num(lo) + ", " + fmt_num(hi) + (hi_open ? ")" : "]");
}

std::string closest_key(const std::string& key, const std::vector<std::string>& valid) {
  std::string best;
  size_t best_d = SIZE_MAX;
  for (const auto& v : valid) {
    const size_t d = edit_distance(key, v);
    if (d < best_d) best_d = d, best = v;
  }
  // Close enough to be a typo: a third of the length, at least 2 edits, or a prefix.
  const size_t limit = std::max<size_t>(2, key.size() / 3);
  if (best_d <= limit) return best;
  for (const auto& v : valid)
    if (v.rfind(key, 0) == 0 || key.rfind(v, 0) == 0) return v;
  return "";
}

void ConfigReader::error_at(int line, const std::string& field, const std::string& msg) {
  errors_.push_back(file_ + ":" + std::to_string(line) + ": " + field + ": " + msg);
}

// A key that is not in the file at all has no line of its own: it is reported
// at line 1, the top of the file it should be added to.
static int line_or_top(const YAML::Node& at) { return std::max(1, ConfigReader::line_of(at)); }

void ConfigReader::error(const YAML::Node& at, const std::string& field, const std::string& msg) {
  error_at(line_or_top(at), field, msg);
}

void ConfigReader::note(const YAML::Node& at, const std::string& field, const std::string& msg) {
  notes_.push_back(file_ + ":" + std::to_string(line_or_top(at)) + ": " + field + ": " + msg);
}

bool ConfigReader::expect_map(const YAML::Node& n, const std::string& path) {
  if (n.IsMap()) return true;
  error(n, path, "must be a mapping of keys (key: value), not " +
                     std::string(n.IsSequence() ? "a list" : n.IsNull() ? "empty" : "a single value"));
  return false;
}

void ConfigReader::check_keys(const YAML::Node& n, const std::string& path, const std::vector<std::string>& valid) {
  if (!n.IsMap()) return;
  for (const auto& kv : n) {
    const std::string k = kv.first.Scalar();
    if (std::find(valid.begin(), valid.end(), k) != valid.end()) continue;
    const std::string near = closest_key(k, valid);
    error(kv.first, join(path, k),
          "unknown key" + (near.empty() ? "" : " (did you mean `" + near + "`?)") + "; valid keys: " + list(valid));
  }
}

bool ConfigReader::get_double(const YAML::Node& parent, const std::string& key, const std::string& path, double& out,
                              const Range& range, const std::string& unit, bool required) {
  const YAML::Node n = parent[key];
  const std::string field = join(path, key);
  if (!n) {
    if (required) error(parent, field, "missing (required): a number in " + range.text() + (unit.empty() ? "" : " " + unit));
    return false;
  }
  double v = 0;
  try {
    if (!n.IsScalar()) throw YAML::Exception(n.Mark(), "not a scalar");
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    error(n, field, "expected a number in " + range.text() + (unit.empty() ? "" : " " + unit) + ", got `" +
                        (n.IsScalar() ? n.Scalar() : std::string(n.IsSequence() ? "a list" : "a mapping")) + "`");
    return false;
  }
  if (!std::isfinite(v) || !range.contains(v)) {
    error(n, field, fmt_num(v) + " is out of range: must be in " + range.text() + (unit.empty() ? "" : " " + unit));
    return false;
  }
  out = v;
  return true;
}

bool ConfigReader::get_int(const YAML::Node& parent, const std::string& key, const std::string& path, int& out,
                           const Range& range, bool required) {
  const YAML::Node n = parent[key];
  const std::string field = join(path, key);
  if (!n) {
    if (required) error(parent, field, "missing (required): an integer in " + range.text());
    return false;
  }
  long long v = 0;
  try {
    if (!n.IsScalar()) throw YAML::Exception(n.Mark(), "not a scalar");
    v = n.as<long long>();
  } catch (const YAML::Exception&) {
    error(n, field, "expected an integer in " + range.text() + ", got `" +
                        (n.IsScalar() ? n.Scalar() : std::string(n.IsSequence() ? "a list" : "a mapping")) + "`");
    return false;
  }
  if (!range.contains(static_cast<double>(v))) {
    error(n, field, std::to_string(v) + " is out of range: must be in " + range.text());
    return false;
  }
  out = static_cast<int>(v);
  return true;
}

bool ConfigReader::get_bool(const YAML::Node& parent, const std::string& key, const std::string& path, bool& out) {
  const YAML::Node n = parent[key];
  if (!n) return false;
  try {
    if (!n.IsScalar()) throw YAML::Exception(n.Mark(), "not a scalar");
    out = n.as<bool>();
    return true;
  } catch (const YAML::Exception&) {
    error(n, join(path, key), "expected true or false, got `" + (n.IsScalar() ? n.Scalar() : std::string("a collection")) + "`");
    return false;
  }
}

bool ConfigReader::get_string(const YAML::Node& parent, const std::string& key, const std::string& path,
                              std::string& out, bool required) {
  const YAML::Node n = parent[key];
  const std::string field = join(path, key);
  if (!n || n.IsNull()) {
    if (required) error(n ? n : parent, field, "missing (required): a string");
    return false;
  }
  if (!n.IsScalar()) {
    error(n, field, std::string("expected a string, got ") + (n.IsSequence() ? "a list" : "a mapping"));
    return false;
  }
  out = n.Scalar();
  return true;
}

bool ConfigReader::get_enum(const YAML::Node& parent, const std::string& key, const std::string& path,
                            std::string& out, const std::vector<std::string>& options, bool required) {
  std::string v;
  if (!get_string(parent, key, path, v, false)) {
    if (required && !parent[key]) error(parent, join(path, key), "missing (required): one of " + list(options));
    return false;
  }
  if (std::find(options.begin(), options.end(), v) == options.end()) {
    const std::string near = closest_key(v, options);
    error(parent[key], join(path, key),
          "`" + v + "` is not valid: one of " + list(options) + (near.empty() ? "" : " (did you mean `" + near + "`?)"));
    return false;
  }
  out = v;
  return true;
}

std::string ConfigReader::expand(const std::string& value, const YAML::Node& at, const std::string& field, bool require,
                                 bool& resolved) {
  resolved = true;
  std::string out;
  size_t i = 0;
  while (i < value.size()) {
    const size_t s = value.find("${", i);
    if (s == std::string::npos) {
      out += value.substr(i);
      break;
    }
    out += value.substr(i, s - i);
    const size_t e = value.find('}', s);
    if (e == std::string::npos) {
      error(at, field, "unterminated ${ in `" + value + "`");
      resolved = false;
      return value;
    }
    std::string name = value.substr(s + 2, e - s - 2), def;
    bool has_def = false;
    if (const size_t d = name.find(":-"); d != std::string::npos) {
      def = name.substr(d + 2);
      name = name.substr(0, d);
      has_def = true;
    }
    const char* env = std::getenv(name.c_str());
    if (env && *env) {
      out += env;
    } else if (has_def) {
      out += def;
    } else {
      resolved = false;
      const std::string hint = name == "CREDENTIALS_DIRECTORY" ? " (systemd sets it for LoadCredential=)"
                               : name == "STATE_DIRECTORY"     ? " (systemd sets it for StateDirectory=)"
                                                               : "";
      if (require) error(at, field, "environment variable " + name + " is not set" + hint +
                                        "; export it, or write ${" + name + ":-default}");
      else note(at, field, "uses $" + name + ", unset here" + hint + ": checked when the daemon starts");
      out += "${" + name + "}";
    }
    i = e + 1;
  }
  return out;
}

}  // namespace dvlc::onboard
