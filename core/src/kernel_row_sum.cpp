#include "kernel_row_sum.h"

#include "parallel_for.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <numeric>
#include <utility>

namespace infosearch::core::detail {

namespace {

// Cells per inner run: a few kB per operand, so that one run of every block being combined stays in L1/L2.
constexpr std::size_t kChunk = 256;

// A function compiled for AVX-512 and AVX2 too and picked at load time (an IFUNC; see combine()). Not under the
// sanitizers: the resolver runs while the dynamic loader relocates, before their runtimes start, and TSan's
// instrumented resolver crashes there (every threaded test died at load in the TSan stage). GCC's avx512f target
// brings FMA with it, which would contract w · s + d into one rounding: fp-contract=off keeps every multiplication
// and addition rounded apart, as in the default clone, so every clone gives the same bits (bench_core e_ and f_
// print the same fingerprints; about 5 % off the GP's updates on 15⁶).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__SANITIZE_THREAD__) && \
    !defined(__SANITIZE_ADDRESS__)
#define INFOSEARCH_AVX2_CLONES __attribute__((target_clones("avx512f", "avx2", "default"), optimize("fp-contract=off")))
#else
#define INFOSEARCH_AVX2_CLONES
#endif

std::size_t chunksOf(std::size_t length) {
  return (length + kChunk - 1) / kChunk;
}

// Cells of a level-2 block per tile of the fused pass (fusedLastLevels): its level-1 buffer, the tile's runs
// times the level-1 prefixes, stays within a core's L2 cache for 15 values per dimension.
constexpr std::size_t kTile = 4 * kChunk;

// The parents (key / n) of sorted keys, each with the index of its first child; firstChild ends with keys.size().
void groupByParent(const std::vector<std::size_t>& keys, std::size_t n, std::vector<std::size_t>& parents,
                   std::vector<std::size_t>& firstChild) {
  parents.clear();
  firstChild.clear();
  for (std::size_t k = 0; k < keys.size(); ++k) {
    if (parents.empty() || parents.back() != keys[k] / n) {
      parents.push_back(keys[k] / n);
      firstChild.push_back(k);
    }
  }
  firstChild.push_back(keys.size());
}

// dst[r] = Σ_k w[k] · src[k][r] (or dst[r] += that), four sources per pass so that dst is read and written once
// per four: the sums are bound by arithmetic, not by the accumulator's loads and stores. The grouping depends only
// on `count`, so every caller's values are the same whatever thread computes them.
// Where the compiler can, also compiled for AVX-512 and AVX2 and picked at load time: eight or four doubles per
// instruction instead of two, with the same multiplications and additions in the same order (no FMA), hence the
// same bits.
INFOSEARCH_AVX2_CLONES
void combine(double* dst, bool overwrite, const double* const* src, const double* w, std::size_t count,
             std::size_t length) {
  std::size_t k = 0;
  if (overwrite) {
    if (count == 0) {
      std::fill(dst, dst + length, 0.0);
      return;
    }
    const double* s0 = src[0];
    const double w0 = w[0];
    for (std::size_t r = 0; r < length; ++r) dst[r] = w0 * s0[r];
    k = 1;
  }
  for (; k + 4 <= count; k += 4) {
    const double* s0 = src[k];
    const double* s1 = src[k + 1];
    const double* s2 = src[k + 2];
    const double* s3 = src[k + 3];
    const double w0 = w[k], w1 = w[k + 1], w2 = w[k + 2], w3 = w[k + 3];
    for (std::size_t r = 0; r < length; ++r) dst[r] += (w0 * s0[r] + w1 * s1[r]) + (w2 * s2[r] + w3 * s3[r]);
  }
  for (; k < count; ++k) {
    const double* s0 = src[k];
    const double w0 = w[k];
    for (std::size_t r = 0; r < length; ++r) dst[r] += w0 * s0[r];
  }
}

// acc[g] += c · k(prefix + last[g]) for one training cell along one run; compiled for AVX2 too, like combine().
INFOSEARCH_AVX2_CLONES
void accumulateKernel(const KernelFormula& formula, double prefix, const double* last, double c, double* squared,
                      double* value, double* acc, std::size_t length) {
  for (std::size_t g = 0; g < length; ++g) squared[g] = prefix + last[g];
  formula.evaluate(squared, value, length);
  for (std::size_t g = 0; g < length; ++g) acc[g] += c * value[g];
}

// acc[p · nLast + g] += Σ_k c_k · table[base_k + prev[|p − tPrev_k|] + last_k[g]] for `count` (1 to 4) training
// cells over a plane of the last two dimensions (a gather per value): one call per plane and four cells spreads the
// index and loop overhead over 4 · n_{D−2} · n_{D−1} values and loads and stores the accumulator once per four.
// The grouping, ((c₀v₀ + c₁v₁) + (c₂v₂ + c₃v₃)), depends only on the cells' order, not on the thread. Compiled for
// AVX2 too, like combine().
INFOSEARCH_AVX2_CLONES
void accumulateTabulated(const double* table, const std::size_t* base, const std::uint32_t* prev, std::size_t nPrev,
                         const int* tPrev, const std::uint32_t* const* last, std::size_t nLast, const double* c,
                         std::size_t count, double* acc) {
  for (std::size_t p = 0; p < nPrev; ++p) {
    const auto row = [&](std::size_t k) { return table + base[k] + prev[std::abs(static_cast<int>(p) - tPrev[k])]; };
    double* out = acc + p * nLast;
    if (count == 4) {
      const double* r0 = row(0);
      const double* r1 = row(1);
      const double* r2 = row(2);
      const double* r3 = row(3);
      const std::uint32_t* l0 = last[0];
      const std::uint32_t* l1 = last[1];
      const std::uint32_t* l2 = last[2];
      const std::uint32_t* l3 = last[3];
      const double c0 = c[0], c1 = c[1], c2 = c[2], c3 = c[3];
      for (std::size_t g = 0; g < nLast; ++g) {
        out[g] += (c0 * r0[l0[g]] + c1 * r1[l1[g]]) + (c2 * r2[l2[g]] + c3 * r3[l3[g]]);
      }
    } else {
      for (std::size_t k = 0; k < count; ++k) {
        const double* r = row(k);
        const std::uint32_t* l = last[k];
        const double ck = c[k];
        for (std::size_t g = 0; g < nLast; ++g) out[g] += ck * r[l[g]];
      }
    }
  }
}

// At most 2²² values (32 MiB): the 5-link preset at 25 values per dimension needs 57 625.
constexpr std::size_t kMaxTableEntries = std::size_t{1} << 22;

}  // namespace

KernelRowSum::KernelRowSum(const KernelFormula& formula, std::vector<std::vector<double>> coords)
    : m_formula(formula), m_coords(std::move(coords)) {
  const std::size_t dims = m_coords.size();
  m_counts.resize(dims);
  m_stride.assign(dims + 1, 1);
  m_factor.resize(dims);
  for (std::size_t d = 0; d < dims; ++d) m_counts[d] = m_coords[d].size();
  for (std::size_t d = dims; d > 0; --d) m_stride[d - 1] = m_stride[d] * m_counts[d - 1];
  const bool separable = m_formula.type == KernelType::SquaredExponential;
  for (std::size_t d = 0; d < dims; ++d) {
    const std::size_t n = m_counts[d];
    std::vector<double>& f = m_factor[d];
    f.resize(n * n);
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t v = 0; v < n; ++v) {
        // The same expressions as the stored-row path's kernel rows (grid_gp.cpp, fillKernelRow).
        const double diff = m_coords[d][i] - m_coords[d][v];
        double value = separable ? std::exp(-diff * diff * m_formula.seScale) : diff * diff;
        if (separable && d == 0) value *= m_formula.signalVariance;
        f[i * n + v] = value;
      }
    }
  }
  if (!separable) {
    auto table = std::make_shared<KernelRowTable>(m_formula, m_coords, kMaxTableEntries);
    if (!table->empty()) m_table = std::move(table);
  }
}

