// The operator environment driven through the CLI prompt with a scripted stdin: each answer kind becomes its
// Outcome, bad input is refused with a clear line and asked again, end of input aborts; the answer parser's
// accepted and rejected forms, each by its exact message.
#include "infosearch/hardware/operator_answer_parser.h"
#include "infosearch/hardware/operator_environment.h"
#include "infosearch/hardware/stream_operator_prompt.h"

#include <QtTest>

#include <sstream>

using namespace infosearch::hardware;
using infosearch::core::Dimension;
using infosearch::core::Outcome;
using infosearch::core::ParameterSpace;

namespace {

ParameterSpace space() {
  return ParameterSpace({Dimension{"l_x", "m", -0.3, 0.1, 5}, Dimension{"w", "rad", -0.97, 0.4, 6}});
}

// An environment over a prompt reading `script`; `out` collects what it printed.
struct Scripted {
  explicit Scripted(const std::string& script)
      : in(script), environment(space(), std::make_shared<StreamOperatorPrompt>(in, out)) {}
  std::istringstream in;
  std::ostringstream out;
  OperatorEnvironment environment;

  Outcome run(double lx = -0.1, double w = 0.3) {
    const std::vector<double> p = {lx, w};
    return environment.execute(p);
  }
};

// A prompt that aborts its environment while the operator is "looking", like a GUI e-stop during the dialog.
class AbortingPrompt : public OperatorPrompt {
public:
  OperatorEnvironment* environment = nullptr;
  int cancels = 0;
  OperatorAnswer ask(const OperatorQuestion&) override {
    environment->abort();
    OperatorAnswer a;
    a.kind = OperatorAnswer::Kind::Success;  // typed before the abort arrived: still not recorded as a success
    a.angle = 1;
    a.distance = 2;
    a.text = "s 1 2";
    return a;
  }
  void cancel() override { ++cancels; }
};

}  // namespace

class TestOperatorEnvironment : public QObject {
  Q_OBJECT
private slots:
  void eachAnswerKindBecomesItsOutcome() {
    Scripted s("s 12.5 180\nf no_contact\nr\nfailure fuse\nSUCCESS -20 95.5\na\n");
    Outcome o = s.run();
    QVERIFY(o.isSuccess());
    QCOMPARE(o.angle, 12.5);
    QCOMPARE(o.distance, 180.0);
    QCOMPARE(o.extras["operator_input"].get<std::string>(), std::string("s 12.5 180"));
    o = s.run();
    QVERIFY(o.isFailure());
    QCOMPARE(o.reason, std::string("no_contact"));
    o = s.run();
    QVERIFY(o.isUnknown());
    QCOMPARE(o.reason, std::string("repeat"));
    QCOMPARE(s.run().reason, std::string("fuse"));
    o = s.run();
    QCOMPARE(o.angle, -20.0);
    QCOMPARE(o.distance, 95.5);
    o = s.run();
    QVERIFY(o.isUnknown());
    QCOMPARE(o.reason, std::string("aborted"));
  }

  void showsTheParametersAndTheSyntaxOnce() {
    Scripted s("s 1 2\nr\n");
    s.run(-0.1, 0.3);
    const std::vector<double> p = {0.1, -0.97};
    s.environment.execute(p, infosearch::core::Target{10, 150});
    const std::string expected = std::string("trial 1: l_x = -0.1 m, w = 0.3 rad\n") + kOperatorAnswerHelp +
                                 "outcome> trial 2: l_x = 0.1 m, w = -0.97 rad\n"
                                 "target: theta = 10 deg, L = 150 cm\n"
                                 "outcome> ";
    QCOMPARE(s.out.str(), expected);
  }

  void badInputIsRefusedAndAskedAgain() {
    Scripted s("bogus\ns 200 10\ns 10 -5\nf Bad!\n\n?\ns -5 90\n");
    const Outcome o = s.run();
    QVERIFY(o.isSuccess());
    QCOMPARE(o.angle, -5.0);
    QCOMPARE(o.distance, 90.0);
    const std::string out = s.out.str();
    for (const char* line : {
             "not understood: 'bogus' is not an answer; type s THETA L, f REASON, r or a (? for help)\n",
             "not understood: success: THETA must be a number of degrees in [-180, 180], got '200'\n",
             "not understood: success: L must be a number of cm >= 0, got '-5'\n",
             "not understood: failure: REASON must be one lower-case word (letters, digits, _), got 'Bad!'\n",
             "not understood: nothing entered; type s THETA L, f REASON, r or a (? for help)\n"}) {
      QVERIFY2(out.find(line) != std::string::npos, line);
    }
    // "?" shows the syntax a second time.
    QVERIFY(out.find(kOperatorAnswerHelp) != out.rfind(kOperatorAnswerHelp));
    int asked = 0;
    for (std::size_t at = out.find("outcome> "); at != std::string::npos; at = out.find("outcome> ", at + 1)) ++asked;
    QCOMPARE(asked, 7);
  }

