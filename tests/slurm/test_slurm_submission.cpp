// The pieces of `sweep --scheduler slurm` that need no cluster: the --array list, the sbatch script,
// squeue/sacct parsing and DIR/slurm/jobs.json (docs/sweeps.md "Running a sweep on Slurm").
#include "infosearch/experiments/slurm_array_script.h"
#include "infosearch/experiments/slurm_client.h"
#include "infosearch/experiments/slurm_jobs_file.h"

#include <QTemporaryDir>
#include <QTest>

#include <fstream>

using namespace infosearch::app;

class TestSlurmSubmission : public QObject {
  Q_OBJECT

private slots:
  void arraySpecMergesConsecutiveIndices() {
    QCOMPARE(slurmArraySpec({0, 1, 2, 3, 5, 7, 8, 9}), std::string("0-3,5,7-9"));
    QCOMPARE(slurmArraySpec({9, 3, 4, 3}), std::string("3-4,9"));
    QCOMPARE(slurmArraySpec({12}), std::string("12"));
    QCOMPARE(slurmArraySpec({}), std::string());
  }

  void arraySpecParsesBack() {
    QCOMPARE(parseSlurmArraySpec("0-3,5,7-9"), (std::vector<std::size_t>{0, 1, 2, 3, 5, 7, 8, 9}));
    QCOMPARE(parseSlurmArraySpec("9,2-3"), (std::vector<std::size_t>{2, 3, 9}));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, parseSlurmArraySpec("3-1"));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, parseSlurmArraySpec("1,x"));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, parseSlurmArraySpec("1,"));
  }

  void shellQuoteSurvivesQuotes() {
    QCOMPARE(shellQuote("/a b/c"), std::string("'/a b/c'"));
    QCOMPARE(shellQuote("it's"), std::string("'it'\\''s'"));
  }

  void scriptHasEveryDirective() {
    SlurmArrayJob job;
    job.executable = "/opt/bin/infosearch-cli";
    job.sweepDir = "/data/my sweep";
    job.indices = {4, 0, 1, 2};
    job.cpusPerTask = 3;
    job.partition = "short";
    job.timeLimit = "00:30:00";
    job.extraArgs = {"--mem=2G", "--qos=low"};
    job.runArgs = {"--threads", "3"};
    const std::string expected =
        "#!/bin/bash\n"
        "#SBATCH --job-name=infosearch-sweep\n"
        "#SBATCH --array=0-2,4\n"
        "#SBATCH --output=\"/data/my sweep/slurm/task-%a.log\"\n"
        "#SBATCH --open-mode=append\n"
        "#SBATCH --chdir=\"/data/my sweep\"\n"
        "#SBATCH --ntasks=1\n"
        "#SBATCH --cpus-per-task=3\n"
        "#SBATCH --partition=short\n"
        "#SBATCH --time=00:30:00\n"
        "#SBATCH --mem=2G\n"
        "#SBATCH --qos=low\n"
        "# Written by infosearch-cli sweep --scheduler slurm: one array task per unfinished run of the sweep.\n"
        "# sweep-run is idempotent: a finished run does nothing, a half-finished one resumes.\n"
        "exec '/opt/bin/infosearch-cli' sweep-run '/data/my sweep' --index \"$SLURM_ARRAY_TASK_ID\" '--threads' "
        "'3'\n";
    QCOMPARE(slurmArrayScript(job), expected);
  }

  void bigSweepsSplitBelowMaxArraySize() {
    SlurmArrayJob job;
    job.executable = "/bin/cli";
    job.sweepDir = "/s";
    job.indices = {2500, 3, 999, 1000, 1001};
    const std::vector<SlurmArrayJob> chunks = slurmArrayChunks(job, 1000);
    QCOMPARE(chunks.size(), std::size_t(3));
    QCOMPARE(chunks[0].indexBase, std::size_t(0));
    QCOMPARE(chunks[0].indices, (std::vector<std::size_t>{3, 999}));
    QCOMPARE(chunks[1].indexBase, std::size_t(1000));
    QCOMPARE(chunks[1].indices, (std::vector<std::size_t>{1000, 1001}));
    QCOMPARE(chunks[2].indexBase, std::size_t(2000));
    const std::string expected =
        "#!/bin/bash\n"
        "#SBATCH --job-name=infosearch-sweep\n"
        "#SBATCH --array=0-1\n"
        "#SBATCH --output=\"/s/slurm/slurm-%A_%a+1000.log\"\n"
        "#SBATCH --open-mode=append\n"
        "#SBATCH --chdir=\"/s\"\n"
        "#SBATCH --ntasks=1\n"
        "#SBATCH --cpus-per-task=1\n"
        "# Written by infosearch-cli sweep --scheduler slurm: one array task per unfinished run of the sweep.\n"
        "# sweep-run is idempotent: a finished run does nothing, a half-finished one resumes.\n"
        "index=$((1000 + SLURM_ARRAY_TASK_ID))\n"
        "exec >>'/s/slurm/task-'\"$index\".log 2>&1\n"
        "exec '/bin/cli' sweep-run '/s' --index \"$index\"\n";
    QCOMPARE(slurmArrayScript(chunks[1]), expected);
  }

  void scriptRejectsWhatSbatchWouldMisread() {
    SlurmArrayJob job;
    job.executable = "/bin/cli";
    job.sweepDir = "/s";
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, slurmArrayScript(job));  // no indices
    job.indices = {0};
    job.extraArgs = {"mem=2G"};
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, slurmArrayScript(job));
    job.extraArgs = {"--mem=2G\n#SBATCH --x"};
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, slurmArrayScript(job));
    job.extraArgs = {};
    job.sweepDir = "relative";
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, slurmArrayScript(job));
    job.sweepDir = "/s/a\"b";
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, slurmArrayScript(job));
    job.sweepDir = "/s";
    job.partition = "a b";
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, slurmArrayScript(job));
    job.partition = "";
    try {
      job.extraArgs = {"mem=2G"};
      slurmArrayScript(job);
      QFAIL("no exception");
    } catch (const std::invalid_argument& error) {
      QCOMPARE(std::string(error.what()),
               std::string("--sbatch-arg: expected one sbatch option starting with '-' on one line, got 'mem=2G'"));
    }
  }

  void jobIdFromParsableOutput() {
    QCOMPARE(SlurmClient::parseJobId("123\n"), std::string("123"));
    QCOMPARE(SlurmClient::parseJobId("77;cluster2\n"), std::string("77"));
    QVERIFY_THROWS_EXCEPTION(std::runtime_error, SlurmClient::parseJobId("Submitted batch job 5"));
    QVERIFY_THROWS_EXCEPTION(std::runtime_error, SlurmClient::parseJobId(""));
  }

  void maxArraySizeFromScontrol() {
    const std::string text = "Configuration data as of 2026-12-13T21:40:00\nMailProg                = /bin/mail\n"
                             "MaxArraySize            = 40001\nMaxJobCount             = 10000\n";
    QCOMPARE(SlurmClient::parseMaxArraySize(text), std::optional<std::size_t>(40001));
    QCOMPARE(SlurmClient::parseMaxArraySize("MaxJobCount = 5\n"), std::optional<std::size_t>());
  }

  void squeueLinesOfOurJobsOnly() {
    const std::string text =
        "5|0|COMPLETED\n5|3|RUNNING\n6|2|PENDING\n9|N/A|RUNNING\n5|4|PENDING\ngarbage\n";
    const auto tasks = SlurmClient::parseSqueue(text, {"5", "9"});
    QCOMPARE(tasks.size(), std::size_t(3));
    QCOMPARE(tasks[1].jobId, std::string("5"));
    QCOMPARE(tasks[1].index, std::size_t(3));
    QCOMPARE(tasks[1].state, std::string("RUNNING"));
    QCOMPARE(tasks[2].index, std::size_t(4));
    QCOMPARE(slurmStateCounts(tasks), std::string("1 completed, 1 pending, 1 running"));
    QCOMPARE(slurmStateCounts({}), std::string("none"));
  }

  void sacctExpandsPendingRanges() {
    const std::string text = "5_0|COMPLETED\n5_1|CANCELLED by 0\n5_[2-3,6%2]|PENDING\n5_0.batch|COMPLETED\n"
                             "8_1|FAILED\n";
    const auto tasks = SlurmClient::parseSacct(text, {"5"});
    QCOMPARE(tasks.size(), std::size_t(5));
    QCOMPARE(tasks[1].state, std::string("CANCELLED"));
    QCOMPARE(tasks[2].index, std::size_t(2));
    QCOMPARE(tasks[4].index, std::size_t(6));
    QCOMPARE(tasks[4].state, std::string("PENDING"));
  }

  void activeStates() {
    QVERIFY(slurmTaskActive("PENDING"));
    QVERIFY(slurmTaskActive("RUNNING"));
    QVERIFY(!slurmTaskActive("COMPLETED"));
    QVERIFY(!slurmTaskActive("CANCELLED"));
    QVERIFY(!slurmTaskActive("TIMEOUT"));
  }

  void jobsFileRoundTrip() {
    QTemporaryDir dir;
    const std::filesystem::path sweep = dir.path().toStdString();
    QVERIFY(SlurmJobsFile::load(sweep).empty());
    std::filesystem::create_directories(sweep / "slurm");
    const std::vector<SlurmJobRecord> jobs = {{"12", "0-3", 0, "2026-12-13T21:00:00Z", "sweep.sbatch"},
                                              {"15", "2", 1000, "2026-12-13T21:05:00Z", "sweep-1000.sbatch"}};
    SlurmJobsFile::save(sweep, jobs);
    const auto back = SlurmJobsFile::load(sweep);
    QCOMPARE(back.size(), std::size_t(2));
    QCOMPARE(back[1].jobId, std::string("15"));
    QCOMPARE(back[1].array, std::string("2"));
    QCOMPARE(back[1].indexBase, std::size_t(1000));
    QCOMPARE(back[1].script, std::string("sweep-1000.sbatch"));
    QCOMPARE(back[0].submittedAt, std::string("2026-12-13T21:00:00Z"));
    QVERIFY(!std::filesystem::exists(sweep / "slurm" / "jobs.json.tmp"));
  }

  void jobsFileErrorsNameTheField() {
    QTemporaryDir dir;
    const std::filesystem::path sweep = dir.path().toStdString();
    std::filesystem::create_directories(sweep / "slurm");
    const std::filesystem::path file = SlurmJobsFile::pathIn(sweep);
    std::ofstream(file) << R"({"format": 1, "jobs": [{"job_id": 12, "array": "0", "index_base": 0, "submitted_at": "", "script": ""}]})";
    try {
      SlurmJobsFile::load(sweep);
      QFAIL("no exception");
    } catch (const std::runtime_error& error) {
      QCOMPARE(std::string(error.what()), file.string() + ": jobs[0].job_id: expected a string");
    }
    std::ofstream(file) << "{";
    QVERIFY_THROWS_EXCEPTION(std::runtime_error, SlurmJobsFile::load(sweep));
  }
};

QTEST_GUILESS_MAIN(TestSlurmSubmission)
#include "test_slurm_submission.moc"