KernelRowSum::KernelRowSum(const KernelRowSum& other)
    : m_formula(other.m_formula),
      m_coords(other.m_coords),
      m_counts(other.m_counts),
      m_stride(other.m_stride),
      m_factor(other.m_factor),
      m_table(other.m_table),
      m_fuseLastLevels(other.m_fuseLastLevels) {}

KernelRowSum& KernelRowSum::operator=(const KernelRowSum& other) {
  if (this != &other) *this = KernelRowSum(other);
  return *this;
}

double KernelRowSum::between(std::span<const int> a, std::span<const int> b) const {
  const std::size_t dims = m_counts.size();
  const auto term = [&](std::size_t d) {
    return m_factor[d][static_cast<std::size_t>(a[d]) * m_counts[d] + static_cast<std::size_t>(b[d])];
  };
  if (m_formula.type == KernelType::SquaredExponential) {
    double prefix = 1.0;
    for (std::size_t d = 0; d + 1 < dims; ++d) prefix *= term(d);
    return prefix * term(dims - 1);
  }
  if (m_table) return m_table->between(a, b);
  double prefix = 0.0;
  for (std::size_t d = 0; d + 1 < dims; ++d) prefix += term(d);
  const double squaredDistance = prefix + term(dims - 1);
  double value = 0.0;
  m_formula.evaluate(&squaredDistance, &value, 1);
  return value;
}

