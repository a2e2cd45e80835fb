#include "infosearch/core/grid_gp.h"

#include "grid_box.h"
#include "kernel_formula.h"
#include "kernel_row_sum.h"
#include "parallel_for.h"

#include <sys/mman.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

namespace infosearch::core {

namespace {

// Kernel values below this fraction of σ_f² are treated as exactly 0: that bounds each kernel row to a box.
constexpr double kKernelCutoff = 1e-17;
// Entries of A below this (times σ_f, A's unit) are dropped from a row's stored box, and rows whose
// contribution |l_j|·max|A_j| is below it are skipped; both errors are far below the 1e-9 agreement with the
// dense solve even after amplification by 1/pivot.
constexpr double kRowTolerance = 1e-17;
// Guard for the Cholesky pivot²: only rounding can bring it this low (it is ≥ σ_ε² in exact arithmetic).
constexpr double kPivotFloor = 1e-15;

// Makes room for `count` values in `v`, which must be empty, asking for its pages to be faulted in 2 MB at a time
// where the kernel has transparent huge pages (a hint; nothing changes without them): a grid-sized vector on 10⁷
// cells is 80 MB, and faulting it in 4 kB pages cost more than filling it (docs/method.md "Rows recomputed instead
// of stored"). Values are not touched, so results are the same.
void reserveGridSized(std::vector<double>& v, std::size_t count) {
  constexpr std::size_t kHugePage = std::size_t{2} << 20;
  if (!v.empty() || v.capacity() >= count || count * sizeof(double) < 2 * kHugePage) return;
  v.reserve(count);
  const auto start = reinterpret_cast<std::uintptr_t>(v.data());
  const std::uintptr_t begin = (start + kHugePage - 1) & ~std::uintptr_t{kHugePage - 1};
  const std::uintptr_t end = (start + count * sizeof(double)) & ~std::uintptr_t{kHugePage - 1};
  if (end > begin) (void)::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

// One row j of A = L⁻¹ K(train, grid), stored over its support box only.
struct Row {
  detail::GridBox box;
  std::vector<double> values;  // row-major over box
  double maxAbs = 0.0;
};

}  // namespace

struct GridGp::State {
  ParameterSpace space;
  Kernel kernel;
  detail::KernelFormula formula;
  std::size_t outputs;
  detail::GridBox grid;                    // the whole grid as a box
  std::vector<int> halfWidth;              // kernel support half-width in cells per dimension
  std::vector<std::vector<double>> coords; // coords[d][i] = value i of dimension d
  double tolerance;                        // kRowTolerance · σ_f

  GridGpOptions options;
  unsigned threads;
  bool storing;                         // rows of A stored; false: recomputed (rowSum)
  std::vector<double> cholesky;         // L, packed by rows: row i holds i + 1 entries from i(i+1)/2
  std::vector<std::vector<int>> cells;  // the training points' cells
  std::optional<detail::KernelRowSum> rowSum;

  std::vector<Row> rows;
  std::vector<std::vector<double>> z;      // z[o] = L⁻¹ y_o, one entry per training point
  std::vector<std::size_t> training;
  std::vector<double> variance;
  std::vector<std::vector<double>> means;
  double varianceSum;
  Work work;
  std::vector<IndexRun> changedRuns;       // runs of the grid the last add() updated

  // Scratch reused by add() (not state in the mathematical sense).
  std::vector<double> l;
  std::vector<double> newRow;
  std::vector<std::vector<double>> factors;
  std::vector<double> runScratch;

  State(const ParameterSpace& s, const Kernel& k, std::size_t outs, GridGpOptions opts)
      : space(s),
        kernel(k),
        formula(k.config(), s.dimensions()),
        outputs(outs),
        tolerance(kRowTolerance * std::sqrt(k.config().signalVariance)),
        options(opts),
        threads(opts.threads > 0 ? opts.threads : detail::defaultThreadCount()),
        storing(opts.storedRowBudget > 0),
        z(outs),
        means(outs),
        varianceSum(k.config().signalVariance * static_cast<double>(s.size())) {
    reserveGridSized(variance, s.size());
    variance.assign(s.size(), k.config().signalVariance);
    for (std::vector<double>& mean : means) {
      reserveGridSized(mean, s.size());
      mean.assign(s.size(), 0.0);
    }
    const std::size_t dims = s.dimensions();
    grid.lo.assign(dims, 0);
    grid.hi.resize(dims);
    halfWidth.resize(dims);
    coords.resize(dims);
    factors.resize(dims);
    const double cutoff = std::sqrt(kernel.cutoffSquaredDistance(kKernelCutoff));
    for (std::size_t d = 0; d < dims; ++d) {
      const Dimension& dim = s.dimension(d);
      grid.hi[d] = dim.count - 1;
      for (int i = 0; i < dim.count; ++i) coords[d].push_back(dim.value(i));
      const double cells = dim.step() > 0.0 ? cutoff / dim.step() : 0.0;
      halfWidth[d] = cells >= dim.count ? dim.count : static_cast<int>(cells);
    }
    if (!storing) rowSum.emplace(formula, coords);
  }

