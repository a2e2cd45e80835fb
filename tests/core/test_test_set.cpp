// TestSet::fromCsv, the custom test-set file (docs/sessions.md "Test sets"): what it accepts and the exact error
// each kind of bad line gives.
#include "infosearch/core/test_set.h"

#include <QTemporaryDir>
#include <QtTest>

#include <fstream>
#include <stdexcept>
#include <string>

using infosearch::core::TestSet;

namespace {

std::string errorOf(const std::string& path) {
  try {
    TestSet::fromCsv(path);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "(no error)";
}

}  // namespace

class TestTestSet : public QObject {
  Q_OBJECT
private slots:
  void init() { QVERIFY(m_dir.isValid()); }

  void readsTargetsHeaderCommentsAndBlankLines() {
    const std::string path = write("targets.csv",
                                   "# three targets\n"
                                   "angle,distance\n"
                                   "\n"
                                   "-20,15\r\n"
                                   "  10.5 , 7.25  \n"
                                   "   # indented comment\n"
                                   "+3e1,0\n");
    const TestSet set = TestSet::fromCsv(path);
    QCOMPARE(set.name, std::string("targets.csv"));
    QCOMPARE(set.targets.size(), std::size_t(3));
    QCOMPARE(set.targets[0].angle, -20.0);
    QCOMPARE(set.targets[0].distance, 15.0);
    QCOMPARE(set.targets[1].angle, 10.5);
    QCOMPARE(set.targets[1].distance, 7.25);
    QCOMPARE(set.targets[2].angle, 30.0);
    QCOMPARE(set.targets[2].distance, 0.0);
    QCOMPARE(set.angles, (std::vector<double>{-20.0, 10.5, 30.0}));
    QCOMPARE(set.distances, (std::vector<double>{0.0, 7.25, 15.0}));
  }

  void aFileNamedLikeAPresetIsNotThatPreset() {
    // A session's own evaluations are those on its preset's name (Session::loggedEvaluations()).
    QCOMPARE(TestSet::fromCsv(write("sim-paper", "0,10\n")).name, std::string("sim-paper (file)"));
    QCOMPARE(TestSet::fromCsv(write("robot-paper", "0,10\n")).name, std::string("robot-paper (file)"));
    QCOMPARE(TestSet::fromCsv(write("sim-paper.csv", "0,10\n")).name, std::string("sim-paper.csv"));
  }

  void headerIsOptional() {
    const TestSet set = TestSet::fromCsv(write("plain.csv", "0,10\n0,20\n5,10\n"));
    QCOMPARE(set.targets.size(), std::size_t(3));
    QCOMPARE(set.angles, (std::vector<double>{0.0, 5.0}));
    QCOMPARE(set.distances, (std::vector<double>{10.0, 20.0}));
  }

  void badLinesNameFileLineAndText() {
    const std::string bad = write("targets.csv", "angle,distance\n0,10\n\nabc,3\n");
    QCOMPARE(errorOf(bad), bad + " line 4: expected 'angle,distance' (two numbers), got 'abc,3'");
    const std::string three = write("three.csv", "1,2,3\n");
    QCOMPARE(errorOf(three), three + " line 1: expected 'angle,distance' (two numbers), got '1,2,3'");
    const std::string one = write("one.csv", "# c\n12\n");
    QCOMPARE(errorOf(one), one + " line 2: expected 'angle,distance' (two numbers), got '12'");
    const std::string locale = write("locale.csv", "1;5\n");
    QCOMPARE(errorOf(locale), locale + " line 1: expected 'angle,distance' (two numbers), got '1;5'");
    // A header after the first target is not a header.
    const std::string lateHeader = write("late.csv", "1,5\nangle,distance\n");
    QCOMPARE(errorOf(lateHeader),
             lateHeader + " line 2: expected 'angle,distance' (two numbers), got 'angle,distance'");
  }

  void nonFiniteAndNegativeDistanceAreErrors() {
    const std::string inf = write("inf.csv", "0,10\ninf,3\n");
    QCOMPARE(errorOf(inf), inf + " line 2: expected finite numbers, got 'inf,3'");
    const std::string nan = write("nan.csv", "0,nan\n");
    QCOMPARE(errorOf(nan), nan + " line 1: expected finite numbers, got '0,nan'");
    const std::string negative = write("neg.csv", "angle,distance\n10,-0.5\n");
    QCOMPARE(errorOf(negative), negative + " line 2: expected a distance >= 0 cm, got '10,-0.5'");
  }

  void emptyAndMissingFilesAreErrors() {
    const std::string empty = write("empty.csv", "");
    QCOMPARE(errorOf(empty), empty + ": no targets (expected lines 'angle,distance')");
    const std::string onlyHeader = write("header.csv", "angle,distance\n# nothing else\n\n");
    QCOMPARE(errorOf(onlyHeader), onlyHeader + ": no targets (expected lines 'angle,distance')");
    const std::string missing = m_dir.filePath("missing.csv").toStdString();
    QCOMPARE(errorOf(missing), missing + ": cannot read the test-set file");
  }

private:
  std::string write(const char* name, const std::string& text) {
    const std::string path = m_dir.filePath(name).toStdString();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  QTemporaryDir m_dir;
};

QTEST_APPLESS_MAIN(TestTestSet)
#include "test_test_set.moc"
