// EvalSchedule (eval_schedule.h): hand-computed schedules, the canonical text, and one clear message per malformed
// string; config.json's eval_every / eval_schedule / eval_rows_at (session_config.h).
#include "infosearch/core/eval_schedule.h"
#include "infosearch/core/session_config.h"

#include <QtTest>

using namespace infosearch::core;
using Trials = std::vector<std::size_t>;

namespace {

QString parseError(const std::string& text) {
  try {
    (void)EvalSchedule::parse(text);
  } catch (const std::invalid_argument& e) {
    return QString::fromStdString(e.what());
  }
  return "(no error)";
}

nlohmann::json minimalConfig() {
  return {{"format_version", 1},
          {"environment", "reacher2"},
          {"parameter_space", {{"dimensions", {{{"name", "q"}, {"lo", 0}, {"hi", 1}, {"count", 3}}}}}}};
}

QString configError(const nlohmann::json& json) {
  try {
    (void)sessionConfigFromJson(json);
  } catch (const std::invalid_argument& e) {
    return QString::fromStdString(e.what());
  }
  return "(no error)";
}

}  // namespace

class TestEvalSchedule : public QObject {
  Q_OBJECT
private slots:
  void handCases_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<int>("upTo");
    QTest::addColumn<Trials>("due");
    QTest::addColumn<QString>("canonical");
    QTest::newRow("1:20,10") << "1:20,10" << 45
                             << Trials{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 30, 40}
                             << "1:20,10";
    QTest::newRow("every 10") << "10" << 35 << Trials{10, 20, 30} << "10";
    QTest::newRow("never") << "0" << 100 << Trials{} << "0";
    QTest::newRow("first five only") << "1:5,0" << 50 << Trials{1, 2, 3, 4, 5} << "1:5,0";
    // Each segment counts from the previous one's end: after 25, every 10 is 35, 45.
    QTest::newRow("offset from segment end") << "5:25,10" << 50 << Trials{5, 10, 15, 20, 25, 35, 45} << "5:25,10";
    QTest::newRow("three segments") << "2:6,3:12,50" << 70 << Trials{2, 4, 6, 9, 12, 62} << "2:6,3:12,50";
    QTest::newRow("leading zeros") << "01:020,010" << 30 << Trials{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15,
                                                                    16, 17, 18, 19, 20, 30}
                                   << "1:20,10";
    QTest::newRow("up to a segment end") << "1:3,10" << 3 << Trials{1, 2, 3} << "1:3,10";
  }
  void handCases() {
    QFETCH(QString, text);
    QFETCH(int, upTo);
    QFETCH(Trials, due);
    QFETCH(QString, canonical);
    const EvalSchedule schedule = EvalSchedule::parse(text.toStdString());
    QCOMPARE(schedule.dueUpTo(static_cast<std::size_t>(upTo)), due);
    Trials byIsDue;
    for (std::size_t t = 0; t <= static_cast<std::size_t>(upTo); ++t) {
      if (schedule.isDue(t)) byIsDue.push_back(t);
    }
    QCOMPARE(byIsDue, due);
    QCOMPARE(QString::fromStdString(schedule.toString()), canonical);
    QVERIFY(EvalSchedule::parse(schedule.toString()) == schedule);
  }

  void everyIsTheUniformSchedule() {
    QVERIFY(EvalSchedule::every(10) == EvalSchedule::parse("10"));
    QVERIFY(EvalSchedule::every(0) == EvalSchedule::never());
    QVERIFY(EvalSchedule::never().isNever());
    QVERIFY(EvalSchedule::parse("10").isUniform());
    QVERIFY(!EvalSchedule::parse("1:20,10").isUniform());
    QVERIFY(!EvalSchedule::parse("1:20,0").isNever());
  }

  void malformedStringsGiveOneClearMessage_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("message");
    const QString grammar =
        "; expected segments STEP:UNTIL joined by commas, the last one STEP alone (e.g. \"1:20,10\"; \"0\": never)";
    QTest::newRow("empty") << "" << "'': empty" + grammar;
    QTest::newRow("text") << "often" << "'often': segment 1 'often' is not a whole number >= 0" + grammar;
    QTest::newRow("negative") << "-5" << "'-5': segment 1 '-5' is not a whole number >= 0" + grammar;
    QTest::newRow("last with until") << "1:20"
                                     << "'1:20': segment 1 '1:20' is the last one and must be STEP alone" + grammar;
    QTest::newRow("middle without until")
        << "5,10" << "'5,10': segment 1 '5' needs STEP:UNTIL (only the last segment is STEP alone)" + grammar;
    QTest::newRow("zero step") << "0:20,10" << "'0:20,10': segment 1 '0:20': STEP must be a whole number >= 1" + grammar;
    QTest::newRow("bad until") << "1:x,10" << "'1:x,10': segment 1 '1:x': UNTIL must be a whole number" + grammar;
    QTest::newRow("until not increasing")
        << "1:20,5:20,10"
        << "'1:20,5:20,10': segment 2 '5:20': UNTIL must exceed the previous segment's (20)" + grammar;
    QTest::newRow("segment without evaluation")
        << "30:20,10" << "'30:20,10': segment 1 '30:20' has no evaluation: STEP is larger than the trials it covers" +
                             grammar;
    QTest::newRow("trailing comma") << "1:20," << "'1:20,': segment 2 '' is not a whole number >= 0" + grammar;
    QTest::newRow("spaces") << "1:20, 10" << "'1:20, 10': segment 2 ' 10' is not a whole number >= 0" + grammar;
  }
  void malformedStringsGiveOneClearMessage() {
    QFETCH(QString, text);
    QFETCH(QString, message);
    QCOMPARE(parseError(text.toStdString()), message);
  }

  void configReadsEveryScheduleAndRows() {
    nlohmann::json json = minimalConfig();
    QVERIFY(sessionConfigFromJson(json).evalSchedule.isNever());  // absent: never
    json["eval_every"] = 10;
    SessionConfig config = sessionConfigFromJson(json);
    QVERIFY(config.evalSchedule == EvalSchedule::every(10));
    QVERIFY(!config.evalRowsAt);
    // A uniform schedule is written as the older eval_every, so such configs read and write back unchanged.
    QCOMPARE(toJson(config).value("eval_every", 0), 10);
    QVERIFY(!toJson(config).contains("eval_schedule"));

    json.erase("eval_every");
    json["eval_schedule"] = "1:20,10";
    json["eval_rows_at"] = {30, 50};
    config = sessionConfigFromJson(json);
    QCOMPARE(config.evalSchedule.toString(), std::string("1:20,10"));
    QCOMPARE(*config.evalRowsAt, (Trials{30, 50}));
    const nlohmann::json written = toJson(config);
    QCOMPARE(written.at("eval_schedule").get<std::string>(), std::string("1:20,10"));
    QVERIFY(!written.contains("eval_every"));
    QVERIFY(sessionConfigFromJson(written).evalSchedule == config.evalSchedule);
    QCOMPARE(*sessionConfigFromJson(written).evalRowsAt, (Trials{30, 50}));

    QVERIFY(config.keepsEvaluationRows(30, false));
    QVERIFY(!config.keepsEvaluationRows(40, false));
    QVERIFY(config.keepsEvaluationRows(40, true));  // the final trial always keeps its rows
    config.evalRowsAt.reset();
    QVERIFY(config.keepsEvaluationRows(40, false));

    json["eval_every"] = 10;  // both, agreeing: fine; disagreeing: an error
    json["eval_schedule"] = "10";
    QVERIFY(sessionConfigFromJson(json).evalSchedule == EvalSchedule::every(10));
  }

  void badConfigFieldsAreNamed_data() {
    QTest::addColumn<QString>("key");
    QTest::addColumn<QString>("value");
    QTest::addColumn<QString>("message");
    QTest::newRow("schedule malformed")
        << "eval_schedule" << "\"1:20\""
        << "field \"eval_schedule\": '1:20': segment 1 '1:20' is the last one and must be STEP alone; expected "
           "segments STEP:UNTIL joined by commas, the last one STEP alone (e.g. \"1:20,10\"; \"0\": never)";
    QTest::newRow("schedule number") << "eval_schedule" << "10" << "field \"eval_schedule\"";
    QTest::newRow("schedule disagrees")
        << "eval_schedule" << "\"1:20,10\""
        << "field \"eval_schedule\": expected the same schedule as \"eval_every\" (5) or no \"eval_every\"";
    QTest::newRow("rows not a list")
        << "eval_rows_at" << "30"
        << "field \"eval_rows_at\": expected an array of increasing counted-trial numbers >= 1, got 30";
    QTest::newRow("rows zero") << "eval_rows_at" << "[0, 5]"
                               << "field \"eval_rows_at\": expected an array of increasing counted-trial numbers >= "
                                  "1, got [0,5]";
    QTest::newRow("rows decreasing") << "eval_rows_at" << "[50, 30]"
                                     << "field \"eval_rows_at\": expected an array of increasing counted-trial "
                                        "numbers >= 1, got [50,30]";
  }
  void badConfigFieldsAreNamed() {
    QFETCH(QString, key);
    QFETCH(QString, value);
    QFETCH(QString, message);
    nlohmann::json json = minimalConfig();
    if (key == "eval_schedule" && value.contains("1:20,10")) json["eval_every"] = 5;
    json[key.toStdString()] = nlohmann::json::parse(value.toStdString());
    const QString error = configError(json);
    QVERIFY2(error.startsWith(message), qPrintable(error));
  }
};

QTEST_GUILESS_MAIN(TestEvalSchedule)
#include "test_eval_schedule.moc"