double KernelRowSum::apply(std::span<const std::vector<int>> cells, std::span<const double> coefficients,
                           unsigned threads, const Visitor& visit) {
  if (m_formula.type == KernelType::SquaredExponential) return applyProduct(cells, coefficients, threads, visit);
  if (m_table) return applyTable(cells, coefficients, threads, visit);
  return applyDirect(cells, coefficients, threads, visit);
}

// Level L holds one block per distinct prefix (t_0 … t_{L−1}) of the training cells: the sum over the cells with
// that prefix of c_j Π_{d ≥ L} e_d(·, t_jd), over dimensions L … D−1 (Π_{d ≥ L} n_d values). Level D is the
// coefficients themselves (cells sorted by flat index, repeats summed); a block of level L−1 is the sum over its
// children v of e_{L−1}(·, v) ⊗ child. Level 0 would be the whole row: it is formed a run at a time and handed to
// the visitor instead of being stored.
double KernelRowSum::applyProduct(std::span<const std::vector<int>> cells, std::span<const double> coefficients,
                                  unsigned threads, const Visitor& visit) {
  const std::size_t dims = m_counts.size();
  std::vector<std::size_t> flat(cells.size());
  for (std::size_t j = 0; j < cells.size(); ++j) {
    std::size_t index = 0;
    for (std::size_t d = 0; d < dims; ++d) index = index * m_counts[d] + static_cast<std::size_t>(cells[j][d]);
    flat[j] = index;
  }
  std::vector<std::size_t> order(cells.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return flat[a] != flat[b] ? flat[a] < flat[b] : a < b; });
  std::vector<std::size_t> keys;  // the current level's prefixes as flat indices over dimensions 0 … L−1
  std::vector<double>& current = m_levelA;
  current.clear();
  for (const std::size_t j : order) {
    if (keys.empty() || keys.back() != flat[j]) {
      keys.push_back(flat[j]);
      current.push_back(coefficients[j]);
    } else {
      current.back() += coefficients[j];
    }
  }

  // With three or more dimensions levels 2 and 1 (each up to M values) are not stored either: the fused pass
  // forms them a tile at a time from level 3 (fusedLastLevels).
  const bool fused = m_fuseLastLevels && dims >= 3 && fusedScratchFits();
  const std::size_t lowest = fused ? 4 : 2;
  std::size_t block = 1;  // Π_{d ≥ L} n_d
  for (std::size_t level = dims; level >= lowest; --level) {
    const std::size_t dim = level - 1;
    const std::size_t n = m_counts[dim];
    std::vector<std::size_t> parentKeys;
    std::vector<std::size_t> firstChild;
    groupByParent(keys, n, parentKeys, firstChild);
    const std::size_t parentBlock = n * block;
    std::vector<double>& next = m_levelB;
    // Every value is written below (combine overwrites each parent's n · block values), so no zero fill.
    if (next.size() < parentKeys.size() * parentBlock) next.resize(parentKeys.size() * parentBlock);
    const std::size_t chunks = chunksOf(block);
    const double* factor = m_factor[dim].data();
    const double* in = current.data();
    double* out = next.data();
    parallelFor(parentKeys.size() * chunks, threads, [&](std::size_t begin, std::size_t end) {
      std::vector<const double*> sources;
      std::vector<double> weights;
      for (std::size_t task = begin; task < end; ++task) {
        const std::size_t parent = task / chunks;
        const std::size_t lo = (task % chunks) * kChunk;
        const std::size_t length = std::min(kChunk, block - lo);
        sources.clear();
        for (std::size_t child = firstChild[parent]; child < firstChild[parent + 1]; ++child) {
          sources.push_back(in + child * block + lo);
        }
        weights.resize(sources.size());
        for (std::size_t i = 0; i < n; ++i) {
          for (std::size_t child = firstChild[parent]; child < firstChild[parent + 1]; ++child) {
            weights[child - firstChild[parent]] = factor[i * n + keys[child] % n];
          }
          combine(out + parent * parentBlock + i * block + lo, true, sources.data(), weights.data(), sources.size(),
                  length);
        }
      }
    });
    std::swap(m_levelA, m_levelB);
    keys = std::move(parentKeys);
    block = parentBlock;
  }
  if (fused) return fusedLastLevels(keys, block, threads, visit);

  // Level 0, a run of kChunk cells at a time for every value of dimension 0: its partial results go in slots
  // ordered by (run, value), summed in that order at the end.
  const std::size_t n0 = m_counts[0];
  const std::size_t chunks = chunksOf(block);
  std::vector<double> partial(chunks * n0, 0.0);
  const double* factor = m_factor[0].data();
  const double* in = m_levelA.data();
  parallelFor(chunks, threads, [&](std::size_t begin, std::size_t end) {
    std::vector<double> values(kChunk);
    std::vector<const double*> sources(keys.size());
    std::vector<double> weights(keys.size());
    for (std::size_t chunk = begin; chunk < end; ++chunk) {
      const std::size_t lo = chunk * kChunk;
      const std::size_t length = std::min(kChunk, block - lo);
      for (std::size_t k = 0; k < keys.size(); ++k) sources[k] = in + k * block + lo;
      for (std::size_t i = 0; i < n0; ++i) {
        for (std::size_t k = 0; k < keys.size(); ++k) weights[k] = factor[i * n0 + keys[k]];
        combine(values.data(), true, sources.data(), weights.data(), keys.size(), length);
        partial[chunk * n0 + i] = visit(i * block + lo, values.data(), length);
      }
    }
  });
  return std::accumulate(partial.begin(), partial.end(), 0.0);
}

