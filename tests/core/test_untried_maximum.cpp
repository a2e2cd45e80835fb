// untriedMaximum() (selection_function.h): the maximum over the untried non-NaN values of a range, how often it
// occurs and where first, whichever of its loops the CPU runs (docs/method.md "Rows recomputed instead of stored"),
// against a plain scan written here: ties, NaN, ±inf, ±0, tried cells, every alignment and short ranges.
#include "infosearch/core/selection_function.h"

#include <QtTest/QtTest>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

using namespace infosearch::core;

namespace {

// The definition, one cell at a time: the first untried non-NaN value above every earlier one, and its equals.
UntriedMaximum plainScan(const std::vector<double>& values, const std::vector<unsigned char>& tried, std::size_t from,
                         std::size_t to) {
  UntriedMaximum result;
  bool any = false;
  for (std::size_t i = from; i < to; ++i) {
    const double v = values[i];
    if (tried[i] || std::isnan(v)) continue;
    if (!any || v > result.best) {
      result = UntriedMaximum{v, 1, i};
      any = true;
    } else if (v == result.best) {
      ++result.count;
    }
  }
  return any ? result : UntriedMaximum{};
}

bool sameMaximum(const UntriedMaximum& a, const UntriedMaximum& b) {
  // The best value compares as a number: +0 and −0 are the same maximum (which of them is kept is not defined).
  return a.count == b.count && a.first == b.first && (a.best == b.best || (a.count == 0 && b.count == 0));
}

// Values drawn from a few levels (ties), with NaN, ±inf and ±0 among them; cells tried with probability `share`.
void draw(std::mt19937_64& rng, std::vector<double>& values, std::vector<unsigned char>& tried, double share,
          bool specials) {
  std::uniform_int_distribution<int> level(0, 6);
  std::uniform_int_distribution<int> special(0, 40);
  std::bernoulli_distribution triedDraw(share);
  const double inf = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < values.size(); ++i) {
    values[i] = static_cast<double>(level(rng)) / 6.0;
    tried[i] = triedDraw(rng) ? 1 : 0;
    if (!specials) continue;
    switch (special(rng)) {
      case 0:
        values[i] = std::numeric_limits<double>::quiet_NaN();
        break;
      case 1:
        values[i] = -inf;
        break;
      case 2:
        values[i] = -0.0;
        break;
      case 3:
        values[i] = inf;
        break;
      default:
        break;
    }
  }
}

}  // namespace

class TestUntriedMaximum : public QObject {
  Q_OBJECT

private slots:
  // Random ranges (every start modulo 8, lengths from 0 to a few hundred) over values with and without specials.
  void matchesThePlainScan() {
    std::mt19937_64 rng(3);
    for (int round = 0; round < 200; ++round) {
      const std::size_t size = 1 + static_cast<std::size_t>(rng() % 700);
      std::vector<double> values(size);
      std::vector<unsigned char> tried(size);
      draw(rng, values, tried, round % 4 == 0 ? 0.9 : 0.2, round % 2 == 0);
      for (int range = 0; range < 20; ++range) {
        const std::size_t from = static_cast<std::size_t>(rng() % size);
        const std::size_t to = from + static_cast<std::size_t>(rng() % (size - from + 1));
        const UntriedMaximum expected = plainScan(values, tried, from, to);
        const UntriedMaximum got = untriedMaximum(values, tried, from, to);
        if (!sameMaximum(got, expected)) {
          QFAIL(qPrintable(QStringLiteral("round %1 [%2, %3): got (%4, %5, %6), expected (%7, %8, %9)")
                               .arg(round)
                               .arg(from)
                               .arg(to)
                               .arg(got.best)
                               .arg(got.count)
                               .arg(got.first)
                               .arg(expected.best)
                               .arg(expected.count)
                               .arg(expected.first)));
        }
      }
    }
  }

  // Special ranges: every untried value −inf (counted, first set), every one NaN or tried (no count), the maximum
  // only in the tail past the last whole group of eight, and +inf among ties.
  void edgeCases() {
    const double inf = std::numeric_limits<double>::infinity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::vector<double> lowest(37, -inf);
    std::vector<unsigned char> tried(37, 0);
    tried[0] = tried[5] = 1;
    UntriedMaximum m = untriedMaximum(lowest, tried, 0, 37);
    QCOMPARE(m.count, std::size_t{35});
    QCOMPARE(m.first, std::size_t{1});
    QVERIFY(m.best == -inf);

    std::vector<double> none(37, nan);
    for (std::size_t i = 0; i < 37; i += 2) none[i] = 1.0;
    std::vector<unsigned char> evenTried(37, 0);
    for (std::size_t i = 0; i < 37; i += 2) evenTried[i] = 1;
    m = untriedMaximum(none, evenTried, 0, 37);
    QCOMPARE(m.count, std::size_t{0});
    QCOMPARE(m.first, std::size_t{0});

    std::vector<double> tail(35, 0.5);
    tail[33] = 2.0;
    m = untriedMaximum(tail, std::vector<unsigned char>(35, 0), 1, 35);
    QCOMPARE(m.count, std::size_t{1});
    QCOMPARE(m.first, std::size_t{33});
    QCOMPARE(m.best, 2.0);

    std::vector<double> infinite(40, 3.0);
    infinite[9] = infinite[30] = inf;
    std::vector<unsigned char> noneTried(40, 0);
    m = untriedMaximum(infinite, noneTried, 0, 40);
    QCOMPARE(m.count, std::size_t{2});
    QCOMPARE(m.first, std::size_t{9});
    noneTried[9] = 1;
    m = untriedMaximum(infinite, noneTried, 0, 40);
    QCOMPARE(m.count, std::size_t{1});
    QCOMPARE(m.first, std::size_t{30});
  }
};

QTEST_APPLESS_MAIN(TestUntriedMaximum)

#include "test_untried_maximum.moc"
