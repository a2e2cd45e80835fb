#include "session_arena.h"

#include "robot_link_status.h"

#include "infosearch/sim/rollout.h"
#include "infosearch/sim/striker_environment.h"

namespace infosearch::app {

SessionArena::SessionArena(SessionEnvironment& environment, const core::SessionConfig& config, Send send,
                           std::function<std::size_t()> nextTrial)
    : m_environment(environment), m_send(std::move(send)), m_nextTrial(std::move(nextTrial)) {
  if (sim::StrikerEnvironment* scene = environment.scene(); scene && scene->spec().topCamera() >= 0) {
    m_renderer = std::make_unique<ArenaRenderer>(*scene);
    m_geometry = m_renderer->geometry();
  }
  if (environment.link()) {
    // The file was read when the environment was made; a click on the camera image maps through it.
    m_geometry = RobotLinkStatus::cameraGeometry(config);
    environment.observeCameraFrames(
        [this](const hardware::EncodedFrame& frame, bool afterSwing) { cameraFrame(frame, afterSwing); });
  }
}

SessionArena::~SessionArena() {
  m_environment.release();
}

int SessionArena::frameStride() const {
  return m_renderer ? m_renderer->frameStride() : 1;
}

void SessionArena::cameraFrame(const hardware::EncodedFrame& frame, bool afterSwing) {
  if (auto shown = RobotLinkStatus::cameraFrame(frame, afterSwing, m_nextTrial(), m_testTarget, m_geometry.get())) {
    m_send({*shown});
  }
}

void SessionArena::showAtRest(const QString& caption) {
  if (m_renderer) m_send(m_renderer->still(std::nullopt, caption));
}

void SessionArena::beginCapture() {
  m_environment.observeRollouts(
      [this](const sim::Rollout& rollout) {
        const std::lock_guard lock(m_rolloutMutex);
        m_lastRollout = std::make_unique<sim::Rollout>(rollout);
      },
      frameStride());
}

void SessionArena::endCapture() {
  m_environment.observeRollouts({}, frameStride());
}

int SessionArena::showTrialRun(const core::TrialRecord& record, bool animate, const std::function<bool()>& wanted) {
  std::unique_ptr<sim::Rollout> rollout;
  {
    const std::lock_guard lock(m_rolloutMutex);
    rollout = std::move(m_lastRollout);
  }
  if (!rollout || !m_renderer || !(animate || wanted())) return 0;
  QVector<ArenaFrame> frames = m_renderer->frames(*rollout, std::nullopt, ArenaRenderer::captionOf(record), animate,
                                                  ArenaRenderer::duringTrial(record.trial));
  int ms = 0;
  for (const auto& frame : frames) ms += frame.intervalMs;
  m_send(frames);
  return ms;
}

void SessionArena::showLogged(const core::TrialRecord* record, bool animate) {
  if (!m_renderer) return;
  m_send(record ? m_renderer->trial(*record, animate) : m_renderer->still(std::nullopt, "before trial 1"));
}

void SessionArena::showTest(const sim::Rollout& rollout, const core::Target& target, const QString& caption,
                            bool animate) {
  if (!m_renderer) return;
  const QString during =
      QString("test θ %1°, L %2 cm · swinging …").arg(target.angle, 0, 'f', 1).arg(target.distance, 0, 'f', 1);
  m_send(rollout.frames.empty() ? m_renderer->still(target, caption)
                                : m_renderer->frames(rollout, target, caption, animate, during));
}

}  // namespace infosearch::app
