// Task transfer (transfer.h, docs/method.md "Transfer").
#include "infosearch/core/transfer.h"

#include <memory>
#include <stdexcept>

namespace infosearch::core {

namespace {

// An unknown outcome (link lost, operator asked to repeat) means the trial was never observed, so it is tried
// again; after this many attempts the source trial is given up and the transfer moves on.
constexpr int kMaxAttempts = 3;

std::string describeDimension(const Dimension& d) {
  return "'" + d.name + "' [" + std::to_string(d.lo) + ", " + std::to_string(d.hi) + "] x " +
         std::to_string(d.count);
}

// Why two spaces differ, for the error message (ParameterSpace::operator== only says that they do).
std::string spaceDifference(const ParameterSpace& source, const ParameterSpace& target) {
  if (source.dimensions() != target.dimensions()) {
    return "the source has " + std::to_string(source.dimensions()) + " dimensions, the environment " +
           std::to_string(target.dimensions());
  }
  for (std::size_t d = 0; d < source.dimensions(); ++d) {
    const Dimension& a = source.dimension(d);
    const Dimension& b = target.dimension(d);
    if (a.name != b.name || a.lo != b.lo || a.hi != b.hi || a.count != b.count) {
      return "dimension " + std::to_string(d) + " is " + describeDimension(a) + " in the source and " +
             describeDimension(b) + " in the environment";
    }
  }
  return "they differ";
}

bool sameDirectory(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::error_code ec;
  if (std::filesystem::exists(a, ec) && std::filesystem::exists(b, ec)) return std::filesystem::equivalent(a, b, ec);
  return std::filesystem::weakly_canonical(a, ec) == std::filesystem::weakly_canonical(b, ec);
}

}  // namespace

TransferResult transferSession(const Session& source, Environment& environment, const std::string& environmentName,
                               const std::filesystem::path& targetDirectory, bool force,
                               const std::function<void(const TrialRecord&)>& onTrial,
                               const std::optional<nlohmann::json>& environmentOptions) {
  const SessionConfig& sourceConfig = source.config();
  if (!(environment.space() == sourceConfig.space)) {
    throw SessionError("transfer: the parameter space of environment '" + environment.name() +
                       "' is not the source session's: " + spaceDifference(sourceConfig.space, environment.space()));
  }
  // With force, create() would replace the source's own log: refuse rather than lose it.
  if (sameDirectory(source.directory(), targetDirectory)) {
    throw SessionError("transfer: the target directory " + targetDirectory.string() + " is the source session");
  }

  std::vector<const TrialRecord*> successes;
  for (const TrialRecord& trial : source.loggedTrials()) {
    if (trial.outcome.isSuccess()) successes.push_back(&trial);
  }

  SessionConfig config = sourceConfig;
  config.environment = environmentName;
  if (environmentOptions) config.environmentOptions = *environmentOptions;
  config.transfer = TransferOrigin{source.directory().string(), sourceConfig.environment, successes.size()};
  // The learner first: if it refuses the config, no half-made session is left behind.
  std::unique_ptr<Learner> learner;
  try {
    learner = std::make_unique<Learner>(config.space, config.learner);
  } catch (const std::invalid_argument& e) {
    throw SessionError("transfer: the source session's config is not usable: " + std::string(e.what()));
  }
  Session target = Session::create(targetDirectory, config, force);

  TransferResult result;
  for (const TrialRecord* sourceTrial : successes) {
    for (int attempt = 0; attempt < kMaxAttempts; ++attempt) {
      if (environment.abortRequested()) {
        result.aborted = true;
        return result;
      }
      Outcome outcome = environment.execute(sourceTrial->params);
      if (!outcome.extras.is_object()) outcome.extras = nlohmann::json::object();
      outcome.extras[TransferOrigin::kSourceTrialExtra] = sourceTrial->trial;
      const TrialRecord& recorded = learner->record(sourceTrial->index, outcome);
      target.appendTrial(recorded);
      if (onTrial) onTrial(recorded);
      if (!outcome.isUnknown()) {
        ++result.replayed;
        ++(outcome.isSuccess() ? result.stillSuccessful : result.nowFailed);
        break;
      }
      ++result.unknown;
    }
  }
  result.aborted = environment.abortRequested();
  return result;
}

}  // namespace infosearch::core
