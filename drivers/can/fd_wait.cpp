#include "drivers/can/fd_wait.hpp"

#include <cerrno>
#include <chrono>
#include <ctime>

namespace dvlc::drivers {

FdWait wait_fd(int fd, short events, hal::Duration timeout) {
  // Wall-clock wait at the I/O edge: the injected hal::Clock may be virtual.
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    auto left = std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() < 0) left = std::chrono::nanoseconds{0};
    timespec ts{static_cast<time_t>(left.count() / 1000000000), static_cast<long>(left.count() % 1000000000)};
    pollfd p{fd, events, 0};
    const int n = ::ppoll(&p, 1, &ts, nullptr);
    if (n > 0) return (p.revents & (POLLERR | POLLNVAL)) && !(p.revents & events) ? FdWait::Error : FdWait::Ready;
    if (n == 0) return FdWait::Timeout;
    if (errno != EINTR) return FdWait::Error;
  }
}

}  // namespace dvlc::drivers
