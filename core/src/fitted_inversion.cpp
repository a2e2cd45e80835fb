// The test-time fitted inversion (fitted_inversion.h, docs/method.md "Inverting the model").
#include "infosearch/core/fitted_inversion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <utility>

namespace infosearch::core {

namespace {

// The outcome frame (docs/environments.md): zero angle along +y, positive angles to the −x side.
std::array<double, 2> toCartesian(double angleDeg, double distance) {
  const double radians = angleDeg * std::numbers::pi / 180.0;
  return {-distance * std::sin(radians), distance * std::cos(radians)};
}

// Each dimension scaled to [0, 1] (a single-valued dimension to 0), so lengthscales are in range units.
void rangeUnits(const ParameterSpace& space, std::size_t index, double* out) {
  for (std::size_t d = 0; d < space.dimensions(); ++d) {
    const Dimension& dim = space.dimension(d);
    out[d] = dim.hi > dim.lo ? (space.value(index, d) - dim.lo) / (dim.hi - dim.lo) : 0.0;
  }
}

// The convex hull of `points` counter-clockwise (Andrew's monotone chain), collinear points dropped.
std::vector<std::array<double, 2>> convexHull(std::vector<std::array<double, 2>> points) {
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return {};
  const auto cross = [](const std::array<double, 2>& o, const std::array<double, 2>& a,
                        const std::array<double, 2>& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  };
  std::vector<std::array<double, 2>> hull(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull.size() >= 3 ? hull : std::vector<std::array<double, 2>>{};
}

// Inside or on the counter-clockwise convex polygon `hull` (empty: nothing is inside).
bool insideHull(const std::vector<std::array<double, 2>>& hull, const std::array<double, 2>& p) {
  if (hull.empty()) return false;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const auto& a = hull[i];
    const auto& b = hull[(i + 1) % hull.size()];
    if ((b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]) < 0.0) return false;
  }
  return true;
}

// The open cells' indices and their points in range units, one after another: the posterior's query points.
std::pair<std::vector<std::size_t>, std::vector<double>> openCells(const ParameterSpace& space,
                                                                   const std::vector<unsigned char>& open) {
  std::pair<std::vector<std::size_t>, std::vector<double>> out;
  std::vector<double> u(space.dimensions());
  for (std::size_t i = 0; i < open.size(); ++i) {
    if (!open[i]) continue;
    out.first.push_back(i);
    rangeUnits(space, i, u.data());
    out.second.insert(out.second.end(), u.begin(), u.end());
  }
  return out;
}
}  // namespace

FittedInversion::FittedInversion(const ParameterSpace& space, const std::vector<TrialRecord>& trials,
                                 std::span<const double> penalty, const InverseConfig& config)
    : m_config(config) {
  const std::size_t m = space.size(), dims = space.dimensions();
  if (!penalty.empty() && penalty.size() != m) {
    throw std::invalid_argument("FittedInversion: the penalty must have one value per grid cell");
  }
  // The last outcome logged for a cell is its outcome (the environment is deterministic; a cell is rarely tried
  // twice).
  std::vector<unsigned char> tried(m, 0), succeeded(m, 0);
  std::vector<std::optional<std::array<double, 2>>> position(m);
  for (const TrialRecord& record : trials) {
    if (record.outcome.isUnknown()) continue;
    tried[record.index] = 1;
    succeeded[record.index] = record.outcome.isSuccess() ? 1 : 0;
    position[record.index] = record.outcome.isSuccess()
                                 ? std::optional(toCartesian(record.outcome.angle, record.outcome.distance))
                                 : std::nullopt;
  }
  std::array<GpData, 2> data{GpData{dims, {}, {}}, GpData{dims, {}, {}}};
  std::vector<double> u(dims);
  for (std::size_t i = 0; i < m; ++i) {
    if (!position[i]) continue;
    m_successCells.push_back(i);
    m_successPositions.push_back(*position[i]);
    rangeUnits(space, i, u.data());
    for (std::size_t o = 0; o < 2; ++o) {
      data[o].inputs.insert(data[o].inputs.end(), u.begin(), u.end());
      data[o].targets.push_back((*position[i])[o]);
    }
  }
  m_successes = m_successCells.size();
  if (m_successes == 0) return;

  m_open.assign(m, 0);
  bool anyOpen = false;
  for (std::size_t i = 0; i < m; ++i) {
    m_open[i] = !tried[i] && !penalty.empty() && penalty[i] < config.epsilon ? 1 : 0;
    anyOpen = anyOpen || m_open[i] != 0;
  }
  for (std::size_t o = 0; o < 2; ++o) m_fit[o] = fitHyperparameters(data[o]);
  if (anyOpen && config.fittedFeasibility > 0.0) anyOpen = keepFeasible(space, tried, succeeded);
  if (!anyOpen) return;

  // The posterior only where an untried cell may be chosen.
  const auto [cells, queries] = openCells(space, m_open);
  m_spread.assign(m, std::numeric_limits<double>::infinity());
  for (std::size_t o = 0; o < 2; ++o) {
    m_mean[o].assign(m, 0.0);
    const GpPrediction prediction = gpPosterior(data[o], m_fit[o], queries);
    for (std::size_t c = 0; c < cells.size(); ++c) {
      m_mean[o][cells[c]] = prediction.mean[c];
      const double spread = prediction.variance[c] + m_fit[o].noiseVariance;
      m_spread[cells[c]] = (o == 0 ? 0.0 : m_spread[cells[c]]) + spread;
    }
  }
  // Interpolation only: a cell whose predicted puck position lies outside the convex hull of the achieved ones
  // is an extrapolation of the model beyond what any success did, where the failures sit (the reach frontier).
  if (config.fittedInterpolate) {
    const std::vector<std::array<double, 2>> hull = convexHull(m_successPositions);
    for (std::size_t cell : cells) {
      if (!insideHull(hull, {m_mean[0][cell], m_mean[1][cell]})) m_open[cell] = 0;
    }
  }
}