// Whether the fused pass's buffers stay small per thread: its level-1 buffer holds up to n_1 · (kTile / kChunk + 1)
// runs times n_0 prefixes, its level-2 buffer up to n_1 children over kTile + 2 · kChunk cells. On grids whose first
// two dimensions are both long (1000 × 1000 × …) that would exceed the stored levels themselves.
bool KernelRowSum::fusedScratchFits() const {
  constexpr std::size_t kMaxValues = std::size_t{1} << 22;  // 32 MiB per thread
  const std::size_t n0 = m_counts[0];
  const std::size_t n1 = m_counts[1];
  const std::size_t level1 = n1 * (kTile / kChunk + 1) * n0 * kChunk;
  const std::size_t level2 = n1 * (kTile + 2 * kChunk);
  return level1 + level2 <= kMaxValues;
}

// Levels 2, 1 and 0 of applyProduct without storing levels 2 and 1 (M values each on the robot's 15⁶ grid, written
// and read back once per add: most of the pass's memory traffic). The grid's level-0 runs (kChunk cells of a
// level-1 block, one per value of dimension 0) are grouped into tiles by where they start within a level-2 block;
// per tile and level-1 prefix, the level-2 values the tile's runs need (kTile + kChunk of each child block, plus
// the head of the blocks where a run crosses into the next value of dimension 1) are formed from level 3 into a
// small buffer and combined into the runs' level-1 values, which level 0 then combines as before. Every value is
// formed by combine() from the same sources with the same weights as the stored levels', and the visits and their
// partial results are the same, so the results are bit for bit those of the stored levels (for any thread count).
double KernelRowSum::fusedLastLevels(const std::vector<std::size_t>& keys3, std::size_t block3, unsigned threads,
                                     const Visitor& visit) {
  const std::size_t n0 = m_counts[0];
  const std::size_t n1 = m_counts[1];
  const std::size_t n2 = m_counts[2];
  const std::size_t block2 = n2 * block3;
  const std::size_t block1 = n1 * block2;
  std::vector<std::size_t> keys2;
  std::vector<std::size_t> first2;
  groupByParent(keys3, n2, keys2, first2);
  std::vector<std::size_t> keys1;
  std::vector<std::size_t> first1;
  groupByParent(keys2, n1, keys1, first1);
  std::size_t widest = 0;  // the most level-2 children of one level-1 prefix
  for (std::size_t k = 0; k < keys1.size(); ++k) widest = std::max(widest, first1[k + 1] - first1[k]);

  const std::size_t chunks = chunksOf(block1);
  const std::size_t tiles = (block2 + kTile - 1) / kTile;
  const std::size_t prefixes = keys1.size();
  std::vector<double> partial(chunks * n0, 0.0);
  const double* level3 = m_levelA.data();
  const double* factor0 = m_factor[0].data();
  const double* factor1 = m_factor[1].data();
  const double* factor2 = m_factor[2].data();
  parallelFor(tiles, threads, [&](std::size_t begin, std::size_t end) {
    // A run's part within one level-2 block: run `local` of the tile, value i1 of dimension 1, cells [r, r + length)
    // of the block, at offset `at` of the run.
    struct Piece {
      std::size_t local;
      std::size_t i1;
      std::size_t r;
      std::size_t length;
      std::size_t at;
    };
    std::vector<Piece> pieces;
    std::vector<std::size_t> runs;  // the tile's level-0 runs (their chunk numbers)
    std::vector<double> level1;     // [run][level-1 prefix][kChunk]
    std::vector<double> level2;     // [child][main range, then head range]
    std::vector<double> values(kChunk);
    std::vector<const double*> sources;
    std::vector<double> weights;
    // Level 2's values of child `q` over cells [from, to) of its block, into out[0 … to − from).
    const auto formLevel2 = [&](std::size_t q, std::size_t from, std::size_t to, double* out) {
      for (std::size_t r = from; r < to;) {
        const std::size_t i2 = r / block3;
        const std::size_t within = r % block3;
        const std::size_t length = std::min(to - r, block3 - within);
        sources.clear();
        weights.clear();
        for (std::size_t child = first2[q]; child < first2[q + 1]; ++child) {
          sources.push_back(level3 + child * block3 + within);
          weights.push_back(factor2[i2 * n2 + keys3[child] % n2]);
        }
        combine(out + (r - from), true, sources.data(), weights.data(), sources.size(), length);
        r += length;
      }
    };
    for (std::size_t tile = begin; tile < end; ++tile) {
      const std::size_t lo = tile * kTile;
      const std::size_t hi = std::min(block2, lo + kTile);
      pieces.clear();
      runs.clear();
      std::size_t mainEnd = lo;  // level-2 cells [lo, mainEnd) and [0, headEnd) are needed
      std::size_t headEnd = 0;
      for (std::size_t i1 = 0; i1 < n1; ++i1) {
        const std::size_t from = i1 * block2 + lo;
        const std::size_t to = std::min(block1, i1 * block2 + hi);
        for (std::size_t start = (from + kChunk - 1) / kChunk * kChunk; start < to; start += kChunk) {
          const std::size_t local = runs.size();
          runs.push_back(start / kChunk);
          const std::size_t length = std::min(kChunk, block1 - start);
          for (std::size_t at = 0; at < length;) {
            const std::size_t p = start + at;
            const std::size_t r = p % block2;
            const std::size_t piece = std::min(length - at, block2 - r);
            pieces.push_back(Piece{local, p / block2, r, piece, at});
            if (at == 0) {
              mainEnd = std::max(mainEnd, r + piece);
            } else {
              headEnd = std::max(headEnd, piece);  // a continuation starts a block: r == 0
            }
            at += piece;
          }
        }
      }
      if (runs.empty()) continue;
      const std::size_t mainLength = mainEnd - lo;
      const std::size_t span = mainLength + headEnd;
      // Each run's cells [0, length) of every prefix are written by its pieces before level 0 reads them.
      if (level1.size() < runs.size() * prefixes * kChunk) level1.resize(runs.size() * prefixes * kChunk);
      if (level2.size() < widest * span) level2.resize(widest * span);
      for (std::size_t k = 0; k < prefixes; ++k) {
        const std::size_t qFirst = first1[k];
        const std::size_t qEnd = first1[k + 1];
        for (std::size_t q = qFirst; q < qEnd; ++q) {
          double* out = level2.data() + (q - qFirst) * span;
          formLevel2(q, lo, mainEnd, out);
          if (headEnd > 0) formLevel2(q, 0, headEnd, out + mainLength);
        }
        for (const Piece& piece : pieces) {
          sources.clear();
          weights.clear();
          for (std::size_t q = qFirst; q < qEnd; ++q) {
            const double* base = level2.data() + (q - qFirst) * span;
            sources.push_back(piece.at == 0 ? base + (piece.r - lo) : base + mainLength + piece.r);
            weights.push_back(factor1[piece.i1 * n1 + keys2[q] % n1]);
          }
          combine(level1.data() + (piece.local * prefixes + k) * kChunk + piece.at, true, sources.data(),
                  weights.data(), sources.size(), piece.length);
        }
      }
      sources.resize(prefixes);
      weights.resize(prefixes);
      for (std::size_t local = 0; local < runs.size(); ++local) {
        const std::size_t chunk = runs[local];
        const std::size_t start = chunk * kChunk;
        const std::size_t length = std::min(kChunk, block1 - start);
        for (std::size_t k = 0; k < prefixes; ++k) sources[k] = level1.data() + (local * prefixes + k) * kChunk;
        for (std::size_t i = 0; i < n0; ++i) {
          for (std::size_t k = 0; k < prefixes; ++k) weights[k] = factor0[i * n0 + keys1[k]];
          combine(values.data(), true, sources.data(), weights.data(), prefixes, length);
          partial[chunk * n0 + i] = visit(i * block1 + start, values.data(), length);
        }
      }
    }
  });
  return std::accumulate(partial.begin(), partial.end(), 0.0);
}

