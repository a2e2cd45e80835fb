// infosearch-cli: the headless command line of Informed Search Studio. A thin dispatcher over the verbs.
#include "cli_error.h"
#include "cli_verbs.h"

#include "infosearch/core/invalid_option.h"

#include <QApplication>
#include <QCoreApplication>
#include <QTextStream>

#include <sys/stat.h>
#include <unistd.h>

#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <string_view>

namespace {

const char* kUsage =
    "usage: infosearch-cli <verb> [options]   (infosearch-cli <verb> --help for each verb)\n"
    "verbs:\n"
    "  envs | strategies | presets       what exists\n"
    "  train                              create a session and learn\n"
    "  resume DIR                         continue a session\n"
    "  evaluate DIR                       test-set error of a session's model\n"
    "  test-target DIR                    hit one target with the learned model\n"
    "  transfer SRC                       replay successful trials in another environment\n"
    "  export DIR                         grid functions or learning curves as CSV, PNG or SVG\n"
    "  render DIR                         a trial's rollout as PNG / frames\n"
    "  run-trial                          execute trials from the command line or stdin (JSON out)\n"
    "  tabulate                           every grid cell's outcome, once, for sweeps and floors\n"
    "  sweep                              a grid of runs (strategies, kernels, ..., seeds), resumable\n"
    "  sweep-run DIR                      run or resume one run of a sweep\n"
    "  sweep-summary DIR                  (re)write a sweep's summary.csv\n"
    "  report DIR                         a sweep's figures, results table and chosen settings\n"
    "  calibrate                          a camera's floor calibration from image <-> floor points\n"
    "  track                              the puck and target in a camera image, on the floor, in (theta, L)\n"
    "  estop --port P [--host H]          e-stop a robot's bridge from outside the session; --release releases it\n"
    "exit status: 0 done, 1 runtime error, 2 bad usage or input, 3 the robot is unreachable or e-stopped\n"
    "(train / resume: the session is intact; release the e-stop or restart the bridge, then `resume DIR`)\n";

// `export` and `report` draw widgets (heat-map panels, charts) into PNG/SVG, which needs a QApplication; they run on
// the offscreen platform unless QT_QPA_PLATFORM says otherwise. Every other verb keeps the cheap QCoreApplication
// (no platform plugin, no fonts), and `render` draws with MuJoCo on EGL, not through Qt.
std::unique_ptr<QCoreApplication> makeApplication(int& argc, char** argv) {
  if (argc > 1 && (std::string_view(argv[1]) == "export" || std::string_view(argv[1]) == "report")) {
    if (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    // Without a login session Qt Gui warns on stderr that XDG_RUNTIME_DIR is unset, which would break the
    // one-line error contract: give it a private one.
    if (qEnvironmentVariableIsEmpty("XDG_RUNTIME_DIR")) {
      const std::string dir = "/tmp/infosearch-runtime-" + std::to_string(::getuid());
      ::mkdir(dir.c_str(), 0700);
      qputenv("XDG_RUNTIME_DIR", QByteArray::fromStdString(dir));
    }
    return std::make_unique<QApplication>(argc, argv);
  }
  return std::make_unique<QCoreApplication>(argc, argv);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace infosearch::app;
  const std::unique_ptr<QCoreApplication> app = makeApplication(argc, argv);
  QCoreApplication::setApplicationName("infosearch-cli");
  QCoreApplication::setApplicationVersion(INFOSEARCH_VERSION);
  const QStringList args = QCoreApplication::arguments();
  const QString verb = args.size() > 1 ? args.at(1) : QString();
  const std::map<QString, std::function<int(const QStringList&)>> verbs = {
      {"envs", runEnvs},
      {"strategies", runStrategies},
      {"presets", runPresets},
      {"train", runTrain},
      {"resume", runResume},
      {"evaluate", runEvaluate},
      {"test-target", runTestTarget},
      {"transfer", runTransfer},
      {"export", runExport},
      {"render", runRender},
      {"run-trial", runRunTrial},
      {"tabulate", runTabulate},
      {"sweep", runSweep},
      {"sweep-run", runSweepRun},
      {"sweep-summary", runSweepSummary},
      {"report", runReport},
      {"calibrate", runCalibrate},
      {"track", runTrack},
      {"estop", runEstop},
  };
  QTextStream err(stderr);
  if (verb == "--help" || verb == "-h" || verb == "help") {
    QTextStream(stdout) << kUsage;
    return kExitOk;
  }
  if (verb == "--version") {
    QTextStream(stdout) << "infosearch-cli " << INFOSEARCH_VERSION << '\n';
    return kExitOk;
  }
  const auto found = verbs.find(verb);
  if (found == verbs.end()) {
    err << (verb.isEmpty() ? QString("infosearch-cli: no verb given\n") : "infosearch-cli: unknown verb '" + verb + "'\n")
        << kUsage;
    return kExitUsage;
  }
  try {
    return found->second(args.mid(2));
  } catch (const UsageError& error) {
    err << "infosearch-cli " << verb << ": " << error.what() << '\n';
    return kExitUsage;
  } catch (const infosearch::core::InvalidOption& error) {
    // A learner option out of range, from any verb: bad input, so the usage status (core/invalid_option.h).
    err << "infosearch-cli " << verb << ": " << error.what() << '\n';
    return kExitUsage;
  } catch (const std::exception& error) {
    err << "infosearch-cli " << verb << ": error: " << error.what() << '\n';
    return kExitRuntime;
  }
}
