// The learning loop (learner.h, docs/method.md "One learning step").
#include "infosearch/core/learner.h"

#include "infosearch/core/grid_gp.h"
#include "infosearch/core/kernel.h"
#include "infosearch/core/learner_validation.h"
#include "infosearch/core/penalisation.h"
#include "infosearch/core/random_draw.h"
#include "infosearch/core/selection_function.h"
#include "infosearch/core/selection_novelty.h"
#include "infosearch/core/strategy.h"
#include "infosearch/core/strategy_factory.h"

#include "uncertainty_field.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace infosearch::core {

namespace {

// A uniformly random untried point: one draw over the `untried` points in index order.
std::size_t uniformUntried(std::span<const unsigned char> tried, std::size_t untried, Rng& rng) {
  std::size_t k = uniformIndex(rng, untried);
  for (std::size_t i = 0; i < tried.size(); ++i) {
    if (tried[i]) continue;
    if (k == 0) return i;
    --k;
  }
  throw std::logic_error("learner: untried count mismatch");
}

// Among the untried points with the smallest penalty, the highest uncertainty (seeded tie-break).
std::size_t leastPenalisedUntried(std::span<const double> penalty, std::span<const double> uncertainty,
                                  std::span<const unsigned char> tried, Rng& rng) {
  double lowest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < penalty.size(); ++i) {
    if (!tried[i]) lowest = std::min(lowest, penalty[i]);
  }
  std::vector<double> masked(uncertainty.begin(), uncertainty.end());
  for (std::size_t i = 0; i < masked.size(); ++i) {
    if (penalty[i] != lowest) masked[i] = -std::numeric_limits<double>::infinity();
  }
  return argMaxUntried(masked, tried, rng);
}

// Every option through the one validator (learner_validation.h): the option table's ranges and cross rules.
LearnerConfig validated(LearnerConfig config) {
  validateLearnerConfig(config);
  return config;
}

// The all-trials uncertainty GP's kernel: the task kernel, with its own σ_l² if one is set.
Kernel uncertaintyKernel(const LearnerConfig& config, std::size_t dimensions) {
  KernelConfig k = config.kernel;
  if (config.uncertaintyLengthscaleSq) k.lengthscaleSq = *config.uncertaintyLengthscaleSq;
  return Kernel(k, dimensions);
}

}  // namespace

struct Learner::State {
  State(ParameterSpace s, LearnerConfig c)
      : space(std::move(s)),
        config(validated(std::move(c))),
        kernel(config.kernel, space.dimensions()),
        taskModel(space, kernel, config.taskPriorMean == TaskPriorMean::Successes ? 3 : 2),
        strategy(makeStrategy(space, config)),
        rng(config.seed),
        tried(space.size(), 0),
        failed(space.size(), 0),
        succeeded(space.size(), 0) {
    if (config.uncertaintyInputs == UncertaintyInputs::AllTrials) {
      uncertaintyModel.emplace(space, uncertaintyKernel(config, space.dimensions()), 0);
    }
    if (strategy->usesPenalisation() || config.constrainBaselines) {
      penalisation.emplace(space, config.penalisation);
    }
    if (config.taskPriorMean == TaskPriorMean::Successes) {
      for (auto& field : priorMeanField) field.assign(space.size(), 0.0);
    }
    uncertainty.reset(uncertaintyVariance(), config.uncertaintyMeasure);
    meanUncertainty = uncertainty.mean();
    scores.resize(space.size());
    updateStopReason();
  }

  ParameterSpace space;
  LearnerConfig config;
  Kernel kernel;
  GridGp taskModel;                        // successes only; outputs θ, L (and 1, for TaskPriorMean::Successes)
  // TaskPriorMean::Successes: with the prior mean m the posterior mean is m·(1 − s(x)) + μ(x), where μ is the
  // zero-mean posterior and s(x) = k(x)ᵀ(K + σ²I)⁻¹1 is the posterior mean of the constant 1 (the third output).
  std::array<std::vector<double>, 2> priorMeanField;
  std::array<double, 2> outcomeSums{0.0, 0.0};
  std::optional<GridGp> uncertaintyModel;  // all trials; absent when the UIDF is the task model's own variance
  std::optional<Penalisation> penalisation;
  std::unique_ptr<Strategy> strategy;
  Rng rng;

