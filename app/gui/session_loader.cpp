#include "session_loader.h"

#include "infosearch/core/test_set.h"

#include <QStringList>

namespace infosearch::app {

QString SessionLoader::damage(const QString& directory) {
  const std::vector<std::string> found = core::Session::damage(directory.toStdString());
  if (found.empty()) return {};
  QStringList lines;
  for (const auto& line : found) lines << QString::fromStdString(line);
  return QString(
             "%1 was not opened and nothing in it was changed: %2. Repair keeps the damaged line as it is and "
             "appends a marker after it, so that it is skipped from then on (docs/sessions.md); every other "
             "line is kept.")
      .arg(directory, lines.join("; "));
}

SessionLoader::Loaded SessionLoader::open(const QString& directory, const MakeEnvironment& make) {
  core::Session session = core::Session::open(directory.toStdString());
  auto environment = make(session.config());
  return Loaded{std::move(session), nullptr, std::move(environment)};
}

std::unique_ptr<core::Learner> SessionLoader::rebuild(const core::Session& session, SnapshotHistory& history,
                                                      const Progress& progress,
                                                      const std::function<void(const core::Learner&)>& unkept) {
  const std::size_t total = session.loggedTrials().size();
  return session.replay(std::nullopt, [&](const core::Learner& learner) {
    // Asked first: at 10⁷ cells a snapshot's field copies cost more than the trial's replay, and a full history
    // would throw them away (docs/gui.md "Opening a large session").
    if (history.accepting(learner.space().size())) history.add(learner.snapshot());
    if (unkept && !history.at(learner.trials().size())) unkept(learner);
    if (progress) progress(learner.trials().size(), total);
  });
}

SessionLoader::Loaded SessionLoader::create(const QString& directory, const core::SessionConfig& requested,
                                            const MakeEnvironment& make) {
  core::SessionConfig config = requested;
  auto environment = make(config);
  config.space = environment->space();
  auto learner = std::make_unique<core::Learner>(config.space, config.learner);  // validates every option
  (void)core::TestSet::preset(config.testSet);
  core::Session session = core::Session::create(directory.toStdString(), config);
  return Loaded{std::move(session), std::move(learner), std::move(environment)};
}

std::filesystem::path SessionLoader::freshBeside(const std::filesystem::path& old) {
  for (int k = 2;; ++k) {
    std::filesystem::path fresh = old.parent_path() / (old.filename().string() + "-" + std::to_string(k));
    if (!std::filesystem::exists(fresh)) return fresh;
  }
}

}  // namespace infosearch::app
