// Bit-for-bit comparison of two learner snapshots, for the resume and transfer tests: a replayed learner must be
// indistinguishable from one that ran without interruption, so doubles are compared by their bytes (a
// tolerance would hide a replay that took a different arithmetic path).
#pragma once

#include "infosearch/core/snapshot.h"

#include <cstring>
#include <string>
#include <vector>

namespace infosearch::test {

namespace detail {
inline bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

inline std::string vectorDifference(const char* name, const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) {
    return std::string(name) + ": sizes " + std::to_string(a.size()) + " and " + std::to_string(b.size());
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!sameBits(a[i], b[i])) {
      return std::string(name) + "[" + std::to_string(i) + "]: " + std::to_string(a[i]) + " vs " +
             std::to_string(b[i]);
    }
  }
  return {};
}
}  // namespace detail

// "" when equal, else the first difference found.
inline std::string snapshotDifference(const core::Snapshot& a, const core::Snapshot& b) {
  if (a.trials.size() != b.trials.size()) {
    return "trial count " + std::to_string(a.trials.size()) + " vs " + std::to_string(b.trials.size());
  }
  for (std::size_t k = 0; k < a.trials.size(); ++k) {
    const core::TrialRecord& x = a.trials[k];
    const core::TrialRecord& y = b.trials[k];
    const std::string where = "trial " + std::to_string(k + 1) + ": ";
    if (x.trial != y.trial) return where + "number " + std::to_string(x.trial) + " vs " + std::to_string(y.trial);
    if (x.index != y.index) return where + "index " + std::to_string(x.index) + " vs " + std::to_string(y.index);
    if (x.outcome.kind != y.outcome.kind) return where + "outcome kind differs";
    if (x.outcome.reason != y.outcome.reason) return where + "reason " + x.outcome.reason + " vs " + y.outcome.reason;
    if (!detail::sameBits(x.outcome.angle, y.outcome.angle)) return where + "angle differs";
    if (!detail::sameBits(x.outcome.distance, y.outcome.distance)) return where + "distance differs";
    if (x.outcome.extras != y.outcome.extras) return where + "extras differ";
    if (const std::string d = detail::vectorDifference("params", x.params, y.params); !d.empty()) return where + d;
  }
  if (a.counted != b.counted) return "counted " + std::to_string(a.counted) + " vs " + std::to_string(b.counted);
  if (a.successes != b.successes || a.failures != b.failures) return "success/failure counts differ";
  for (const core::GridFunction function : core::kGridFunctions) {
    const std::string name = core::toString(function);
    const std::string d = detail::vectorDifference(name.c_str(), a.field(function).vector(), b.field(function).vector());
    if (!d.empty()) return d;
  }
  if (a.tried.vector() != b.tried.vector()) return "tried flags differ";
  if (a.nextPick != b.nextPick) return "nextPick differs";
  if (!detail::sameBits(a.meanUncertainty, b.meanUncertainty)) return "meanUncertainty differs";
  if (a.selectionDegenerate != b.selectionDegenerate) return "selectionDegenerate differs";
  if (a.stopReason != b.stopReason) return "stopReason differs";
  return {};
}

}  // namespace infosearch::test