  std::vector<TrialRecord> trials;
  std::vector<unsigned char> tried;
  std::vector<unsigned char> failed;     // tried and failed: never an inversion's answer (InverseConfig::excludeFailed)
  std::vector<unsigned char> succeeded;  // tried and succeeded (InverseConfig::trustSuccesses)
  std::size_t counted = 0;
  std::size_t successes = 0;
  std::size_t failures = 0;
  detail::UncertaintyField uncertainty;  // the UIDF as used for selection
  double meanUncertainty = 0.0;
  // Selection novelty (docs/method.md "Selection"): the outcomes successes achieved, and the factor from them,
  // recomputed after every success (the task model changes only then); empty while off or before any success.
  std::array<std::vector<double>, 2> achieved;
  std::vector<double> novelty;
  std::vector<double> scores;  // selectNext()'s buffer for the selection function, reused every trial
  // Whether `scores` (and `scoresMaximum`, their untried maximum) already hold the next selection function: written
  // by record() in the UIDF's refresh pass (refreshUncertainty()); false from the start of every counted record().
  bool scoresReady = false;
  UntriedMaximum scoresMaximum;
  std::vector<UntriedMaximum> blockMaxima;  // refreshUncertainty()'s per-block maxima
  // The UIDF's own untried maximum, for the degenerate fallback's arg-max (choose()): written in the same fused pass
  // when the selection just made was degenerate (the next one most likely is too); otherwise that arg-max scans.
  bool uncertaintyMaximumReady = false;
  UntriedMaximum uncertaintyMaximum;
  std::vector<UntriedMaximum> uncertaintyBlockMaxima;
  bool lastDegenerate = false;
  std::size_t degenerateCount = 0;
  // What the latest selectNext() drew from, until its trial is recorded: an unknown outcome (or a failed execute)
  // puts it back.
  struct Draw {
    Rng rng;
    std::size_t degenerateCount = 0;
    bool lastDegenerate = false;
    std::size_t picked = 0;
  };
  std::optional<Draw> pendingDraw;
  bool rewindOnUnknown = true;
  void undoDraw() {
    rng = pendingDraw->rng;
    degenerateCount = pendingDraw->degenerateCount;
    lastDegenerate = pendingDraw->lastDegenerate;
    pendingDraw.reset();
  }
  std::optional<StopReason> stopReason;
  std::function<void(const TrialRecord&)> observer;
  std::function<void(const std::string&)> log;

  // What the previous snapshot shared out, and whether each part changed since (see snapshot()).
  struct SnapshotCache {
    std::uint64_t sequence = 0;
    std::shared_ptr<const ParameterSpace> space;
    std::shared_ptr<const LearnerConfig> config;
    // (The penalty and the UIDF are not kept here: snapshots share the learner's own vectors, which copy on
    // write, and a reference kept here would force that copy even after every snapshot is gone.)
    SharedField angle, distance, variance;
    SharedArray<unsigned char> tried;
    bool taskStale = true, triedStale = true;
  };
  mutable SnapshotCache cache;

  // The task model's posterior mean of output o (0 angle, 1 distance) under the configured prior mean.
  std::span<const double> taskMean(std::size_t o) const {
    return config.taskPriorMean == TaskPriorMean::Successes ? std::span<const double>(priorMeanField[o])
                                                            : taskModel.mean(o);
  }

