// Asks a running TrainingLoop to stop between trials ("pause"): the trial in flight finishes, is recorded and
// logged, and the loop returns. This is distinct from Environment::abort(), which cuts the trial in flight short
// and records it as unknown (to be repeated).
//
// Thread rule: any thread may call any member at any time (one atomic flag).
#pragma once

#include <atomic>

namespace infosearch::core {

class StopToken {
public:
  void requestPause() { m_pause.store(true, std::memory_order_release); }
  bool pauseRequested() const { return m_pause.load(std::memory_order_acquire); }
  void reset() { m_pause.store(false, std::memory_order_release); }

private:
  std::atomic<bool> m_pause{false};
};

}  // namespace infosearch::core
