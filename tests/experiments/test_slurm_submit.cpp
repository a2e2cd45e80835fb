// Submitting a sweep to Slurm (experiments/slurm_submission.h) against a scripted cluster: SlurmClient's command
// runner is replaced, so no sbatch, squeue or scontrol runs. For a hand-built sweep directory and options it checks
// the commands issued and their arguments, the array scripts written (split below MaxArraySize, runs an earlier job
// still holds left out), the parse of sbatch's reply, jobs.json read back, and the `sweep --status` lines
// (docs/sweeps.md "Running a sweep on Slurm").
#include "infosearch/experiments/slurm_client.h"
#include "infosearch/experiments/slurm_jobs_file.h"
#include "infosearch/experiments/slurm_submission.h"

#include <QTemporaryDir>
#include <QtTest/QtTest>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace infosearch::app;
namespace fs = std::filesystem;

namespace {

std::string readText(const fs::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A one-node cluster as the client commands see it: MaxArraySize 4, the tasks squeue lists, no accounting (sacct
// fails), and sbatch answering each submission with the next reply of `sbatchReplies`.
class ScriptedCluster {
public:
  std::vector<std::string> squeueLines;
  std::vector<SlurmCommandResult> sbatchReplies;
  std::vector<std::string> commands;     // program and arguments, space-separated, in order
  std::vector<std::string> scriptsSeen;  // each submitted script's text when sbatch was called

  ScriptedCluster() {
    m_previous = SlurmClient::setCommandRunner(
        [this](const std::string& program, const std::vector<std::string>& args) { return answer(program, args); });
  }
  ~ScriptedCluster() { SlurmClient::setCommandRunner(m_previous); }
  ScriptedCluster(const ScriptedCluster&) = delete;
  ScriptedCluster& operator=(const ScriptedCluster&) = delete;

  std::vector<std::string> commandsOf(const std::string& program) const {
    std::vector<std::string> out;
    for (const std::string& command : commands) {
      if (command.rfind(program + " ", 0) == 0) out.push_back(command);
    }
    return out;
  }

private:
  SlurmCommandResult answer(const std::string& program, const std::vector<std::string>& args) {
    std::string command = program;
    for (const std::string& arg : args) command += " " + arg;
    commands.push_back(command);
    if (program == "scontrol") return {"ClusterName = test\nMaxArraySize            = 4\nMaxJobCount = 10000\n", "", 0};
    if (program == "squeue") {
      std::string out;
      for (const std::string& line : squeueLines) out += line + "\n";
      return {out, "", 0};
    }
    if (program == "sacct") return {"", "sacct: error: Slurm accounting storage is disabled\n", 1};
    if (program == "sbatch") {
      scriptsSeen.push_back(readText(args.back()));
      if (sbatchReplies.empty()) throw std::runtime_error("unexpected sbatch");
      SlurmCommandResult reply = sbatchReplies.front();
      sbatchReplies.erase(sbatchReplies.begin());
      return reply;
    }
    throw std::runtime_error("unexpected command " + command);
  }

  SlurmCommandRunner m_previous;
};

SlurmArrayOptions options() {
  SlurmArrayOptions options;
  options.executable = "/opt/bin/infosearch-cli";
  options.cpusPerTask = 2;
  options.partition = "short";
  options.runArgs = {"--threads", "2", "--quiet"};
  return options;
}

void compareRecords(const SlurmJobRecord& a, const SlurmJobRecord& b) {
  QCOMPARE(a.jobId, b.jobId);
  QCOMPARE(a.array, b.array);
  QCOMPARE(a.indexBase, b.indexBase);
  QCOMPARE(a.submittedAt, b.submittedAt);
  QCOMPARE(a.script, b.script);
}

}  // namespace

class TestSlurmSubmit : public QObject {
  Q_OBJECT

private:
  // A sweep directory whose jobs.json holds one earlier job (17, run 1).
  static fs::path sweepWithEarlierJob(const QTemporaryDir& dir) {
    const fs::path sweep = fs::path(dir.path().toStdString()) / "sweep";
    fs::create_directories(sweep / "slurm");
    SlurmJobsFile::save(sweep, {{"17", "1", 0, "2026-01-02T03:04:05Z", "sweep.sbatch"}});
    return sweep;
  }

private slots:
  void submitsTheRunsNoJobHolds() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const fs::path sweep = sweepWithEarlierJob(dir);
    ScriptedCluster cluster;
    cluster.squeueLines = {"17|1|RUNNING", "99|0|RUNNING"};  // job 99 is not the sweep's
    cluster.sbatchReplies = {{"4242;cluster\n", "", 0}, {"4243\n", "", 0}};
    std::ostringstream out;
    const std::vector<SlurmJobRecord> jobs = SlurmSubmission::submit(sweep, {0, 1, 2, 5}, options(), out);

    // Run 1 is still running in job 17: runs 0, 2 and 5 go, split at MaxArraySize 4 into tasks {0, 2} (base 0)
    // and {1} (base 4).
    const std::string dirText = sweep.string();
    QCOMPARE(cluster.commandsOf("squeue"), std::vector<std::string>{"squeue --me -h -r -t all -o %F|%K|%T"});
    QCOMPARE(cluster.commandsOf("scontrol"), std::vector<std::string>{"scontrol show config"});
    QCOMPARE(cluster.commandsOf("sbatch"),
             (std::vector<std::string>{"sbatch --parsable " + dirText + "/slurm/sweep.sbatch",
                                       "sbatch --parsable " + dirText + "/slurm/sweep-4.sbatch"}));
    const std::string first =
        "#!/bin/bash\n"
        "#SBATCH --job-name=infosearch-sweep\n"
        "#SBATCH --array=0,2\n"
        "#SBATCH --output=\"" +
        dirText +
        "/slurm/task-%a.log\"\n"
        "#SBATCH --open-mode=append\n"
        "#SBATCH --chdir=\"" +
        dirText +
        "\"\n"
        "#SBATCH --ntasks=1\n"
        "#SBATCH --cpus-per-task=2\n"
        "#SBATCH --partition=short\n"
        "# Written by infosearch-cli sweep --scheduler slurm: one array task per unfinished run "
        "of the sweep.\n"
        "# sweep-run is idempotent: a finished run does nothing, a half-finished one resumes.\n"
        "exec '/opt/bin/infosearch-cli' sweep-run '" +
        dirText + "' --index \"$SLURM_ARRAY_TASK_ID\" '--threads' '2' '--quiet'\n";
    QCOMPARE(cluster.scriptsSeen.size(), std::size_t(2));
    QCOMPARE(cluster.scriptsSeen[0], first);
    QCOMPARE(readText(sweep / "slurm" / "sweep.sbatch"), first);
    const std::string& second = cluster.scriptsSeen[1];
    QVERIFY2(second.find("#SBATCH --array=1\n") != std::string::npos, second.c_str());
    QVERIFY2(second.find("index=$((4 + SLURM_ARRAY_TASK_ID))\n") != std::string::npos, second.c_str());
    QVERIFY2(second.find("' --index \"$index\" '--threads' '2' '--quiet'\n") != std::string::npos, second.c_str());

    // sbatch's replies parsed ("4242;cluster" → 4242), each job recorded; jobs.json reads back the same.
    QCOMPARE(jobs.size(), std::size_t(2));
    QCOMPARE(jobs[0].jobId, std::string("4242"));
    QCOMPARE(jobs[0].array, std::string("0,2"));
    QCOMPARE(jobs[0].indexBase, std::size_t(0));
    QCOMPARE(jobs[0].script, std::string("sweep.sbatch"));
    QCOMPARE(jobs[1].jobId, std::string("4243"));
    QCOMPARE(jobs[1].array, std::string("1"));
    QCOMPARE(jobs[1].indexBase, std::size_t(4));
    QCOMPARE(jobs[1].script, std::string("sweep-4.sbatch"));
    QVERIFY(std::regex_match(jobs[0].submittedAt, std::regex("\\d{4}-\\d\\d-\\d\\dT\\d\\d:\\d\\d:\\d\\dZ")));
    const std::vector<SlurmJobRecord> back = SlurmJobsFile::load(sweep);
    QCOMPARE(back.size(), std::size_t(3));
    QCOMPARE(back[0].jobId, std::string("17"));
    compareRecords(back[1], jobs[0]);
    compareRecords(back[2], jobs[1]);
    QCOMPARE(out.str(), std::string("slurm: submitted job 4242 (runs 0,2); 1 run still queued from earlier jobs\n"
                                    "slurm: submitted job 4243 (run 5 (tasks 1)); 1 run still queued from earlier "
                                    "jobs\n"));

    // The run index of a task is its job's base plus the task id: task 1 of job 4243 is run 5.
    cluster.squeueLines = {"17|1|COMPLETED", "4242|0|RUNNING", "4242|2|COMPLETED", "4243|1|PENDING"};
    QCOMPARE(SlurmSubmission::activeRuns(sweep), (std::set<std::size_t>{0, 5}));
    // Nothing left to submit when every unfinished run is held by a job.
    out.str({});
    QVERIFY(SlurmSubmission::submit(sweep, {0, 5}, options(), out).empty());
    QCOMPARE(out.str(), std::string("slurm: nothing to submit (2 runs still queued or running)\n"));
    QCOMPARE(cluster.commandsOf("sbatch").size(), std::size_t(2));
  }

  void statusLinesFromSqueueWithoutAccounting() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const fs::path sweep = sweepWithEarlierJob(dir);
    SlurmJobsFile::save(sweep, {{"17", "0-2", 0, "2026-01-02T03:04:05Z", "sweep.sbatch"},
                                {"18", "1", 4, "2026-01-02T04:00:00Z", "sweep-4.sbatch"}});
    ScriptedCluster cluster;
    cluster.squeueLines = {"17|0|RUNNING", "17|1|PENDING", "18|1|PENDING"};
    QCOMPARE(SlurmSubmission::statusLines(sweep),
             (std::vector<std::string>{
                 "slurm job 17 (submitted 2026-01-02T03:04:05Z, runs 0-2): 1 pending, 1 running, 1 left the queue "
                 "[squeue]",
                 "slurm job 18 (submitted 2026-01-02T04:00:00Z, run 5 (tasks 1)): 1 pending [squeue]"}));
    QCOMPARE(cluster.commandsOf("sacct"), std::vector<std::string>{"sacct -n -P -X -j 17,18 -o JobID,State"});
  }