// Each run along the last dimension sums the N kernel rows there: the squared distance is the prefix over the
// other dimensions plus the last dimension's term, evaluated a run at a time by the batch formula.
double KernelRowSum::applyDirect(std::span<const std::vector<int>> cells, std::span<const double> coefficients,
                                 unsigned threads, const Visitor& visit) {
  const std::size_t dims = m_counts.size();
  const std::size_t nLast = m_counts[dims - 1];
  const std::size_t runs = m_stride[0] / nLast;
  std::vector<double> partial(runs, 0.0);
  parallelFor(runs, threads, [&](std::size_t begin, std::size_t end) {
    std::vector<double> acc(nLast);
    std::vector<double> squared(nLast);
    std::vector<double> value(nLast);
    std::vector<std::size_t> index(dims, 0);  // the run's cell in dimensions 0 … D−2
    for (std::size_t run = begin; run < end; ++run) {
      std::size_t rest = run;
      for (std::size_t d = dims - 1; d > 0; --d) {
        index[d - 1] = rest % m_counts[d - 1];
        rest /= m_counts[d - 1];
      }
      std::fill(acc.begin(), acc.end(), 0.0);
      for (std::size_t j = 0; j < cells.size(); ++j) {
        double prefix = 0.0;
        for (std::size_t d = 0; d + 1 < dims; ++d) {
          prefix += m_factor[d][index[d] * m_counts[d] + static_cast<std::size_t>(cells[j][d])];
        }
        const double* last = m_factor[dims - 1].data() + static_cast<std::size_t>(cells[j][dims - 1]) * nLast;
        accumulateKernel(m_formula, prefix, last, coefficients[j], squared.data(), value.data(), acc.data(), nLast);
      }
      partial[run] = visit(run * nLast, acc.data(), nLast);
    }
  });
  return std::accumulate(partial.begin(), partial.end(), 0.0);
}

