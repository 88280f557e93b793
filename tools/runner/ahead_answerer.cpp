#include "tools/runner/ahead_answerer.hpp"

namespace dvlc::tools {

AheadAnswerer::AheadAnswerer(std::unique_ptr<onboard::ImmediateAnswerer> inner)
    : inner_(std::move(inner)), worker_([this] { work(); }) {}

AheadAnswerer::~AheadAnswerer() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  wake_.notify_all();
  worker_.join();
}

void AheadAnswerer::expect(uint64_t ticket, std::shared_ptr<const onboard::ReasonerRequest> request) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    Job& j = jobs_[ticket];
    j = Job{};
    j.request = std::move(request);
    queue_.push_back(ticket);
  }
  wake_.notify_one();
}

void AheadAnswerer::work() {
  std::unique_lock<std::mutex> lock(mu_);
  for (;;) {
    wake_.wait(lock, [&] { return stop_ || !queue_.empty(); });
    if (stop_) return;
    const uint64_t ticket = queue_.front();
    queue_.pop_front();
    auto it = jobs_.find(ticket);
    if (it == jobs_.end() || it->second.state != State::Queued) continue;  // forgotten, or taken by the caller
    it->second.state = State::Running;
    const std::shared_ptr<const onboard::ReasonerRequest> request = it->second.request;
    lock.unlock();
    onboard::ReasonerReply reply = inner_->answer(*request);
    lock.lock();
    it = jobs_.find(ticket);
    if (it->second.forgotten) {
      jobs_.erase(it);
      ++stats_.wasted;
      continue;
    }
    it->second.reply = std::move(reply);
    it->second.state = State::Done;
    done_.notify_all();
  }
}

onboard::ReasonerReply AheadAnswerer::answer_expected(uint64_t ticket, const onboard::ReasonerRequest& request) {
  std::unique_lock<std::mutex> lock(mu_);
  auto it = jobs_.find(ticket);
  if (it == jobs_.end() || it->second.state == State::Queued) {
    if (it != jobs_.end()) jobs_.erase(it);  // the worker skips it
    ++stats_.inline_;
    lock.unlock();
    return inner_->answer(request);
  }
  if (it->second.state == State::Running) {
    ++stats_.waited;
    done_.wait(lock, [&] { return it->second.state == State::Done; });
  } else {
    ++stats_.ahead;
  }
  onboard::ReasonerReply reply = std::move(*it->second.reply);
  jobs_.erase(it);
  return reply;
}

void AheadAnswerer::forget(uint64_t ticket) {
  std::lock_guard<std::mutex> lock(mu_);
  auto it = jobs_.find(ticket);
  if (it == jobs_.end()) return;
  if (it->second.state == State::Running) {
    it->second.forgotten = true;  // the worker drops it when done
    return;
  }
  if (it->second.state == State::Done) ++stats_.wasted;
  jobs_.erase(it);
}

AheadAnswererStats AheadAnswerer::stats() const {
  std::lock_guard<std::mutex> lock(mu_);
  return stats_;
}

}  // namespace dvlc::tools
