#include "tools/runner/tick_pool.hpp"

#include <algorithm>

namespace dvlc::tools {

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
    if (++done_ == n_) finished_.notify_all();
  }
}

void TickPool::worker() {
  unsigned long seen = 0;
  for (;;) {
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
  }
  start_.notify_all();
  drain();
  std::exception_ptr err;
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
