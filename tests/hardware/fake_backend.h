// An in-test robot for the link tests: a BridgeBackend whose answers the test sets, which records every call, and
// whose execute can be held until the test releases it (or an e-stop ends it), so that faults can be timed to
// happen mid-execute. Like a robot (bridge_backend.h), its e-stop latches: until resume(), execute() returns aborted
// without moving and reset() throws. Its frames are real PNGs (a grey image whose level is the capture count).
#pragma once

#include "infosearch/hardware/bridge_backend.h"
#include "infosearch/hardware/bridge_server.h"
#include "infosearch/hardware/png_codec.h"

#include <opencv2/core.hpp>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace infosearch::test {

class FakeBackend : public hardware::BridgeBackend {
public:
  FakeBackend() {
    m_info.robot = "fake-robot";
    m_info.capabilities = {"state", "execute", "frame", "reset", "estop"};
    m_info.parameters = {"l_x", "l_y", "r_x", "r_y", "w", "s"};
    for (const auto& name : m_info.parameters) m_info.limits.parameters[name] = {-10.0, 10.0};
    m_info.limits.parameters["s"] = {0.1, 1.0};
    m_info.limits.maxSwingSeconds = 10.0;
    m_info.limits.left = {{-5.0, 5.0}, {-5.0, 5.0}, {-5.0, 5.0}};
    m_info.limits.right = m_info.limits.left;
    m_state.left = {0.40, 0.20, 0.90};
    m_state.right = {0.40, -0.20, 0.90};
    m_state.joints = {0.1, -0.2, 0.3};
  }

  hardware::RobotInfo welcome() override {
    std::lock_guard lock(m_mutex);
    return m_info;
  }
  hardware::RobotState state() override {
    std::lock_guard lock(m_mutex);
    ++m_stateCalls;
    return m_state;
  }
  hardware::SwingResult execute(const hardware::SwingParameters& parameters) override {
    std::unique_lock lock(m_mutex);
    if (m_estopped) return hardware::SwingResult::unknown("aborted");  // latched: no motion starts
    m_executed.push_back(parameters);
    m_executing = true;
    m_changed.notify_all();
    if (m_hold) {
      m_changed.wait(lock, [this] { return !m_hold || m_estopped; });
    }
    m_executing = false;
    m_changed.notify_all();
    if (m_estopped) return hardware::SwingResult::unknown("aborted");
    return m_result;
  }
  hardware::EncodedFrame capture() override {
    const int level = (m_captures.fetch_add(1) * 40 + 20) % 250;
    const cv::Mat image(24, 32, CV_8UC3, cv::Scalar(level, level, level));
    const std::vector<unsigned char> png = infosearch::hardware::encodePng(image);
    return {"png", 32, 24, std::string(png.begin(), png.end())};
  }
  void reset() override {
    std::lock_guard lock(m_mutex);
    if (m_estopped) throw std::runtime_error("e-stopped: reset refused until resume");
    m_resets.fetch_add(1);
  }
  void resume() override {
    std::lock_guard lock(m_mutex);
    ++m_resumes;
    m_estopped = false;
  }
  void emergencyStop() override {
    std::lock_guard lock(m_mutex);
    ++m_estops;
    m_estopped = true;
    m_changed.notify_all();
  }

  // --- the test's side ---
  void setResult(hardware::SwingResult result) {
    std::lock_guard lock(m_mutex);
    m_result = std::move(result);
  }
  void setState(hardware::RobotState state) {
    std::lock_guard lock(m_mutex);
    m_state = std::move(state);
  }
  // While held, execute() waits for release() or an e-stop.
  void hold() {
    std::lock_guard lock(m_mutex);
    m_hold = true;
  }
  void release() {
    std::lock_guard lock(m_mutex);
    m_hold = false;
    m_changed.notify_all();
  }
  void clearEstop() {
    std::lock_guard lock(m_mutex);
    m_estopped = false;
  }
  bool waitUntilExecuting(std::chrono::milliseconds timeout = std::chrono::milliseconds(5000)) {
    std::unique_lock lock(m_mutex);
    return m_changed.wait_for(lock, timeout, [this] { return m_executing; });
  }
  std::vector<hardware::SwingParameters> executed() const {
    std::lock_guard lock(m_mutex);
    return m_executed;
  }
  int estops() const {
    std::lock_guard lock(m_mutex);
    return m_estops;
  }
  int resumes() const {
    std::lock_guard lock(m_mutex);
    return m_resumes;
  }
  bool estopped() const {
    std::lock_guard lock(m_mutex);
    return m_estopped;
  }
  void setInfo(hardware::RobotInfo info) {
    std::lock_guard lock(m_mutex);
    m_info = std::move(info);
  }
  int stateCalls() const {
    std::lock_guard lock(m_mutex);
    return m_stateCalls;
  }
  int resets() const { return m_resets.load(); }
  int captures() const { return m_captures.load(); }

private:
  mutable std::mutex m_mutex;
  std::condition_variable m_changed;
  hardware::RobotInfo m_info;
  hardware::RobotState m_state;
  hardware::SwingResult m_result = hardware::SwingResult::done({{"puck", {1.2, -0.1}}});
  std::vector<hardware::SwingParameters> m_executed;
  bool m_hold = false;
  bool m_executing = false;
  bool m_estopped = false;
  int m_estops = 0;
  int m_resumes = 0;
  int m_stateCalls = 0;
  std::atomic<int> m_resets{0};
  std::atomic<int> m_captures{0};
};

inline std::vector<std::string> readLines(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The "type" of every command the bridge logged as received, in order.
inline std::vector<std::string> loggedTypes(const std::filesystem::path& log) {
  std::vector<std::string> types;
  for (const std::string& line : readLines(log)) {
    const nlohmann::json entry = nlohmann::json::parse(line);
    if (entry.contains("received")) types.push_back(entry["received"]["type"].get<std::string>());
  }
  return types;
}

inline hardware::SwingParameters swing(double lx, double ly, double rx, double ry, double w = 0.0, double s = 1.0) {
  return {{"l_x", lx}, {"l_y", ly}, {"r_x", rx}, {"r_y", ry}, {"w", w}, {"s", s}};
}

}  // namespace infosearch::test
