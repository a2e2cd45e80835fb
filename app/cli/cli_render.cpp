// `render`: a logged trial's rollout, drawn offscreen from the top camera, as one PNG or a folder of frames.
#include "cli_error.h"
#include "cli_verbs.h"
#include "environment_flags.h"
#include "session_access.h"
#include "verb_parser.h"

#include "infosearch/sim/offscreen_renderer.h"
#include "infosearch/sim/striker_environment.h"

#include <QDir>
#include <filesystem>
#include <QImage>
#include <QTextStream>

namespace infosearch::app {

namespace {

QImage toQImage(const sim::RgbImage& image) {
  QImage out(image.pixels.data(), image.width, image.height, image.width * 3, QImage::Format_RGB888);
  return out.copy();  // own the pixels
}

void save(const QImage& image, const QString& path) {
  if (!image.save(path, "PNG")) throw UsageError("cannot write " + path.toStdString());
}

}  // namespace

int runRender(const QStringList& args) {
  VerbParser verb("render", "Render a logged trial's rollout offscreen (top camera).", "DIR");
  verb.addValue("trial", "Logged trial number (1-based, as in trials.jsonl).", "K");
  verb.addValue("png", "Write the trial's final frame as PNG.", "FILE");
  verb.addValue("frames", "Write every frame as DIR/frame_0000.png ...", "DIR");
  verb.addValue("width", "Image width (default 640, at most 1920).", "W", "640");
  verb.addValue("height", "Image height (default 480, at most 1440).", "H", "480");
  verb.addValue("stride", "Control steps between frames (default 5).", "N", "5");
  if (!verb.parse(args)) return kExitOk;
  core::Session session = openSession(verb.singlePositional("session directory"));
  const auto k = static_cast<std::size_t>(verb.integerValue("trial", 1));
  const auto& trials = session.loggedTrials();
  if (k > trials.size()) {
    throw UsageError("--trial " + std::to_string(k) + " but the session has " +
                     std::to_string(trials.size()) + " trials");
  }
  if (!verb.isSet("png") && !verb.isSet("frames")) throw UsageError("give --png FILE or --frames DIR");
  if (verb.isSet("png")) refuseSessionFile(session, verb.value("png"));
  if (verb.isSet("frames") && std::filesystem::weakly_canonical(verb.value("frames").toStdString()) ==
                                  std::filesystem::weakly_canonical(session.directory())) {
    throw UsageError("refusing to write frames into the session directory itself");
  }
  const int width = static_cast<int>(verb.integerValue("width", 1));
  const int height = static_cast<int>(verb.integerValue("height", 1));
  if (width > 1920 || height > 1440) throw UsageError("at most 1920x1440");
  const int stride = static_cast<int>(verb.integerValue("stride", 1));

  auto environment = createEnvironment(session.config(), session.directory());
  auto* striker = dynamic_cast<sim::StrikerEnvironment*>(environment.get());
  if (striker == nullptr) throw UsageError("environment '" + session.config().environment + "' has no scene");
  const core::TrialRecord& record = trials[k - 1];
  const sim::Rollout rollout = striker->rollout(record.params, std::nullopt, stride);
  sim::OffscreenRenderer renderer(striker->model(), width, height);
  const int camera = striker->spec().topCamera();
  QTextStream out(stdout);
  if (verb.isSet("png")) {
    save(toQImage(renderer.renderState(rollout.frames.back(), camera, width, height)), verb.value("png"));
    out << "render: trial " << k << " (" << QString::fromStdString(rollout.outcome.status()) << ") final frame -> "
        << verb.value("png") << '\n';
  }
  if (verb.isSet("frames")) {
    QDir dir(verb.value("frames"));
    if (!dir.exists() && !QDir().mkpath(dir.path())) throw UsageError("cannot create " + dir.path().toStdString());
    int n = 0;
    for (const sim::SimState& state : rollout.frames) {
      save(toQImage(renderer.renderState(state, camera, width, height)),
           dir.filePath(QString("frame_%1.png").arg(n++, 4, 10, QChar('0'))));
    }
    out << "render: trial " << k << " (" << QString::fromStdString(rollout.outcome.status()) << ") " << n
        << " frames -> " << dir.path() << '\n';
  }
  return kExitOk;
}

}  // namespace infosearch::app
