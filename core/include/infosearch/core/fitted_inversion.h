// The inversion by a task model fitted at test time (docs/method.md "Inverting the model", inverse.fitted): two
// GPs over the grid, one per coordinate of the puck position (x, y in cm), fitted on the successes so far by ML-II
// (marginal_likelihood.h). For a target t a cell's score is the posterior expected squared test error
//   S(x) = |μ(x) − t|² + κ (v_x(x) + v_y(x) + σ_n,x² + σ_n,y²)  (v: the latent posterior variances),
// κ = inverse.fitted_risk; a tried success scores its own observed squared error (the environment is
// deterministic). Candidates: every tried success, and every untried cell that is
//   - under the penalisation's threshold, penalty < inverse.epsilon (without a penalisation, none qualifies),
//   - predicted to succeed by a GP of the success indicator (+1/−1 over the tried cells, ML-II) by at least
//     inverse.fitted_feasibility posterior standard deviations (0: not checked),
//   - with inverse.fitted_interpolate, predicted to land inside the convex hull of the achieved puck positions.
// The lowest score wins, ties to the lowest grid index. So a cell between successes is chosen only where the
// fitted model expects it to land nearer the target than the nearest tried success, its own uncertainty included.
#pragma once

#include "infosearch/core/inverse_model.h"
#include "infosearch/core/learner_config.h"
#include "infosearch/core/marginal_likelihood.h"
#include "infosearch/core/outcome.h"
#include "infosearch/core/parameter_space.h"
#include "infosearch/core/trial_record.h"

#include <array>
#include <cstddef>
#include <span>
#include <vector>

namespace infosearch::core {

class FittedInversion {
public:
  // Fits on the successful counted trials and predicts over the whole grid (O(M·N²) once). `penalty` is empty
  // (no constraint: untried cells never qualify) or one value per cell. Throws std::invalid_argument on a penalty
  // of the wrong length.
  FittedInversion(const ParameterSpace& space, const std::vector<TrialRecord>& trials, std::span<const double> penalty,
                  const InverseConfig& config);

  // Unreachable before the first success.
  InverseResult invert(const Target& target) const;

  // The fitted hyperparameters of the x (0) and y (1) model; meaningless before the first success.
  const GpHyperparameters& hyperparameters(std::size_t output) const { return m_fit[output]; }
  std::size_t successes() const { return m_successes; }

private:
  // Closes the open cells the success-indicator model is not confident of; false if none stays open.
  bool keepFeasible(const ParameterSpace& space, const std::vector<unsigned char>& tried,
                    const std::vector<unsigned char>& succeeded);

  InverseConfig m_config;
  GpHyperparameters m_feasibilityFit;
  std::size_t m_successes = 0;
  std::array<GpHyperparameters, 2> m_fit;
  std::array<std::vector<double>, 2> m_mean;  // per cell
  std::vector<double> m_spread;               // per cell: v_x + v_y + σ_n,x² + σ_n,y²
  std::vector<unsigned char> m_open;          // 1: an untried cell under the penalty threshold
  std::vector<std::size_t> m_successCells;
  std::vector<std::array<double, 2>> m_successPositions;
};

}  // namespace infosearch::core
