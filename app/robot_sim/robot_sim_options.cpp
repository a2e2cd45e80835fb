#include "robot_sim_options.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace infosearch::robot_sim {

namespace {

double number(const std::string& option, const std::string& text, double lo, double hi, const char* expected) {
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno != 0 || !std::isfinite(value) || value < lo ||
      value > hi) {
    throw RobotSimUsageError(option + " '" + text + "': expected " + expected);
  }
  return value;
}

int integer(const std::string& option, const std::string& text, long lo, long hi, const char* expected) {
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || errno != 0 || value < lo || value > hi) {
    throw RobotSimUsageError(option + " '" + text + "': expected " + expected);
  }
  return static_cast<int>(value);
}

}  // namespace

const char* RobotSimOptions::usage() {
  return "usage: infosearch-robot-sim [options]\n"
         "Serves the simulated bimanual robot over the robot protocol (docs/robot-protocol.md, docs/robot-sim.md).\n"
         "The first line on stdout is the port it listens on.\n"
         "  --host ADDR            address to listen on (default 127.0.0.1)\n"
         "  --port N               TCP port, 0 = any free one (default 0)\n"
         "  --log FILE             append the audit log to FILE (NDJSON: every request, reply, refusal, e-stop)\n"
         "  --model FILE           scene file (default robot-bimanual.xml in the model directory)\n"
         "  --frame WxH            camera frame size (default 1280x960)\n"
         "  --target THETA,L       show a green target disc at (THETA deg, L cm) about the puck's start\n"
         "  --puck-mass KG         physics variant: the puck's mass (default 0.17)\n"
         "  --floor-friction MU    physics variant: the floor's sliding friction (default 0.12)\n"
         "  --drop-at N            fault: drop the session's connection during the N-th execute (the robot stops)\n"
         "  --delay-ms D           fault: delay every reply but pongs and estopped by D ms\n"
         "  --garbage-at K         fault: send a line that is not JSON before the K-th reply\n"
         "  --corrupt-state-at K   fault: add 7 m to the left hand's x in the K-th state reply\n"
         "  --real-time            each swing (move and settling) takes its simulated duration in wall time\n"
         "  --markers Z            print the head camera's model and 20 floor markers at height Z m (JSON) and exit\n"
         "  --help                 this text\n";
}

RobotSimOptions RobotSimOptions::parse(const std::vector<std::string>& arguments) {
  RobotSimOptions o;
  for (size_t i = 0; i < arguments.size(); ++i) {
    const std::string& option = arguments[i];
    if (option == "--help" || option == "-h") {
      o.help = true;
      continue;
    }
    if (option == "--real-time") {
      o.realTime = true;
      continue;
    }
    if (option.rfind("--", 0) != 0) throw RobotSimUsageError("unexpected argument '" + option + "' (see --help)");
    if (i + 1 >= arguments.size()) throw RobotSimUsageError(option + ": a value is missing (see --help)");
    const std::string& value = arguments[++i];
    if (option == "--host") {
      if (value.empty()) throw RobotSimUsageError("--host '': expected an address");
      o.host = value;
    } else if (option == "--port") {
      o.port = static_cast<std::uint16_t>(integer(option, value, 0, 65535, "a port 0..65535"));
    } else if (option == "--log") {
      o.log = value;
    } else if (option == "--model") {
      o.model = value;
    } else if (option == "--frame") {
      const auto x = value.find('x');
      const char* expected = "WxH with 16..4096 pixels each way, e.g. 1280x960";
      if (x == std::string::npos) throw RobotSimUsageError("--frame '" + value + "': expected " + expected);
      try {
        o.frameWidth = integer(option, value.substr(0, x), 16, 4096, expected);
        o.frameHeight = integer(option, value.substr(x + 1), 16, 4096, expected);
      } catch (const RobotSimUsageError&) {
        throw RobotSimUsageError("--frame '" + value + "': expected " + expected);
      }
    } else if (option == "--target") {
      const auto comma = value.find(',');
      if (comma == std::string::npos) throw RobotSimUsageError("--target '" + value + "': expected THETA,L");
      const double big = std::numeric_limits<double>::max();
      o.target = core::Target{number(option, value.substr(0, comma), -360.0, 360.0, "THETA,L (degrees, cm)"),
                              number(option, value.substr(comma + 1), 0.0, big, "THETA,L (degrees, cm >= 0)")};
    } else if (option == "--markers") {
      o.markersPlane = number(option, value, 0.0, 1.0, "a height in m, 0..1");
    } else if (option == "--puck-mass") {
      o.physics.puckMass = number(option, value, 1e-3, 100.0, "a mass in kg, 0.001..100");
    } else if (option == "--floor-friction") {
      o.physics.floorFriction = number(option, value, 1e-3, 5.0, "a friction coefficient, 0.001..5");
    } else if (option == "--drop-at") {
      o.faults.dropDuringExecute = integer(option, value, 0, 1000000000, "a count >= 0 (0 = off)");
    } else if (option == "--delay-ms") {
      o.faults.replyDelay = std::chrono::milliseconds(integer(option, value, 0, 3600000, "milliseconds >= 0"));
    } else if (option == "--garbage-at") {
      o.faults.malformedBeforeReply = integer(option, value, 0, 1000000000, "a count >= 0 (0 = off)");
    } else if (option == "--corrupt-state-at") {
      o.faults.corruptStateAt = integer(option, value, 1, 1000000000, "a count >= 1");
    } else {
      throw RobotSimUsageError("unknown option '" + option + "' (see --help)");
    }
  }
  return o;
}

}  // namespace infosearch::robot_sim
