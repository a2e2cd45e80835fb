// Σ_j c_j k(t_j, g) at every cell g of a grid, for a few grid cells t_j, without an N × M matrix (private to
// core/src; docs/method.md "Rows recomputed instead of stored").
//
// The GP's new row of A = L⁻¹ K(train, grid) is such a sum: with c the new row of L⁻¹, a_new = Σ_j c_j k(t_j, ·).
// For SE the kernel is a product over dimensions, k(t, g) = σ_f² Π_d e_d(g_d, t_d), so the sum is the sparse
// tensor of the c_j multiplied by one n_d × n_d matrix per dimension: grouped by prefix of the training cells'
// coordinates it costs about (distinct first coordinates + N/n_0) · M operations and O(M) scratch, whatever N.
// Other kernels (RQ, Matérn) are not products: each cell sums N kernel values, O(N · M), still without storage;
// the values are read from a KernelRowTable (the kernel over the grid's offsets) where it fits, else evaluated.
//
// SE values (and the evaluated ones) are computed exactly as the GP's stored-row path computes them (the same
// per-dimension factors or squared-distance terms, summed in the same order), so both paths combine the same
// numbers; tabulated values differ from those only by the rounding of the squared distance (a few ulps).
#pragma once

#include "kernel_formula.h"
#include "kernel_row_table.h"

#include <cstddef>
#include <functional>
#include <memory>
#include <span>
#include <vector>

namespace infosearch::core::detail {

class KernelRowSum {
public:
  // coords[d][i]: value i of dimension d of a row-major grid (last dimension fastest).
  KernelRowSum(const KernelFormula& formula, std::vector<std::vector<double>> coords);
  // Copies share nothing and start without the level buffers (scratch, up to M values).
  KernelRowSum(const KernelRowSum& other);
  KernelRowSum& operator=(const KernelRowSum& other);
  KernelRowSum(KernelRowSum&&) noexcept = default;
  KernelRowSum& operator=(KernelRowSum&&) noexcept = default;
  ~KernelRowSum() = default;

  // k(a, b) between two grid cells, bit-identical to the values the sums below combine.
  double between(std::span<const int> a, std::span<const int> b) const;

  // Receives the sum over `length` consecutive cells from flat index `offset` and returns a partial result (e.g. a
  // change of the summed variance). Called concurrently for disjoint ranges when threads > 1.
  using Visitor = std::function<double(std::size_t offset, const double* values, std::size_t length)>;

  // Calls `visit` once for every cell of the grid with Σ_j coefficients[j] · k(cells[j], ·) and returns the sum of
  // its partial results, taken in an order fixed by the grid (not by the threads): the values and the returned sum
  // are bit-identical for every `threads`.
  double apply(std::span<const std::vector<int>> cells, std::span<const double> coefficients, unsigned threads,
               const Visitor& visit);

  // Whether the non-separable kernel's values come from the table (false for SE, and where it would not fit).
  bool tabulated() const { return m_table != nullptr; }

  // SE on three or more dimensions: whether levels 2 and 1 of the product are formed a tile at a time instead of
  // stored (the default where its buffers stay small; the same bits). False stores them, for tests comparing the two.
  void setFuseLastLevels(bool fuse) { m_fuseLastLevels = fuse; }

private:
  double applyProduct(std::span<const std::vector<int>> cells, std::span<const double> coefficients, unsigned threads,
                      const Visitor& visit);
  bool fusedScratchFits() const;
  double fusedLastLevels(const std::vector<std::size_t>& keys3, std::size_t block3, unsigned threads,
                         const Visitor& visit);
  double applyDirect(std::span<const std::vector<int>> cells, std::span<const double> coefficients, unsigned threads,
                     const Visitor& visit);
  double applyTable(std::span<const std::vector<int>> cells, std::span<const double> coefficients, unsigned threads,
                    const Visitor& visit);

  KernelFormula m_formula;
  std::vector<std::vector<double>> m_coords;
  std::vector<std::size_t> m_counts;  // n_d
  std::vector<std::size_t> m_stride;  // m_stride[d] = Π_{e ≥ d} n_e, m_stride[D] = 1
  // SE: m_factor[d][i · n_d + v] = exp(−(x_i − x_v)² / (2σ_l²)), σ_f² folded into dimension 0. Others: the
  // squared coordinate differences (x_i − x_v)².
  std::vector<std::vector<double>> m_factor;
  // Non-separable kernels: their values over the grid's offsets, shared by copies (never changed once built).
  std::shared_ptr<const KernelRowTable> m_table;
  // Level buffers of the product path, kept between calls so that their pages are not faulted in every time.
  std::vector<double> m_levelA;
  std::vector<double> m_levelB;
  bool m_fuseLastLevels = true;
};

}  // namespace infosearch::core::detail
