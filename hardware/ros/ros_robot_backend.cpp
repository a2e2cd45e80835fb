#include "ros_robot_backend.h"

#include "ros_image_png.h"

#include <iostream>
#include <regex>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

namespace infosearch::ros_bridge {

namespace {

// Callbacks only store what arrived; 10 ms is how often a wait looks at the robot's connections.
constexpr std::chrono::milliseconds kPoll{10};

bool isWord(const std::string& text) {
  static const std::regex word("[a-z0-9_]{1,64}");
  return std::regex_match(text, word);
}

}  // namespace

RosRobotBackend::RosRobotBackend(RosBridgeConfig config, std::function<void()> onRobotLost)
    : m_config(std::move(config)), m_onRobotLost(std::move(onRobotLost)), m_settledAt(Clock::now()) {
  RosGraphCallbacks callbacks;
  callbacks.result = [this](const std::string& text) { onResult(text); };
  callbacks.image = [this](std::shared_ptr<const RosImage> image) { onImage(std::move(image)); };
  callbacks.hand = [this](bool left, const std::array<double, 3>& p) { onHand(left, p); };
  callbacks.joints = [this](const std::vector<double>& positions) { onJoints(positions); };
  m_graph = std::make_unique<RosGraph>(std::move(callbacks));
}

hardware::RobotInfo RosRobotBackend::welcome() {
  hardware::RobotInfo info;
  info.robot = m_config.robot;
  info.capabilities = {"state", "execute", "frame", "reset", "estop"};
  info.parameters = m_config.parameters;
  info.limits = m_config.limits;
  return info;
}

void RosRobotBackend::onResult(const std::string& text) {
  Answer answer;
  std::uint64_t id = 0;
  try {
    const auto json = nlohmann::json::parse(text);
    id = json.at("id").get<std::uint64_t>();
    answer.status = json.at("status").get<std::string>();
    answer.reason = json.value("reason", std::string());
    answer.debug = json.value("debug", nlohmann::json::object());
    if (!answer.debug.is_object()) answer.debug = nlohmann::json::object();
  } catch (const std::exception& error) {
    std::cerr << "infosearch-ros-bridge: ignored a result that is not {\"id\", \"status\", ...}: " << error.what()
              << "\n";
    return;
  }
  {
    const std::lock_guard lock(m_mutex);
    // Only the request being waited for is kept: a late answer to an abandoned one is dropped on the next wait.
    m_answers[id] = std::move(answer);
  }
  m_changed.notify_all();
}

void RosRobotBackend::onImage(std::shared_ptr<const RosImage> image) {
  {
    const std::lock_guard lock(m_mutex);
    m_lastImage = std::move(image);
    m_lastImageAt = Clock::now();
  }
  m_changed.notify_all();
}

void RosRobotBackend::onHand(bool left, const std::array<double, 3>& p) {
  {
    const std::lock_guard lock(m_mutex);
    (left ? m_leftHand : m_rightHand) = p;
  }
  m_changed.notify_all();
}

void RosRobotBackend::onJoints(const std::vector<double>& positions) {
  const std::lock_guard lock(m_mutex);
  m_jointPositions = positions;
}

bool RosRobotBackend::waitConnected() {
  const auto deadline = Clock::now() + m_config.connectTimeout;
  while (!m_graph->robotConnected()) {
    if (m_estopped.load() || Clock::now() >= deadline) return false;
    std::this_thread::sleep_for(kPoll);
  }
  return true;
}

RosRobotBackend::Wait RosRobotBackend::waitAnswer(std::uint64_t id, Clock::time_point deadline, Answer& answer) {
  std::unique_lock lock(m_mutex);
  for (;;) {
    if (const auto it = m_answers.find(id); it != m_answers.end()) {
      answer = std::move(it->second);
      m_answers.clear();
      m_settledAt = Clock::now();
      return Wait::Answered;
    }
    if (m_estopped.load()) return Wait::Stopped;
    if (!m_graph->robotConnected()) return Wait::Lost;
    if (Clock::now() >= deadline) return Wait::TimedOut;
    m_changed.wait_for(lock, kPoll);
  }
}

void RosRobotBackend::robotLost(const std::string& why) {
  // The robot may still be moving and nobody can tell it to stop but the latched e-stop (docs/ros.md "Link loss").
  m_graph->publishEstop(true);
  if (!m_lost.exchange(true)) {
    std::cerr << "infosearch-ros-bridge: the robot is lost: " << why << "; e-stop published, no longer serving\n";
    if (m_onRobotLost) m_onRobotLost();
  }
  holdUntilReleased();
}

void RosRobotBackend::holdUntilReleased() {
  // Bounded: a server that never stops must not hang its worker for ever.
  std::unique_lock lock(m_mutex);
  m_changed.wait_for(lock, std::chrono::seconds(10), [&] { return m_released.load(); });
}

void RosRobotBackend::releaseHeldCall() {
  m_released.store(true);
  m_changed.notify_all();
}

hardware::SwingResult RosRobotBackend::execute(const hardware::SwingParameters& parameters) {
  if (m_estopped.load()) return hardware::SwingResult::unknown("aborted");
  if (m_lost.load()) {
    holdUntilReleased();
    return hardware::SwingResult::unknown("robot_lost");
  }
  if (!waitConnected()) {
    if (m_estopped.load()) return hardware::SwingResult::unknown("aborted");
    robotLost("no robot subscribes to " + m_graph->name(RosGraph::Topic::Swing) + " and publishes " +
              m_graph->name(RosGraph::Topic::Result));
    return hardware::SwingResult::unknown("robot_lost");
  }
  const std::uint64_t id = ++m_nextId;
  // The id goes in header.frame_id and the result echoes it (docs/ros.md "Swings").
  std::vector<double> values;
  for (const auto& name : m_config.parameters) values.push_back(parameters.at(name));
  m_drove.store(true);
  m_graph->publishSwing(id, m_config.parameters, values);
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(m_config.limits.maxSwingSeconds));
  Answer answer;
  switch (waitAnswer(id, deadline, answer)) {
    case Wait::Answered:
      break;
    case Wait::Stopped:
      return hardware::SwingResult::unknown("aborted");
    case Wait::Lost:
      robotLost("it left the graph during swing " + std::to_string(id));
      return hardware::SwingResult::unknown("robot_lost");
    case Wait::TimedOut:
      robotLost("no result for swing " + std::to_string(id) + " within max_swing_s");
      return hardware::SwingResult::unknown("robot_lost");
  }
  if (m_estopped.load()) return hardware::SwingResult::unknown("aborted", answer.debug);
  if (answer.status == "done") return hardware::SwingResult::done(answer.debug);
  const std::string reason = isWord(answer.reason) ? answer.reason : "bad_reason";
  if (answer.status == "failure") return hardware::SwingResult::failure(reason, answer.debug);
  if (answer.status == "unknown") return hardware::SwingResult::unknown(reason, answer.debug);
  return hardware::SwingResult::unknown("bad_result", answer.debug);
}

