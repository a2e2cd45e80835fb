#include "interrupt_guard.h"

#include <atomic>
#include <csignal>

namespace infosearch::app {

namespace {

std::atomic<core::Environment*> g_environment{nullptr};
std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<core::Environment*>::is_always_lock_free && std::atomic<bool>::is_always_lock_free,
              "signal handlers may only touch lock-free atomics");

struct sigaction g_previousInt{};
struct sigaction g_previousTerm{};

extern "C" void onInterrupt(int) {
  g_interrupted.store(true);
  if (core::Environment* environment = g_environment.load()) environment->abort();
}

}  // namespace

InterruptGuard::InterruptGuard(core::Environment& environment) {
  g_interrupted.store(false);
  g_environment.store(&environment);
  struct sigaction action {};
  action.sa_handler = onInterrupt;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &g_previousInt);
  sigaction(SIGTERM, &action, &g_previousTerm);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &g_previousInt, nullptr);
  sigaction(SIGTERM, &g_previousTerm, nullptr);
  g_environment.store(nullptr);
}

bool InterruptGuard::interrupted() const { return g_interrupted.load(); }

}  // namespace infosearch::app
