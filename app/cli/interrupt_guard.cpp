#include "interrupt_guard.h"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <exception>
#include <iostream>
#include <mutex>
#include <system_error>

#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <unistd.h>

namespace infosearch::app {

namespace {

// The handler's whole state: lock-free atomics and the pipe's write end (write() is async-signal-safe).
std::atomic<bool> g_armed{false};
std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free, "signal handlers may only touch lock-free atomics");

// What the pipe carries: a signal, or the guard's destructor telling the watcher to end.
constexpr char kSignal = 's';
constexpr char kQuit = 'q';

// One pipe for the process, made by the first guard and never closed, so a handler still running on another thread
// while a guard goes away can never write into a descriptor that was closed and reused. Both ends non-blocking.
int g_pipe[2] = {-1, -1};
std::once_flag g_pipeMade;

struct sigaction g_previousInt{};
struct sigaction g_previousTerm{};

extern "C" void onInterrupt(int) {
  const int savedErrno = errno;  // the interrupted code may be about to read errno
  if (g_armed.load()) {
    g_interrupted.store(true);
    // With the pipe full (thousands of signals not yet seen) one more byte would add nothing: it is dropped.
    [[maybe_unused]] const ssize_t written = ::write(g_pipe[1], &kSignal, 1);
  }
  errno = savedErrno;
}

void makePipe() {
  if (::pipe2(g_pipe, O_CLOEXEC | O_NONBLOCK) != 0) {
    throw std::system_error(errno, std::generic_category(), "interrupt guard: pipe2");
  }
}

// Discards what an earlier guard left unread (a signal that raced its destructor).
void drainPipe() {
  char bytes[64];
  while (::read(g_pipe[0], bytes, sizeof bytes) > 0) {
  }
}

}  // namespace

InterruptGuard::InterruptGuard(core::Environment& environment) {
  std::call_once(g_pipeMade, makePipe);
  drainPipe();
  g_interrupted.store(false);
  // The watcher starts with both signals blocked (a new thread inherits the mask), so they go to the other threads:
  // a blocking read on the main thread — the operator's prompt on stdin — must see EINTR to end.
  sigset_t stopSignals;
  sigemptyset(&stopSignals);
  sigaddset(&stopSignals, SIGINT);
  sigaddset(&stopSignals, SIGTERM);
  sigset_t previousMask;
  pthread_sigmask(SIG_BLOCK, &stopSignals, &previousMask);
  m_watcher = std::thread([&environment] { watch(environment); });
  pthread_sigmask(SIG_SETMASK, &previousMask, nullptr);
  g_armed.store(true);
  struct sigaction action {};
  action.sa_handler = onInterrupt;
  sigemptyset(&action.sa_mask);
  // No SA_RESTART: a read blocked in the interrupted thread fails with EINTR, which is how the CLI's operator prompt
  // (StreamOperatorPrompt, whose cancel() cannot unblock std::getline) ends on Ctrl-C.
  action.sa_flags = 0;
  sigaction(SIGINT, &action, &g_previousInt);
  sigaction(SIGTERM, &action, &g_previousTerm);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &g_previousInt, nullptr);
  sigaction(SIGTERM, &g_previousTerm, nullptr);
  g_armed.store(false);
  // The watcher drains the pipe, so this byte finds room (after at most one poll round).
  while (::write(g_pipe[1], &kQuit, 1) < 0 && (errno == EINTR || errno == EAGAIN)) {
    ::usleep(1000);
  }
  m_watcher.join();
}

bool InterruptGuard::interrupted() const { return g_interrupted.load(); }

// The watcher thread: one abort() per signal, from an ordinary thread where locks and sockets are allowed.
void InterruptGuard::watch(core::Environment& environment) {
  for (;;) {
    pollfd readable{g_pipe[0], POLLIN, 0};
    if (::poll(&readable, 1, -1) < 0) continue;  // only EINTR / ENOMEM: the destructor's byte is still to come
    char bytes[64];
    const ssize_t got = ::read(g_pipe[0], bytes, sizeof bytes);
    for (ssize_t i = 0; i < got; ++i) {
      if (bytes[i] == kQuit) return;
      try {
        environment.abort();
      } catch (const std::exception& error) {  // not std::terminate on Ctrl-C; the abort flag is set regardless
        std::cerr << "infosearch-cli: aborting the environment failed: " << error.what() << '\n';
      }
    }
  }
}

}  // namespace infosearch::app
