#include "bag_recorder.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace infosearch::ros_bridge {

BagRecorder::BagRecorder(const std::filesystem::path& file, const std::vector<std::string>& topics) {
  std::vector<std::string> args = {"rosbag", "record", "--quiet", "-O", file.string()};
  args.insert(args.end(), topics.begin(), topics.end());
  std::vector<char*> argv;
  for (auto& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);
  // The bridge blocks SIGINT and SIGTERM for sigtimedwait(); rosbag must get them, so its mask is cleared.
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK);
  const int error = posix_spawnp(&m_pid, "rosbag", nullptr, &attributes, argv.data(), environ);
  posix_spawnattr_destroy(&attributes);
  if (error != 0) {
    m_pid = -1;
    throw std::runtime_error("--bag: cannot start rosbag record: " + std::string(std::strerror(error)));
  }
}

BagRecorder::~BagRecorder() {
  stop();
}

void BagRecorder::stop() {
  if (m_pid <= 0) return;
  kill(m_pid, SIGINT);
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (waitpid(m_pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() >= deadline) {
      kill(m_pid, SIGKILL);
      waitpid(m_pid, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  m_pid = -1;
}

}  // namespace infosearch::ros_bridge