  void addSuccessToTaskModel(std::size_t index, double angle, double distance) {
    if (config.taskPriorMean == TaskPriorMean::Zero) {
      const std::array<double, 2> observed{angle, distance};
      taskModel.add(index, observed);
      return;
    }
    const std::array<double, 3> observed{angle, distance, 1.0};
    taskModel.add(index, observed);
    outcomeSums[0] += angle;
    outcomeSums[1] += distance;
    const std::span<const double> ones = taskModel.mean(2);
    for (std::size_t o = 0; o < 2; ++o) {
      const double prior = outcomeSums[o] / static_cast<double>(taskModel.size());
      const std::span<const double> mu = taskModel.mean(o);
      priorMeanField[o].resize(mu.size());
      for (std::size_t i = 0; i < mu.size(); ++i) priorMeanField[o][i] = prior * (1.0 - ones[i]) + mu[i];
    }
  }

  // After a success: the novelty factor from the task model's new predictions (informed search only; O(M × successes)).
  void refreshNovelty(double angle, double distance) {
    if (config.selectionNovelty.reading == SelectionNovelty::Off || config.strategy != StrategyKind::Informed) return;
    achieved[0].push_back(angle);
    achieved[1].push_back(distance);
    novelty.resize(space.size());
    const NoveltyInputs inputs{taskMean(0), taskMean(1), taskModel.variance(), config.kernel.signalVariance,
                               achieved[0], achieved[1]};
    fillNoveltyFactor(inputs, config.selectionNovelty.weight, novelty);
  }

  std::span<const double> uncertaintyVariance() const {
    return uncertaintyModel ? uncertaintyModel->variance() : taskModel.variance();
  }

  // The trial's penalisation bump, prepared by record(), added now unless the fused pass adds it.
  void applyPreparedBump() {
    if (!penalisation || !penalisation->hasPrepared()) return;
    penalisation->applyPrepared();
    penalisation->finishPrepared();
  }

  // After a trial's GP adds: the UIDF changed only where the GP it comes from changed.
  void refreshUncertainty(bool taskModelChanged) {
    const GridGp* source = uncertaintyModel ? &*uncertaintyModel : (taskModelChanged ? &taskModel : nullptr);
    if (source == nullptr) {
      applyPreparedBump();
      return;
    }
    if (!strategy->fillsScoreRanges() || !penalisation || !(novelty.empty() || novelty.size() == space.size()) ||
        !uncertainty.fusesBlocks(source->lastChangedRuns())) {
      applyPreparedBump();
      uncertainty.refresh(source->variance(), source->lastChangedRuns());
      meanUncertainty = uncertainty.mean();
      return;
    }
    // When the refresh is one pass over a large grid (a GP add on the recomputed path), the next selection
    // function and its untried maximum are written in that pass too, each block while its new values are in
    // cache: the penalty, the tried mask and the novelty factor are final by now (docs/method.md "Rows
    // recomputed instead of stored"). Each cell's score is the same product as fillScores()', and the blocks'
    // maxima merge in block order exactly as one scan's, so selectNext() picks what it would have.
    const std::size_t blocks = (space.size() + detail::UncertaintyField::kBlock - 1) / detail::UncertaintyField::kBlock;
    blockMaxima.resize(blocks);
    const bool withUncertaintyMaximum = lastDegenerate && config.degenerateFallback == DegenerateFallback::Uncertainty;
    if (withUncertaintyMaximum) uncertaintyBlockMaxima.resize(blocks);
    // The penalisation's bump too, block by block just before the block's scores read it (its separate pass read
    // and wrote the whole penalty once more): the same cells by the same operations (Penalisation, the same bits).
    const bool withBump = penalisation->hasPrepared();
    const auto fill = [this, withUncertaintyMaximum, withBump](std::size_t block, std::size_t begin, std::size_t end) {
      if (withBump) penalisation->applyPreparedRange(begin, end);
      // The context built here: the refresh may have replaced the UIDF's vector (copy on write) before the pass.
      const SelectionContext selection = context();
      strategy->fillScoreRange(selection, scores, begin, end, blockMaxima[block]);
      if (withUncertaintyMaximum) {
        uncertaintyBlockMaxima[block] = untriedMaximum(selection.uncertainty, tried, begin, end);
      }
    };
    if (uncertainty.refresh(source->variance(), source->lastChangedRuns(), fill)) {
      scoresMaximum = UntriedMaximum{};
      for (const UntriedMaximum& block : blockMaxima) mergeUntriedMaximum(scoresMaximum, block);
      scoresReady = true;
      if (withUncertaintyMaximum) {
        uncertaintyMaximum = UntriedMaximum{};
        for (const UntriedMaximum& block : uncertaintyBlockMaxima) mergeUntriedMaximum(uncertaintyMaximum, block);
        uncertaintyMaximumReady = true;
      }
      if (withBump) penalisation->finishPrepared();
    }
    applyPreparedBump();  // (only if the pass did not run after all)
    meanUncertainty = uncertainty.mean();
  }