hardware::RobotState RosRobotBackend::state() {
  std::unique_lock lock(m_mutex);
  const bool have = m_changed.wait_for(lock, m_config.frameTimeout, [&] { return m_leftHand && m_rightHand; });
  if (!have) {
    throw std::runtime_error("no hand position on " + m_graph->name(RosGraph::Topic::LeftHand) + " and " +
                             m_graph->name(RosGraph::Topic::RightHand) + " within " +
                             std::to_string(m_config.frameTimeout.count()) + " ms");
  }
  hardware::RobotState state;
  state.left = *m_leftHand;
  state.right = *m_rightHand;
  state.joints = m_jointPositions;
  return state;
}

hardware::EncodedFrame RosRobotBackend::capture() {
  std::shared_ptr<const RosImage> image;
  {
    // An image that arrived after the robot last said it was still: the "after" frame shows where the puck went
    // (docs/ros.md "Camera").
    std::unique_lock lock(m_mutex);
    const bool fresh =
        m_changed.wait_for(lock, m_config.frameTimeout, [&] { return m_lastImage && m_lastImageAt > m_settledAt; });
    if (!fresh) {
      throw std::runtime_error("no camera image on " + m_graph->name(RosGraph::Topic::Image) + " within " +
                               std::to_string(m_config.frameTimeout.count()) + " ms");
    }
    image = m_lastImage;
  }
  m_graph->publishFrame(*image);
  return pngFromImage(*image);
}

void RosRobotBackend::reset() {
  if (m_estopped.load()) throw std::runtime_error("reset: the robot is e-stopped (resume first)");
  if (m_lost.load()) {
    holdUntilReleased();
    throw std::runtime_error("reset: the robot is lost");
  }
  if (!waitConnected()) {
    if (m_estopped.load()) throw std::runtime_error("reset: e-stopped");
    robotLost("no robot subscribes to " + m_graph->name(RosGraph::Topic::Reset) + " and publishes " +
              m_graph->name(RosGraph::Topic::Result));
    throw std::runtime_error("reset: the robot is lost");
  }
  const std::uint64_t id = ++m_nextId;
  m_drove.store(true);
  m_graph->publishReset(id);
  Answer answer;
  switch (waitAnswer(id, Clock::now() + m_config.resetTimeout, answer)) {
    case Wait::Answered:
      break;
    case Wait::Stopped:
      throw std::runtime_error("reset: e-stopped");
    case Wait::Lost:
      robotLost("it left the graph during reset " + std::to_string(id));
      throw std::runtime_error("reset: the robot is lost");
    case Wait::TimedOut:
      robotLost("no result for reset " + std::to_string(id) + " within ~timeouts/reset_ms");
      throw std::runtime_error("reset: the robot is lost");
  }
  if (answer.status != "done")
    throw std::runtime_error("reset: the robot answered " + answer.status + " " + answer.reason);
}

void RosRobotBackend::emergencyStop() {
  m_estopped.store(true);
  m_graph->publishEstop(true);
  m_changed.notify_all();
}

bool RosRobotBackend::sessionClosed() {
  // A learner that drove the robot and is gone cannot stop it any more, idle or not; a connection that only released
  // the latch or read the state leaves the robot as it is, or the operator's own release would latch again.
  if (!m_drove.exchange(false)) return false;
  emergencyStop();
  std::cerr << "infosearch-ros-bridge: the learner's session ended: e-stop published and latched (release it with "
               "infosearch-cli estop --release)\n";
  return true;
}

void RosRobotBackend::resume() {
  m_estopped.store(false);
  m_graph->publishEstop(false);
}

}  // namespace infosearch::ros_bridge
