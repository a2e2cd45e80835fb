// infosearch-cli end to end on small budgets: train → resume → evaluate → test-target → export → render →
// transfer, then bad arguments and corrupted sessions (exit 2, a clear message, files untouched).
#include "cli_test_support.h"

#include <nlohmann/json.hpp>

#include <QDir>
#include <QFile>
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <utility>

namespace {

using infosearch::test::cli;
using infosearch::test::jsonLines;
using infosearch::test::readAll;
using infosearch::test::digestOf;
using Run = infosearch::test::CliRun;

}  // namespace

class TestCli : public QObject {
  Q_OBJECT
private slots:
  void initTestCase() { QVERIFY(m_dir.isValid()); }

  void listsWhatExists() {
    const Run envs = cli({"envs"});
    QCOMPARE(envs.status, 0);
    for (const char* name : {"reacher2", "reacher5", "reacher2-nl", "reacher5-nl", "reacher2-tip"}) {
      QVERIFY2(envs.out.contains(QRegularExpression(QString("^%1 ").arg(name), QRegularExpression::MultilineOption)),
               name);
    }
    // Every strategy `--strategy` accepts (its refusal lists them) is listed, each on a line of its own.
    const QString strategies = cli({"strategies"}).out;
    const Run refused = cli({"train", "--strategy", "nope", "--out", "unused"});
    QCOMPARE(refused.status, 2);
    const QString accepted = refused.err.section("expected one of ", 1).section(", got", 0, 0);
    QVERIFY2(accepted.count('\'') >= 12, qPrintable(refused.err));
    for (QString name : accepted.split(", ")) {
      name.remove('\'');
      QVERIFY2(strategies.contains(QRegularExpression(QString("^%1 ").arg(name), QRegularExpression::MultilineOption)),
               qPrintable(name));
    }
    const QString presets = cli({"presets"}).out;
    QVERIFY(presets.contains("paper-2link"));
    // Every field a preset sets is listed, the profile and the width's unit and the success bumps included.
    QVERIFY2(presets.contains(QRegularExpression("studio-robot +env robot, profile studio, informed, kernel se, "
                                                 "lengthscale-sq 0.01, cov 0.028 \\(range\\), success bumps x1, "
                                                 "100 trials")),
             qPrintable(presets));
    QVERIFY(
        presets.contains(QRegularExpression("paper-2link +env reacher2, profile reference, .*cov 10 \\(raw\\), 150")));
    for (const char* verb : {"train", "resume", "evaluate", "test-target", "transfer", "export", "render",
                             "run-trial", "envs", "strategies", "presets"}) {
      const Run help = cli({verb, "--help"});
      QCOMPARE(help.status, 0);
      QVERIFY2(help.out.contains("Usage:"), verb);
    }
  }

