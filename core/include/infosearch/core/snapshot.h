// An immutable picture of a learner after a trial: the functions over the whole grid and the trial list, for a
// view, a file or a click-to-test (invertSnapshot). Produced by Learner::snapshot(); shared between threads as
// shared_ptr<const Snapshot>. Grid fields that did not change since the learner's previous snapshot, the space and
// the config are shared with it, not copied (shared_field.h); the selection and the tried mask are lazy, computed
// on their first read from what the snapshot captured, with the same values as an eager computation.
#pragma once

#include "infosearch/core/inverse_model.h"
#include "infosearch/core/learner_config.h"
#include "infosearch/core/outcome.h"
#include "infosearch/core/parameter_space.h"
#include "infosearch/core/shared_field.h"
#include "infosearch/core/trial_record.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace infosearch::core {

enum class StopReason { TrialBudget, UncertaintyThreshold, GridExhausted };
std::string toString(StopReason reason);  // "trial budget reached", "mean uncertainty below threshold", ...

// The grid functions a snapshot carries, by name ("penalisation", "uncertainty", "selection", "angle",
// "distance", "model_variance") for the CLI's --what and the GUI's panel choice.
enum class GridFunction { Penalisation, Uncertainty, Selection, Angle, Distance, ModelVariance };
inline constexpr std::array kGridFunctions{GridFunction::Penalisation, GridFunction::Uncertainty,
                                           GridFunction::Selection,    GridFunction::Angle,
                                           GridFunction::Distance,     GridFunction::ModelVariance};
std::string toString(GridFunction function);
std::string describe(GridFunction function);  // a caption with units, e.g. "angle model θ [deg]"
// Throws std::invalid_argument listing the names.
GridFunction gridFunctionFromString(std::string_view name);

struct Snapshot {
  std::uint64_t sequence = 0;        // 1 for a learner's first snapshot, +1 for each later one
  std::shared_ptr<const ParameterSpace> space;
  std::shared_ptr<const LearnerConfig> config;
  std::vector<TrialRecord> trials;   // every trial so far, in order
  std::size_t counted = 0;           // trials that count toward the budget (not unknown)
  std::size_t successes = 0;
  std::size_t failures = 0;
  std::optional<std::size_t> lastIndex;  // grid index of the last trial (nullopt before the first)
  std::optional<std::size_t> nextPick;   // the grid point the next trial will try (nullopt once stopped)

  // Each of length M = space->size().
  SharedField penalisation;   // penalty P in [1/M, 1] (1 − goodness); empty if the strategy keeps none
  SharedField uncertainty;    // the uncertainty function as used for selection (std or variance)
  SharedField selection;      // the selection function, normalised to sum 1 over untried points (all 0 if
                              // degenerate), for the current state: what the next selectNext() uses
                              // (lazy: normalised on the first read)
  SharedField angle;          // task model posterior mean θ (degrees)
  SharedField distance;       // task model posterior mean L (cm)
  SharedField modelVariance;  // task model posterior variance (successes only)
  SharedArray<unsigned char> tried;  // 1 where a counted trial was executed (lazy: built on the first read)

  double meanUncertainty = 0.0;
  bool selectionDegenerate = false;  // the last selection fell back to max uncertainty
  std::optional<StopReason> stopReason;

  const SharedField& field(GridFunction function) const;
};

using SnapshotPtr = std::shared_ptr<const Snapshot>;

// Chooses parameters for a target from a snapshot's models, exactly as Learner::invert() would have at that
// moment, without touching the live learner (a GUI's click-to-test).
InverseResult invertSnapshot(const Snapshot& snapshot, const Target& target);

}  // namespace infosearch::core
