// An immutable copy of everything a view or a file needs after a learning step: the functions over the whole
// grid and the trial list. Produced by Learner::snapshot(); shared between threads as shared_ptr<const Snapshot>.
#pragma once

#include "infosearch/core/learner_config.h"
#include "infosearch/core/parameter_space.h"
#include "infosearch/core/trial_record.h"

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace infosearch::core {

struct Snapshot {
  ParameterSpace space;
  LearnerConfig config;
  std::vector<TrialRecord> trials;   // every trial so far, in order
  std::size_t counted = 0;           // trials that count toward the budget (not unknown)
  std::size_t successes = 0;
  std::size_t failures = 0;

  // Each of length M = space.size().
  std::vector<double> penalisation;  // penalty P in [0, 1] (1 − goodness); empty if the strategy keeps none
  std::vector<double> uncertainty;   // the uncertainty function as used for selection (std or variance)
  std::vector<double> selection;     // the selection function, normalised to sum 1 over untried points (all 0 if
                                     // degenerate), for the current state: what the next selectNext() uses
  std::vector<double> angle;         // task model posterior mean θ (degrees)
  std::vector<double> distance;      // task model posterior mean L (cm)
  std::vector<double> modelVariance; // task model posterior variance (successes only)
  std::vector<unsigned char> tried;  // 1 where a counted trial was executed

  double meanUncertainty = 0.0;
  bool selectionDegenerate = false;  // the last selection fell back to max uncertainty (SPEC 2.3)
  std::optional<std::string> stopReason;
};

using SnapshotPtr = std::shared_ptr<const Snapshot>;

}  // namespace infosearch::core