  void trainResumeEvaluateExportRenderTransfer() {
    const QString session = m_dir.filePath("s");
    Run train = cli({"train", "--env", "reacher2", "--resolution", "20", "--strategy", "informed", "--trials", "12",
                     "--seed", "3", "--eval-every", "6", "--out", session});
    QVERIFY2(train.status == 0, qPrintable(train.err));
    QVERIFY(train.out.contains("stopped: trial budget reached after 12 trials"));
    const auto config = nlohmann::json::parse(readAll(session + "/config.json").toStdString());
    QCOMPARE(config["environment"].get<std::string>(), std::string("reacher2"));
    QCOMPARE(jsonLines(session + "/trials.jsonl").size(), 12);
    QCOMPARE(jsonLines(session + "/evaluations.jsonl").size(), 2);

    // Resume to a larger budget: the first 12 lines stay byte-identical, 6 more follow.
    const QByteArray before = readAll(session + "/trials.jsonl");
    const Run resume = cli({"resume", session, "--trials", "18"});
    QVERIFY2(resume.status == 0, qPrintable(resume.err));
    const QByteArray after = readAll(session + "/trials.jsonl");
    QVERIFY(after.startsWith(before));
    QCOMPARE(jsonLines(session + "/trials.jsonl").size(), 18);

    // Same seed, same config, uninterrupted → the same 18 trials.
    const QString straight = m_dir.filePath("straight");
    QCOMPARE(cli({"train", "--env", "reacher2", "--resolution", "20", "--trials", "18", "--seed", "3", "--out",
                  straight}).status, 0);
    QCOMPARE(readAll(straight + "/trials.jsonl"), after);

    const Run evaluate = cli({"evaluate", session});
    QVERIFY2(evaluate.status == 0, qPrintable(evaluate.err));
    QVERIFY(evaluate.out.contains("evaluation at trial 18 on sim-paper (140 targets): mean error"));
    // docs/environments.md: with the basic puck's ±0.3 m slide range, 15 of the paper's targets cannot be reached at
    // all.
    QVERIFY2(evaluate.out.contains("of 125 physically reachable targets") &&
                 evaluate.out.contains("of 15 physically unreachable"),
             qPrintable(evaluate.out));
    const Run early = cli({"evaluate", session, "--at-trial", "6"});
    QVERIFY(early.out.contains("evaluation at trial 6"));

    const Run target = cli({"test-target", session, "--angle", "-10", "--distance", "20"});
    QVERIFY2(target.status == 0, qPrintable(target.err));
    QVERIFY(target.out.contains("chosen parameters:") || target.out.contains("unreachable"));
    if (target.out.contains("chosen parameters:")) QVERIFY(target.out.contains("predicted: angle"));

    const QString csv = m_dir.filePath("selection.csv");
    QCOMPARE(cli({"export", session, "--what", "uncertainty", "--csv", csv}).status, 0);
    const QList<QByteArray> rows = readAll(csv).trimmed().split('\n');
    QCOMPARE(rows.size(), 1 + 400);
    QCOMPARE(rows.front(), QByteArray("index,dq0,dq1,uncertainty"));
    QVERIFY(rows[1].startsWith("0,-1.57"));
    const QString curves = m_dir.filePath("curves.csv");
    QCOMPARE(cli({"export", session, "--curves", curves}).status, 0);
    QCOMPARE(readAll(curves).trimmed().split(QChar(10).toLatin1()).size(), 1 + 3);  // evaluations at 6, 12, 18

    const QString png = m_dir.filePath("trial.png");
    const Run render = cli({"render", session, "--trial", "1", "--png", png, "--width", "320", "--height", "240"});
    QVERIFY2(render.status == 0, qPrintable(render.err));
    QImage image(png);
    QCOMPARE(image.size(), QSize(320, 240));
    const QString frames = m_dir.filePath("frames");
    QCOMPARE(cli({"render", session, "--trial", "2", "--frames", frames, "--stride", "25", "--width", "160",
                  "--height", "120"}).status, 0);
    QVERIFY(QDir(frames).entryList({"frame_*.png"}).size() >= 2);

    const QString transferred = m_dir.filePath("t");
    const Run transfer = cli({"transfer", session, "--env", "reacher2-heavy", "--out", transferred, "--quiet"});
    QVERIFY2(transfer.status == 0, qPrintable(transfer.err));
    std::size_t successes = 0;
    for (const auto& line : jsonLines(session + "/trials.jsonl")) successes += line["status"] == "success" ? 1 : 0;
    QCOMPARE(static_cast<std::size_t>(jsonLines(transferred + "/trials.jsonl").size()), successes);
  }

  void runTrialAnswersJsonPerLine() {
    const Run one = cli({"run-trial", "--env", "reacher2", "--params", "0,0"});
    QCOMPARE(one.status, 0);
    const auto outcome = nlohmann::json::parse(one.out.toStdString());
    QCOMPARE(outcome["status"].get<std::string>(), std::string("no_contact"));
    const Run stream = cli({"run-trial", "--env", "reacher2", "--params", "-"}, "0,0\n1,2,3\n0,0\n");
    QCOMPARE(stream.status, 2);  // one bad line
    const QStringList lines = stream.out.trimmed().split('\n');
    QCOMPARE(lines.size(), 3);
    QVERIFY(lines[1].contains("\"error\""));
    QCOMPARE(lines[0], lines[2]);  // deterministic
    // Absurd parameters make MuJoCo zero the controls: that is no result, never a "success".
    const Run absurd = cli({"run-trial", "--env", "reacher2", "--params", "1e300,1e300"});
    QCOMPARE(absurd.status, 0);
    QVERIFY2(nlohmann::json::parse(absurd.out.toStdString())["status"] != "success", qPrintable(absurd.out));
  }

  void userModelFileWorksLikeTheCatalogEntry() {
    const QString model = INFOSEARCH_RESOURCE_DIR "/models/reacher2.xml";
    const Run byName = cli({"run-trial", "--env", "reacher2", "--params", "0.523,-1.047"});
    const Run byFile = cli({"run-trial", "--env-file", model, "--params", "0.523,-1.047"});
    QCOMPARE(byFile.status, 0);
    QCOMPARE(byFile.out, byName.out);
    QVERIFY(byName.out.contains("\"status\":\"success\""));

    // A model that breaks the conventions is rejected, naming what is missing.
    const QString broken = m_dir.filePath("no_puck.xml");
    QFile file(broken);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("<mujoco><worldbody><body name='arm'><joint name='joint0' type='hinge'/>"
               "<geom type='capsule' size='0.01' fromto='0 0 0 0.1 0 0'/></body></worldbody></mujoco>");
    file.close();
    const Run rejected = cli({"run-trial", "--env-file", broken, "--params", "0"});
    QCOMPARE(rejected.status, 2);
    QVERIFY2(rejected.err.contains("no_puck.xml") && rejected.err.contains("puck"), qPrintable(rejected.err));
  }

