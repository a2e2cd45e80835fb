// The values of a non-separable kernel (RQ, Matérn 5/2) over the offsets between grid cells, tabulated once, so
// that kernel rows are read instead of evaluated (private to core/src; docs/method.md "Rows recomputed instead of
// stored").
//
// On a grid the squared distance between cells a and b is Σ_d s_d² δ_d², δ_d = |a_d − b_d|, with s_d the step of
// dimension d. Dimensions with the same step form a group whose part of the sum is s² m, m = Σ δ_d² an integer: the
// kernel depends on the groups' m only (on δ itself for a group of one dimension). The table holds k at every
// combination, Π_g (range of m_g) values — 25 × 2 305 on the 5-link 25⁵ grid instead of a division and a square
// root per cell and training point — and the index of a pair of cells is a sum of per-dimension terms, c_d(δ_d).
#pragma once

#include "kernel_formula.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace infosearch::core::detail {

class KernelRowTable {
public:
  // coords[d][i]: value i of dimension d of the grid (equally spaced). The table is built only if it has at most
  // `maxEntries` values; otherwise empty() is true and nothing is held.
  KernelRowTable(const KernelFormula& formula, const std::vector<std::vector<double>>& coords, std::size_t maxEntries);

  bool empty() const { return m_values.empty(); }
  std::size_t entries() const { return m_values.size(); }
  const double* values() const { return m_values.data(); }
  // term(d)[δ] = c_d(δ), for δ in [0, n_d): the table index is Σ_d term(d)[|a_d − b_d|].
  const std::uint32_t* term(std::size_t d) const { return m_terms[d].data(); }
  // mirrored(d)[n_d − 1 + k] = c_d(|k|), for k in (−n_d, n_d): a run's indices along d without an abs().
  const std::uint32_t* mirrored(std::size_t d) const { return m_mirrored[d].data(); }

  // k(a, b) between two grid cells (their value indices).
  double between(std::span<const int> a, std::span<const int> b) const;

private:
  std::vector<std::vector<std::uint32_t>> m_terms;
  std::vector<std::vector<std::uint32_t>> m_mirrored;
  std::vector<double> m_values;
};

}  // namespace infosearch::core::detail
