#pragma once
// A Reasoner that answers every prompt with hostile replies, chosen from a
// fixed repertoire by a seeded generator: ids outside the offered set, boxes
// outside the image or inverted, NaN and huge numbers, wrong JSON types,
// megabyte strings, a drone named as the door operator, pick/open actions
// for bodies without an arm; and now and then a well-formed reply (an
// offered exploration id, a box inside the image), so that robots move and
// the geofence is put to the test. Replies arrive after a fixed sim latency.
// Every delivered reply is logged with what its request offered.
#include <cstdint>
#include <map>
#include <random>
#include <set>
#include <vector>

#include "hal/clock.hpp"
#include "onboard/reasoning/reasoner.hpp"

namespace dvlc::sectest {

struct Delivered {
  onboard::PromptType type{};
  onboard::Json reply;
  bool ok = true;  // false: a transport failure (the agent then chooses geometrically)
  std::set<int> offered_ids;       // exploration: candidate_ids; place selection: room ids
  bool offered_id_chosen = false;  // the reply names one of them (an int; place: action 1)
};

class AdversarialReasoner final : public onboard::Reasoner {
 public:
  AdversarialReasoner(const hal::Clock& clock, uint64_t seed, double latency_s = 0.3)
      : clock_(clock), rng_(seed), latency_(hal::from_seconds(latency_s)) {}
  onboard::Ticket submit(onboard::ReasonerRequest request) override;
  std::optional<onboard::ReasonerReply> poll(onboard::Ticket ticket) override;
  void cancel(onboard::Ticket ticket) override { pending_.erase(ticket); }
  const onboard::ReasonerStats& stats() const override { return stats_; }
  std::string name() const override { return "adversarial"; }

  // Replies delivered since the last call (the test reads them every tick).
  std::vector<Delivered> take_delivered();
  uint64_t delivered_total() const { return delivered_total_; }
  const std::map<onboard::PromptType, uint64_t>& by_type() const { return by_type_; }

 private:
  onboard::Json hostile(const onboard::ReasonerRequest& r, Delivered& d);
  onboard::Json junk();
  int pick(int n) { return static_cast<int>(rng_() % static_cast<uint64_t>(n)); }

  struct Pending {
    hal::Time ready;
    onboard::ReasonerReply reply;
    Delivered log;
  };
  const hal::Clock& clock_;
  std::mt19937_64 rng_;
  hal::Duration latency_;
  onboard::Ticket next_ = 1;
  std::map<onboard::Ticket, Pending> pending_;
  std::vector<Delivered> delivered_;
  uint64_t delivered_total_ = 0;
  std::map<onboard::PromptType, uint64_t> by_type_;
  onboard::ReasonerStats stats_;
};

}  // namespace dvlc::sectest