  void interruptLeavesAResumableSession() {
    const QString session = m_dir.filePath("interrupted");
    QProcess process;
    process.setProgram(INFOSEARCH_CLI);
    process.setArguments({"train", "--env", "reacher2", "--resolution", "40", "--trials", "1000", "--eval-every",
                          "3", "--out", session});
    process.start();
    QVERIFY(process.waitForStarted());
    // Wait until a few trials are logged, then interrupt as Ctrl-C would.
    QTRY_VERIFY_WITH_TIMEOUT(jsonLines(session + "/trials.jsonl").size() >= 5, 60000);
    process.terminate();  // SIGTERM; SIGINT takes the same path
    QVERIFY(process.waitForFinished(60000));
    QCOMPARE(process.exitStatus(), QProcess::NormalExit);  // handled, not killed
    QCOMPARE(process.exitCode(), 1);
    QVERIFY(QString::fromUtf8(process.readAllStandardError()).contains("resume"));
    const QList<nlohmann::json> logged = jsonLines(session + "/trials.jsonl");
    QVERIFY(logged.size() < 1000);
    const Run resume = cli({"resume", session, "--trials", std::to_string(logged.size() + 3).c_str()});
    QVERIFY2(resume.status == 0, qPrintable(resume.err));
  }

  void badUsageGivesExitTwoAndLeavesFilesUntouched() {
    const QString session = m_dir.filePath("bad");
    QCOMPARE(cli({"train", "--env", "reacher2", "--resolution", "10", "--trials", "5", "--out", session}).status, 0);
    const QByteArray digest = digestOf(session);

    // Each case with its exact one-line message (what was wrong and where), then the usage text only for a bad verb.
    const QString x = m_dir.filePath("x");
    const QString envs = "reacher2, reacher2-tip, reacher2-nl, reacher2-nl-tip, reacher2-heavy, reacher2-heavy-tip, "
                         "reacher2-damped, reacher2-damped-tip, reacher5, reacher5-tip, reacher5-nl, reacher5-nl-tip, "
                         "reacher5-heavy, reacher5-heavy-tip, reacher5-damped, reacher5-damped-tip";
    const QList<std::pair<QStringList, QString>> bad = {
        {{"train", "--env", "reacher2", "--trials", "5", "--out", session},
         "infosearch-cli train: " + session +
             " already holds a session (config.json exists); open it to resume, or create with force to replace it"},
        {{"train", "--env", "nope", "--out", x},
         "infosearch-cli train: unknown environment 'nope' (known: " + envs + "; or --env-file FILE.xml)"},
        {{"train", "--env", "reacher2", "--trials", "many", "--out", x},
         "infosearch-cli train: --trials: expected an integer >= 1, got 'many'"},
        {{"train", "--env", "reacher2", "--kernel", "cubic", "--out", x},
         "infosearch-cli train: --kernel: expected one of 'se', 'rq', 'matern52', got 'cubic'"},
        {{"train", "--bogus-flag"}, "infosearch-cli train: Unknown option 'bogus-flag'."},
        {{"resume", m_dir.filePath("missing")},
         "infosearch-cli resume: session directory " + m_dir.filePath("missing") + " does not exist"},
        {{"evaluate", session, "--at-trial", "-1"},
         "infosearch-cli evaluate: --at-trial expects an integer >= 0, got '-1'"},
        {{"test-target", session, "--angle", "x", "--distance", "3"},
         "infosearch-cli test-target: --angle expects a number, got 'x'"},
        {{"export", session, "--what", "nonsense", "--csv", m_dir.filePath("n.csv")},
         "infosearch-cli export: --what expects penalisation | uncertainty | selection | angle | distance | "
         "model_variance, got 'nonsense'"},
        {{"render", session, "--trial", "99", "--png", m_dir.filePath("n.png")},
         "infosearch-cli render: --trial 99 but the session has 5 trials"},
        {{"run-trial", "--env", "reacher2", "--params", "1"},
         "infosearch-cli run-trial: --params: expected 2 values, got 1"},
        {{"no-such-verb"}, "infosearch-cli: unknown verb 'no-such-verb'"},
        // Found in review: each of these once changed or replaced the session's files.
        {{"train", "--env", "reacher2", "--resolution", "10", "--trials", "5", "--out", session, "--force", "--threads",
          "abc"},
         "infosearch-cli train: --threads expects an integer >= 1, got 'abc'"},
        {{"export", session, "--what", "selection", "--csv", session + "/trials.jsonl"},
         "infosearch-cli export: refusing to write " + session + "/trials.jsonl: it is the session's own trials.jsonl"},
        {{"export", session, "--curves", session + "/config.json"},
         "infosearch-cli export: refusing to write " + session + "/config.json: it is the session's own config.json"},
        {{"render", session, "--trial", "1", "--png", session + "/evaluations.jsonl"},
         "infosearch-cli render: refusing to write " + session +
             "/evaluations.jsonl: it is the session's own evaluations.jsonl"},
        {{"evaluate", session, "--at-trial", "1000"},
         "infosearch-cli evaluate: --at-trial 1000, but " + session + " has 5 logged trials"},
        {{"envs", "extra"}, "infosearch-cli envs: unexpected argument 'extra'"},
        {{"train", "--env", "reacher2", "--noise", "-1", "--out", x},
         "infosearch-cli train: --noise: expected a number >= 0, got '-1'"},
        {{"train", "--env", "reacher2", "--set", "inverse.max_variance_ratio=2", "--out", x},
         "infosearch-cli train: learner.inverse.max_variance_ratio: expected a number in [0, 1], got '2'"},
        // A cross-option rule the learner checks: core::InvalidOption, mapped to exit 2 in main.cpp alone.
        {{"train", "--env", "reacher2", "--set", "uncertainty.inputs=successes_only", "--set",
          "uncertainty.lengthscale_sq=0.5", "--out", x},
         "infosearch-cli train: learner.uncertainty.lengthscale_sq: expected 'none' unless uncertainty.inputs is "
         "'all_trials' (it is 'successes_only'), got '0.5'"},
        {{"evaluate", session, "--set", "bo.undecided_band=2"},
         "infosearch-cli evaluate: learner.bo.undecided_band: expected a number in [0, 1], got '2'"},
        {{"train", "--env", "reacher2", "--set", "nonsense", "--out", x},
         "infosearch-cli train: --set: expected key=value, got 'nonsense'"},
    };
    for (const auto& [args, expected] : bad) {
      const Run run = cli(args);
      QVERIFY2(run.status == 2, qPrintable(args.join(' ') + " -> " + QString::number(run.status) + " " + run.err));
      const QStringList errLines = run.err.trimmed().split('\n');
      QCOMPARE(errLines.front(), expected);
      // One line, but for the verb list after an unknown verb.
      if (args.front() != "no-such-verb") QVERIFY2(errLines.size() == 1, qPrintable(run.err));
    }
    QCOMPARE(digestOf(session), digest);
    QVERIFY2(!QDir(m_dir.filePath("x")).exists(), "a refused train left a directory behind");
  }

