// The penalisation function (PIDF, docs/method.md "Penalisation"), kept as the reference keeps it: a penalty P over
// the grid.
//
//   P starts at max(1/M, initialPenalty) everywhere (M = grid size; initialPenalty 0 in the reference). The
//   goodness the selection function uses is 1 − P.
//   A failed trial at c adds       b_F(x) = exp(−½ Σ_d (x_d − c_d)² / (cov·s_d))      (peak 1),
//   a successful trial at c subtracts b_S(x) = exp(−½ |x − c|² / (successCovScale·cov)) (peak 1),
//   and after every trial P is clipped to [1/M, 1]. Distances are in raw parameter units.
// Each bump is added once, with the shape s in force when its trial is recorded (after that trial's counter
// update); earlier bumps are not re-shaped. Clipping after every trial makes the order of trials matter,
// exactly as in an incremental update of the reference's array.
//
// Counters c_d(v): per dimension d and value index v, the failed trials whose d-th value is v.
//   CounterRule::FailuresOnly:       a success changes nothing (= recounting over failed trials);
//   CounterRule::DecrementOnSuccess: a success decrements its own values' counters, floored at 0 (Algorithm 1).
// f_d = max_v c_d(v). Failure shape, with F = max_d f_d and m = min_d f_d:
//   FailureShape::Reference: s_d = 1 + (f_d − m)/F        (wider along dimensions whose values repeat)
//   FailureShape::Paper:     s_d = 1 / (1 + (f_d − m)/F)  (narrower there)
//   and s_d = 1 for every d while F = 0 (no failure counted yet, or all decremented away).
//
// Locality: a bump is evaluated only inside the box where every per-dimension factor can exceed
// exp(−½·kCutoffExponent) ≈ 1e-14, so a trial costs O(box) instead of O(M); with a wide covariance (e.g.
// cov = 10 rad² on the 2-link grid) the box is the whole grid. Values outside the box would change P by less
// than that, below anything the selection or the inverse threshold can see.
#pragma once

#include "infosearch/core/learner_config.h"
#include "infosearch/core/parameter_space.h"

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

namespace infosearch::core {

class Penalisation {
public:
  // exp(−½·64.5) ≈ 9.7e-15: beyond this exponent a bump factor is treated as 0.
  static constexpr double kCutoffExponent = 64.5;

  // Throws std::invalid_argument if cov <= 0 or successCovScale <= 0.
  Penalisation(const ParameterSpace& space, PenalisationConfig config);
  // The constructor's check on its own, naming the field.
  static void validate(const PenalisationConfig& config);

  void addFailure(std::size_t index);
  void addSuccess(std::size_t index);
  // addFailure()/addSuccess() in two steps, so that a caller can apply the bump inside a pass of its own over the
  // grid while the cells are in cache (docs/method.md "Rows recomputed instead of stored"): prepare*() updates the
  // counters and forms the bump (P unchanged), then either applyPrepared() or applyPreparedRange() over ranges that
  // together cover the grid once (disjoint ranges from any threads at once) and finishPrepared(). P comes out the
  // same bits either way.
  void prepareFailure(std::size_t index);
  void prepareSuccess(std::size_t index);
  void applyPrepared();
  void applyPreparedRange(std::size_t begin, std::size_t end);
  void finishPrepared() { m_prepared = false; }
  bool hasPrepared() const { return m_prepared; }

  std::span<const double> penalty() const { return *m_penalty; }  // P, length M, in [1/M, 1]
  double penalty(std::size_t index) const { return (*m_penalty)[index]; }
  double goodness(std::size_t index) const { return 1.0 - (*m_penalty)[index]; }
  // P itself, shared: the next update copies it first while anyone else still holds it, so a snapshot costs no
  // copy of the grid, and copies of this object stay independent.
  std::shared_ptr<const std::vector<double>> sharedPenalty() const { return m_penalty; }
  double floor() const { return m_floor; }  // 1/M

  // c_d(v): counters()[d][v].
  const std::vector<std::vector<int>>& counters() const { return m_counters; }
  // s_d from the current counters (the shape the next failure bump will use).
  std::vector<double> failureShape() const;
  // What cov is multiplied by along dimension d to get raw units² (PenalisationConfig::covUnit).
  double unitScale(std::size_t d) const;
  const PenalisationConfig& config() const { return m_config; }
  // The threads a bump over a large box uses (0, the default: the machine's cores, at most 8); P is the same for
  // any count (docs/method.md "Rows recomputed instead of stored").
  void setThreads(unsigned threads) { m_threads = threads; }

private:
  // Forms sign·bump with per-dimension variances `variances` centred on grid point `index` (its box and factors),
  // for applyPrepared*() to add and clip.
  void prepareBump(std::size_t index, std::span<const double> variances, double sign);

  ParameterSpace m_space;
  PenalisationConfig m_config;
  double m_floor;
  std::shared_ptr<std::vector<double>> m_penalty;
  std::vector<std::vector<int>> m_counters;
  std::vector<std::size_t> m_strides;
  // Scratch for applyBump (reused so a trial allocates little): the box per dimension and the
  // 1-D bump factors over the box.
  std::vector<int> m_first, m_last;
  std::vector<std::vector<double>> m_factors;
  double m_sign = 1.0;
  bool m_prepared = false;
  unsigned m_threads = 0;
};

}  // namespace infosearch::core
