#include "tools/dvlc/process_group.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <thread>

namespace dvlc::tools {

pid_t ProcessGroup::spawn(const std::string& name, const std::vector<std::string>& argv, const std::string& log_file,
                          std::string* error) {
  const int log = ::open(log_file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (log < 0) {
    if (error) *error = "cannot open " + log_file + ": " + std::strerror(errno);
    return -1;
  }
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(log);
    if (error) *error = std::string("fork: ") + std::strerror(errno);
    return -1;
  }
  if (pid == 0) {
    ::setpgid(0, pgid_);  // 0 for the first: a new group led by this child
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) _exit(127);  // launch died before the prctl
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    ::signal(SIGINT, SIG_DFL);
    ::signal(SIGTERM, SIG_DFL);
    ::dup2(log, STDOUT_FILENO);
    ::dup2(log, STDERR_FILENO);
    const int devnull = ::open("/dev/null", O_RDONLY);
    if (devnull >= 0) ::dup2(devnull, STDIN_FILENO);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    std::fprintf(stderr, "exec %s: %s\n", args[0], std::strerror(errno));
    _exit(127);
  }
  ::close(log);
  if (pgid_ == 0) pgid_ = pid;
  ::setpgid(pid, pgid_);  // also from the parent: no race with the first kill
  names_[pid] = name;
  return pid;
}

bool ProcessGroup::running(pid_t pid) {
  if (ended_.count(pid)) return false;
  int st = 0;
  const pid_t r = ::waitpid(pid, &st, WNOHANG);
  if (r == 0) return true;
  ended_[pid] = r == pid ? (WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st)) : -2;
  return false;
}

int ProcessGroup::exit_code(pid_t pid) const {
  auto it = ended_.find(pid);
  return it == ended_.end() ? -1 : it->second;
}

void ProcessGroup::stop(pid_t pid, std::chrono::milliseconds grace) {
  if (!running(pid)) return;
  ::kill(pid, SIGTERM);
  const auto end = std::chrono::steady_clock::now() + grace;
  while (running(pid) && std::chrono::steady_clock::now() < end) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  if (running(pid)) {
    ::kill(pid, SIGKILL);
    while (running(pid)) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

void ProcessGroup::stop_all(std::chrono::milliseconds grace) {
  auto any = [&] {
    bool r = false;
    for (const auto& [pid, n] : names_) r |= running(pid);
    return r;
  };
  if (!any()) return;
  if (pgid_ > 0) ::kill(-pgid_, SIGTERM);
  const auto end = std::chrono::steady_clock::now() + grace;
  while (any() && std::chrono::steady_clock::now() < end) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  if (any() && pgid_ > 0) ::kill(-pgid_, SIGKILL);
  while (any()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  if (pgid_ > 0) ::kill(-pgid_, SIGKILL);  // grandchildren, if any
}

}  // namespace dvlc::tools
