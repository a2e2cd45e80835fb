#include "outcome_map_content.h"

#include <QFuture>
#include <QThreadPool>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <cmath>

namespace infosearch::app {

namespace {
namespace omc {

// Cutting a running build short is worth it only while the view is fresh: under a stream of requests (training)
// each build must be allowed to finish, or the map would never update.
constexpr qint64 kFreshMs = 1000;

bool sameTarget(const core::Target& a, const core::Target& b) {
  return std::abs(a.angle - b.angle) <= 1e-9 && std::abs(a.distance - b.distance) <= 1e-9;
}

// The evaluation row of `target`: the same position in the test set when that row is for it, else the first row
// for the same target.
const core::TestRow* rowFor(const core::EvaluationSummary& evaluation, std::size_t i, const core::Target& target) {
  if (i < evaluation.rows.size() && sameTarget(evaluation.rows[i].target, target)) return &evaluation.rows[i];
  for (const core::TestRow& row : evaluation.rows) {
    if (sameTarget(row.target, target)) return &row;
  }
  return nullptr;
}

bool sameEvaluation(const std::optional<core::EvaluationSummary>& a, const std::optional<core::EvaluationSummary>& b) {
  if (a.has_value() != b.has_value()) return false;
  if (!a) return true;
  if (a->trial != b->trial || a->testSet != b->testSet || a->rows.size() != b->rows.size()) return false;
  for (std::size_t i = 0; i < a->rows.size(); ++i) {
    const core::TestRow &x = a->rows[i], &y = b->rows[i];
    if (!sameTarget(x.target, y.target) || x.failed != y.failed || x.status != y.status ||
        x.achievedAngle != y.achievedAngle || x.achievedDistance != y.achievedDistance)
      return false;
  }
  return true;
}

QString cmText(double v) {
  return std::isfinite(v) ? QString::number(v, 'f', 2) + QStringLiteral(" cm") : QStringLiteral("n/a");
}

}  // namespace omc
}  // namespace

widgets::OutcomeMapData OutcomeMapContent::build(const core::Snapshot& snapshot,
                                                 const core::EvaluationSummary* evaluation, const core::TestSet& tests,
                                                 std::optional<Shown> shown, const std::atomic<bool>* cancel,
                                                 int threads) {
  widgets::OutcomeMapData out;
  for (const core::TrialRecord& record : snapshot.trials) {
    if (record.outcome.isSuccess()) {
      out.successes.push_back({{record.outcome.angle, record.outcome.distance}, static_cast<int>(record.trial)});
    }
  }
  out.lastTrial = snapshot.trials.empty() ? 0 : static_cast<int>(snapshot.trials.back().trial);
  if (evaluation && evaluation->trial > snapshot.counted) evaluation = nullptr;  // a later state than the map's

  // The inverse model's inputs, exactly as invertSnapshot() builds them (snapshot.cpp), once for every target
  // rather than per call: two M-byte masks per target would be 280 MB of writes on a 10⁶ grid.
  const std::size_t m = snapshot.space ? snapshot.space->size() : 0;
  std::vector<unsigned char> failed(m, 0), succeeded(m, 0);
  for (const core::TrialRecord& record : snapshot.trials) {
    if (record.index >= m) continue;
    if (record.outcome.isFailure()) failed[record.index] = 1;
    if (record.outcome.isSuccess()) succeeded[record.index] = 1;
  }
  const core::InverseInputs inputs{snapshot.angle,
                                   snapshot.distance,
                                   snapshot.penalisation,
                                   snapshot.modelVariance,
                                   snapshot.config->kernel.signalVariance,
                                   failed,
                                   succeeded};
  const std::size_t count = tests.targets.size();
  std::vector<std::optional<core::InverseResult>> choices(count);
  const bool hasModel = m > 0 && snapshot.angle.size() == m && snapshot.distance.size() == m;
  auto invertRange = [&](std::size_t from, std::size_t to) {
    for (std::size_t i = from; i < to; ++i) {
      if (cancel && cancel->load(std::memory_order_relaxed)) return;
      choices[i] = core::invertModel(inputs, tests.targets[i], snapshot.config->inverse);
    }
  };
  if (hasModel && count > 0) {
    // Chunks on pool threads, the first on this one; a chunk not started when waited for is run by the waiter
    // (QFuture::waitForFinished), so this cannot deadlock even when every pool thread is busy.
    const std::size_t parts = std::clamp<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)), 1, count);
    std::vector<QFuture<void>> others;
    for (std::size_t k = 1; k < parts; ++k) {
      others.push_back(QtConcurrent::run(invertRange, k * count / parts, (k + 1) * count / parts));
    }
    invertRange(0, count / parts);
    for (QFuture<void>& f : others) f.waitForFinished();
  }

  std::size_t predicted = 0;
  for (std::size_t i = 0; i < count; ++i) {
    widgets::OutcomeMapTarget mark;
    mark.number = static_cast<int>(i + 1);
    mark.target = tests.targets[i];
    if (choices[i] && choices[i]->reachable) {
      mark.predicted = core::Target{choices[i]->predictedAngle, choices[i]->predictedDistance};
      ++predicted;
    }
    if (evaluation) {
      if (const core::TestRow* row = omc::rowFor(*evaluation, i, mark.target)) {
        mark.failed = row->failed;
        mark.status = QString::fromStdString(row->status);
        if (!row->failed) {
          mark.achieved = core::Target{row->achievedAngle, row->achievedDistance};
          mark.error = row->error;
        }
      }
    }
    out.targets.push_back(std::move(mark));
  }
  if (shown) out.current = currentOf(snapshot, *shown);

  out.title = QStringLiteral("outcome map · after trial %1").arg(snapshot.trials.size());
  // A scrub's preview has no model fields (slice_trail.h): its predictions come with the replayed state.
  QString subtitle =
      hasModel || m == 0
          ? QStringLiteral("%1 successes · %2 targets, %3 predicted")
                .arg(out.successes.size())
                .arg(count)
                .arg(predicted)
          : QStringLiteral("%1 successes · %2 targets, predicted once replayed").arg(out.successes.size()).arg(count);
  if (evaluation) {
    subtitle += QStringLiteral(" · test after %1: mean %2, %3 failed")
                    .arg(evaluation->trial)
                    .arg(omc::cmText(evaluation->meanError))
                    .arg(evaluation->failed);
  } else {
    subtitle += QStringLiteral(" · not evaluated yet");
  }
  out.subtitle = subtitle;
  return out;
}