  void endOfInputAborts() {
    Scripted s("bogus\n");
    const Outcome o = s.run();
    QVERIFY(o.isUnknown());
    QCOMPARE(o.reason, std::string("aborted"));
    QCOMPARE(o.extras["operator_input"].get<std::string>(), std::string("(end of input)"));
    QVERIFY(s.out.str().find("(end of input: aborted)") != std::string::npos);
  }

  void abortBeforeOrDuringTheQuestion() {
    Scripted s("s 1 2\n");
    s.environment.abort();
    QCOMPARE(s.run().reason, std::string("aborted"));
    QVERIFY(s.out.str().empty());  // not asked
    s.environment.clearAbort();
    QVERIFY(s.run().isSuccess());

    auto prompt = std::make_shared<AbortingPrompt>();
    OperatorEnvironment environment(space(), prompt);
    prompt->environment = &environment;
    const std::vector<double> p = {0.1, 0.4};
    const Outcome o = environment.execute(p);
    QVERIFY(o.isUnknown());
    QCOMPARE(o.reason, std::string("aborted"));
    QCOMPARE(o.extras["operator_input"].get<std::string>(), std::string("s 1 2"));  // kept for the log
    QCOMPARE(prompt->cancels, 1);
  }

  void wrongParameterCountIsRefused() {
    Scripted s("");
    const std::vector<double> p = {0.1};
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, s.environment.execute(p));
  }

  void parserCases_data() {
    QTest::addColumn<QString>("line");
    QTest::addColumn<QString>("expected");  // kind:values, or error:message
    QTest::newRow("success") << "s 12.5 180" << "success:12.5,180";
    QTest::newRow("success comma") << "s 12.5,180" << "success:12.5,180";
    QTest::newRow("success long") << "  Success  -180 0 " << "success:-180,0";
    QTest::newRow("failure") << "f no_ik" << "failure:no_ik";
    QTest::newRow("failure long") << "failure constraint" << "failure:constraint";
    QTest::newRow("repeat") << "r" << "repeat:";
    QTest::newRow("repeat long") << "REPEAT\r" << "repeat:";
    QTest::newRow("abort") << "abort" << "abort:";
    QTest::newRow("quit") << "q" << "abort:";
    QTest::newRow("help") << "?" << "help:";
    QTest::newRow("one number") << "s 12" << "error:success needs two numbers: s THETA L (degrees, cm), e.g. s 12.5 180";
    QTest::newRow("text angle") << "s ten 100" << "error:success: THETA must be a number of degrees in [-180, 180], got 'ten'";
    QTest::newRow("nan") << "s nan 100" << "error:success: THETA must be a number of degrees in [-180, 180], got 'nan'";
    QTest::newRow("inf distance") << "s 0 inf" << "error:success: L must be a number of cm >= 0, got 'inf'";
    QTest::newRow("no reason") << "f" << "error:failure needs one reason word: f REASON, e.g. f no_contact";
    QTest::newRow("two reasons") << "f no ik" << "error:failure needs one reason word: f REASON, e.g. f no_contact";
    QTest::newRow("repeat extra") << "r now" << "error:repeat takes nothing after it: r";
    QTest::newRow("abort extra") << "a 1" << "error:abort takes nothing after it: a";
    QTest::newRow("long word") << "abcdefghijklmnopqrstuvwxyz"
                               << "error:'abcdefghijklmnopqrst...' is not an answer; type s THETA L, f REASON, r or a (? for help)";
  }
  void parserCases() {
    QFETCH(QString, line);
    QFETCH(QString, expected);
    const ParsedOperatorAnswer parsed = parseOperatorAnswer(line.toStdString());
    QString got;
    if (parsed.help) {
      got = "help:";
    } else if (!parsed.answer) {
      got = "error:" + QString::fromStdString(parsed.error);
    } else {
      const OperatorAnswer& a = *parsed.answer;
      switch (a.kind) {
        case OperatorAnswer::Kind::Success: got = QString("success:%1,%2").arg(a.angle).arg(a.distance); break;
        case OperatorAnswer::Kind::Failure: got = "failure:" + QString::fromStdString(a.reason); break;
        case OperatorAnswer::Kind::Repeat: got = "repeat:"; break;
        case OperatorAnswer::Kind::Abort: got = "abort:"; break;
      }
    }
    QCOMPARE(got, expected);
  }
};

QTEST_APPLESS_MAIN(TestOperatorEnvironment)
#include "test_operator_environment.moc"
