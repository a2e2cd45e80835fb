// Opening and creating the learning worker's sessions: the session, the learner replayed from its log (or new) and
// the environment it names, made together so that a failure leaves nothing half-open. Opening reads the log and makes
// the environment; the learner is replayed by rebuild(), so the worker can show a stored state first
// (docs/gui.md "Opening a large session"). A log ending in a damaged line is not opened without the user's word
// (docs/sessions.md "trials.jsonl"): damage() explains, repair() mends.
#pragma once

#include "infosearch/core/environment.h"
#include "infosearch/core/learner.h"
#include "infosearch/core/session.h"

#include "snapshot_history.h"

#include <QString>

#include <filesystem>
#include <functional>
#include <memory>

namespace infosearch::app {

class SessionLoader {
public:
  using MakeEnvironment = std::function<std::unique_ptr<core::Environment>(const core::SessionConfig&)>;

  struct Loaded {
    core::Session session;
    std::unique_ptr<core::Learner> learner;  // null after open(): rebuild() makes it
    std::unique_ptr<core::Environment> environment;
  };
  // Called before the first replayed trial (0) and after each (k), of `total` logged; it may throw to stop the
  // rebuild (the window closing).
  using Progress = std::function<void(std::size_t k, std::size_t total)>;

  // What core::Session::damage() found, as a paragraph for the user (what is wrong, that nothing was changed, what
  // repair would do); empty when the logs end well.
  static QString damage(const QString& directory);
  // The session and its environment, the learner not yet replayed. Throws what Session::open and the environment
  // throw.
  static Loaded open(const QString& directory, const MakeEnvironment& make);
  // The learner replayed from `session`'s log; `history` keeps the state after each trial while it accepts one
  // (snapshot_history.h: no snapshot is taken once it is full), and `unkept` (may be empty) is called with the
  // learner at each state it does not keep (the worker's slice trail). Throws what Session::replay, `progress` and
  // `unkept` throw.
  static std::unique_ptr<core::Learner> rebuild(const core::Session& session, SnapshotHistory& history,
                                                const Progress& progress = {},
                                                const std::function<void(const core::Learner&)>& unkept = {});
  // The config's space becomes the environment's; every option is validated before anything is written.
  static Loaded create(const QString& directory, const core::SessionConfig& requested, const MakeEnvironment& make);
  // A directory beside `old` that does not exist yet: old-2, old-3, …
  static std::filesystem::path freshBeside(const std::filesystem::path& old);
};

}  // namespace infosearch::app