  void corruptedSessionGivesExitTwoNamingFileAndLine() {
    const QString session = m_dir.filePath("corrupt");
    QCOMPARE(cli({"train", "--env", "reacher2", "--resolution", "10", "--trials", "6", "--out", session}).status, 0);
    QFile log(session + "/trials.jsonl");
    QByteArray lines = readAll(log.fileName());
    const int second = lines.indexOf('\n') + 1;
    lines.insert(second, "{\"trial\": 2, \"index\": oops}\n");
    QVERIFY(log.open(QIODevice::WriteOnly | QIODevice::Truncate));
    log.write(lines);
    log.close();
    const QByteArray digest = digestOf(session);
    for (const QStringList& args : QList<QStringList>{{"resume", session, "--trials", "10"}, {"evaluate", session}}) {
      const Run run = cli(args);
      QCOMPARE(run.status, 2);
      QVERIFY2(run.err.contains("trials.jsonl") && run.err.contains("line 2"), qPrintable(run.err));
    }
    QCOMPARE(digestOf(session), digest);

    const QString broken = m_dir.filePath("badconfig");
    QCOMPARE(cli({"train", "--env", "reacher2", "--resolution", "10", "--trials", "2", "--out", broken}).status, 0);
    QFile config(broken + "/config.json");
    QVERIFY(config.open(QIODevice::WriteOnly | QIODevice::Truncate));
    config.write("{\"format_version\": 1, \"environment\": ");
    config.close();
    const Run run = cli({"resume", broken});
    QCOMPARE(run.status, 2);
    QVERIFY2(run.err.contains("config.json"), qPrintable(run.err));
  }

private:
  QTemporaryDir m_dir;
};

QTEST_APPLESS_MAIN(TestCli)
#include "test_cli.moc"
