// The learner (docs/method.md, "one learning step"). One Learner owns the parameter space, the uncertainty GP (all
// trials or successes), the task-model GP over successful trials with two outputs (θ, L), the penalisation, a strategy
// and one seeded RNG. step() = select → execute → record → update.
//
// Determinism: the same space, config (incl. seed) and the same sequence of outcomes give the same selections.
// Replaying a log = for each logged trial, selectNext() (must return the logged index) then record().
//
// Thread rule: a Learner is used by one thread at a time; snapshot() returns an immutable copy for others.
#pragma once

#include "infosearch/core/environment.h"
#include "infosearch/core/inverse_model.h"
#include "infosearch/core/learner_config.h"
#include "infosearch/core/parameter_space.h"
#include "infosearch/core/snapshot.h"
#include "infosearch/core/trial_record.h"

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace infosearch::core {

class Learner {
public:
  // Throws std::invalid_argument on an invalid config (naming the field).
  Learner(ParameterSpace space, LearnerConfig config);
  ~Learner();
  Learner(const Learner&) = delete;
  Learner& operator=(const Learner&) = delete;

  // One learning step against `environment`; returns the recorded trial. Call only while !stopReason().
  TrialRecord step(Environment& environment);

  // The two halves of step(), for replay and transfer. selectNext() advances the RNG exactly as step() does.
  std::size_t selectNext();
  // Records the outcome of a trial at grid point `index` and updates every model. Unknown outcomes are only
  // appended to the trial list; when `index` is the one selectNext() just picked, what that selection drew (the
  // RNG, the degenerate count) is also undone, so the repeat picks the same point with the same draws and a run
  // with an unknown trial goes on exactly as one without it (docs/method.md "The problem"). Throws
  // std::invalid_argument if `index` was already tried (counted).
  const TrialRecord& record(std::size_t index, const Outcome& outcome);
  // Sessions of format 1 were logged without that undo (their repeat drew afresh): replaying one turns it off.
  void setRewindOnUnknown(bool rewind);

  std::optional<StopReason> stopReason() const;
  // Replaces the stopping rules (e.g. a larger budget when resuming); nothing else changes.
  void setStopping(StoppingConfig stopping);
  const std::vector<TrialRecord>& trials() const;
  std::size_t countedTrials() const;
  const ParameterSpace& space() const;
  const LearnerConfig& config() const;
  double meanUncertainty() const;

  // The current state. Grid fields that did not change since this learner's previous snapshot are shared with
  // it; the others are copied (O(M) each), so call this only when someone will look at the result.
  SnapshotPtr snapshot() const;
  // What snapshot() would hold, read in place without its copies of grid fields (for a view that keeps a few cells
  // of every trial's state: the window's slice trail, docs/gui.md "The scrubber is the window's clock").
  // sampleField() writes `function`'s values at grid points `cells` into `out` (one per cell, bit for bit
  // snapshot()->field(function)'s); false, writing nothing, when the learner keeps no such function (a baseline's
  // penalisation). The selection costs an O(M) pass for its normalising sum, and one more for its scores unless the
  // last record() left them ready. nextPick() is snapshot()->nextPick (O(M)). Throws std::invalid_argument for a
  // cell outside the grid or `out` of another size.
  bool sampleField(GridFunction function, std::span<const std::size_t> cells, std::span<double> out) const;
  std::optional<std::size_t> nextPick() const;
  // Chooses parameters for a target from the current models (docs/method.md "Inverting the model").
  InverseResult invert(const Target& target) const;

  // Called after every record(), on the learner's thread.
  void setObserver(std::function<void(const TrialRecord&)> observer);

  // Degenerate selections (docs/method.md "Penalisation": the selection function had no mass on untried points, so the
  // pick fell back to the highest uncertainty): how many so far, and whether the latest selectNext() was one.
  std::size_t degenerateSelections() const;
  bool lastSelectionDegenerate() const;
  // Receives one human-readable line per notable event (each degenerate selection), on the
  // learner's thread. Empty by default.
  void setLogSink(std::function<void(const std::string&)> sink);
  // The penalty P over the grid (Penalisation, penalisation.h), or nullopt if this learner keeps none
  // (a baseline without constrainBaselines). Valid until the next record().
  std::optional<std::span<const double>> penalty() const;

private:
  struct State;
  std::unique_ptr<State> m_state;
};

}  // namespace infosearch::core
