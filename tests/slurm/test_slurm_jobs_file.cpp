// DIR/slurm/jobs.json (slurm_jobs_file.h) written through core's durable write: a failed save leaves no temporary
// file in DIR/slurm/ and the jobs list as it was, so `sweep --status` still reads the earlier submissions.
#include "infosearch/experiments/slurm_jobs_file.h"

#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <string>
#include <vector>

#include <sys/resource.h>

using namespace infosearch::app;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

class TestSlurmJobsFile : public QObject {
  Q_OBJECT

private slots:
  // write() fails part-way (a file-size limit below the new list's size; SIGXFSZ ignored so that write() reports it).
  void aFailedSaveLeavesNoTemporaryAndTheOldList() {
    QTemporaryDir dir;
    const fs::path sweep = dir.path().toStdString();
    fs::create_directories(sweep / "slurm");
    const std::vector<SlurmJobRecord> first = {{"12", "0-3", 0, "2026-12-13T21:00:00Z", "sweep.sbatch"}};
    SlurmJobsFile::save(sweep, first);
    std::vector<SlurmJobRecord> many = first;
    for (int k = 0; k < 200; ++k) many.push_back({std::to_string(100 + k), "0-9", 0, "2026-12-13T22:00:00Z", "s"});
    rlimit saved{};
    getrlimit(RLIMIT_FSIZE, &saved);
    const auto handler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit lowered = saved;
    lowered.rlim_cur = 4096;
    setrlimit(RLIMIT_FSIZE, &lowered);
    std::string error;
    try {
      SlurmJobsFile::save(sweep, many);
    } catch (const std::runtime_error& e) {
      error = e.what();
    }
    setrlimit(RLIMIT_FSIZE, &saved);
    std::signal(SIGXFSZ, handler);
    QCOMPARE(entries(sweep / "slurm"), std::vector<std::string>{"jobs.json"});
    QVERIFY2(error.starts_with(SlurmJobsFile::pathIn(sweep).string() + ".tmp."), error.c_str());
    QVERIFY2(error.ends_with(": cannot write: File too large"), error.c_str());
    const std::vector<SlurmJobRecord> back = SlurmJobsFile::load(sweep);
    QCOMPARE(back.size(), std::size_t(1));
    QCOMPARE(back[0].jobId, std::string("12"));
  }

  // The rename fails (jobs.json is a directory): the temporary file is removed, and the error names the file.
  void aFailedRenameLeavesNoTemporary() {
    QTemporaryDir dir;
    const fs::path sweep = dir.path().toStdString();
    fs::create_directories(SlurmJobsFile::pathIn(sweep));
    try {
      SlurmJobsFile::save(sweep, {{"12", "0", 0, "2026-12-13T21:00:00Z", "sweep.sbatch"}});
      QFAIL("saved over a directory");
    } catch (const std::runtime_error& e) {
      QCOMPARE(std::string(e.what()),
               SlurmJobsFile::pathIn(sweep).string() + ": cannot rename the temporary file into place: Is a directory");
    }
    QCOMPARE(entries(sweep / "slurm"), std::vector<std::string>{"jobs.json"});
  }
};

QTEST_APPLESS_MAIN(TestSlurmJobsFile)
#include "test_slurm_jobs_file.moc"