  // The pick from the selection scores, or — when they have no mass on untried points (degenerate selection,
  // docs/method.md "Degenerate selection") — the configured fallback. Draws from `random` only. `uncertaintyKnown`:
  // the UIDF's untried maximum as it is now, when known (the fallback's arg-max then skips its scan, same pick).
  std::size_t choose(const SelectionContext& selection, std::span<const double> values, bool degenerate, Rng& random,
                     const UntriedMaximum* uncertaintyKnown = nullptr) const {
    if (!degenerate) return strategy->pick(selection, values, random);
    switch (config.degenerateFallback) {
      case DegenerateFallback::Uncertainty:
        break;
      case DegenerateFallback::Random:
        return uniformUntried(tried, space.size() - counted, random);
      case DegenerateFallback::LeastPenalised:
        if (penalisation) return leastPenalisedUntried(penalisation->penalty(), uncertainty.values(), tried, random);
        break;
    }
    return argMaxUntried(uncertainty.values(), tried, random, config.tieTolerance, 0, uncertaintyKnown);
  }

  SelectionContext context() const {
    return SelectionContext{space,
                            config.selection,
                            tried,
                            uncertainty.values(),
                            uncertaintyVariance(),
                            penalisation ? &*penalisation : nullptr,
                            config.tieTolerance,
                            novelty};
  }

  void updateStopReason() {
    if (counted >= config.stopping.maxTrials) {
      stopReason = StopReason::TrialBudget;
    } else if (config.stopping.meanUncertaintyBelow && meanUncertainty < *config.stopping.meanUncertaintyBelow) {
      stopReason = StopReason::UncertaintyThreshold;
    } else if (counted >= space.size()) {
      stopReason = StopReason::GridExhausted;
    }
  }
};

Learner::Learner(ParameterSpace space, LearnerConfig config)
    : m_state(std::make_unique<State>(std::move(space), std::move(config))) {}

Learner::~Learner() = default;

TrialRecord Learner::step(Environment& environment) {
  if (!(environment.space() == m_state->space)) {
    throw std::invalid_argument("learner: environment '" + environment.name() + "' has a different parameter space");
  }
  // If execute() throws, undo what selecting drew, so that a retry selects as a replay of the log would.
  State& s = *m_state;
  const std::size_t index = selectNext();
  Outcome outcome;
  try {
    outcome = environment.execute(s.space.values(index));
  } catch (...) {
    s.undoDraw();
    throw;
  }
  return record(index, outcome);
}

