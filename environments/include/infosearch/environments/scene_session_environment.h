// A MuJoCo scene as a session environment (session_environment.h): the arena renders its striker, and each
// execute()'s rollout can be observed (sim::StrikerEnvironment::setRolloutObserver).
#pragma once

#include "infosearch/environments/session_environment.h"

#include "infosearch/sim/striker_environment.h"

namespace infosearch::app {

class SceneSessionEnvironment final : public SessionEnvironment {
public:
  explicit SceneSessionEnvironment(sim::StrikerEnvironment& striker)
      : SessionEnvironment(striker), m_striker(striker) {}

  sim::StrikerEnvironment* scene() const override { return &m_striker; }
  void observeRollouts(RolloutObserver observer, int frameStride) override {
    m_striker.setRolloutObserver(std::move(observer), frameStride);
  }

private:
  sim::StrikerEnvironment& m_striker;
};

}  // namespace infosearch::app
