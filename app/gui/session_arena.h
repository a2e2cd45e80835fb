// What the arena shows of the learning worker's session (docs/gui.md "The window"), from its session environment
// (session_environment.h): a MuJoCo scene with a top camera renders its stills, its trials from their rollouts and
// its tests, and maps clicks through the rendered view; a robot sends its camera's frames before and after each
// swing (the test's target marked) and maps clicks through the camera's calibration; anything else shows nothing.
//
// Lives on the learning worker's thread and sends frames through `send`, the worker's framesReady(). The rollout
// observer runs on the thread of execute() (the worker's); the captured rollout is guarded all the same.
#pragma once

#include "arena_frame.h"
#include "arena_geometry.h"
#include "arena_renderer.h"

#include "infosearch/core/session_config.h"
#include "infosearch/core/trial_record.h"
#include "infosearch/environments/session_environment.h"

#include <QString>
#include <QVector>

#include <functional>
#include <memory>
#include <mutex>
#include <optional>

namespace infosearch::hardware {
struct EncodedFrame;
}  // namespace infosearch::hardware

namespace infosearch::sim {
struct Rollout;
}  // namespace infosearch::sim

namespace infosearch::app {

class SessionArena {
public:
  using Send = std::function<void(const QVector<ArenaFrame>& frames)>;
  // `nextTrial`: the 1-based number of the trial a camera frame belongs to. Observes `environment` until destroyed.
  SessionArena(SessionEnvironment& environment, const core::SessionConfig& config, Send send,
               std::function<std::size_t()> nextTrial);
  ~SessionArena();
  SessionArena(const SessionArena&) = delete;
  SessionArena& operator=(const SessionArena&) = delete;

  // Image ↔ table geometry: the rendered view's or the camera's; null when neither.
  const std::shared_ptr<const ArenaGeometry>& geometry() const { return m_geometry; }
  // Rendered frames are drawn every this many simulation steps (1 without a renderer).
  int frameStride() const;

  // The scene at rest, captioned (nothing without a renderer).
  void showAtRest(const QString& caption);
  // Captures the next execute()'s rollout (a scene), until endCapture() or the next trial's frames are sent.
  void beginCapture();
  void endCapture();
  // After a trial: the captured rollout's frames (all when `animate`), if `animate` or `wanted()` (asked only when
  // there are frames to send, so a request waits for them); returns their total duration in ms.
  int showTrialRun(const core::TrialRecord& record, bool animate, const std::function<bool()>& wanted);
  // A logged trial, replayed (a still unless `animate`), or the scene before any trial when `record` is null.
  void showLogged(const core::TrialRecord* record, bool animate);
  // A test's target, for the camera frames during it; nullopt once it is over.
  void setTestTarget(std::optional<core::Target> target) { m_testTarget = target; }
  // A test's frames: its rollout's (all when `animate`), or the target at rest without one.
  void showTest(const sim::Rollout& rollout, const core::Target& target, const QString& caption, bool animate);

private:
  void cameraFrame(const hardware::EncodedFrame& frame, bool afterSwing);

  SessionEnvironment& m_environment;
  Send m_send;
  std::function<std::size_t()> m_nextTrial;
  std::unique_ptr<ArenaRenderer> m_renderer;  // a MuJoCo scene with a top camera
  std::shared_ptr<const ArenaGeometry> m_geometry;
  std::optional<core::Target> m_testTarget;
  std::mutex m_rolloutMutex;
  std::unique_ptr<sim::Rollout> m_lastRollout;
};

}  // namespace infosearch::app
