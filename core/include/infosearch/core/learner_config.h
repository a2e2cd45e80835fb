// Every choice of the method as a plain runtime option (docs/method.md "Profiles"), with its default beside it. A
// session stores the whole struct, so results made with different readings can be compared side by side.
//
// forProfile(Reference) is the default: what the reference implementation does (the presets were tuned with it).
// forProfile(Paper) applies the paper's text wherever it differs; forProfile(Studio) the readings this project's
// study found best. Individual fields may then be overridden.
#pragma once

#include "infosearch/core/kernel.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace infosearch::core {

// reference: the reference implementation; paper: the paper's text where it differs; studio: the reading this
// project's study found best (docs/method.md "Profiles", docs/RESULTS.md).
enum class Profile { Reference, Paper, Studio };

// GoalBabbling: random-goal exploration in the outcome space (docs/method.md "Baselines").
enum class StrategyKind { Informed, Random, Uncertainty, Entropy, Bo, GoalBabbling };

// arg-max with a seeded random tie-break (reference, default), or sampling from the selection function (paper).
enum class SelectionRule { ArgMax, Sample };

// Failure-bump covariance Σ = cov·diag(s) (docs/method.md "Penalisation"). Reference: s_d = 1 + (f_d − min f)/max f
// (wider along repeating dimensions). Paper: s_d = 1 / (1 + (f_d − min f)/max f) (narrower).
enum class FailureShape { Reference, Paper };

// Per-dimension failure counters: Algorithm 1 decrements a success's values (floored at 0; paper), or recount
// over failed trials only (reference).
enum class CounterRule { DecrementOnSuccess, FailuresOnly };

// Which trials train the uncertainty GP (docs/method.md "Model uncertainty"): all trials (default) or successes only.
enum class UncertaintyInputs { AllTrials, SuccessesOnly };

// The uncertainty value used: the posterior standard deviation (reference, default) or the variance (eq. 2).
enum class UncertaintyMeasure { StandardDeviation, Variance };

// Modified BO acquisition (docs/method.md "Baselines"): the well-defined version (default) or the reference's
// degenerate one.
enum class BoReading { Standard, Reference };

// The unit `cov` is given in (docs/method.md "Penalisation"): raw parameter units² (reference), or per dimension
// a fraction of (range_d)² or of (grid step_d)², so one value means the same width on any grid.
enum class CovUnit { Raw, Range, Cells };

// What selection does when the selection function has no mass on untried points (docs/method.md "Degenerate
// selection"): the highest uncertainty (the default), a uniformly random untried point (what the reference
// implementation does), or the least-penalised untried point (ties by the highest uncertainty).
enum class DegenerateFallback { Uncertainty, Random, LeastPenalised };
// The task models' prior mean (docs/method.md "Task model"): 0 (the reference), or the mean of the successful
// outcomes so far, which keeps predictions between sparse successes from shrinking towards 0°, 0 cm.
enum class TaskPriorMean { Zero, Successes };
// What the inverse model minimises between a cell's predicted outcome and the target (docs/method.md "Inverting the
// model"): the paper's weighted sqrt((1 − δ)Δθ² + δΔL²) of degrees and cm, or the distance in cm between the
// predicted and the target puck position — the test error itself.
enum class InverseCriterion { Weighted, Euclidean };
// A factor on informed search's selection function (docs/method.md "Selection"): none (default), or how far a cell's
// predicted outcome lies from the outcomes successes achieved, weighted by the task model's confidence there.
enum class SelectionNovelty { Off, PredictedOutcome };

struct PenalisationConfig {
  double cov = 10.0;                   // the PIDF covariance coefficient, in covUnit
  double successCovScale = 0.5;        // success bumps use successCovScale·cov·I (reference 0.5, paper 1.0)
  FailureShape failureShape = FailureShape::Reference;
  CounterRule counterRule = CounterRule::FailuresOnly;
  CovUnit covUnit = CovUnit::Raw;
  // Where P starts: max(1/M, initialPenalty). 0 is the reference's 1/M (every untried point as good as any);
  // near 1 an untried point counts as failing until a success's bump says otherwise (docs/method.md
  // "Penalisation").
  double initialPenalty = 0.0;
};

struct InverseConfig {
  double delta = 0.5;          // weight of distance vs angle in the model error
  double epsilon = 0.1;        // initial penalty threshold: candidates need penalty < ε
  double epsilonStep = 0.05;   // relaxation step when nothing qualifies
  double epsilonMax = 1.0;     // beyond this the target is unreachable (1.0 = unconstrained)
  // Candidates need a task-model variance below maxVarianceRatio·σ_f²: a cell the models know nothing about
  // predicts the prior (0°, 0 cm), which is no prediction at all. 1 admits every cell (no variance rule).
  double maxVarianceRatio = 0.5;
  bool excludeFailed = true;   // never choose a cell already tried and failed
  // A cell tried and succeeded qualifies whatever its penalty: the log says it works, and failure bumps around it
  // must not hide it. Off: the penalty threshold applies to it as to any cell (the reference's reading).
  bool trustSuccesses = false;
  InverseCriterion criterion = InverseCriterion::Weighted;
  // At test time, invert a GP over the successes' puck positions whose hyperparameters are fitted by ML-II instead
  // of the task models, choosing the cell of lowest posterior expected squared error (docs/method.md "Inverting
  // the model", fitted_inversion.h). Off: the task models, as above.
  bool fitted = false;
  double fittedRisk = 1.0;  // κ ≥ 0: the weight of the fitted model's predictive variance in the expected error
  // z ≥ 0: an untried cell qualifies only if a GP of the success indicator (+1/−1, all tried cells, fitted by ML-II)
  // predicts success by at least z posterior standard deviations; 0 leaves that check out.
  double fittedFeasibility = 2.0;
  // An untried cell qualifies only if its predicted puck position lies inside the convex hull of the achieved ones
  // (the model interpolates between successes, never beyond them).
  bool fittedInterpolate = true;
};

