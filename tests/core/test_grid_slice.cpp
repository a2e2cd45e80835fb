// Grid slices (core/grid_slice.h): cuts and Max/Mean projections compared with a naive reference that visits every
// flat index through ParameterSpace::multiIndex, for 1-D … 5-D spaces with unequal counts, every (x, y) pair,
// random cuts and NaN-laden fields; trial placement; validation messages; ParameterSpace::stride/multiIndex(span).
#include "infosearch/core/grid_slice.h"

#include <QtTest/QtTest>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

using namespace infosearch::core;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

ParameterSpace makeSpace(const std::vector<int>& counts) {
  std::vector<Dimension> dims;
  for (std::size_t d = 0; d < counts.size(); ++d) {
    const double lo = -1.0 + 0.25 * static_cast<double>(d);
    std::string name = std::to_string(d);
    name.insert(name.begin(), 'q');  // (not "q" + …: GCC 12 warns falsely about that, -Wrestrict)
    dims.push_back({name, "rad", lo, counts[d] == 1 ? lo : lo + 2.0 + static_cast<double>(d), counts[d]});
  }
  return ParameterSpace(std::move(dims));
}

// Random values in [-3, 3], about `nanShare` of them NaN and a few ±inf.
std::vector<double> randomField(const ParameterSpace& space, std::mt19937_64& rng, double nanShare) {
  std::uniform_real_distribution<double> value(-3.0, 3.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> field(space.size());
  for (double& v : field) {
    const double r = u(rng);
    v = r < nanShare ? kNaN : (r < nanShare + 0.005 ? -kInf : value(rng));
  }
  return field;
}

bool isHidden(const SliceSpec& spec, std::size_t dims, std::size_t d) {
  return d != spec.xDim && !(dims > 1 && d == spec.yDim);
}

// The slice computed the slow way: every flat index, its multi-index, its cell.
std::vector<double> referenceSlice(const ParameterSpace& space, const SliceSpec& spec, const std::vector<double>& f) {
  const std::size_t dims = space.dimensions();
  const int cx = space.dimension(spec.xDim).count;
  const int cy = dims > 1 ? space.dimension(spec.yDim).count : 1;
  std::vector<double> sum(static_cast<std::size_t>(cx * cy), 0.0);
  std::vector<double> best(sum.size(), kNaN);
  std::vector<int> count(sum.size(), 0);
  std::vector<double> cut(sum.size(), kNaN);
  std::vector<int> cutHits(sum.size(), 0);
  for (std::size_t i = 0; i < space.size(); ++i) {
    const std::vector<int> multi = space.multiIndex(i);
    const std::vector<double> values = space.values(i);
    const int col = multi[spec.xDim];
    const int row = dims > 1 ? multi[spec.yDim] : 0;
    // The cell's axis values are the point's own parameter values.
    if (values[spec.xDim] != space.dimension(spec.xDim).value(col)) qFatal("reference: x value mismatch");
    const auto cell = static_cast<std::size_t>(row * cx + col);
    bool inCut = true;
    for (std::size_t d = 0; d < dims; ++d) {
      if (isHidden(spec, dims, d) && multi[d] != spec.fixed[d]) inCut = false;
    }
    if (inCut) {
      cut[cell] = f[i];
      ++cutHits[cell];
    }
    if (!std::isnan(f[i])) {
      best[cell] = std::fmax(best[cell], f[i]);
      sum[cell] += f[i];
      ++count[cell];
    }
  }
  std::vector<double> out(sum.size());
  for (std::size_t c = 0; c < out.size(); ++c) {
    switch (spec.mode) {
      case SliceMode::Cut:
        if (cutHits[c] != 1) qFatal("reference: cut cell hit %d times", cutHits[c]);
        out[c] = cut[c];
        break;
      case SliceMode::Max:
        out[c] = best[c];
        break;
      case SliceMode::Mean:
        out[c] = count[c] == 0 ? kNaN : sum[c] / count[c];
        break;
    }
  }
  return out;
}

bool sameValue(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  if (std::isinf(a) || std::isinf(b)) return a == b;
  return std::abs(a - b) <= 1e-12 * (1.0 + std::abs(b));
}

const char* modeName(SliceMode mode) {
  return mode == SliceMode::Cut ? "cut" : (mode == SliceMode::Max ? "max" : "mean");
}

QString rejection(const ParameterSpace& space, const SliceSpec& spec) {
  try {
    validateSliceSpec(space, spec);
  } catch (const std::invalid_argument& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

}  // namespace

class TestGridSlice : public QObject {
  Q_OBJECT

private slots:
  void strideAndSpanMultiIndexAgreeWithTheSpace() {
    const ParameterSpace space = makeSpace({3, 4, 2, 5, 3});
    std::vector<int> buffer(space.dimensions(), -1);
    for (std::size_t i = 0; i < space.size(); ++i) {
      space.multiIndex(i, buffer);
      QCOMPARE(buffer, space.multiIndex(i));
      std::size_t rebuilt = 0;
      for (std::size_t d = 0; d < space.dimensions(); ++d) rebuilt += buffer[d] * space.stride(d);
      QCOMPARE(rebuilt, i);
    }
    QCOMPARE(space.stride(4), std::size_t{1});
    QCOMPARE(space.stride(0), space.size() / 3);
    std::vector<int> wrong(4);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, space.multiIndex(0, wrong));
  }

  void slicesMatchTheNaiveReference_data() {
    QTest::addColumn<std::vector<int>>("counts");
    QTest::newRow("2-D 5x3") << std::vector<int>{5, 3};
    QTest::newRow("3-D 4x3x5") << std::vector<int>{4, 3, 5};
    QTest::newRow("3-D with a single-valued dimension") << std::vector<int>{4, 1, 3};
    QTest::newRow("5-D 3x4x2x5x3") << std::vector<int>{3, 4, 2, 5, 3};
  }

  void slicesMatchTheNaiveReference() {
    QFETCH(std::vector<int>, counts);
    const ParameterSpace space = makeSpace(counts);
    std::mt19937_64 rng(1234 + counts.size());
    const std::vector<double> field = randomField(space, rng, 0.15);
    std::vector<double> out(3, 99.0);  // reused across calls: must be resized and overwritten
    int checked = 0;
    for (std::size_t x = 0; x < space.dimensions(); ++x) {
      for (std::size_t y = 0; y < space.dimensions(); ++y) {
        if (x == y) continue;
        for (int trial = 0; trial < 4; ++trial) {
          SliceSpec spec;
          spec.xDim = x;
          spec.yDim = y;
          spec.fixed.resize(space.dimensions());
          for (std::size_t d = 0; d < space.dimensions(); ++d) {
            spec.fixed[d] = std::uniform_int_distribution<int>(0, space.dimension(d).count - 1)(rng);
          }
          for (const SliceMode mode : {SliceMode::Cut, SliceMode::Max, SliceMode::Mean}) {
            spec.mode = mode;
            sliceField(space, spec, field, out);
            const std::vector<double> expected = referenceSlice(space, spec, field);
            const SliceShape shape = sliceShape(space, spec);
            QCOMPARE(shape.columns, counts[x]);
            QCOMPARE(shape.rows, counts[y]);
            QCOMPARE(out.size(), expected.size());
            for (std::size_t c = 0; c < out.size(); ++c) {
              if (!sameValue(out[c], expected[c])) {
                QFAIL(qPrintable(QString("x=%1 y=%2 %3 cell %4: got %5, expected %6")
                                     .arg(x)
                                     .arg(y)
                                     .arg(modeName(mode))
                                     .arg(c)
                                     .arg(out[c])
                                     .arg(expected[c])));
              }
            }
            ++checked;
          }
        }
      }
    }
    QVERIFY(checked > 0);
  }

  void oneDimensionalSpaceGivesOneRow() {
    const ParameterSpace space = makeSpace({7});
    const std::vector<double> field{0.5, kNaN, -1.0, 2.0, 3.0, kInf, 4.0};
    SliceSpec spec = defaultSliceSpec(space);
    QCOMPARE(spec.yDim, std::size_t{0});
    for (const SliceMode mode : {SliceMode::Cut, SliceMode::Max, SliceMode::Mean}) {
      spec.mode = mode;
      std::vector<double> out;
      sliceField(space, spec, field, out);
      QCOMPARE(out.size(), field.size());
      for (std::size_t i = 0; i < field.size(); ++i) QVERIFY(sameValue(out[i], field[i]));
      const SlicePlacement p = placeInSlice(space, spec, 3);
      QCOMPARE(p.column, 3);
      QCOMPARE(p.row, 0);
      QVERIFY(p.inCut);
    }
  }

  void projectionsIgnoreNaNAndAreNaNOnlyWhenAllAre() {
    const ParameterSpace space = makeSpace({2, 3, 4});
    std::vector<double> field(space.size(), kNaN);
    // Cell (x=q0=1, y=q2=2): hidden q1 values NaN, -2, -inf  → max -2, mean -inf.
    // Cell (x=1, y=3): hidden values 1, NaN, 5 → max 5, mean 3.  Everything else stays NaN.
    const std::vector<int> a0{1, 0, 2}, a1{1, 1, 2}, a2{1, 2, 2};
    field[space.index(a1)] = -2.0;
    field[space.index(a2)] = -kInf;
    const std::vector<int> b0{1, 0, 3}, b2{1, 2, 3};
    field[space.index(b0)] = 1.0;
    field[space.index(b2)] = 5.0;
    SliceSpec spec{0, 2, SliceMode::Max, {0, 0, 0}};
    std::vector<double> out;
    sliceField(space, spec, field, out);
    QCOMPARE(out.size(), std::size_t{8});
    auto at = [&](int col, int row) { return out[static_cast<std::size_t>(row * 2 + col)]; };
    QCOMPARE(at(1, 2), -2.0);
    QCOMPARE(at(1, 3), 5.0);
    QVERIFY(std::isnan(at(0, 0)) && std::isnan(at(1, 0)) && std::isnan(at(0, 3)));
    spec.mode = SliceMode::Mean;
    sliceField(space, spec, field, out);
    QCOMPARE(at(1, 2), -kInf);
    QCOMPARE(at(1, 3), 3.0);
    QVERIFY(std::isnan(at(0, 0)) && std::isnan(at(1, 1)));
  }

  void trialsArePlacedAtTheirCellAndFlaggedInCut() {
    const ParameterSpace space = makeSpace({3, 4, 2, 5, 3});
    std::mt19937_64 rng(7);
    for (std::size_t x = 0; x < space.dimensions(); ++x) {
      for (std::size_t y = 0; y < space.dimensions(); ++y) {
        if (x == y) continue;
        SliceSpec spec{x, y, SliceMode::Cut, {}};
        for (std::size_t d = 0; d < space.dimensions(); ++d) {
          spec.fixed.push_back(std::uniform_int_distribution<int>(0, space.dimension(d).count - 1)(rng));
        }
        int inCut = 0;
        for (std::size_t i = 0; i < space.size(); ++i) {
          const std::vector<int> multi = space.multiIndex(i);
          bool expectedInCut = true;
          for (std::size_t d = 0; d < space.dimensions(); ++d) {
            if (d != x && d != y && multi[d] != spec.fixed[d]) expectedInCut = false;
          }
          spec.mode = SliceMode::Cut;
          const SlicePlacement cut = placeInSlice(space, spec, i);
          QCOMPARE(cut.column, multi[x]);
          QCOMPARE(cut.row, multi[y]);
          QCOMPARE(cut.inCut, expectedInCut);
          inCut += cut.inCut ? 1 : 0;
          spec.mode = SliceMode::Max;
          const SlicePlacement projected = placeInSlice(space, spec, i);
          QCOMPARE(projected.column, multi[x]);
          QCOMPARE(projected.row, multi[y]);
          QVERIFY(!projected.inCut);
        }
        // Exactly one grid point per cell lies in the cut.
        QCOMPARE(inCut, space.dimension(x).count * space.dimension(y).count);
      }
    }
    // No hidden extent: a projection is the field itself, so its points are in the slice.
    const ParameterSpace flat = makeSpace({4, 1, 3});
    const SliceSpec spec{2, 0, SliceMode::Mean, {0, 0, 0}};
    QVERIFY(placeInSlice(flat, spec, 5).inCut);
    QVERIFY_THROWS_EXCEPTION(std::out_of_range, placeInSlice(flat, spec, flat.size()));
  }

  void invalidSpecsAreRejectedWithAReason() {
    const ParameterSpace space = makeSpace({3, 4, 5});
    QVERIFY(rejection(space, defaultSliceSpec(space)).isEmpty());
    QVERIFY(rejection(space, {0, 0, SliceMode::Cut, {0, 0, 0}}).contains("both dimension 0"));
    QVERIFY(rejection(space, {3, 0, SliceMode::Cut, {0, 0, 0}}).contains("x dimension 3 out of range"));
    QVERIFY(rejection(space, {0, 7, SliceMode::Max, {0, 0, 0}}).contains("y dimension 7 out of range"));
    QVERIFY(rejection(space, {0, 1, SliceMode::Cut, {0, 0}}).contains("fixed has 2 value indices"));
    const QString outside = rejection(space, {0, 1, SliceMode::Cut, {0, 0, 5}});
    QVERIFY2(outside.contains("fixed value index 5") && outside.contains("'q2'") && outside.contains("[0, 4]"),
             qPrintable(outside));
    QVERIFY(!rejection(space, {0, 1, SliceMode::Cut, {0, 0, -1}}).isEmpty());
    std::vector<double> shortField(space.size() - 1, 0.0), out;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, sliceField(space, defaultSliceSpec(space), shortField, out));
  }

  void defaultSpecCutsThroughTheMiddle() {
    const ParameterSpace space = makeSpace({3, 4, 5, 6});
    const SliceSpec spec = defaultSliceSpec(space);
    QCOMPARE(spec.xDim, std::size_t{0});
    QCOMPARE(spec.yDim, std::size_t{1});
    QCOMPARE(spec.mode, SliceMode::Cut);
    QCOMPARE(spec.fixed, (std::vector<int>{1, 2, 2, 3}));
  }

  void finiteRangeSkipsNaNAndInfinity() {
    const std::vector<double> values{kNaN, 2.0, -kInf, -1.5, kInf, 0.25};
    const auto range = finiteRange(values);
    QVERIFY(range.has_value());
    QCOMPARE(range->lo, -1.5);
    QCOMPARE(range->hi, 2.0);
    const std::vector<double> none{kNaN, kInf};
    QVERIFY(!finiteRange(none).has_value());
    QVERIFY(!finiteRange({}).has_value());
  }
};

QTEST_APPLESS_MAIN(TestGridSlice)
#include "test_grid_slice.moc"
