// `estop`: stop the robot from outside the session, or release its e-stop (docs/robot-protocol.md "E-stop").
#include "cli_error.h"
#include "cli_verbs.h"
#include "verb_parser.h"

#include "infosearch/hardware/estop_client.h"
#include "infosearch/hardware/link_error.h"

#include <QTextStream>

#include <chrono>
#include <cstdint>

namespace infosearch::app {

int runEstop(const QStringList& args) {
  VerbParser verb("estop",
                  "E-stop the robot behind a bridge, on a connection of its own (works while another process's "
                  "session holds the robot), or with --release, release its e-stop. Exit 0 once the bridge "
                  "acknowledged, 1 when it could not be reached or refused.");
  verb.addValue("host", "The bridge's host (default 127.0.0.1).", "HOST", "127.0.0.1");
  verb.addValue("port", "The bridge's port.", "PORT");
  verb.addFlag("release", "Release the e-stop instead (needs the robot free: no session may hold it).");
  verb.addValue("timeout-ms", "How long to wait for the bridge's answer (default 2000).", "N", "2000");
  if (!verb.parse(args)) return kExitOk;
  const std::string host = verb.value("host").toStdString();
  if (host.empty()) throw UsageError("--host: expected a host name or address, got ''");
  const long long port = verb.integerValue("port", 1);
  if (port > 65535)
    throw UsageError("--port expects an integer in [1, 65535], got '" + verb.value("port").toStdString() + "'");
  const auto timeout = std::chrono::milliseconds(verb.integerValue("timeout-ms", 1));
  const std::string address = host + ":" + std::to_string(port);
  const bool release = verb.isSet("release");
  try {
    if (release) {
      hardware::releaseEmergencyStop(host, static_cast<std::uint16_t>(port), timeout);
    } else {
      hardware::sendEmergencyStop(host, static_cast<std::uint16_t>(port), timeout);
    }
  } catch (const hardware::LinkError& error) {
    QTextStream(stderr) << "infosearch-cli estop: " << (release ? "e-stop not released: " : "NOT e-stopped: ")
                        << error.what() << '\n';
    return kExitRuntime;
  }
  QTextStream(stdout) << (release ? "e-stop released " : "e-stopped ") << QString::fromStdString(address) << '\n';
  return kExitOk;
}

}  // namespace infosearch::app
