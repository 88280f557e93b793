#pragma once
// Runs a control period's independent jobs (one per robot: its sensors
// rendered, its agent ticked) on a fixed set of threads, the caller's among
// them, and returns when every job is done. Which thread runs which job is
// left to chance; a caller that needs a deterministic result makes the jobs
// independent (each touches its own robot, its own link, its own event
// buffer) and merges what they produced afterwards in a fixed order.
//
//   TickPool pool(2);
//   pool.run(team.size(), [&](size_t k) { team[k].agent->tick(); });
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace dvlc::tools {

class TickPool {
 public:
  // threads <= 1: every job on the caller's thread, in order.
  explicit TickPool(int threads);
  ~TickPool();
  TickPool(const TickPool&) = delete;
  TickPool& operator=(const TickPool&) = delete;

  // job(0) .. job(n - 1), each exactly once; rethrows the first exception a
  // job threw (after all jobs have finished).
  void run(size_t n, const std::function<void(size_t)>& job);
  int threads() const { return static_cast<int>(workers_.size()) + 1; }

 private:
  void worker();
  void drain();  // takes jobs until none is left

  std::vector<std::thread> workers_;
  std::mutex mu_;
  std::condition_variable start_, finished_;
  const std::function<void(size_t)>* job_ = nullptr;
  size_t n_ = 0, next_ = 0, done_ = 0;
  unsigned long generation_ = 0;
  // Mirrors of generation_ and of done_ == n_, read without the lock while
  // a thread polls before sleeping (the lock stays the truth).
  std::atomic<unsigned long> published_{0};
  std::atomic<bool> all_done_{false};
  bool stop_ = false;
  std::exception_ptr error_;
};

// The threads a run uses when asked for `requested` (0: one per robot, at
// most the machine's cores) for `robots` robots.
int tick_threads(int requested, size_t robots);

}  // namespace dvlc::tools
