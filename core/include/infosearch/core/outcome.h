// What one trial returned (docs/method.md "The problem"): a success with the puck's resting position in polar
// coordinates (angle θ in degrees, distance L in cm), a failure with a reason, or "unknown" — the result could not be
// observed (e.g. the robot link was lost mid-trial); an unknown trial is logged but neither counts toward the
// budget nor marks its grid point as tried.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <string_view>

namespace infosearch::core {

// Failure reasons known to the tools; environments may report others (any non-empty word).
namespace failure {
inline constexpr std::string_view kCollision = "collision";     // arm touched a wall / itself
inline constexpr std::string_view kNoContact = "no_contact";    // the puck did not move
inline constexpr std::string_view kNoIk = "no_ik";              // no inverse-kinematics solution
inline constexpr std::string_view kConstraint = "constraint";   // e.g. the stick constraint
inline constexpr std::string_view kFuse = "fuse";               // mechanical fuse broke off
}  // namespace failure

// Reasons for unknown outcomes (the result could not be observed), and the status word itself.
namespace unknown {
inline constexpr std::string_view kLinkLost = "link_lost";  // robot link lost
inline constexpr std::string_view kRepeat = "repeat";       // operator asked to repeat
inline constexpr std::string_view kAborted = "aborted";     // abort() during the trial
inline constexpr std::string_view kUnknown = "unknown";     // the `status` of an unknown trial; default reason
}  // namespace unknown

struct Target {
  double angle = 0.0;     // degrees
  double distance = 0.0;  // cm
};

struct Outcome {
  enum class Kind { Success, Failure, Unknown };

  Kind kind = Kind::Unknown;
  double angle = 0.0;     // degrees, successes only
  double distance = 0.0;  // cm, successes only
  std::string reason;     // failures and unknowns
  nlohmann::json extras = nlohmann::json::object();  // free-form, logged with the trial

  static Outcome success(double angleDeg, double distanceCm, nlohmann::json extras = nlohmann::json::object()) {
    return {Kind::Success, angleDeg, distanceCm, {}, std::move(extras)};
  }
  static Outcome failure(std::string_view reason, nlohmann::json extras = nlohmann::json::object()) {
    return {Kind::Failure, 0.0, 0.0, std::string(reason), std::move(extras)};
  }
  static Outcome unknown(std::string_view reason, nlohmann::json extras = nlohmann::json::object()) {
    return {Kind::Unknown, 0.0, 0.0, std::string(reason), std::move(extras)};
  }

  bool isSuccess() const { return kind == Kind::Success; }
  bool isFailure() const { return kind == Kind::Failure; }
  bool isUnknown() const { return kind == Kind::Unknown; }
  // "success", a failure reason, or "unknown" (the `status` field of trials.jsonl).
  std::string status() const {
    if (kind == Kind::Success) return "success";
    if (kind == Kind::Unknown) return std::string(unknown::kUnknown);
    return reason;
  }
};

}  // namespace infosearch::core
