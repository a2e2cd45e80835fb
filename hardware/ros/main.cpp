// infosearch-ros-bridge: the robot protocol (docs/robot-protocol.md) served for a robot on a ROS 1 graph
// (docs/ros.md). The learner connects over TCP as to any bridge; the robot sees standard ROS messages only.
// Prints the port on stdout's first line; SIGINT/SIGTERM stop it (status 0); a robot that leaves the graph stops it
// with status 3 after publishing the e-stop (docs/ros.md "Link loss").
#include "bag_recorder.h"
#include "ros_bridge_config.h"
#include "ros_node.h"
#include "ros_robot_backend.h"

#include "infosearch/hardware/bridge_server.h"

#include <pthread.h>
#include <atomic>
#include <chrono>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace {

const char* const kUsage =
    "usage: infosearch-ros-bridge [--host H] [--port P] [--log FILE] [--bag FILE] [ROS remappings name:=name ...]\n"
    "Serves the robot protocol on H:P (default 127.0.0.1, a free port printed on stdout's first line) for the robot\n"
    "on the ROS graph of ROS_MASTER_URI. --bag records the session's topics with rosbag. Topics, parameters and\n"
    "timeouts: docs/ros.md.\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace infosearch;
  // Every thread started from here on (ROS's, the server's) inherits the blocked signals; only sigtimedwait() below
  // takes them.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  // ros::init takes the remappings (from:=to, __name:=...) out of argv; what is left is ours.
  std::optional<ros_bridge::RosNode> rosNode;
  try {
    rosNode.emplace(argc, argv, "infosearch_ros_bridge");
  } catch (const std::exception& error) {
    std::cerr << "infosearch-ros-bridge: " << error.what() << "\n";
    return 1;
  }
  hardware::BridgeServerOptions serverOptions;
  std::filesystem::path bagFile;
  const std::vector<std::string> args(argv + 1, argv + argc);
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    const bool hasValue = i + 1 < args.size();
    if (arg == "--help" || arg == "-h") {
      std::cout << kUsage;
      return 0;
    } else if (arg == "--host" && hasValue) {
      serverOptions.host = args[++i];
    } else if (arg == "--port" && hasValue) {
      const int port = std::stoi(args[++i]);
      if (port < 0 || port > 65535) {
        std::cerr << "infosearch-ros-bridge: --port " << port << ": expected 0..65535\n";
        return 2;
      }
      serverOptions.port = static_cast<std::uint16_t>(port);
    } else if (arg == "--log" && hasValue) {
      serverOptions.commandLog = args[++i];
    } else if (arg == "--bag" && hasValue) {
      bagFile = args[++i];
    } else {
      std::cerr << "infosearch-ros-bridge: unknown argument \"" << arg << "\"\n" << kUsage;
      return 2;
    }
  }
  try {
    const auto config = ros_bridge::RosBridgeConfig::fromParameters(*rosNode);
    std::atomic<bool> robotLost{false};
    ros_bridge::RosRobotBackend backend(config, [&] { robotLost.store(true); });
    std::optional<ros_bridge::BagRecorder> bag;
    if (!bagFile.empty()) {
      using Topic = ros_bridge::RosGraph::Topic;
      const auto& graph = backend.graph();
      bag.emplace(bagFile, std::vector<std::string>{graph.name(Topic::Swing), graph.name(Topic::Reset),
                                                    graph.name(Topic::Result), graph.name(Topic::Estop),
                                                    graph.name(Topic::Frames)});
      // Serve only once rosbag listens, so that the first swing is in the bag too.
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
      while (graph.frameSubscribers() == 0) {
        if (std::chrono::steady_clock::now() >= deadline) throw std::runtime_error("--bag: rosbag did not subscribe");
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
      // "frames" is the last topic rosbag is given (BagRecorder), but each of its subscriptions connects on its own,
      // the robot's "result" among them: a moment's grace lets the others finish too (a first reset's result was
      // missing from the bag when the learner connected at once).
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
    hardware::BridgeServer server(backend, serverOptions);
    server.start();
    std::cout << server.port() << std::endl;
    std::cerr << "infosearch-ros-bridge: serving " << config.robot << " on " << serverOptions.host << ":"
              << server.port() << " (ROS master " << rosNode->masterUri() << ")\n";
    const timespec tick{0, 20'000'000};
    for (;;) {
      const int received = sigtimedwait(&signals, nullptr, &tick);
      if (received > 0) {
        std::cerr << "infosearch-ros-bridge: signal " << received << ", stopping\n";
        server.stop();
        if (bag) bag->stop();
        break;
      }
      if (robotLost.load()) {
        // Closing the learner's connection and the listener is the link loss docs/robot.md "Link loss" describes.
        // The request that found the robot gone holds its reply until the connections are closed (stop() closes
        // them first, then joins the backend's thread, which the release lets go).
        std::thread stopping([&] { server.stop(); });
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
        backend.releaseHeldCall();
        stopping.join();
        if (bag) bag->stop();
        return 3;
      }
    }
  } catch (const std::exception& error) {
    std::cerr << "infosearch-ros-bridge: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
