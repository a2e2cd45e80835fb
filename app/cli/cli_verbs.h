// The verbs of infosearch-cli. Each takes the arguments after the verb, prints to stdout/stderr and returns the
// exit status (0 ok, 1 runtime failure, 3 the robot unavailable: cli_error.h); bad usage or input throws
// UsageError (exit 2).
#pragma once

#include <QStringList>

namespace infosearch::app {

int runEnvs(const QStringList& args);
int runStrategies(const QStringList& args);
int runPresets(const QStringList& args);
int runTrain(const QStringList& args);
int runResume(const QStringList& args);
int runEvaluate(const QStringList& args);
int runTestTarget(const QStringList& args);
int runTransfer(const QStringList& args);
int runExport(const QStringList& args);
int runRender(const QStringList& args);
int runRunTrial(const QStringList& args);
int runTabulate(const QStringList& args);
int runSweep(const QStringList& args);
int runSweepRun(const QStringList& args);
int runSweepSummary(const QStringList& args);
int runReport(const QStringList& args);
int runCalibrate(const QStringList& args);
int runTrack(const QStringList& args);
int runEstop(const QStringList& args);

}  // namespace infosearch::app
