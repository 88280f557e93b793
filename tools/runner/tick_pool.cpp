#include "tools/runner/tick_pool.hpp"

#include <algorithm>
#include <chrono>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define DVLC_CPU_RELAX() _mm_pause()
#else
#define DVLC_CPU_RELAX() std::this_thread::yield()
#endif

namespace dvlc::tools {

namespace {
// How long a thread waits for the next run (a worker) or for the last job
// (the caller) by polling before it sleeps on the condition variable. The
// runner's gap between two runs is one world step (about 0.1 ms); a wake-up
// from sleep takes longer than that on a loaded machine.
constexpr auto kSpin = std::chrono::microseconds(200);

// Polls `ready` until it holds or kSpin has passed; true when it holds.
template <typename F>
bool spin_until(F ready) {
  const auto until = std::chrono::steady_clock::now() + kSpin;
  for (int i = 0;; ++i) {
    if (ready()) return true;
    DVLC_CPU_RELAX();
    if ((i & 63) == 63 && std::chrono::steady_clock::now() >= until) return false;
  }
}
}  // namespace

TickPool::TickPool(int threads) {
  for (int i = 1; i < threads; ++i) workers_.emplace_back([this] { worker(); });
}

TickPool::~TickPool() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  start_.notify_all();
  for (auto& t : workers_) t.join();
}

void TickPool::drain() {
  std::unique_lock<std::mutex> lock(mu_);
  while (next_ < n_) {
    const size_t k = next_++;
    const auto* job = job_;
    lock.unlock();
    std::exception_ptr err;
    try {
      (*job)(k);
    } catch (...) {
      err = std::current_exception();
    }
    lock.lock();
    if (err && !error_) error_ = err;
    if (++done_ == n_) {
      all_done_.store(true, std::memory_order_release);
      finished_.notify_all();
    }
  }
}

void TickPool::worker() {
  unsigned long seen = 0;
  for (;;) {
    spin_until([&] { return published_.load(std::memory_order_acquire) != seen; });
    {
      std::unique_lock<std::mutex> lock(mu_);
      start_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
    }
    drain();
  }
}

void TickPool::run(size_t n, const std::function<void(size_t)>& job) {
  if (n == 0) return;
  if (workers_.empty() || n == 1) {
    for (size_t k = 0; k < n; ++k) job(k);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mu_);
    job_ = &job;
    n_ = n;
    next_ = done_ = 0;
    error_ = nullptr;
    ++generation_;
    all_done_.store(false, std::memory_order_relaxed);
    published_.store(generation_, std::memory_order_release);
  }
  start_.notify_all();
  drain();
  std::exception_ptr err;
  spin_until([&] { return all_done_.load(std::memory_order_acquire); });
  {
    std::unique_lock<std::mutex> lock(mu_);
    finished_.wait(lock, [&] { return done_ == n_; });
    err = error_;
    job_ = nullptr;
    n_ = next_ = 0;  // a worker that wakes late finds nothing to take
  }
  if (err) std::rethrow_exception(err);
}

int tick_threads(int requested, size_t robots) {
  if (requested > 0) return requested;
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, std::min(cores, static_cast<int>(robots)));
}

}  // namespace dvlc::tools
