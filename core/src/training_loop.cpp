#include "infosearch/core/training_loop.h"

#include <algorithm>
#include <stdexcept>

namespace infosearch::core {

namespace {

// The 1-based position in the log of the trial that made the count reach `counted` (unknown outcomes do not
// count, so positions and counts differ); 0 if the log never reaches it.
std::size_t loggedPositionOfCounted(const std::vector<TrialRecord>& trials, std::size_t counted) {
  std::size_t count = 0;
  for (std::size_t k = 0; k < trials.size(); ++k) {
    if (!trials[k].outcome.isUnknown() && ++count == counted) return k + 1;
  }
  return 0;
}

std::size_t countedIn(const std::vector<TrialRecord>& trials) {
  return static_cast<std::size_t>(
      std::count_if(trials.begin(), trials.end(), [](const TrialRecord& t) { return !t.outcome.isUnknown(); }));
}

bool isLogged(const Session& session, std::size_t trial) {
  const auto& logged = session.loggedEvaluations();
  return std::any_of(logged.begin(), logged.end(), [&](const EvaluationSummary& e) { return e.trial == trial; });
}

}  // namespace

std::string TrainingResult::describe() const {
  switch (end) {
    case End::StopRule:
      return stopReason ? toString(*stopReason) : "stopped";
    case End::Paused:
      return "paused";
    case End::StepLimit:
      return "step limit";
    case End::Aborted:
      return "aborted";
    case End::NoAnswers:
      return "no outcome in " + std::to_string(unknownsInARow) + " trials in a row (" + lastUnknownReason + ")";
    case End::Unavailable:
      return "robot unavailable (" + unavailableCode + "): " + unavailableMessage;
  }
  return "stopped";
}

std::vector<std::size_t> missingEvaluations(const Session& session) {
  std::vector<std::size_t> out;
  for (std::size_t trial : session.config().evalSchedule.dueUpTo(countedIn(session.loggedTrials()))) {
    if (!isLogged(session, trial)) out.push_back(trial);
  }
  return out;
}

TrainingLoop::TrainingLoop(Session& session, Learner& learner, Environment& environment)
    : m_session(session),
      m_learner(learner),
      m_environment(environment),
      m_tests(TestSet::preset(session.config().testSet)) {}

bool TrainingLoop::evaluateAndLog(const Learner& learner, const TrainingOptions& options, TrainingObserver* observer) {
  const EvaluationSummary summary = evaluate(learner, m_environment, m_tests, options.threads);
  if (m_environment.abortRequested()) return false;  // its test trials were cut short: not a result worth keeping
  // The observer hears the whole summary; the log keeps the rows only where the config asks for them.
  m_session.appendEvaluation(summary,
                             m_session.config().keepsEvaluationRows(summary.trial, learner.stopReason().has_value()));
  if (observer != nullptr) observer->evaluationRecorded(summary);
  return true;
}

bool TrainingLoop::makeUpEvaluations(const TrainingOptions& options, TrainingObserver* observer,
                                     const StopToken* stop) {
  const std::vector<std::size_t> missing = missingEvaluations(m_session);
  if (!missing.empty() && observer != nullptr) {
    std::string list;
    for (std::size_t trial : missing) list += (list.empty() ? "" : ", ") + std::to_string(trial);
    observer->message("making up " + std::to_string(missing.size()) + " missed evaluation" +
                      (missing.size() == 1 ? "" : "s") + " (after trial" + (missing.size() == 1 ? " " : "s ") + list +
                      ")");
  }
  for (std::size_t trial : missing) {
    if (stop != nullptr && stop->pauseRequested()) return true;  // the next run() goes on with the rest
    // A learner exactly as it was right after that counted trial: the same model an uninterrupted run evaluated.
    const std::unique_ptr<Learner> past = m_session.replay(loggedPositionOfCounted(m_session.loggedTrials(), trial));
    if (!evaluateAndLog(*past, options, observer)) return false;
  }
  m_madeUp = true;
  return true;
}

TrainingResult TrainingLoop::run(const TrainingOptions& options, TrainingObserver* observer, const StopToken* stop) {
  TrainingResult result;
  // A degenerate selection (no selection mass on untried points) is reported once per run, then only counted.
  bool degenerateReported = false;
  m_learner.setLogSink([&](const std::string& line) {
    if (degenerateReported || observer == nullptr) return;
    degenerateReported = true;
    observer->message(line + " (further occurrences are counted, not printed)");
  });
  const std::size_t degenerateBefore = m_learner.degenerateSelections();
  result.end = TrainingResult::End::StopRule;
  // No trial took place (EnvironmentUnavailable, core/environment.h): nothing is logged for that attempt, and an
  // evaluation it cut short is made up on resume, as after an abort.
  try {
    if (!m_madeUp && !makeUpEvaluations(options, observer, stop)) {
      result.end = TrainingResult::End::Aborted;
    } else if (!m_madeUp) {
      result.end = TrainingResult::End::Paused;
    }
    std::size_t unknownsInARow = 0;
    while (result.end == TrainingResult::End::StopRule && !m_learner.stopReason()) {
      if (stop != nullptr && stop->pauseRequested()) {
        result.end = TrainingResult::End::Paused;
        break;
      }
      if (options.maxSteps && result.steps >= *options.maxSteps) {
        result.end = TrainingResult::End::StepLimit;
        break;
      }
      const TrialRecord record = m_learner.step(m_environment);
      m_session.appendTrial(record);
      ++result.steps;
      if (observer != nullptr) observer->trialRecorded(record, m_learner);
      if (record.outcome.isUnknown() && record.outcome.reason == unknown::kAborted) {
        result.end = TrainingResult::End::Aborted;
        break;
      }
      unknownsInARow = record.outcome.isUnknown() ? unknownsInARow + 1 : 0;
      if (unknownsInARow >= options.maxConsecutiveUnknowns) {
        result.end = TrainingResult::End::NoAnswers;
        result.unknownsInARow = unknownsInARow;
        result.lastUnknownReason = record.outcome.reason;
        break;
      }
      if (!evaluateIfDue(record, options, observer)) {
        result.end = TrainingResult::End::Aborted;
        break;
      }
    }
  } catch (const EnvironmentUnavailable& error) {
    result.end = TrainingResult::End::Unavailable;
    result.unavailableCode = error.code();
    result.unavailableMessage = error.what();
  }
  m_learner.setLogSink({});
  result.degenerateSelections = m_learner.degenerateSelections() - degenerateBefore;
  fillCounts(result);
  return result;
}

bool TrainingLoop::evaluateIfDue(const TrialRecord& record, const TrainingOptions& options,
                                 TrainingObserver* observer) {
  const std::size_t counted = m_learner.countedTrials();
  if (record.outcome.isUnknown() || !m_session.config().evalSchedule.isDue(counted) || isLogged(m_session, counted)) {
    return true;
  }
  return evaluateAndLog(m_learner, options, observer);
}

void TrainingLoop::fillCounts(TrainingResult& result) const {
  result.stopReason = m_learner.stopReason();
  result.counted = m_learner.countedTrials();
  for (const auto& record : m_learner.trials()) {
    result.successes += record.outcome.isSuccess() ? 1 : 0;
    result.failures += record.outcome.isFailure() ? 1 : 0;
  }
}

TrainingResult TrainingLoop::runManualTrial(std::size_t index, const TrainingOptions& options,
                                            TrainingObserver* observer) {
  if (index >= m_learner.space().size()) throw std::invalid_argument("grid index out of range");
  TrainingResult result;
  result.end = TrainingResult::End::StepLimit;
  try {
    Outcome outcome = m_environment.execute(m_learner.space().values(index));
    outcome.extras[Session::kManualTrialExtra] = true;
    const TrialRecord record = m_learner.record(index, outcome);
    m_session.appendTrial(record);
    result.steps = 1;
    if (observer != nullptr) observer->trialRecorded(record, m_learner);
    if (!evaluateIfDue(record, options, observer)) {
      result.end = TrainingResult::End::Aborted;
    } else if (m_learner.stopReason()) {
      result.end = TrainingResult::End::StopRule;
    }
  } catch (const EnvironmentUnavailable& error) {
    result.end = TrainingResult::End::Unavailable;
    result.unavailableCode = error.code();
    result.unavailableMessage = error.what();
  }
  fillCounts(result);
  return result;
}

std::optional<EvaluationSummary> TrainingLoop::evaluateNow(const TrainingOptions& options, TrainingObserver* observer) {
  const EvaluationSummary summary = evaluate(m_learner, m_environment, m_tests, options.threads);
  if (m_environment.abortRequested()) return std::nullopt;  // cut short: not a result worth keeping
  if (!isLogged(m_session, summary.trial)) m_session.appendEvaluation(summary);
  if (observer != nullptr) observer->evaluationRecorded(summary);
  return summary;
}

}  // namespace infosearch::core
