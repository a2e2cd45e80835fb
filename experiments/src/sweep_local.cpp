#include "infosearch/experiments/sweep_local.h"

#include "infosearch/experiments/sweep_status.h"

#include <QCoreApplication>
#include <QEventLoop>
#include <QProcess>
#include <QTextStream>
#include <QTimer>

#include <sys/prctl.h>

#include <algorithm>
#include <csignal>
#include <functional>
#include <memory>
#include <vector>

namespace infosearch::app {

namespace {

volatile std::sig_atomic_t g_stopRequested = 0;

extern "C" void requestStop(int) {
  g_stopRequested = 1;
}

// SIGINT/SIGTERM set a flag the event loop polls, instead of killing the parent before its workers.
class StopSignals {
public:
  StopSignals() {
    g_stopRequested = 0;
    struct sigaction action {};
    action.sa_handler = requestStop;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &m_int);
    sigaction(SIGTERM, &action, &m_term);
  }
  ~StopSignals() {
    sigaction(SIGINT, &m_int, nullptr);
    sigaction(SIGTERM, &m_term, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

private:
  struct sigaction m_int {};
  struct sigaction m_term {};
};

struct Worker {
  std::unique_ptr<QProcess> process;
  std::size_t index = 0;
  QByteArray errors;
};

QString lastLine(const QByteArray& text) {
  const QStringList lines = QString::fromUtf8(text).split('\n', Qt::SkipEmptyParts);
  return lines.isEmpty() ? QString("no message") : lines.back();
}

}  // namespace

LocalSweepResult runSweepLocally(const SweepPlan& plan, const std::filesystem::path& dir,
                                 const LocalSweepOptions& options) {
  LocalSweepResult result;
  std::vector<std::size_t> pending;
  for (std::size_t k = 0; k < plan.runs.size(); ++k) {
    if (sweepRunState(plan, dir, plan.runs[k]).kind == SweepRunState::Kind::Finished) {
      ++result.finished;
    } else {
      pending.push_back(k);
    }
  }
  const std::size_t total = plan.runs.size();
  QTextStream out(stdout);
  QTextStream err(stderr);
  bool barShown = false;
  std::vector<Worker> workers;
  const auto showProgress = [&] {
    if (options.mode != SweepOutput::Terminal) return;
    const int width = 30;
    const int filled = total > 0 ? static_cast<int>(width * result.finished / total) : width;
    out << "\r\033[K[" << QString(filled, '#') << QString(width - filled, '.') << "] "
        << QString("%1/%2 runs finished, %3 running").arg(result.finished).arg(total).arg(workers.size())
        << (result.failed > 0 ? QString(", %1 failed").arg(result.failed) : QString());
    out.flush();
    barShown = true;
  };
  const auto printLine = [&](QTextStream& stream, const QString& line) {
    if (barShown) {
      out << "\r\033[K";
      out.flush();
      barShown = false;
    }
    stream << line << '\n';
    stream.flush();
  };

  const StopSignals stopSignals;
  QEventLoop loop;
  std::size_t next = 0;
  bool stopping = false;
  const QString program = QCoreApplication::applicationFilePath();
  const QString dirText = QString::fromStdString(std::filesystem::absolute(dir).string());

  std::function<void()> startMore;
  const auto finishedWorker = [&](QProcess* process, int exitCode, QProcess::ExitStatus status) {
    auto found =
        std::find_if(workers.begin(), workers.end(), [&](const Worker& w) { return w.process.get() == process; });
    if (found == workers.end()) return;
    found->errors += process->readAllStandardError();
    const SweepRun& run = plan.runs[found->index];
    if (status == QProcess::NormalExit && exitCode == 0) {
      ++result.finished;
      ++result.ranNow;
      if (options.mode == SweepOutput::Lines) {
        printLine(out, QString("run %1 finished (%2/%3 runs)")
                           .arg(QString::fromStdString(run.id))
                           .arg(result.finished)
                           .arg(total));
      }
    } else if (!stopping) {
      ++result.failed;
      printLine(err, QString("infosearch-cli sweep: run %1 failed (%2): %3")
                         .arg(QString::fromStdString(run.id),
                              status == QProcess::NormalExit ? QString("exit %1").arg(exitCode) : QString("crashed"),
                              lastLine(found->errors)));
    }
    // Deleting a QProcess inside its own finished signal is unsafe: hand it to the event loop.
    found->process.release()->deleteLater();
    workers.erase(found);
    startMore();
    showProgress();
    if (workers.empty() && (stopping || next >= pending.size())) loop.quit();
  };
  startMore = [&] {
    while (!stopping && workers.size() < static_cast<std::size_t>(std::max(1, options.jobs)) && next < pending.size()) {
      Worker worker;
      worker.index = pending[next++];
      worker.process = std::make_unique<QProcess>();
      QProcess* process = worker.process.get();
      process->setProgram(program);
      process->setArguments({"sweep-run", dirText, "--index", QString::number(worker.index), "--quiet", "--threads",
                             QString::number(options.threadsPerRun)});
      process->setStandardOutputFile(QProcess::nullDevice());
      // A worker must not outlive a parent that was killed: it gets SIGTERM and stops between trials.
      process->setChildProcessModifier([] { ::prctl(PR_SET_PDEATHSIG, SIGTERM); });
      QObject::connect(process, &QProcess::readyReadStandardError, process, [&workers, process] {
        for (Worker& w : workers) {
          if (w.process.get() == process) w.errors += process->readAllStandardError();
        }
      });
      QObject::connect(
          process, &QProcess::finished, &loop,
          [&finishedWorker, process](int code, QProcess::ExitStatus status) { finishedWorker(process, code, status); });
      QObject::connect(process, &QProcess::errorOccurred, &loop, [&finishedWorker, process](QProcess::ProcessError e) {
        if (e == QProcess::FailedToStart) finishedWorker(process, 127, QProcess::CrashExit);
      });
      workers.push_back(std::move(worker));
      process->start();
    }
  };

  QTimer poll;
  int stoppingTicks = 0;
  QObject::connect(&poll, &QTimer::timeout, &loop, [&] {
    if (g_stopRequested && !stopping) {
      stopping = true;
      result.interrupted = true;
      for (Worker& w : workers) w.process->terminate();
      if (workers.empty()) loop.quit();
    } else if (stopping && ++stoppingTicks == 600) {  // a worker that ignores SIGTERM for a minute
      for (Worker& w : workers) w.process->kill();
    }
  });
  poll.start(100);
  startMore();
  showProgress();
  if (!workers.empty()) loop.exec();
  poll.stop();
  if (barShown) {
    out << "\r\033[K";
    out.flush();
  }
  QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
  return result;
}

}  // namespace infosearch::app
