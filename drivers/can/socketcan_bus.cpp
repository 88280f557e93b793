#include "drivers/can/socketcan_bus.hpp"

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

#include "drivers/can/can_bus_stats_text.hpp"
#include "drivers/can/can_error_frame.hpp"
#include "drivers/can/fd_wait.hpp"

namespace dvlc::drivers {

namespace {
std::string errno_text(const char* what) { return std::string(what) + ": " + std::strerror(errno); }
}  // namespace

std::unique_ptr<SocketCanBus> SocketCanBus::open(const std::string& ifname, const hal::Clock& clock,
                                                 SetupStatus& status) {
  std::unique_ptr<SocketCanBus> bus(new SocketCanBus(clock));
  bus->ifname_ = ifname;
  const std::string where = "socketcan:" + ifname + ": ";
  if (ifname.empty() || ifname.size() >= IFNAMSIZ) {
    status = SetupStatus::failure(where + "bad interface name");
    return nullptr;
  }
  bus->fd_ = ::socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC | SOCK_NONBLOCK, CAN_RAW);
  if (bus->fd_ < 0) {
    if (errno == EAFNOSUPPORT || errno == EPROTONOSUPPORT)
      status = SetupStatus::failure(where + "this kernel has no AF_CAN/CAN_RAW support (" + std::strerror(errno) +
                                    "); load the modules: modprobe can can-raw can-dev vcan");
    else
      status = SetupStatus::failure(where + errno_text("socket(PF_CAN, SOCK_RAW, CAN_RAW)"));
    return nullptr;
  }
  ifreq ifr{};
  std::strncpy(ifr.ifr_name, ifname.c_str(), IFNAMSIZ - 1);
  if (::ioctl(bus->fd_, SIOCGIFINDEX, &ifr) < 0) {
    status = SetupStatus::failure(where + "interface not found (" + std::strerror(errno) +
                                  "); for a virtual bus: ip link add dev " + ifname + " type vcan && ip link set up " +
                                  ifname);
    return nullptr;
  }
  const int ifindex = ifr.ifr_ifindex;
  if (::ioctl(bus->fd_, SIOCGIFFLAGS, &ifr) == 0 && !(ifr.ifr_flags & IFF_UP)) {
    status = SetupStatus::failure(where + "interface is down; bring it up: ip link set up " + ifname);
    return nullptr;
  }
  const int one = 1;
  bus->fd_enabled_ = ::setsockopt(bus->fd_, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &one, sizeof one) == 0;
  const can_err_mask_t err_mask = CAN_ERR_TX_TIMEOUT | CAN_ERR_CRTL | CAN_ERR_PROT | CAN_ERR_ACK | CAN_ERR_BUSOFF |
                                  CAN_ERR_BUSERROR | CAN_ERR_RESTARTED;
  if (::setsockopt(bus->fd_, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof err_mask) < 0) {
    status = SetupStatus::failure(where + errno_text("CAN_RAW_ERR_FILTER"));
    return nullptr;
  }
  ::setsockopt(bus->fd_, SOL_SOCKET, SO_TIMESTAMP, &one, sizeof one);
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifindex;
  if (::bind(bus->fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0) {
    status = SetupStatus::failure(where + errno_text("bind"));
    return nullptr;
  }
  status = SetupStatus::success();
  return bus;
}

SocketCanBus::~SocketCanBus() {
  if (fd_ >= 0) ::close(fd_);
}

hal::IoResult SocketCanBus::send(const hal::CanFrame& frame, hal::Duration deadline) {
  if (!frame.valid() || (frame.fd && !fd_enabled_)) {
    std::lock_guard lock(mu_);
    ++stats_.errors;
    last_error_ = "cannot send " + hal::to_string(frame) + (frame.fd ? " (CAN FD not enabled)" : "");
    return hal::IoResult::Error;
  }
  canfd_frame raw{};
  raw.can_id = frame.wire_id();
  raw.len = frame.len;
  if (frame.fd && frame.brs) raw.flags = CANFD_BRS;
  if (!frame.rtr) std::memcpy(raw.data, frame.data.data(), frame.len);
  const std::size_t size = frame.fd ? CANFD_MTU : CAN_MTU;
  for (;;) {
    const ssize_t r = ::write(fd_, &raw, size);
    if (r == static_cast<ssize_t>(size)) {
      std::lock_guard lock(mu_);
      ++stats_.tx;
      return hal::IoResult::Ok;
    }
    if (r < 0 && errno == EINTR) continue;
    if (r < 0 && (errno == ENOBUFS || errno == EAGAIN)) {
      // The interface's transmit queue is full: back-pressure. ENOBUFS does
      // not wake POLLOUT reliably, so wait in short slices up to the deadline.
      if (deadline > hal::Duration::zero()) {
        const hal::Duration slice = std::min<hal::Duration>(deadline, std::chrono::milliseconds(1));
        wait_fd(fd_, POLLOUT, slice);
        deadline -= slice;
        continue;
      }
      std::lock_guard lock(mu_);
      ++stats_.would_block;
      return hal::IoResult::WouldBlock;
    }
    std::lock_guard lock(mu_);
    ++stats_.errors;
    last_error_ = errno_text("write");
    if (errno == ENETDOWN) last_error_ += " (ip link set up " + ifname_ + ")";
    return hal::IoResult::Error;
  }
}

hal::IoResult SocketCanBus::read_one(hal::CanFrame& frame, bool& was_error_frame) {
  was_error_frame = false;
  canfd_frame raw{};
  iovec iov{&raw, sizeof raw};
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timeval))];
  msghdr msg{};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  msg.msg_controllen = sizeof control;
  const ssize_t r = ::recvmsg(fd_, &msg, MSG_DONTWAIT);
  if (r < 0) {
    if (errno == EAGAIN || errno == EINTR) return hal::IoResult::WouldBlock;
    std::lock_guard lock(mu_);
    ++stats_.errors;
    last_error_ = errno_text("recvmsg");
    return hal::IoResult::Error;
  }
  if (r != CAN_MTU && r != CANFD_MTU) {
    std::lock_guard lock(mu_);
    ++stats_.dropped;
    return hal::IoResult::WouldBlock;
  }
  hal::CanFrame f;
  f.set_wire_id(raw.can_id);
  f.fd = r == CANFD_MTU;
  f.brs = f.fd && (raw.flags & CANFD_BRS);
  f.len = std::min<uint8_t>(raw.len, static_cast<uint8_t>(f.max_len()));
  if (!f.rtr) std::memcpy(f.data.data(), raw.data, f.len);
  // Kernel timestamp (wall clock) -> the injected clock: now minus its age.
  const auto now = clock_.now();
  f.timestamp = now;
  for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c; c = CMSG_NXTHDR(&msg, c)) {
    if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMP) {
      timeval tv;
      std::memcpy(&tv, CMSG_DATA(c), sizeof tv);
      const int64_t kts = int64_t(tv.tv_sec) * 1000000000 + int64_t(tv.tv_usec) * 1000;
      timespec rt;
      ::clock_gettime(CLOCK_REALTIME, &rt);
      const int64_t age = int64_t(rt.tv_sec) * 1000000000 + rt.tv_nsec - kts;
      if (age > 0) f.timestamp = now - hal::Duration(age);
      last_kernel_ts_ns_ = kts;
    }
  }
  if (f.error) {
    was_error_frame = true;
    const auto rep = parse_can_error_frame(f);
    std::lock_guard lock(mu_);
    ++stats_.errors;
    stats_.tx_error_counter = rep.tx_error_counter;
    stats_.rx_error_counter = rep.rx_error_counter;
    if (rep.state) {
      if (*rep.state == hal::CanBusState::BusOff && state_ != hal::CanBusState::BusOff) ++stats_.bus_off_count;
      state_ = *rep.state;
    }
    last_error_ = rep.text;
    return hal::IoResult::WouldBlock;
  }
  frame = f;
  std::lock_guard lock(mu_);
  ++stats_.rx;
  return hal::IoResult::Ok;
}