// applyDirect with the kernel values read from the table, a plane of the last two dimensions at a time: per plane
// and training cell the leading dimensions' terms give a base index, dimension D−2's term is added per run, and the
// last dimension's mirrored terms, shifted by the training cell's coordinate, index the run. Each cell's sum over
// the training cells is taken in the same order on every thread.
double KernelRowSum::applyTable(std::span<const std::vector<int>> cells, std::span<const double> coefficients,
                                unsigned threads, const Visitor& visit) {
  const std::size_t dims = m_counts.size();
  const std::size_t nLast = m_counts[dims - 1];
  // Planes over the last two dimensions (the last one alone on a 1-D grid), each a block of whole runs.
  const std::size_t lead = dims >= 2 ? dims - 2 : 0;
  const std::size_t nPrev = dims >= 2 ? m_counts[dims - 2] : 1;
  const std::uint32_t zero = 0;
  const std::uint32_t* prevTerm = dims >= 2 ? m_table->term(dims - 2) : &zero;
  const std::size_t planes = m_stride[0] / (nPrev * nLast);
  const std::size_t count = cells.size();
  // The training cells' coordinates, one contiguous row each.
  std::vector<int> at(count * dims);
  for (std::size_t j = 0; j < count; ++j) std::copy(cells[j].begin(), cells[j].end(), at.begin() + j * dims);
  const double* values = m_table->values();
  const std::uint32_t* mirrored = m_table->mirrored(dims - 1);
  std::vector<double> partial(planes * nPrev, 0.0);  // one per run, in grid order
  parallelFor(planes, threads, [&](std::size_t begin, std::size_t end) {
    std::vector<double> acc(nPrev * nLast);
    std::vector<int> index(lead + 1, 0);  // the plane's cell in dimensions 0 … D−3
    for (std::size_t plane = begin; plane < end; ++plane) {
      std::size_t rest = plane;
      for (std::size_t d = lead; d > 0; --d) {
        index[d - 1] = static_cast<int>(rest % m_counts[d - 1]);
        rest /= m_counts[d - 1];
      }
      std::fill(acc.begin(), acc.end(), 0.0);
      // Four training cells at a time (the last group may hold fewer).
      for (std::size_t first = 0; first < count; first += 4) {
        const std::size_t group = std::min<std::size_t>(4, count - first);
        std::size_t base[4];
        int tPrev[4];
        const std::uint32_t* last[4];
        for (std::size_t k = 0; k < group; ++k) {
          const int* t = at.data() + (first + k) * dims;
          base[k] = 0;
          for (std::size_t d = 0; d < lead; ++d) base[k] += m_table->term(d)[std::abs(index[d] - t[d])];
          tPrev[k] = dims >= 2 ? t[dims - 2] : 0;
          last[k] = mirrored + (nLast - 1) - static_cast<std::size_t>(t[dims - 1]);
        }
        accumulateTabulated(values, base, prevTerm, nPrev, tPrev, last, nLast, coefficients.data() + first, group,
                            acc.data());
      }
      for (std::size_t p = 0; p < nPrev; ++p) {
        const std::size_t run = plane * nPrev + p;
        partial[run] = visit(run * nLast, acc.data() + p * nLast, nLast);
      }
    }
  });
  return std::accumulate(partial.begin(), partial.end(), 0.0);
}

}  // namespace infosearch::core::detail
