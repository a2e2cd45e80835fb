#include "infosearch/core/strategy_factory.h"

#include "infosearch/core/bo_strategy.h"
#include "infosearch/core/entropy_strategy.h"
#include "infosearch/core/goal_babbling_strategy.h"
#include "infosearch/core/informed_strategy.h"
#include "infosearch/core/random_strategy.h"
#include "infosearch/core/uncertainty_strategy.h"

#include <stdexcept>

namespace infosearch::core {

std::unique_ptr<Strategy> makeStrategy(const ParameterSpace& space, const LearnerConfig& config) {
  switch (config.strategy) {
    case StrategyKind::Informed:
      return std::make_unique<InformedStrategy>(config.goalDirected, config.goalBabbling.goalMargin,
                                                config.outcomeDensity);
    case StrategyKind::Random:
      return std::make_unique<RandomStrategy>();
    case StrategyKind::Uncertainty:
      return std::make_unique<UncertaintyStrategy>();
    case StrategyKind::Entropy:
      return std::make_unique<EntropyStrategy>();
    case StrategyKind::Bo:
      return std::make_unique<BoStrategy>(space, config.kernel, config.boReading, config.boUndecidedBand);
    case StrategyKind::GoalBabbling:
      return std::make_unique<GoalBabblingStrategy>(config.goalBabbling);
  }
  throw std::invalid_argument("learner.strategy: unknown strategy kind");
}

}  // namespace infosearch::core
