#include "infosearch/hardware/robot_environment.h"

#include "infosearch/hardware/image_decoder.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <tuple>

namespace infosearch::hardware {

namespace {

using core::Outcome;
using nlohmann::json;

// A frame the robot sent that is no image (or not the size it says) makes the trial unknown, like an unseen puck.
struct BadFrame : std::runtime_error {
  using std::runtime_error::runtime_error;
};

cv::Mat decodeFrame(const EncodedFrame& frame, const char* which) {
  if (frame.bytes.empty()) throw BadFrame(std::string("the ") + which + " frame is empty");
  cv::Mat image;
  try {
    image = decodeImage(reinterpret_cast<const unsigned char*>(frame.bytes.data()), frame.bytes.size());
  } catch (const std::runtime_error& e) {
    throw BadFrame(std::string("the ") + which + " frame is not a readable " + frame.encoding + " image (" + e.what() +
                   ")");
  }
  if (image.cols != frame.width || image.rows != frame.height) {
    throw BadFrame(std::string("the ") + which + " frame is " + std::to_string(image.cols) + "x" +
                   std::to_string(image.rows) + ", the robot said " + std::to_string(frame.width) + "x" +
                   std::to_string(frame.height));
  }
  return image;
}

std::string_view kindName(LinkError::Kind kind) {
  switch (kind) {
    case LinkError::Kind::Lost:
      return "lost";
    case LinkError::Kind::Timeout:
      return "timeout";
    case LinkError::Kind::Refused:
      return "refused";
    case LinkError::Kind::Aborted:
      return "aborted";
    case LinkError::Kind::Unreachable:
      return "unreachable";
    case LinkError::Kind::EStopped:
      return "estopped";
  }
  return "lost";
}

// Two decimals, as the limits refusal quotes numbers ("the grid reaches 0.40").
std::string twoDecimals(double value) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.2f", value);
  return buffer;
}

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

json boxJson(const WorkspaceBox& box) {
  return {{"x", {box.x.lo, box.x.hi}}, {"y", {box.y.lo, box.y.hi}}, {"z", {box.z.lo, box.z.hi}}};
}

}  // namespace

RobotEnvironment::RobotEnvironment(std::shared_ptr<RobotLink> link, std::shared_ptr<const PuckObserver> observer,
                                   SafetyGuard guard, core::ParameterSpace space, RobotEnvironmentOptions options)
    : m_link(std::move(link)),
      m_observer(std::move(observer)),
      m_guard(std::move(guard)),
      m_space(std::move(space)),
      m_options(options) {
  if (!m_link) throw std::invalid_argument("RobotEnvironment: no link");
  if (!m_observer) throw std::invalid_argument("RobotEnvironment: no puck observer");
}

void RobotEnvironment::abort() {
  core::Environment::abort();
  m_link->emergencyStop();
}

// docs/robot-protocol.md "Messages" (welcome.limits): a grid that reaches outside what the bridge allows would be
// refused trial after trial; better one clear line before the first.
void RobotEnvironment::checkBridge() {
  RobotInfo info;
  try {
    info = m_link->info();
  } catch (const LinkError& e) {
    unavailable(e);
  }
  const std::string address = m_link->health().address;
  for (const core::Dimension& dimension : m_space.allDimensions()) {
    const auto it = info.limits.parameters.find(dimension.name);
    if (it == info.limits.parameters.end()) {
      throw core::EnvironmentUnavailable("limits", "parameter \"" + dimension.name + "\": the bridge at " + address +
                                                       " declares no limits for it (it takes no such parameter)");
    }
    const Range& allowed = it->second;
    if (dimension.lo < allowed.lo) {
      throw core::EnvironmentUnavailable("limits", "parameter \"" + dimension.name + "\": the grid reaches " +
                                                       twoDecimals(dimension.lo) + " but the bridge at " + address +
                                                       " allows at least " + twoDecimals(allowed.lo));
    }
    const double top = dimension.value(dimension.count - 1);
    if (top > allowed.hi) {
      throw core::EnvironmentUnavailable("limits", "parameter \"" + dimension.name + "\": the grid reaches " +
                                                       twoDecimals(top) + " but the bridge at " + address +
                                                       " allows at most " + twoDecimals(allowed.hi));
    }
  }
  m_bridgeLimits = info.limits;
  m_guard.boundBy(info.limits.left, info.limits.right);
  m_checkedLimits = true;
}

std::optional<json> RobotEnvironment::implausible(const RobotState& state) const {
  for (const auto& [hand, position, box] :
       {std::tuple{"left", state.left, m_bridgeLimits.left}, std::tuple{"right", state.right, m_bridgeLimits.right}}) {
    const bool finite = std::isfinite(position[0]) && std::isfinite(position[1]) && std::isfinite(position[2]);
    if (!finite || !box.contains(position)) {
      return json{{"hand", hand},
                  {"position", finite ? json(position) : json("not finite")},
                  {"rule", "outside the bridge's workspace"},
                  {"workspace", boxJson(box)}};
    }
    if (m_options.resetEachTrial && m_lastPlausible) {
      const auto& before = std::string_view(hand) == "left" ? m_lastPlausible->left : m_lastPlausible->right;
      const double moved = distance(position, before);
      if (moved > m_options.plausibleJump) {
        return json{{"hand", hand},
                    {"position", position},
                    {"rule", "more than " + twoDecimals(m_options.plausibleJump) +
                                 " m from the last plausible state after a reset"},
                    {"last_plausible", before},
                    {"distance", moved}};
      }
    }
  }
  return std::nullopt;
}