  detail::GridBox kernelBox(std::span<const int> cell) const {
    detail::GridBox box{std::vector<int>(cell.begin(), cell.end()), std::vector<int>(cell.begin(), cell.end())};
    for (std::size_t d = 0; d < box.dims(); ++d) {
      box.lo[d] = std::max(0, cell[d] - halfWidth[d]);
      box.hi[d] = std::min(grid.hi[d], cell[d] + halfWidth[d]);
    }
    return box;
  }

  void fillKernelRow(const detail::GridBox& box, std::span<const int> cell, double* out);
  void addStored(std::span<const int> cell, std::span<const double> targets, const RunHook& hook);
  void addRecomputed(std::span<const int> cell, std::span<const double> targets, const RunHook& hook);
  void appendCholeskyRow(std::span<const double> row, double pivot);
  // z_new = (y − l·z) / pivot for each output.
  std::vector<double> nextZ(std::span<const double> targets, double inverse) const;
  detail::GridBox shrink(const detail::GridBox& box, const double* values) const;
};

// k(cell, ·) over `box`, row-major. Squared distances are separable per dimension, so each dimension's terms are
// computed once; for SE the kernel itself is a product of 1-D factors and needs no exp() per cell.
void GridGp::State::fillKernelRow(const detail::GridBox& box, std::span<const int> cell, double* out) {
  const std::size_t dims = box.dims();
  const bool separable = formula.type == KernelType::SquaredExponential;
  for (std::size_t d = 0; d < dims; ++d) {
    std::vector<double>& f = factors[d];
    f.resize(box.extent(d));
    const double centre = coords[d][static_cast<std::size_t>(cell[d])];
    for (std::size_t j = 0; j < f.size(); ++j) {
      const double diff = coords[d][static_cast<std::size_t>(box.lo[d]) + j] - centre;
      f[j] = separable ? std::exp(-diff * diff * formula.seScale) : diff * diff;
    }
  }
  if (separable) {
    for (double& v : factors[0]) v *= formula.signalVariance;
  }
  const std::vector<double>& last = factors[dims - 1];
  const std::size_t runLength = last.size();
  const std::size_t runs = box.volume() / runLength;
  runScratch.resize(runLength);
  std::vector<int> index(dims, 0);  // relative to box.lo; only dimensions before the last are used
  for (std::size_t r = 0; r < runs; ++r) {
    double* dst = out + r * runLength;
    if (separable) {
      double prefix = 1.0;
      for (std::size_t d = 0; d + 1 < dims; ++d) prefix *= factors[d][static_cast<std::size_t>(index[d])];
      for (std::size_t j = 0; j < runLength; ++j) dst[j] = prefix * last[j];
    } else {
      double prefix = 0.0;
      for (std::size_t d = 0; d + 1 < dims; ++d) prefix += factors[d][static_cast<std::size_t>(index[d])];
      for (std::size_t j = 0; j < runLength; ++j) runScratch[j] = prefix + last[j];
      formula.evaluate(runScratch.data(), dst, runLength);
    }
    for (std::size_t d = dims - 1; d > 0; --d) {
      if (++index[d - 1] < static_cast<int>(box.extent(d - 1))) break;
      index[d - 1] = 0;
    }
  }
}

// The smallest box inside `box` holding every entry with |value| ≥ tolerance: peel off boundary slabs whose
// entries are all below it. A dense row stops at the first large entry of each face, so this is cheap.
detail::GridBox GridGp::State::shrink(const detail::GridBox& box, const double* values) const {
  detail::GridBox out = box;
  const auto slabNegligible = [&](std::size_t d, int at) {
    detail::GridBox slab = out;
    slab.lo[d] = slab.hi[d] = at;
    return detail::forEachRun(box, slab, [&](std::size_t offset, std::size_t, std::size_t length) {
      for (std::size_t j = 0; j < length; ++j) {
        if (std::abs(values[offset + j]) >= tolerance) return false;
      }
      return true;
    });
  };
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t d = 0; d < out.dims(); ++d) {
      while (out.lo[d] < out.hi[d] && slabNegligible(d, out.lo[d])) {
        ++out.lo[d];
        changed = true;
      }
      while (out.hi[d] > out.lo[d] && slabNegligible(d, out.hi[d])) {
        --out.hi[d];
        changed = true;
      }
    }
  }
  return out;
}