std::size_t Learner::selectNext() {
  State& s = *m_state;
  if (s.counted >= s.space.size()) throw std::logic_error("learner: every grid point has been tried");
  State::Draw draw{s.rng, s.degenerateCount, s.lastDegenerate, 0};
  // The scores and, where the strategy can, their untried maximum in the same pass (the arg-max then skips its
  // own pass over the grid, docs/method.md "Rows recomputed instead of stored").
  SelectionContext context = s.context();
  UntriedMaximum maximum;
  if (s.scoresReady) {
    maximum = s.scoresMaximum;
    context.scoresMaximum = &maximum;
  } else if (s.strategy->fillScoresAndMaximum(context, s.scores, maximum)) {
    context.scoresMaximum = &maximum;
  }
  // The untried maximum answers whether the selection has mass (the same answer as the scan): a positive finite one
  // is mass; one of 0 or below means no untried score is positive. Only +inf or no untried value at all leaves it
  // to the scan, which looks for a positive finite score.
  const UntriedMaximum* known = context.scoresMaximum;
  const bool decided = known != nullptr && known->count > 0 && known->best < std::numeric_limits<double>::infinity();
  s.lastDegenerate = decided ? !(known->best > 0.0) : !hasUntriedMass(s.scores, s.tried);
  if (s.lastDegenerate) {
    ++s.degenerateCount;
    if (s.log) {
      s.log("degenerate selection before trial " + std::to_string(s.trials.size() + 1) +
            ": falling back to the highest uncertainty among untried points");
    }
  }
  draw.picked =
      s.choose(context, s.scores, s.lastDegenerate, s.rng, s.uncertaintyMaximumReady ? &s.uncertaintyMaximum : nullptr);
  s.pendingDraw = draw;
  return draw.picked;
}

void Learner::setRewindOnUnknown(bool rewind) { m_state->rewindOnUnknown = rewind; }

const TrialRecord& Learner::record(std::size_t index, const Outcome& outcome) {
  State& s = *m_state;
  if (index >= s.space.size()) {
    throw std::invalid_argument("learner: grid index " + std::to_string(index) + " out of range (grid has " +
                                std::to_string(s.space.size()) + " points)");
  }
  if (s.tried[index]) {
    throw std::invalid_argument("learner: grid point " + std::to_string(index) + " was already tried");
  }
  if (outcome.isSuccess() && !(std::isfinite(outcome.angle) && std::isfinite(outcome.distance))) {
    throw std::invalid_argument("learner: a success needs a finite angle and distance (grid point " +
                                std::to_string(index) + ")");
  }
  s.trials.push_back(TrialRecord{s.trials.size() + 1, index, s.space.values(index), outcome});
  if (outcome.isUnknown() && s.rewindOnUnknown && s.pendingDraw && s.pendingDraw->picked == index) s.undoDraw();
  s.pendingDraw.reset();
  if (!outcome.isUnknown()) {
    s.scoresReady = false;  // everything the scores depend on changes below
    s.uncertaintyMaximumReady = false;
    const double before = s.meanUncertainty;
    s.tried[index] = 1;
    ++s.counted;
    if (outcome.isSuccess()) {
      ++s.successes;
      s.succeeded[index] = 1;
      s.addSuccessToTaskModel(index, outcome.angle, outcome.distance);
      s.refreshNovelty(outcome.angle, outcome.distance);
      if (s.penalisation) s.penalisation->prepareSuccess(index);
    } else {
      ++s.failures;
      s.failed[index] = 1;
      if (s.penalisation) s.penalisation->prepareFailure(index);
    }
    // The bump is added in refreshUncertainty(): the GP adds below do not read the penalty.
    if (s.uncertaintyModel) s.uncertaintyModel->add(index, std::span<const double>{});
    s.refreshUncertainty(outcome.isSuccess());
    s.strategy->observe(TrialFeedback{index, outcome.isFailure(), before, s.meanUncertainty, outcome.isSuccess(),
                                      outcome.isSuccess() ? outcome.angle : 0.0,
                                      outcome.isSuccess() ? outcome.distance : 0.0});
    s.updateStopReason();
    s.cache.triedStale = true;
    s.cache.taskStale = s.cache.taskStale || outcome.isSuccess();
  }
  if (s.observer) s.observer(s.trials.back());
  return s.trials.back();
}

std::optional<StopReason> Learner::stopReason() const {
  return m_state->stopReason;
}