hal::IoResult SocketCanBus::receive(hal::CanFrame& frame, hal::Duration timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    bool err_frame = false;
    const auto r = read_one(frame, err_frame);
    if (r == hal::IoResult::Ok || r == hal::IoResult::Error) return r;
    if (err_frame) continue;  // look for a data frame behind it
    const auto left = std::chrono::duration_cast<hal::Duration>(deadline - std::chrono::steady_clock::now());
    if (timeout <= hal::Duration::zero()) return hal::IoResult::WouldBlock;
    if (left <= hal::Duration::zero()) return hal::IoResult::Timeout;
    const auto w = wait_fd(fd_, POLLIN, left);
    if (w == FdWait::Timeout) return hal::IoResult::Timeout;
    if (w == FdWait::Error) return hal::IoResult::Error;
  }
}

bool SocketCanBus::set_filters(std::span<const hal::CanFilter> filters) {
  std::vector<can_filter> raw;
  for (const auto& f : filters) {
    can_filter r{};
    r.can_id = f.extended ? ((f.id & CAN_EFF_MASK) | CAN_EFF_FLAG) : (f.id & CAN_SFF_MASK);
    // Match the EFF flag too, so an 11-bit filter never accepts 29-bit frames.
    r.can_mask = (f.extended ? (f.mask & CAN_EFF_MASK) : (f.mask & CAN_SFF_MASK)) | CAN_EFF_FLAG;
    raw.push_back(r);
  }
  if (raw.empty()) {
    can_filter all{0, 0};
    raw.push_back(all);
  }
  const bool ok = ::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, raw.data(),
                               static_cast<socklen_t>(raw.size() * sizeof(can_filter))) == 0;
  if (!ok) {
    std::lock_guard lock(mu_);
    last_error_ = errno_text("CAN_RAW_FILTER");
  }
  return ok;
}

hal::CanBusState SocketCanBus::state() const {
  std::lock_guard lock(mu_);
  return state_;
}

hal::CanBusStats SocketCanBus::stats() const {
  std::lock_guard lock(mu_);
  return stats_;
}

std::string SocketCanBus::status() const {
  std::lock_guard lock(mu_);
  std::string s = uri() + (fd_enabled_ ? " (CAN_RAW, FD)" : " (CAN_RAW)") + " state=" + hal::to_string(state_) + " " +
                  format_can_stats(stats_);
  if (!last_error_.empty()) s += " last_error=\"" + last_error_ + "\"";
  return s;
}

}  // namespace dvlc::drivers
