#include "infosearch/core/snapshot.h"

#include <stdexcept>

namespace infosearch::core {

std::string toString(StopReason reason) {
  switch (reason) {
    case StopReason::TrialBudget:
      return "trial budget reached";
    case StopReason::UncertaintyThreshold:
      return "mean uncertainty below threshold";
    case StopReason::GridExhausted:
      return "every grid point tried";
  }
  return "unknown stop reason";
}

std::string toString(GridFunction function) {
  switch (function) {
    case GridFunction::Penalisation:
      return "penalisation";
    case GridFunction::Uncertainty:
      return "uncertainty";
    case GridFunction::Selection:
      return "selection";
    case GridFunction::Angle:
      return "angle";
    case GridFunction::Distance:
      return "distance";
    case GridFunction::ModelVariance:
      return "model_variance";
  }
  return "unknown";
}

std::string describe(GridFunction function) {
  switch (function) {
    case GridFunction::Penalisation:
      return "penalisation P";
    case GridFunction::Uncertainty:
      return "model uncertainty";
    case GridFunction::Selection:
      return "selection function";
    case GridFunction::Angle:
      return "angle model θ [deg]";
    case GridFunction::Distance:
      return "distance model L [cm]";
    case GridFunction::ModelVariance:
      return "task model variance";
  }
  return "unknown";
}

GridFunction gridFunctionFromString(std::string_view name) {
  std::string known;
  for (GridFunction function : kGridFunctions) {
    if (toString(function) == name) return function;
    known += (known.empty() ? "" : " | ") + toString(function);
  }
  throw std::invalid_argument("unknown grid function '" + std::string(name) + "' (expected " + known + ")");
}

const SharedField& Snapshot::field(GridFunction function) const {
  switch (function) {
    case GridFunction::Penalisation:
      return penalisation;
    case GridFunction::Uncertainty:
      return uncertainty;
    case GridFunction::Selection:
      return selection;
    case GridFunction::Angle:
      return angle;
    case GridFunction::Distance:
      return distance;
    case GridFunction::ModelVariance:
      return modelVariance;
  }
  return selection;
}

InverseResult invertSnapshot(const Snapshot& snapshot, const Target& target) {
  // The same inputs as Learner::invert(); the failed cells are read off the snapshot's trials.
  std::vector<unsigned char> failed(snapshot.space->size(), 0);
  for (const TrialRecord& record : snapshot.trials) {
    if (record.outcome.isFailure()) failed[record.index] = 1;
  }
  const InverseInputs inputs{snapshot.angle, snapshot.distance, snapshot.penalisation, snapshot.modelVariance,
                             snapshot.config->kernel.signalVariance, failed};
  return invertModel(inputs, target, snapshot.config->inverse);
}

}  // namespace infosearch::core