void Learner::setStopping(StoppingConfig stopping) {
  m_state->config.stopping = std::move(stopping);
  m_state->cache.config.reset();
  m_state->stopReason.reset();
  m_state->updateStopReason();
}
const std::vector<TrialRecord>& Learner::trials() const {
  return m_state->trials;
}
std::size_t Learner::countedTrials() const {
  return m_state->counted;
}
const ParameterSpace& Learner::space() const {
  return m_state->space;
}
const LearnerConfig& Learner::config() const {
  return m_state->config;
}
double Learner::meanUncertainty() const {
  return m_state->meanUncertainty;
}
std::size_t Learner::degenerateSelections() const {
  return m_state->degenerateCount;
}
bool Learner::lastSelectionDegenerate() const {
  return m_state->lastDegenerate;
}
void Learner::setObserver(std::function<void(const TrialRecord&)> observer) {
  m_state->observer = std::move(observer);
}
void Learner::setLogSink(std::function<void(const std::string&)> sink) {
  m_state->log = std::move(sink);
}

std::optional<std::span<const double>> Learner::penalty() const {
  if (!m_state->penalisation) return std::nullopt;
  return m_state->penalisation->penalty();
}

SnapshotPtr Learner::snapshot() const {
  const State& s = *m_state;
  State::SnapshotCache& c = s.cache;
  const std::size_t m = s.space.size();
  const auto copy = [](std::span<const double> values) {
    return SharedField(std::vector<double>(values.begin(), values.end()));
  };
  if (!c.space) c.space = std::make_shared<const ParameterSpace>(s.space);
  if (!c.config) c.config = std::make_shared<const LearnerConfig>(s.config);
  if (c.taskStale) {
    c.angle = copy(s.taskMean(0));
    c.distance = copy(s.taskMean(1));
    c.variance = copy(s.taskModel.variance());
  }
  if (c.triedStale) {
    // Lazy: one byte flips per trial, so the snapshot keeps the counted trials' indices (O(N)) and builds the
    // mask of M bytes only when someone reads it (docs/method.md "Rows recomputed instead of stored").
    std::vector<std::size_t> indices;
    indices.reserve(s.counted);
    for (const TrialRecord& record : s.trials) {
      if (!record.outcome.isUnknown()) indices.push_back(record.index);
    }
    c.tried = SharedArray<unsigned char>::lazy(m, [m, indices = std::move(indices)] {
      std::vector<unsigned char> mask(m, 0);
      for (const std::size_t index : indices) mask[index] = 1;
      return mask;
    });
  }
  c.taskStale = c.triedStale = false;

  // The selection function the next selectNext() would use, and the point it would pick: computing scores draws
  // nothing from the RNG, and the pick is made with a copy of it, so the learner's sequence is untouched. The pick
  // needs the raw scores now (the strategy's state moves on); their normalisation over the untried points, an
  // O(M) pass and a second grid-sized vector, waits for a reader (normaliseOverUntried, the same bits as before).
  SharedField selection;
  std::optional<std::size_t> nextPick;
  if (s.counted < m) {
    SelectionContext context = s.context();
    auto scores = std::make_shared<std::vector<double>>(m);
    UntriedMaximum maximum;
    if (s.strategy->fillScoresAndMaximum(context, *scores, maximum)) context.scoresMaximum = &maximum;
    if (!s.stopReason) {
      Rng rng = s.rng;
      nextPick = s.choose(context, *scores, !hasUntriedMass(*scores, s.tried), rng);
    }
    selection = SharedField::lazy(m, [scores = std::shared_ptr<const std::vector<double>>(std::move(scores)),
                                      tried = c.tried] { return normaliseOverUntried(*scores, tried); });
  } else {
    selection = SharedField::lazy(m, [m] { return std::vector<double>(m, 0.0); });
  }
  auto snapshot = std::make_shared<Snapshot>();
  snapshot->sequence = ++c.sequence;
  snapshot->space = c.space;
  snapshot->config = c.config;
  snapshot->trials = s.trials;
  snapshot->counted = s.counted;
  snapshot->successes = s.successes;
  snapshot->failures = s.failures;
  if (!s.trials.empty()) snapshot->lastIndex = s.trials.back().index;
  snapshot->nextPick = nextPick;
  snapshot->penalisation = s.penalisation ? SharedField(s.penalisation->sharedPenalty()) : SharedField();
  snapshot->uncertainty = SharedField(s.uncertainty.shared());
  snapshot->selection = std::move(selection);
  snapshot->angle = c.angle;
  snapshot->distance = c.distance;
  snapshot->modelVariance = c.variance;
  snapshot->tried = c.tried;
  snapshot->meanUncertainty = s.meanUncertainty;
  snapshot->selectionDegenerate = s.lastDegenerate;
  snapshot->stopReason = s.stopReason;
  return snapshot;
}