const core::EvaluationSummary* OutcomeMapContent::latestEvaluation(
    const std::vector<core::EvaluationSummary>& evaluations, std::size_t counted, const std::string& testSet) {
  const core::EvaluationSummary* best = nullptr;
  for (const core::EvaluationSummary& e : evaluations) {
    if (e.trial > counted || !(e.testSet.empty() || e.testSet == testSet)) continue;
    if (!best || e.trial >= best->trial) best = &e;  // the later of two at one trial: the last logged
  }
  return best;
}

std::optional<widgets::OutcomeMapCurrent> OutcomeMapContent::currentOf(const core::Snapshot& snapshot,
                                                                       const Shown& shown) {
  const core::TrialRecord* record = nullptr;
  if (shown.trial >= 1 && shown.trial <= snapshot.trials.size() &&
      snapshot.trials[shown.trial - 1].trial == shown.trial) {
    record = &snapshot.trials[shown.trial - 1];
  } else {
    for (const core::TrialRecord& r : snapshot.trials) {
      if (r.trial == shown.trial) record = &r;
    }
  }
  if (!record) return std::nullopt;
  widgets::OutcomeMapCurrent current;
  current.trial = static_cast<int>(record->trial);
  if (record->outcome.isSuccess()) current.outcome = core::Target{record->outcome.angle, record->outcome.distance};
  current.target = shown.target;
  current.status = QString::fromStdString(record->outcome.status());
  return current;
}