GridGp::GridGp(const ParameterSpace& space, const Kernel& kernel, std::size_t outputs, GridGpOptions options)
    : m_state(std::make_unique<State>(space, kernel, outputs, options)) {
  if (kernel.dimensions() != space.dimensions()) {
    throw std::invalid_argument("GridGp: kernel has " + std::to_string(kernel.dimensions()) +
                                " dimensions, parameter space " + std::to_string(space.dimensions()));
  }
}

GridGp::~GridGp() = default;
GridGp::GridGp(GridGp&&) noexcept = default;
GridGp& GridGp::operator=(GridGp&&) noexcept = default;
GridGp::GridGp(const GridGp& other) : m_state(std::make_unique<State>(*other.m_state)) {}
GridGp& GridGp::operator=(const GridGp& other) {
  if (this != &other) m_state = std::make_unique<State>(*other.m_state);
  return *this;
}

void GridGp::add(std::size_t gridIndex, std::span<const double> targets) {
  add(gridIndex, targets, RunHook{});
}

void GridGp::add(std::size_t gridIndex, std::span<const double> targets, const RunHook& hook) {
  State& s = *m_state;
  if (gridIndex >= s.space.size()) {
    throw std::invalid_argument("GridGp::add: grid index " + std::to_string(gridIndex) + " outside the grid of " +
                                std::to_string(s.space.size()) + " points");
  }
  if (targets.size() != s.outputs) {
    throw std::invalid_argument("GridGp::add: " + std::to_string(targets.size()) + " targets given, " +
                                std::to_string(s.outputs) + " outputs expected");
  }
  const std::vector<int> cell = s.space.multiIndex(gridIndex);
  if (s.storing) {
    s.addStored(cell, targets, hook);
  } else {
    s.addRecomputed(cell, targets, hook);
  }
  s.cells.push_back(cell);
  s.training.push_back(gridIndex);
}

