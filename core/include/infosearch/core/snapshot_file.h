// snapshot.bin: a session's latest Snapshot stored beside its log, so that a large session opens at once and the
// learner is rebuilt from the log behind it (docs/sessions.md "snapshot.bin"). It is a cache: the log stays the
// truth, a missing, stale or damaged file is "not usable" (with a one-line reason) and never an error, and nothing
// here touches config.json, trials.jsonl or evaluations.jsonl.
//
// Layout (every word a little-endian 64-bit integer or IEEE double, so the fields read back bit for bit):
//   header: magic "ISSNAPSH", format version, cell count M, logged trials, digest of the log, checksum of the body
//   body:   counted, successes, failures, has lastIndex, lastIndex, has nextPick, nextPick, meanUncertainty,
//           selectionDegenerate, has stopReason, stopReason, then each grid field's length (0 or M) in
//           kGridFunctions order, then their values in that order.
// The digest is FNV-1a over config.json's and trials.jsonl's bytes (each preceded by its length) at writing time;
// the checksum is a four-lane FNV-1a over the body's words. The trial list, space and config are not stored: the
// reader passes what it read from the session, and the tried mask is rebuilt (lazily) from the trials.
//
// Writing streams the file to a temporary file beside it, fsyncs, renames it over snapshot.bin and fsyncs the
// directory (the idea of durable_file.h without a 470 MB string): a reader sees the old file or the new one whole.
#pragma once

#include "infosearch/core/learner_config.h"
#include "infosearch/core/parameter_space.h"
#include "infosearch/core/snapshot.h"
#include "infosearch/core/trial_record.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace infosearch::core {

class SnapshotFile {
public:
  static constexpr const char* kFileName = "snapshot.bin";
  static constexpr std::uint64_t kFormatVersion = 1;
  // Grids from this size on get a cache: below it replaying the log is quick enough (docs/sessions.md "snapshot.bin").
  static constexpr std::size_t kDefaultMinCells = std::size_t{1} << 19;

  struct Loaded {
    SnapshotPtr snapshot;  // null when not usable
    std::string reason;    // why not, in one line ("" when usable)
  };

  static std::filesystem::path pathIn(const std::filesystem::path& directory) { return directory / kFileName; }
  static bool worthCaching(std::size_t cells, std::size_t minCells = kDefaultMinCells) { return cells >= minCells; }

  // FNV-1a (64-bit) of `bytes`, continuing from `hash`.
  static std::uint64_t fnv1a(std::string_view bytes, std::uint64_t hash = 0xcbf29ce484222325ULL);
  // The digest of config.json and trials.jsonl in `directory` as they are now. Throws std::runtime_error when
  // either cannot be read.
  static std::uint64_t logDigest(const std::filesystem::path& directory);

  // Writes `snapshot` (the state after every logged trial of the session in `directory`) as snapshot.bin, first
  // removing the temporary files of writers that died mid-write (named for a process that no longer exists). Throws
  // DurableWriteError (durable_file.h) or std::runtime_error; snapshot.bin then keeps its old content (or stays
  // absent).
  static void write(const std::filesystem::path& directory, const Snapshot& snapshot);
  // The stored snapshot for the session in `directory`, whose log the caller read as `trials`, with that space and
  // config; or why it is not usable. Never throws for a bad file.
  static Loaded read(const std::filesystem::path& directory, std::shared_ptr<const ParameterSpace> space,
                     std::shared_ptr<const LearnerConfig> config, const std::vector<TrialRecord>& trials);

  // "" when `a` and `b` hold the same state bit for bit (every grid field and the small state; not the sequence
  // number), else the first part that differs ("uncertainty", "nextPick", ...).
  static std::string difference(const Snapshot& a, const Snapshot& b);
};

}  // namespace infosearch::core
