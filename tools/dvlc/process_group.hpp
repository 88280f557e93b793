#pragma once
// The processes `dvlc launch` starts: one process group of their own (so a
// terminal's Ctrl-C reaches launch only, which stops them in order), output
// to a log file each, and PR_SET_PDEATHSIG so that none outlives launch even
// when launch itself is killed. stop_all(): SIGTERM to the group, then
// SIGKILL after the grace period; every child is reaped.
#include <sys/types.h>

#include <chrono>
#include <map>
#include <string>
#include <vector>

namespace dvlc::tools {

class ProcessGroup {
 public:
  ProcessGroup() = default;
  ~ProcessGroup() { stop_all(std::chrono::seconds(5)); }
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

  // Starts argv[0] (a path) with stdout+stderr appended to log_file; -1 and
  // `error` set on failure.
  pid_t spawn(const std::string& name, const std::vector<std::string>& argv, const std::string& log_file,
              std::string* error);
  // True while the child runs; reaps it (and records its status) once it ended.
  bool running(pid_t pid);
  // Exit code (or 128 + signal) of an ended child; -1 while it runs.
  int exit_code(pid_t pid) const;
  // SIGTERM to one child, SIGKILL after `grace`.
  void stop(pid_t pid, std::chrono::milliseconds grace);
  void stop_all(std::chrono::milliseconds grace);
  pid_t pgid() const { return pgid_; }
  const std::string& name_of(pid_t pid) const { return names_.at(pid); }

 private:
  pid_t pgid_ = 0;
  std::map<pid_t, std::string> names_;
  std::map<pid_t, int> ended_;
};

}  // namespace dvlc::tools