bool FittedInversion::keepFeasible(const ParameterSpace& space, const std::vector<unsigned char>& tried,
                                   const std::vector<unsigned char>& succeeded) {
  // The success indicator (+1 success, −1 failure) of every tried cell, regressed by a GP fitted by ML-II: an
  // untried cell stays open only if its posterior mean is at least z standard deviations above 0.
  const std::size_t m = space.size(), dims = space.dimensions();
  GpData labels{dims, {}, {}};
  std::vector<double> u(dims);
  for (std::size_t i = 0; i < m; ++i) {
    if (!tried[i]) continue;
    rangeUnits(space, i, u.data());
    labels.inputs.insert(labels.inputs.end(), u.begin(), u.end());
    labels.targets.push_back(succeeded[i] ? 1.0 : -1.0);
  }
  m_feasibilityFit = fitHyperparameters(labels);
  const auto [cells, queries] = openCells(space, m_open);
  const GpPrediction prediction = gpPosterior(labels, m_feasibilityFit, queries);
  bool any = false;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const bool keep = prediction.mean[c] - m_config.fittedFeasibility * std::sqrt(prediction.variance[c]) > 0.0;
    m_open[cells[c]] = keep ? 1 : 0;
    any = any || keep;
  }
  return any;
}

InverseResult FittedInversion::invert(const Target& target) const {
  InverseResult result;
  if (m_successes == 0) return result;
  const std::array<double, 2> t = toCartesian(target.angle, target.distance);
  double best = std::numeric_limits<double>::infinity();
  std::size_t bestIndex = 0;
  std::array<double, 2> bestPosition{0.0, 0.0};
  const auto consider = [&](std::size_t index, const std::array<double, 2>& p, double score) {
    if (score < best || (score == best && index < bestIndex)) {
      best = score;
      bestIndex = index;
      bestPosition = p;
    }
  };
  for (std::size_t s = 0; s < m_successes; ++s) {
    const std::array<double, 2>& p = m_successPositions[s];
    consider(m_successCells[s], p, (p[0] - t[0]) * (p[0] - t[0]) + (p[1] - t[1]) * (p[1] - t[1]));
  }
  for (std::size_t i = 0; i < m_open.size() && !m_spread.empty(); ++i) {
    if (!m_open[i]) continue;
    const std::array<double, 2> p{m_mean[0][i], m_mean[1][i]};
    const double bias = (p[0] - t[0]) * (p[0] - t[0]) + (p[1] - t[1]) * (p[1] - t[1]);
    consider(i, p, bias + m_config.fittedRisk * m_spread[i]);
  }
  result.reachable = true;
  result.index = bestIndex;
  result.predictedDistance = std::hypot(bestPosition[0], bestPosition[1]);
  result.predictedAngle = std::atan2(-bestPosition[0], bestPosition[1]) * 180.0 / std::numbers::pi;
  result.modelError = std::sqrt(best);
  result.epsilonUsed = m_config.epsilon;
  return result;
}

}  // namespace infosearch::core