void RobotEnvironment::unavailable(const LinkError& error) const {
  const LinkHealth health = m_link->health();
  if (error.kind() == LinkError::Kind::EStopped) {
    const auto colon = health.address.rfind(':');
    const std::string host = colon == std::string::npos ? health.address : health.address.substr(0, colon);
    const std::string port = colon == std::string::npos ? std::string("?") : health.address.substr(colon + 1);
    throw core::EnvironmentUnavailable("estopped", "the robot at " + health.address + " is e-stopped (" + error.what() +
                                                       "); release it with infosearch-cli estop "
                                                       "--release --host " +
                                                       host + " --port " + port);
  }
  throw core::EnvironmentUnavailable("unreachable", error.what());
}

EncodedFrame RobotEnvironment::capture(bool afterSwing) {
  EncodedFrame frame = m_link->capture();
  if (m_frameObserver) m_frameObserver(frame, afterSwing);
  return frame;
}

Outcome RobotEnvironment::execute(std::span<const double> parameters, std::optional<core::Target> target) {
  (void)target;  // a robot has no scene to show it in
  if (parameters.size() != m_space.dimensions()) {
    throw std::invalid_argument("robot: expected " + std::to_string(m_space.dimensions()) + " parameters, got " +
                                std::to_string(parameters.size()));
  }
  if (abortRequested()) return Outcome::unknown(core::unknown::kAborted);
  if (!m_checkedLimits) checkBridge();
  SwingParameters swing;
  for (std::size_t d = 0; d < parameters.size(); ++d) swing[m_space.dimension(d).name] = parameters[d];

  json extras = json::object();
  // Where in the trial the link went, for the log: a link lost after "execute" was sent may have moved the robot.
  std::string step = "reset";
  try {
    if (m_options.resetEachTrial) m_link->reset();
    step = "state";
    const RobotState now = m_link->state();
    if (auto why = implausible(now)) {  // not believed, so not used for the guard either
      extras["implausible_state"] = std::move(*why);
      return Outcome::unknown("implausible_state", std::move(extras));
    }
    m_lastPlausible = now;
    if (const auto violation = m_guard.check(now, swing)) {
      extras["safety"] = violation->numbers;
      extras["safety_violation"] = violation->what;
      return Outcome::failure(core::failure::kConstraint, std::move(extras));
    }
    step = "frame_before";
    const cv::Mat before = decodeFrame(capture(false), "before");
    if (abortRequested()) return Outcome::unknown(core::unknown::kAborted, {{"step", step}});
    step = "execute";
    const SwingResult result = m_link->execute(swing);
    if (!result.debug.empty()) extras["bridge"] = result.debug;  // for the log only, never for the outcome
    if (result.status == SwingResult::Status::Failure) return Outcome::failure(result.reason, std::move(extras));
    if (result.status == SwingResult::Status::Unknown) return Outcome::unknown(result.reason, std::move(extras));
    step = "frame_after";
    const cv::Mat after = decodeFrame(capture(true), "after");
    const PuckObservation seen = m_observer->observe(before, after);
    switch (seen.kind) {
      case PuckObservation::Kind::Moved:
        extras["floor"] = json::array({seen.floor.x, seen.floor.y});
        return Outcome::success(seen.polar.angle, seen.polar.distance, std::move(extras));
      case PuckObservation::Kind::NotMoved:
        if (!seen.detail.empty()) extras["observer"] = seen.detail;
        return Outcome::failure(core::failure::kNoContact, std::move(extras));
      case PuckObservation::Kind::NotSeen:
        if (!seen.detail.empty()) extras["observer"] = seen.detail;
        return Outcome::unknown("puck_not_seen", std::move(extras));
    }
    return Outcome::unknown(core::unknown::kUnknown, std::move(extras));
  } catch (const LinkError& e) {
    extras["link_error"] = e.what();
    extras["link_error_kind"] = kindName(e.kind());
    extras["step"] = step;
    if (e.kind() == LinkError::Kind::Aborted || abortRequested()) {
      return Outcome::unknown(core::unknown::kAborted, std::move(extras));
    }
    // Nothing was sent for this call and no swing was made (Unreachable before the execute was answered), or
    // nothing moves (EStopped): no trial. After a swing the trial happened, and is logged unknown like any loss.
    const bool swung = step == "frame_after";
    if (e.kind() == LinkError::Kind::EStopped || (e.kind() == LinkError::Kind::Unreachable && !swung)) {
      unavailable(e);
    }
    if (e.kind() == LinkError::Kind::Refused) return Outcome::unknown("robot_error", std::move(extras));
    return Outcome::unknown(core::unknown::kLinkLost, std::move(extras));
  } catch (const BadFrame& e) {
    extras["frame_error"] = e.what();
    extras["step"] = step;
    return Outcome::unknown("bad_frame", std::move(extras));
  }
}

}  // namespace infosearch::hardware