void GridGp::State::addStored(std::span<const int> cell, std::span<const double> targets, const RunHook& hook) {
  const std::size_t n = rows.size();

  // New row of L: l = L⁻¹ k(train, x) is column x of A, i.e. entry x of every stored row (0 outside its box).
  l.assign(n, 0.0);
  double lDotL = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Row& row = rows[i];
    if (row.box.contains(cell)) {
      l[i] = row.values[row.box.offsetOf(cell)];
      lDotL += l[i] * l[i];
    }
  }
  const KernelConfig& config = kernel.config();
  const double prior = config.signalVariance + config.noise;
  const double pivot = std::sqrt(std::max(prior - lDotL, kPivotFloor * prior));

  // The new row lives on the new point's kernel box plus the boxes of the rows it mixes in.
  detail::GridBox box = kernelBox(cell);
  std::vector<std::size_t> active;
  for (std::size_t i = 0; i < n; ++i) {
    if (std::abs(l[i]) * rows[i].maxAbs >= tolerance) {
      active.push_back(i);
      box.merge(rows[i].box);
    }
  }
  reserveGridSized(newRow, box.volume());
  newRow.resize(box.volume());
  double* a = newRow.data();
  fillKernelRow(box, cell, a);
  work.rowValuesRead = 0;
  work.newRowValues = newRow.size();
  // a −= Σ l_i A_i. Rows sharing one box (the rule for wide kernels, where every row spans the grid) go four at
  // a time, so the accumulator is read and written once per four rows and the pass stays bound by reading A.
  for (std::size_t k = 0; k < active.size();) {
    const Row& first = rows[active[k]];
    std::size_t end = k + 1;
    while (end < active.size() && end - k < 4 && rows[active[end]].box == first.box) ++end;
    if (end - k == 4) {
      const double l0 = l[active[k]], l1 = l[active[k + 1]], l2 = l[active[k + 2]], l3 = l[active[k + 3]];
      const double* r0 = first.values.data();
      const double* r1 = rows[active[k + 1]].values.data();
      const double* r2 = rows[active[k + 2]].values.data();
      const double* r3 = rows[active[k + 3]].values.data();
      detail::forEachRun(box, first.box, [&](std::size_t offset, std::size_t sub, std::size_t length) {
        double* dst = a + offset;
        for (std::size_t j = 0; j < length; ++j) {
          dst[j] -= (l0 * r0[sub + j] + l1 * r1[sub + j]) + (l2 * r2[sub + j] + l3 * r3[sub + j]);
        }
        return true;
      });
    } else {
      for (std::size_t q = k; q < end; ++q) {
        const double li = l[active[q]];
        const double* src = rows[active[q]].values.data();
        detail::forEachRun(box, rows[active[q]].box, [&](std::size_t offset, std::size_t sub, std::size_t length) {
          double* dst = a + offset;
          const double* in = src + sub;
          for (std::size_t j = 0; j < length; ++j) dst[j] -= li * in[j];
          return true;
        });
      }
    }
    for (std::size_t q = k; q < end; ++q) work.rowValuesRead += rows[active[q]].values.size();
    k = end;
  }
  const double inverse = 1.0 / pivot;
  for (std::size_t j = 0; j < newRow.size(); ++j) a[j] *= inverse;

  // z_new = (y − l·z) / pivot for each output; then var −= a², mean += z_new · a over the box.
  const std::vector<double> zNew = nextZ(targets, inverse);
  double varianceChange = 0.0;
  changedRuns.clear();
  detail::forEachRun(grid, box, [&](std::size_t offset, std::size_t subOffset, std::size_t length) {
    changedRuns.push_back(IndexRun{offset, length});
    double* var = variance.data() + offset;
    const double* in = a + subOffset;
    double change = 0.0;
    for (std::size_t j = 0; j < length; ++j) {
      const double updated = std::max(var[j] - in[j] * in[j], 0.0);
      change += updated - var[j];
      var[j] = updated;
    }
    varianceChange += change;
    for (std::size_t o = 0; o < outputs; ++o) {
      double* mean = means[o].data() + offset;
      const double zo = zNew[o];
      for (std::size_t j = 0; j < length; ++j) mean[j] += zo * in[j];
    }
    return true;
  });
  varianceSum += varianceChange;
  // This path is serial and its runs short: the hook is called afterwards, out of the update's loop.
  if (hook) {
    for (const IndexRun& run : changedRuns) hook(run.offset, run.length);
  }

  appendCholeskyRow(l, pivot);
  for (std::size_t o = 0; o < outputs; ++o) z[o].push_back(zNew[o]);

  // Store the row over the box of its non-negligible entries only, or, past the budget, no row any more (checked
  // before the row is copied: on a fine grid the row that crosses the budget is the grid's size).
  Row row;
  row.box = shrink(box, a);
  if ((work.storedValues + row.box.volume()) * sizeof(double) > options.storedRowBudget) {
    rows.clear();
    rows.shrink_to_fit();
    newRow.clear();
    newRow.shrink_to_fit();
    work.storedValues = 0;
    storing = false;
    rowSum.emplace(formula, coords);
    return;
  }
  reserveGridSized(row.values, row.box.volume());
  if (row.box == box) {
    row.values.assign(a, a + newRow.size());
  } else {
    row.values.resize(row.box.volume());
    detail::forEachRun(box, row.box, [&](std::size_t offset, std::size_t subOffset, std::size_t length) {
      std::copy(a + offset, a + offset + length, row.values.begin() + static_cast<std::ptrdiff_t>(subOffset));
      return true;
    });
  }
  for (const double v : row.values) row.maxAbs = std::max(row.maxAbs, std::abs(v));
  work.storedValues += row.values.size();
  rows.push_back(std::move(row));
}

