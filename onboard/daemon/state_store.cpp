#include "onboard/daemon/state_store.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace dvlc::onboard {

namespace fs = std::filesystem;
using drivers::SetupStatus;

namespace {
std::string err(const std::string& what) { return what + ": " + std::strerror(errno); }
}  // namespace

StateStore::StateStore(std::string dir) : dir_(std::move(dir)) {}

SetupStatus StateStore::open() {
  if (dir_.empty()) return SetupStatus::failure("state directory: not set (state_dir in the robot YAML)");
  std::error_code ec;
  if (fs::exists(dir_, ec) && !fs::is_directory(dir_, ec))
    return SetupStatus::failure("state directory " + dir_ + " exists but is not a folder");
  if (!fs::exists(dir_, ec)) {
    fs::create_directories(dir_, ec);
    if (ec)
      return SetupStatus::failure("state directory " + dir_ + ": cannot create it: " + ec.message() +
                                  " (systemd: StateDirectory=dvlc and ReadWritePaths=/var/lib/dvlc)");
    ::chmod(dir_.c_str(), 0700);
  }
  if (::access(dir_.c_str(), W_OK | X_OK) != 0)
    return SetupStatus::failure(err("state directory " + dir_ + " is not writable") +
                                " (ProtectSystem=strict needs ReadWritePaths= or StateDirectory= for it)");
  return SetupStatus::success();
}

SetupStatus StateStore::write_file(const std::string& name, std::span<const uint8_t> bytes) {
  if (name.empty() || name.find('/') != std::string::npos)
    return SetupStatus::failure("state file name '" + name + "' must be a plain file name");
  const std::string final_path = dir_ + "/" + name;
  const std::string tmp = dir_ + "/." + name + ".tmp." + std::to_string(::getpid());
  auto fail = [&](const std::string& what) {
    ++stats_.write_errors;
    const auto msg = err(what);
    ::unlink(tmp.c_str());
    return SetupStatus::failure(msg);
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0) return fail("cannot create " + tmp);
  size_t off = 0;
  while (off < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + off, bytes.size() - off);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ::close(fd);
      return fail("cannot write " + tmp);
    }
    off += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0) {
    ::close(fd);
    return fail("fsync " + tmp);
  }
  ::close(fd);
  if (::rename(tmp.c_str(), final_path.c_str()) != 0) return fail("rename to " + final_path);
  const int dfd = ::open(dir_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
  ++stats_.writes;
  stats_.bytes_written += bytes.size();
  return SetupStatus::success();
}

std::optional<std::vector<uint8_t>> StateStore::read_file(const std::string& name, std::string* error) const {
  const std::string path = dir_ + "/" + name;
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (error) *error = "cannot read " + path;
    return std::nullopt;
  }
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

SetupStatus StateStore::save_history(const nlohmann::json& history) {
  const nlohmann::json doc{{"format", "dvlc-history"}, {"version", kHistoryVersion}, {"history", history}};
  const std::string text = doc.dump(1);
  return write_file(kHistoryFile, std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

std::optional<nlohmann::json> StateStore::load_history(std::string* error) const {
  auto bytes = read_file(kHistoryFile, error);
  if (!bytes) return std::nullopt;
  const std::string path = dir_ + "/" + kHistoryFile;
  const auto doc = nlohmann::json::parse(bytes->begin(), bytes->end(), nullptr, false);
  if (doc.is_discarded() || !doc.is_object() || doc.value("format", "") != "dvlc-history" ||
      !doc.contains("history")) {
    if (error) *error = path + " is not a dvlc history file (delete it to start afresh)";
    return std::nullopt;
  }
  if (doc.value("version", 0) != kHistoryVersion) {
    if (error) *error = path + ": version " + std::to_string(doc.value("version", 0)) + ", this dvlcd reads " +
                        std::to_string(kHistoryVersion);
    return std::nullopt;
  }
  return doc["history"];
}

SetupStatus StateStore::save_map(std::span<const uint8_t> bytes) { return write_file(kMapFile, bytes); }

std::optional<std::vector<uint8_t>> StateStore::load_map(std::string* error) const {
  return read_file(kMapFile, error);
}

}  // namespace dvlc::onboard
