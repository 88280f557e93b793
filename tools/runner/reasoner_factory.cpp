#include "tools/runner/reasoner_factory.hpp"

#include <stdexcept>

#include "onboard/reasoning/builtin_reasoner.hpp"
#include "onboard/reasoning/latency_reasoner.hpp"

namespace dvlc::tools {

std::unique_ptr<onboard::Reasoner> make_reasoner(const RunOptions& opt, int robot, const hal::Clock& clock) {
  if (opt.reasoner == "builtin") {
    onboard::LatencyModel lm;
    lm.mean_s = opt.reasoning_latency_s;
    lm.seed = opt.seed * 1000003ULL + static_cast<uint64_t>(robot);
    return std::make_unique<onboard::LatencyReasoner>(
        std::make_unique<onboard::BuiltinReasoner>(opt.seed * 31 + static_cast<uint64_t>(robot)), clock, lm);
  }
  throw std::runtime_error("reasoner '" + opt.reasoner + "' is not available in this build (use builtin)");
}

}  // namespace dvlc::tools