OutcomeMapContent::OutcomeMapContent(widgets::OutcomeMapView* view, QObject* parent)
    : QObject(parent), m_view(view), m_threads(std::max(1, QThreadPool::globalInstance()->maxThreadCount())) {
  connect(&m_watcher, &QFutureWatcher<widgets::OutcomeMapData>::finished, this, &OutcomeMapContent::finished);
}

OutcomeMapContent::~OutcomeMapContent() {
  // The build holds its own copies of everything it reads; cut it short so that quitting does not wait for it.
  if (m_runningCancel) m_runningCancel->store(true);
  m_watcher.disconnect(this);
  m_watcher.waitForFinished();
}

void OutcomeMapContent::request(core::SnapshotPtr snapshot, const std::vector<core::EvaluationSummary>& evaluations,
                                std::shared_ptr<const core::TestSet> tests) {
  if (!snapshot || !snapshot->space || !snapshot->config) return;
  if (!tests) tests = std::make_shared<const core::TestSet>();
  std::optional<core::EvaluationSummary> evaluation;
  if (const core::EvaluationSummary* e = latestEvaluation(evaluations, snapshot->counted, tests->name)) evaluation = *e;
  const bool same =
      snapshot == m_latest.snapshot && tests == m_latest.tests && omc::sameEvaluation(evaluation, m_latest.evaluation);
  m_latest = Inputs{std::move(snapshot), std::move(evaluation), std::move(tests)};
  if (same && !busy() && m_shownSnapshot == m_latest.snapshot) {
    emit updated();
    return;
  }
  if (m_inFlight) {
    m_pending = true;  // latest wins: launched when the running one ends
    if (m_runningCancel && m_sinceShown.isValid() && m_sinceShown.elapsed() < omc::kFreshMs)
      m_runningCancel->store(true);
    return;
  }
  launch();
}

void OutcomeMapContent::setShown(std::optional<Shown> shown) {
  m_shown = std::move(shown);
  if (!m_view) return;
  if (m_shownSnapshot && m_shown) {
    m_view->setCurrent(currentOf(*m_shownSnapshot, *m_shown));
  } else {
    m_view->setCurrent(std::nullopt);
  }
}

void OutcomeMapContent::reset() {
  if (m_runningCancel) m_runningCancel->store(true);
  m_pending = false;
  m_latest = Inputs{};
  m_shownSnapshot.reset();
  m_shown.reset();
  m_sinceShown.invalidate();
  if (m_view) m_view->clear();
}

void OutcomeMapContent::launch() {
  m_pending = false;
  m_inFlight = true;
  m_running = m_latest.snapshot;
  m_runningCancel = std::make_shared<std::atomic<bool>>(false);
  m_watcher.setFuture(QtConcurrent::run([inputs = m_latest, cancel = m_runningCancel, threads = m_threads] {
    return build(*inputs.snapshot, inputs.evaluation ? &*inputs.evaluation : nullptr, *inputs.tests, std::nullopt,
                 cancel.get(), threads);
  }));
}

void OutcomeMapContent::finished() {
  m_inFlight = false;
  const bool cancelled = m_runningCancel && m_runningCancel->load();
  core::SnapshotPtr snapshot = std::move(m_running);
  m_runningCancel.reset();
  if (!cancelled && snapshot) {
    widgets::OutcomeMapData data = m_watcher.result();
    if (m_shown) data.current = currentOf(*snapshot, *m_shown);
    m_shownSnapshot = std::move(snapshot);
    if (m_view) m_view->setData(std::move(data));
    m_sinceShown.start();
  }
  if (m_pending && m_latest.snapshot) {
    launch();
    return;
  }
  if (!cancelled) emit updated();
}

}  // namespace infosearch::app
