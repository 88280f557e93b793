// Agent::restore: what a restarted daemon hands back from its state directory.
#include "onboard/agent/agent.hpp"

namespace dvlc::onboard {

bool Agent::restore(const TaskHistory& history, const std::vector<Cell>& cells, int steps) {
  if (cells.size() != mapper_->grid().cells().size()) return false;
  history_.restore(history.entries(), history.found());
  std::vector<std::pair<uint32_t, Cell>> known;
  for (size_t i = 0; i < cells.size(); ++i)
    if (cells[i] != Cell::Unknown) known.emplace_back(static_cast<uint32_t>(i), cells[i]);
  // As a teammate's cells: unknown and free ones give way to own observations;
  // occupied ones stay (occupied wins in the fusion) until cleared (footprint, an opened door).
  if (!known.empty()) mapper_->fuse(encode_delta(known));
  steps_ = std::max(steps_, steps);
  return true;
}

}  // namespace dvlc::onboard
