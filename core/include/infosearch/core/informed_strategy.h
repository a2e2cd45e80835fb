// Informed search (docs/method.md "Selection"): selection = goodness × uncertainty = (1 − P)·UIDF.
#pragma once

#include "infosearch/core/strategy.h"

namespace infosearch::core {

class InformedStrategy final : public Strategy {
public:
  StrategyKind kind() const override { return StrategyKind::Informed; }
  bool usesPenalisation() const override { return true; }
  // Throws std::logic_error if the context carries no penalisation.
  void fillScores(const SelectionContext& context, std::span<double> out) const override;
};

}  // namespace infosearch::core