  void sbatchRefusingOrAnsweringOddlyRecordsNothing() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const fs::path sweep = sweepWithEarlierJob(dir);
    ScriptedCluster cluster;
    cluster.sbatchReplies = {{"", "sbatch: error: invalid partition specified: short\n", 1},
                             {"Submitted batch job 5\n", "", 0}};
    std::ostringstream out;
    try {
      SlurmSubmission::submit(sweep, {0}, options(), out);
      QFAIL("a refused submission was taken");
    } catch (const std::runtime_error& error) {
      QCOMPARE(std::string(error.what()), "sbatch refused " + sweep.string() +
                                              "/slurm/sweep.sbatch (exit status 1): sbatch: error: invalid "
                                              "partition specified: short");
    }
    try {
      SlurmSubmission::submit(sweep, {0}, options(), out);
      QFAIL("a reply that is no job id was taken");
    } catch (const std::runtime_error& error) {
      QCOMPARE(std::string(error.what()),
               std::string("sbatch --parsable printed 'Submitted batch job 5', expected a job id"));
    }
    const std::vector<SlurmJobRecord> back = SlurmJobsFile::load(sweep);
    QCOMPARE(back.size(), std::size_t(1));
    QCOMPARE(back[0].jobId, std::string("17"));
    QVERIFY(out.str().empty());
  }

  void jobsFileRoundTrip() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const fs::path sweep = fs::path(dir.path().toStdString());
    QVERIFY(SlurmJobsFile::load(sweep).empty());  // no file: no jobs
    const std::vector<SlurmJobRecord> jobs = {{"12", "0-3,5", 0, "2026-05-06T07:08:09Z", "sweep.sbatch"},
                                              {"13", "0-1", 1000, "2026-05-06T07:08:10Z", "sweep-1000.sbatch"}};
    fs::create_directories(sweep / "slurm");
    SlurmJobsFile::save(sweep, jobs);
    QCOMPARE(SlurmJobsFile::pathIn(sweep), sweep / "slurm" / "jobs.json");
    const std::vector<SlurmJobRecord> back = SlurmJobsFile::load(sweep);
    QCOMPARE(back.size(), jobs.size());
    for (std::size_t i = 0; i < jobs.size(); ++i) compareRecords(back[i], jobs[i]);
    std::ofstream(SlurmJobsFile::pathIn(sweep)) << R"({"format": 1, "jobs": [{"job_id": "12"}]})";
    QVERIFY_THROWS_EXCEPTION(std::runtime_error, SlurmJobsFile::load(sweep));
  }
};

QTEST_GUILESS_MAIN(TestSlurmSubmit)
#include "test_slurm_submit.moc"
