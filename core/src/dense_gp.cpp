#include "infosearch/core/dense_gp.h"

#include "kernel_formula.h"

#include <Eigen/Cholesky>
#include <Eigen/Core>

#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

#include <algorithm>
#include <stdexcept>
#include <string>

namespace infosearch::core {

namespace {
// With small lengthscales most kernel values are tiny, and the solve's products of them fall into the subnormal
// range, where x86 arithmetic is ~100× slower. Values below 1e-308 cannot matter here, so flush them to zero
// while this function runs (restoring the caller's mode).
class FlushSubnormals {
public:
#if defined(__SSE2__)
  FlushSubnormals() : m_saved(_mm_getcsr()) { _mm_setcsr(m_saved | 0x8040); }  // FTZ | DAZ
  ~FlushSubnormals() { _mm_setcsr(m_saved); }
  FlushSubnormals(const FlushSubnormals&) = delete;
  FlushSubnormals& operator=(const FlushSubnormals&) = delete;

private:
  unsigned int m_saved;
#endif
};
}  // namespace

DensePosterior densePosterior(const ParameterSpace& space, const Kernel& kernel,
                              std::span<const std::size_t> trainingIndices,
                              const std::vector<std::vector<double>>& targets) {
  const std::size_t m = space.size();
  const std::size_t n = trainingIndices.size();
  const std::size_t dims = space.dimensions();
  const double signalVariance = kernel.config().signalVariance;
  for (std::size_t i = 0; i < n; ++i) {
    if (trainingIndices[i] >= m) {
      throw std::invalid_argument("densePosterior: training index " + std::to_string(trainingIndices[i]) +
                                  " outside the grid of " + std::to_string(m) + " points");
    }
  }
  for (std::size_t o = 0; o < targets.size(); ++o) {
    if (targets[o].size() != n) {
      throw std::invalid_argument("densePosterior: output " + std::to_string(o) + " has " +
                                  std::to_string(targets[o].size()) + " targets for " + std::to_string(n) +
                                  " training points");
    }
  }

  DensePosterior out;
  out.variance.assign(m, signalVariance);
  out.means.assign(targets.size(), std::vector<double>(m, 0.0));
  if (n == 0) return out;

  const FlushSubnormals flush;
  const detail::KernelFormula formula(kernel.config(), dims);
  const auto nn = static_cast<Eigen::Index>(n);
  const auto mm = static_cast<Eigen::Index>(m);

  // Grid coordinates once (one row per dimension), so each kernel row is a few contiguous array passes.
  Eigen::ArrayXXd grid(static_cast<Eigen::Index>(dims), mm);
  for (std::size_t g = 0; g < m; ++g) {
    for (std::size_t d = 0; d < dims; ++d) {
      grid(static_cast<Eigen::Index>(d), static_cast<Eigen::Index>(g)) = space.value(g, d);
    }
  }
  // K(train, grid), one training point per contiguous row, overwritten in place by A = L⁻¹ K(train, grid).
  using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  RowMajorMatrix cross(nn, mm);
  Eigen::ArrayXd squared(mm);
  for (Eigen::Index i = 0; i < nn; ++i) {
    const auto at = static_cast<Eigen::Index>(trainingIndices[static_cast<std::size_t>(i)]);
    squared.setZero();
    for (Eigen::Index d = 0; d < grid.rows(); ++d) squared += (grid.row(d).transpose() - grid(d, at)).square();
    formula.evaluate(squared.data(), cross.row(i).data(), m);
  }
  Eigen::MatrixXd train(nn, nn);
  for (Eigen::Index j = 0; j < nn; ++j) {
    for (Eigen::Index i = 0; i < nn; ++i) {
      train(i, j) = cross(i, static_cast<Eigen::Index>(trainingIndices[static_cast<std::size_t>(j)]));
    }
    train(j, j) += kernel.config().noise;
  }
  const Eigen::LLT<Eigen::MatrixXd> llt(train);
  if (llt.info() != Eigen::Success) {
    throw std::runtime_error("densePosterior: Cholesky of the training kernel failed (" + std::to_string(n) +
                             " points; not positive definite)");
  }
  llt.matrixL().solveInPlace(cross);
  squared = cross.colwise().squaredNorm().transpose().array();
  for (Eigen::Index g = 0; g < mm; ++g) {
    out.variance[static_cast<std::size_t>(g)] = std::max(0.0, signalVariance - squared[g]);
  }
  for (std::size_t o = 0; o < targets.size(); ++o) {
    Eigen::VectorXd z = Eigen::Map<const Eigen::VectorXd>(targets[o].data(), nn);
    llt.matrixL().solveInPlace(z);
    Eigen::Map<Eigen::VectorXd>(out.means[o].data(), mm).noalias() = cross.transpose() * z;
  }
  return out;
}

}  // namespace infosearch::core