// The same update with the new row of A computed from the kernel (docs/method.md "Rows recomputed instead of
// stored"): l = L⁻¹ k(train, x) by forward substitution, the new row of L⁻¹ is c = (−L⁻ᵀ l, 1) / pivot, and
// a_new = Σ_j c_j k(x_j, ·) is formed a run at a time and applied to variance and means at once.
void GridGp::State::addRecomputed(std::span<const int> cell, std::span<const double> targets, const RunHook& hook) {
  const std::size_t n = training.size();
  l.assign(n, 0.0);
  double lDotL = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    double sum = rowSum->between(cells[i], cell);
    const double* li = cholesky.data() + i * (i + 1) / 2;
    for (std::size_t k = 0; k < i; ++k) sum -= li[k] * l[k];
    l[i] = sum / li[i];
    lDotL += l[i] * l[i];
  }
  const KernelConfig& config = kernel.config();
  const double prior = config.signalVariance + config.noise;
  const double pivot = std::sqrt(std::max(prior - lDotL, kPivotFloor * prior));
  const double inverse = 1.0 / pivot;

  // Lᵀ u = l by back substitution, over the rows of the packed factor (column i of L is spread over rows ≥ i).
  std::vector<double> coefficients(l.begin(), l.end());
  for (std::size_t i = n; i > 0; --i) {
    const std::size_t row = i - 1;
    const double* lr = cholesky.data() + row * (row + 1) / 2;
    coefficients[row] /= lr[row];
    for (std::size_t k = 0; k < row; ++k) coefficients[k] -= lr[k] * coefficients[row];
  }
  for (double& c : coefficients) c *= -inverse;
  coefficients.push_back(inverse);
  cells.emplace_back(cell.begin(), cell.end());

  const std::vector<double> zNew = nextZ(targets, inverse);
  const double varianceChange =
      rowSum->apply(cells, coefficients, threads, [&](std::size_t offset, const double* in, std::size_t length) {
        // The update itself as one vectorisable loop; its change summed by four running sums (position mod 4), so
        // the sum is not bound by one addition chain. Visits are at most a few hundred cells long.
        double* var = variance.data() + offset;
        // SE's fused pass (kernel_row_sum.cpp, fusedLastLevels) mostly visits this run's neighbour along the grid
        // n_0 visits later: fetch its lines now, so that they arrive while the visits between are combined instead
        // of stalling that visit.
        const std::size_t ahead = std::min(length, space.size() - std::min(space.size(), offset + length));
        for (std::size_t k = 0; k < ahead; k += 8) {
          __builtin_prefetch(var + length + k, 1);
          for (std::size_t o = 0; o < outputs; ++o) __builtin_prefetch(means[o].data() + offset + length + k, 1);
        }
        double delta[512];
        double change[4] = {0.0, 0.0, 0.0, 0.0};
        for (std::size_t from = 0; from < length; from += 512) {
          const std::size_t count = std::min<std::size_t>(512, length - from);
          double* v = var + from;
          const double* x = in + from;
          for (std::size_t j = 0; j < count; ++j) {
            const double updated = std::max(v[j] - x[j] * x[j], 0.0);
            delta[j] = updated - v[j];
            v[j] = updated;
          }
          std::size_t j = 0;
          for (; j + 4 <= count; j += 4) {
            change[0] += delta[j];
            change[1] += delta[j + 1];
            change[2] += delta[j + 2];
            change[3] += delta[j + 3];
          }
          for (; j < count; ++j) change[j % 4] += delta[j];  // `from` is a multiple of 4
        }
        for (std::size_t o = 0; o < outputs; ++o) {
          double* mean = means[o].data() + offset;
          const double zo = zNew[o];
          for (std::size_t k = 0; k < length; ++k) mean[k] += zo * in[k];
        }
        if (hook) hook(offset, length);
        return (change[0] + change[1]) + (change[2] + change[3]);
      });
  cells.pop_back();  // add() appends it for both paths
  varianceSum += varianceChange;
  changedRuns.assign(1, IndexRun{0, space.size()});
  work.rowValuesRead = 0;
  work.newRowValues = space.size();
  work.storedValues = 0;
  appendCholeskyRow(l, pivot);
  for (std::size_t o = 0; o < outputs; ++o) z[o].push_back(zNew[o]);
}

void GridGp::State::appendCholeskyRow(std::span<const double> row, double pivot) {
  cholesky.insert(cholesky.end(), row.begin(), row.end());
  cholesky.push_back(pivot);
}

std::vector<double> GridGp::State::nextZ(std::span<const double> targets, double inverse) const {
  std::vector<double> zNew(outputs);
  for (std::size_t o = 0; o < outputs; ++o) {
    double dot = 0.0;
    for (std::size_t i = 0; i < l.size(); ++i) dot += l[i] * z[o][i];
    zNew[o] = (targets[o] - dot) * inverse;
  }
  return zNew;
}

bool GridGp::rowsStored() const {
  return m_state->storing;
}

std::size_t GridGp::size() const { return m_state->training.size(); }
std::size_t GridGp::outputs() const { return m_state->outputs; }
const std::vector<std::size_t>& GridGp::trainingIndices() const { return m_state->training; }
std::span<const double> GridGp::variance() const { return m_state->variance; }

std::span<const double> GridGp::mean(std::size_t output) const {
  if (output >= m_state->outputs) {
    throw std::out_of_range("GridGp::mean: output " + std::to_string(output) + " of " +
                            std::to_string(m_state->outputs));
  }
  return m_state->means[output];
}

GridGp::Work GridGp::lastAddWork() const { return m_state->work; }
std::span<const GridGp::IndexRun> GridGp::lastChangedRuns() const { return m_state->changedRuns; }

double GridGp::meanVariance() const {
  return std::max(0.0, m_state->varianceSum) / static_cast<double>(m_state->space.size());
}

}  // namespace infosearch::core
