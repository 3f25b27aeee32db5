#include "rslam/eval/metrics.hpp"

#include <stdexcept>
#include <string>

namespace rslam::eval {

LoopOutcome classifyLoop(bool is_true_loop, bool accepted) {
  if (accepted) return is_true_loop ? LoopOutcome::Success : LoopOutcome::DangerousFailure;
  return is_true_loop ? LoopOutcome::SafeFailureTrueRejected : LoopOutcome::SafeFailureFalseRejected;
}

std::string toString(LoopOutcome outcome) {
  switch (outcome) {
    case LoopOutcome::DangerousFailure:
      return "dangerous_failure";
    case LoopOutcome::SafeFailureFalseRejected:
      return "safe_failure_false_rejected";
    case LoopOutcome::SafeFailureTrueRejected:
      return "safe_failure_true_rejected";
    case LoopOutcome::Success:
      return "success";
  }
  return "unknown";
}

void LoopOutcomeCounts::add(LoopOutcome outcome) {
  switch (outcome) {
    case LoopOutcome::DangerousFailure:
      ++dangerous_failure;
      break;
    case LoopOutcome::SafeFailureFalseRejected:
      ++safe_failure_false_rejected;
      break;
    case LoopOutcome::SafeFailureTrueRejected:
      ++safe_failure_true_rejected;
      break;
    case LoopOutcome::Success:
      ++success;
      break;
  }
}

std::size_t LoopOutcomeCounts::count(LoopOutcome outcome) const {
  switch (outcome) {
    case LoopOutcome::DangerousFailure:
      return dangerous_failure;
    case LoopOutcome::SafeFailureFalseRejected:
      return safe_failure_false_rejected;
    case LoopOutcome::SafeFailureTrueRejected:
      return safe_failure_true_rejected;
    case LoopOutcome::Success:
      return success;
  }
  return 0;
}

LoopOutcomeCounts countLoopOutcomes(const std::vector<bool>& is_true_loop, const std::vector<bool>& accepted) {
  if (is_true_loop.size() != accepted.size())
    throw std::invalid_argument("loop outcomes: expected one decision per candidate (" +
                                std::to_string(is_true_loop.size()) + " labels), found " +
                                std::to_string(accepted.size()) + " decisions");
  LoopOutcomeCounts counts;
  for (std::size_t i = 0; i < accepted.size(); ++i) counts.add(classifyLoop(is_true_loop[i], accepted[i]));
  return counts;
}

}  // namespace rslam::eval