bool Learner::sampleField(GridFunction function, std::span<const std::size_t> cells, std::span<double> out) const {
  const State& s = *m_state;
  const std::size_t m = s.space.size();
  if (out.size() != cells.size()) throw std::invalid_argument("learner: sampleField needs one value per cell");
  for (const std::size_t cell : cells) {
    if (cell >= m)
      throw std::invalid_argument("learner: sampleField cell " + std::to_string(cell) + " is off the grid");
  }
  const auto gather = [&](std::span<const double> field) {
    for (std::size_t i = 0; i < cells.size(); ++i) out[i] = field[cells[i]];
    return true;
  };
  switch (function) {
    case GridFunction::Penalisation:
      return s.penalisation ? gather(s.penalisation->penalty()) : false;
    case GridFunction::Uncertainty:
      return gather(s.uncertainty.values());
    case GridFunction::Angle:
      return gather(s.taskMean(0));
    case GridFunction::Distance:
      return gather(s.taskMean(1));
    case GridFunction::ModelVariance:
      return gather(s.taskModel.variance());
    case GridFunction::Selection:
      break;
  }
  std::fill(out.begin(), out.end(), 0.0);
  if (s.counted >= m) return true;
  // snapshot()'s selection: the next selectNext()'s scores over their untried sum (normaliseOverUntried, cell by cell).
  std::vector<double> fresh;
  std::span<const double> scores = s.scores;
  if (!s.scoresReady) {
    fresh.resize(m);
    UntriedMaximum unused;
    (void)s.strategy->fillScoresAndMaximum(s.context(), fresh, unused);
    scores = fresh;
  }
  const double mass = untriedMass(scores, s.tried);
  if (!(mass > 0.0) || !std::isfinite(mass)) return true;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const double v = scores[cells[i]];
    if (!s.tried[cells[i]] && std::isfinite(v) && v > 0.0) out[i] = v / mass;
  }
  return true;
}

std::optional<std::size_t> Learner::nextPick() const {
  const State& s = *m_state;
  const std::size_t m = s.space.size();
  if (s.counted >= m || s.stopReason) return std::nullopt;
  SelectionContext context = s.context();
  UntriedMaximum maximum;
  std::vector<double> fresh;
  std::span<const double> scores = s.scores;
  if (s.scoresReady) {
    maximum = s.scoresMaximum;
    context.scoresMaximum = &maximum;
  } else {
    fresh.resize(m);
    if (s.strategy->fillScoresAndMaximum(context, fresh, maximum)) context.scoresMaximum = &maximum;
    scores = fresh;
  }
  Rng rng = s.rng;  // a copy: the learner's sequence is untouched, as in snapshot()
  return s.choose(context, scores, !hasUntriedMass(scores, s.tried), rng);
}

InverseResult Learner::invert(const Target& target) const {
  const State& s = *m_state;
  const std::span<const double> penalty = s.penalisation ? s.penalisation->penalty() : std::span<const double>{};
  const InverseInputs inputs{s.taskMean(0), s.taskMean(1), penalty, s.taskModel.variance(),
                             s.config.kernel.signalVariance, s.failed, s.succeeded};
  return invertModel(inputs, target, s.config.inverse);
}

}  // namespace infosearch::core
