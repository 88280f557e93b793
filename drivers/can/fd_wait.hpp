#pragma once
// The one place the bus backends wait on a file descriptor (the I/O edge):
// ppoll with a monotonic deadline, retried on EINTR.
#include <poll.h>

#include "hal/clock.hpp"

namespace dvlc::drivers {

enum class FdWait { Ready, Timeout, Error };

FdWait wait_fd(int fd, short events, hal::Duration timeout);

}  // namespace dvlc::drivers
