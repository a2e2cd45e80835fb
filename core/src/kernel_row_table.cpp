#include "kernel_row_table.h"

#include <cstdlib>
#include <limits>

namespace infosearch::core::detail {

namespace {

struct Group {
  double step = 0.0;
  bool single = true;      // one dimension: indexed by δ; several: by m = Σ δ²
  std::size_t range = 1;   // number of index values
  std::size_t stride = 1;  // in the table
};

}  // namespace

KernelRowTable::KernelRowTable(const KernelFormula& formula, const std::vector<std::vector<double>>& coords,
                               std::size_t maxEntries) {
  const std::size_t dims = coords.size();
  // Dimensions whose steps are bit for bit equal share a group (the 5-link preset's four 2π joints).
  std::vector<double> steps(dims, 0.0);
  for (std::size_t d = 0; d < dims; ++d) {
    const std::size_t n = coords[d].size();
    steps[d] = n > 1 ? (coords[d][n - 1] - coords[d][0]) / static_cast<double>(n - 1) : 0.0;
  }
  std::vector<Group> groups;
  std::vector<std::size_t> groupOf(dims, 0);
  std::vector<std::size_t> maxM;  // per group, the largest m
  for (std::size_t d = 0; d < dims; ++d) {
    std::size_t g = 0;
    while (g < groups.size() && groups[g].step != steps[d]) ++g;
    const std::size_t top = coords[d].empty() ? 0 : coords[d].size() - 1;
    if (g == groups.size()) {
      groups.push_back(Group{steps[d], true, coords[d].size(), 1});
      maxM.push_back(top * top);
    } else {
      groups[g].single = false;
      maxM[g] += top * top;
    }
    groupOf[d] = g;
  }
  double total = 1.0;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    if (!groups[g].single) groups[g].range = maxM[g] + 1;
    total *= static_cast<double>(groups[g].range);
  }
  if (total > static_cast<double>(maxEntries) ||
      total > static_cast<double>(std::numeric_limits<std::uint32_t>::max())) {
    return;
  }
  for (std::size_t g = groups.size(); g > 1; --g) groups[g - 2].stride = groups[g - 1].stride * groups[g - 1].range;

  m_terms.resize(dims);
  m_mirrored.resize(dims);
  for (std::size_t d = 0; d < dims; ++d) {
    const Group& group = groups[groupOf[d]];
    const std::size_t n = coords[d].size();
    m_terms[d].resize(n);
    for (std::size_t delta = 0; delta < n; ++delta) {
      const std::size_t index = group.single ? delta : delta * delta;
      m_terms[d][delta] = static_cast<std::uint32_t>(index * group.stride);
    }
    m_mirrored[d].resize(2 * n - 1);
    for (std::size_t k = 0; k < 2 * n - 1; ++k) {
      const std::size_t delta = k >= n - 1 ? k - (n - 1) : (n - 1) - k;
      m_mirrored[d][k] = m_terms[d][delta];
    }
  }

  // Entry by entry, the squared distance Σ_g s_g² m_g (groups in dimension order), then the batch formula.
  const std::size_t entries = static_cast<std::size_t>(total);
  std::vector<double> squared(entries);
  for (std::size_t e = 0; e < entries; ++e) {
    double sum = 0.0;
    for (const Group& group : groups) {
      const std::size_t index = (e / group.stride) % group.range;
      const double m = group.single ? static_cast<double>(index * index) : static_cast<double>(index);
      sum += group.step * group.step * m;
    }
    squared[e] = sum;
  }
  m_values.resize(entries);
  formula.evaluate(squared.data(), m_values.data(), entries);
}

double KernelRowTable::between(std::span<const int> a, std::span<const int> b) const {
  std::size_t index = 0;
  for (std::size_t d = 0; d < m_terms.size(); ++d) index += m_terms[d][static_cast<std::size_t>(std::abs(a[d] - b[d]))];
  return m_values[index];
}

}  // namespace infosearch::core::detail