// The goal-babbling baseline (docs/method.md "Baselines"): random goals in the box of the outcomes achieved so far,
// reached by perturbing the parameters of the success nearest the goal.
struct GoalBabblingConfig {
  double perturbation = 0.05;  // σ_d of the Gaussian perturbation as a fraction of dimension d's range
  double goalMargin = 0.1;     // each side of the goal box extends by this fraction of the achieved extent
  // Uniformly random untried cells until this many trials are counted and at least one succeeded (0 and 1 both
  // mean: until the first success).
  std::size_t bootstrap = 1;
};

// The novelty factor 1 + w·c(x)·n(x)/max n (docs/method.md "Selection"); off leaves the scores bit-identical.
struct SelectionNoveltyConfig {
  SelectionNovelty reading = SelectionNovelty::Off;
  double weight = 1.0;  // w ≥ 0
};

// Goal-directed steps in informed search's selection (docs/method.md "Selection"): on every `every`-th counted
// trial, once a trial has succeeded, a random goal is drawn in the achieved outcomes' box (goal babbling's box and
// margin, GoalBabblingConfig::goalMargin), and the pick is the arg-max of the selection function times a Gaussian of
// width `width` (a fraction of each dimension's range) around the success nearest that goal. 0: never (default;
// the picks stay bit-identical).
struct GoalDirectedConfig {
  std::size_t every = 0;
  double width = 0.1;  // > 0
};

// Informed search's outcome-density damping (docs/method.md "Outcome-density damping"): the selection divided by
// 1 + weight × the outcome-space crowding of the successes near each cell.
struct OutcomeDensityConfig {
  double weight = 0.0;     // β ≥ 0: the factor is 1 / (1 + β·D(x)); 0: off (default; scores stay bit-identical)
  double bandwidth = 3.0;  // h > 0, cm: two achieved puck positions h apart count exp(−½) towards each other's crowding
  double width = 0.15;     // w > 0: the Gaussian around each success in parameter space, a fraction of each range
};

struct StoppingConfig {
  std::size_t maxTrials = 150;                     // counted trials (unknown outcomes do not count)
  std::optional<double> meanUncertaintyBelow;      // stop when mean uncertainty falls below this
};

struct LearnerConfig {
  Profile profile = Profile::Reference;
  StrategyKind strategy = StrategyKind::Informed;
  SelectionRule selection = SelectionRule::ArgMax;
  // Arg-max picks: untried points within this fraction of the maximum count as tied (one seeded uniform draw).
  // 0 is the exact arg-max. A flat uncertainty differs in its last digits, and those favour the grid's corners
  // (docs/method.md "Selection").
  double tieTolerance = 0.0;
  KernelConfig kernel;
  PenalisationConfig penalisation;
  UncertaintyInputs uncertaintyInputs = UncertaintyInputs::AllTrials;
  UncertaintyMeasure uncertaintyMeasure = UncertaintyMeasure::StandardDeviation;
  // The all-trials uncertainty GP's own σ_l² (unset: the task kernel's), so the uncertainty can reach across
  // grid cells while the task models stay local (docs/method.md "Model uncertainty").
  std::optional<double> uncertaintyLengthscaleSq;
  bool constrainBaselines = false;   // keep a penalisation for baselines too (test-time constraint only)
  BoReading boReading = BoReading::Standard;
  DegenerateFallback degenerateFallback = DegenerateFallback::Uncertainty;
  TaskPriorMean taskPriorMean = TaskPriorMean::Zero;
  double boUndecidedBand = 0.1;      // b: add σ_F where |μ_F − 0.5| < b
  GoalBabblingConfig goalBabbling;
  SelectionNoveltyConfig selectionNovelty;
  GoalDirectedConfig goalDirected;
  OutcomeDensityConfig outcomeDensity;
  InverseConfig inverse;
  StoppingConfig stopping;
  std::uint64_t seed = 1;

  // All options set as the profile says (stopping and seed keep their defaults; kernel and cov too, except under
  // studio, whose cov is in another unit).
  static LearnerConfig forProfile(Profile profile);
};

// Names used in config.json and on the command line: "reference"/"paper", "informed"/"random"/"uncertainty"/
// "entropy"/"bo"/"goal-babbling", "argmax"/"sample", ... fromString functions throw std::invalid_argument naming the
// value and the accepted names.
std::string toString(Profile value);
std::string toString(StrategyKind value);
std::string toString(SelectionRule value);
std::string toString(FailureShape value);
std::string toString(CounterRule value);
std::string toString(UncertaintyInputs value);
std::string toString(UncertaintyMeasure value);
std::string toString(BoReading value);
std::string toString(CovUnit value);
std::string toString(DegenerateFallback value);
std::string toString(TaskPriorMean value);
std::string toString(InverseCriterion value);
std::string toString(SelectionNovelty value);
Profile profileFromString(std::string_view name);
StrategyKind strategyFromString(std::string_view name);

// JSON form (every field written). fromJson throws std::invalid_argument naming the field path
// (e.g. "learner.kernel.lengthscale_sq") and what was expected; missing fields take the profile's value.
nlohmann::json toJson(const LearnerConfig& config);
LearnerConfig learnerConfigFromJson(const nlohmann::json& json);

}  // namespace infosearch::core
