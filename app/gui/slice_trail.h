// What the panels showed after each trial, kept where the scrubber keeps no states (docs/gui.md "The scrubber is the
// window's clock"): on a grid of 10⁷ cells a state is hundreds of MB, but the three slices the panels show are a few
// thousand numbers. The worker records them after every trial it trains or replays (its open's rebuild, a scrub's
// replay), read from the learner in place (Learner::sampleField: no grid-sized copy), so a scrub to a recorded trial
// shows those panels at once, bit for bit what the replay will show, while the replay of the full state runs behind.
//
// Recorded for the views the window shows (a function and a slice per panel, trail_views.h); views that do not fit
// the snapshot's space are left out, and when none fits, the panels' defaults are recorded (what a window opening
// the session shows first). A scrub with other views finds nothing and waits for the replay. Past `byteBudget`
// nothing more is kept. Not thread-safe: the worker records on its thread and guards the trail with a mutex, since the
// window reads previews from its own (LearningWorker::preview()).
#pragma once

#include "trail_views.h"

#include "infosearch/core/learner.h"
#include "infosearch/core/snapshot.h"
#include "infosearch/core/trial_record.h"

#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace infosearch::app {

// A scrubbed trial's panels, before its state is replayed: `snapshot` has the trials, counts and next pick after
// `trials` logged trials but no grid fields; values[i] is views[i]'s slice there (core::sliceField's layout).
struct ScrubPreview {
  core::SnapshotPtr snapshot;
  std::vector<TrailView> views;
  std::vector<std::vector<double>> values;
  // views[i]'s slice, or null when this preview has no such view.
  const std::vector<double>* valuesOf(const TrailView& view) const;
};

class SliceTrail {
public:
  static constexpr std::size_t kDefaultBudget = std::size_t{256} << 20;

  explicit SliceTrail(std::size_t byteBudget = kDefaultBudget) : m_budget(byteBudget) {}

  // The views of `views` that fit `space`, or the panels' defaults there when none does.
  static std::vector<TrailView> fitting(const core::ParameterSpace& space, std::vector<TrailView> views);

  // Whether record() would keep anything for the state after `trials` trials: false when it is kept for these views
  // already or the budget is spent (a replay need not take a snapshot for it).
  bool wants(std::size_t trials, const std::vector<TrailView>& views) const;
  // Keeps the slices of `snapshot` for fitting(views) as the state after `snapshot.trials.size()` logged trials
  // (replacing what was kept there), unless the budget is spent. Reads the snapshot's fields: a lazy selection is
  // computed here.
  void record(const core::Snapshot& snapshot, const std::vector<TrailView>& views);
  // The same from `learner`'s state after its trials: a cut is read in place, a maximum or mean over the other
  // dimensions needs the whole field, so for those the learner's snapshot is taken.
  void record(const core::Learner& learner, const std::vector<TrailView>& views);
  // The preview of the state after `trials` of the `logged` trials for `views`; nullopt unless every one of them
  // was recorded there.
  std::optional<ScrubPreview> preview(std::size_t trials, std::span<const core::TrialRecord> logged,
                                      const std::vector<TrailView>& views) const;
  // Forgets every recorded trial (the session changed other than by appending trials).
  void clear();
  std::size_t size() const { return m_entries.size(); }
  std::size_t bytes() const { return m_bytes; }

private:
  struct Entry {
    std::vector<TrailView> views;
    std::vector<std::vector<double>> values;
    std::optional<std::size_t> nextPick;
    double meanUncertainty = 0.0;
    bool selectionDegenerate = false;
    std::optional<core::StopReason> stopReason;
    std::size_t bytes = 0;
  };
  const Entry* find(std::size_t trials, const std::vector<TrailView>& views) const;
  // Keeps `entry` (its views and values filled) as the state after `trials`, unless the budget is spent.
  void keep(std::size_t trials, Entry entry);

  std::size_t m_budget;
  bool m_full = false;
  std::size_t m_bytes = 0;
  std::map<std::size_t, Entry> m_entries;  // by trials logged
  std::shared_ptr<const core::ParameterSpace> m_space;
  std::shared_ptr<const core::LearnerConfig> m_config;
};

}  // namespace infosearch::app
