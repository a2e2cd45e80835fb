// --bag FILE: `rosbag record` as a child process of the bridge, recording the session's topics (docs/ros.md
// "Recording"): the swings, resets, results, e-stops and the frames handed to the learner. Stopped with SIGINT, so
// that rosbag closes the file (it writes FILE.active until then).
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace infosearch::ros_bridge {

class BagRecorder {
public:
  // Starts `rosbag record -O file topics...` (rosbag from PATH). Throws std::runtime_error when it cannot.
  BagRecorder(const std::filesystem::path& file, const std::vector<std::string>& topics);
  ~BagRecorder();  // stop()
  BagRecorder(const BagRecorder&) = delete;
  BagRecorder& operator=(const BagRecorder&) = delete;

  // SIGINT, then waits (at most 10 s, then SIGKILL). Idempotent.
  void stop();

private:
  pid_t m_pid = -1;
};

}  // namespace infosearch::ros_bridge
