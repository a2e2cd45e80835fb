// The durable write (durable_file.h): the target is the old file or the new one, whole, whatever happens; two writers
// of one path at once never share a temporary file; every failure removes the temporary file, keeps the old content
// and names the file and the OS reason.
#include "infosearch/core/durable_file.h"

#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <csignal>
#include <fstream>
#include <latch>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <sys/resource.h>

using namespace infosearch::core;
namespace fs = std::filesystem;

namespace {

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

// Lowers the file-size limit for the scope, so that write() fails with EFBIG once the file is `bytes` long: a real
// failure of the OS after the temporary file exists (SIGXFSZ ignored, else it would end the process).
class FileSizeLimit {
public:
  explicit FileSizeLimit(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &m_saved);
    m_handler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit lowered = m_saved;
    lowered.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &lowered);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &m_saved);
    std::signal(SIGXFSZ, m_handler);
  }

private:
  rlimit m_saved{};
  void (*m_handler)(int) = nullptr;
};

}  // namespace

class TestDurableFile : public QObject {
  Q_OBJECT

private slots:
  void writesAndReplacesLeavingOnlyTheFile() {
    QTemporaryDir dir;
    const fs::path path = fs::path(dir.path().toStdString()) / "config.json";
    writeFileDurably(path, "first\n");
    QCOMPARE(readFile(path), std::string("first\n"));
    writeFileDurably(path, "");
    QCOMPARE(readFile(path), std::string());
    writeFileDurably(path, std::string(100000, 'x'));
    QCOMPARE(readFile(path), std::string(100000, 'x'));
    QCOMPARE(entries(dir.path().toStdString()), std::vector<std::string>{"config.json"});
  }

  // Two threads write one path at the same instant, 30 times: both writes succeed every time and the file is one of
  // the two contents, whole. A temporary name shared by the two (one per process) fails this: the second rename
  // finds no file, or the two writes interleave in one temporary file.
  void twoWritersOfOnePathNeverShareATemporaryFile() {
    QTemporaryDir dir;
    const fs::path path = fs::path(dir.path().toStdString()) / "summary.csv";
    const std::string a(256 * 1024, 'a');
    const std::string b(256 * 1024 + 7, 'b');
    for (int round = 0; round < 30; ++round) {
      std::latch start(2);
      std::string errors[2];
      const auto writer = [&](int k, const std::string& content) {
        start.arrive_and_wait();
        try {
          writeFileDurably(path, content);
        } catch (const std::exception& e) {
          errors[k] = e.what();
        }
      };
      std::thread first(writer, 0, std::cref(a));
      std::thread second(writer, 1, std::cref(b));
      first.join();
      second.join();
      QVERIFY2(errors[0].empty(), errors[0].c_str());
      QVERIFY2(errors[1].empty(), errors[1].c_str());
      const std::string content = readFile(path);
      QVERIFY2(content == a || content == b, ("round " + std::to_string(round) + ": a mix of the two").c_str());
      QCOMPARE(entries(dir.path().toStdString()), std::vector<std::string>{"summary.csv"});
    }
  }

  // write() fails part-way (the file-size limit): the temporary file is removed and the old content stays.
  void aFailedWriteKeepsTheOldFileAndLeavesNoTemporary() {
    QTemporaryDir dir;
    const fs::path path = fs::path(dir.path().toStdString()) / "sweep.json";
    writeFileDurably(path, "old\n");
    try {
      const FileSizeLimit limit(4096);
      writeFileDurably(path, std::string(64 * 1024, 'n'));
      QFAIL("the write past the file-size limit succeeded");
    } catch (const DurableWriteError& e) {
      QVERIFY(e.reason() == std::make_error_code(std::errc::file_too_large));
      const std::string temporaryPrefix = path.string() + ".tmp.";
      QVERIFY2(e.path().string().starts_with(temporaryPrefix), e.what());
      QCOMPARE(std::string(e.what()), e.path().string() + ": cannot write: File too large");
    }
    QCOMPARE(readFile(path), std::string("old\n"));
    QCOMPARE(entries(dir.path().toStdString()), std::vector<std::string>{"sweep.json"});
  }

  // The rename fails (the target is a directory): the temporary file is removed, the directory and its content stay.
  void aFailedRenameLeavesNoTemporary() {
    QTemporaryDir dir;
    const fs::path path = fs::path(dir.path().toStdString()) / "report.md";
    fs::create_directory(path);
    std::ofstream(path / "inside") << "kept";
    try {
      writeFileDurably(path, "new\n");
      QFAIL("a file was renamed over a directory");
    } catch (const DurableWriteError& e) {
      QCOMPARE(e.path().string(), path.string());
      QVERIFY(e.reason() == std::make_error_code(std::errc::is_a_directory));
      QCOMPARE(std::string(e.what()), path.string() + ": cannot rename the temporary file into place: Is a directory");
    }
    QVERIFY(fs::is_directory(path));
    QCOMPARE(readFile(path / "inside"), std::string("kept"));
    QCOMPARE(entries(dir.path().toStdString()), std::vector<std::string>{"report.md"});
  }

  // No directory to write in: nothing is created and the error names the file it could not create.
  void aMissingDirectoryIsNamed() {
    QTemporaryDir dir;
    const fs::path path = fs::path(dir.path().toStdString()) / "missing" / "jobs.json";
    try {
      writeFileDurably(path, "x");
      QFAIL("wrote into a missing directory");
    } catch (const DurableWriteError& e) {
      QVERIFY2(e.path().string().starts_with(path.string() + ".tmp."), e.what());
      QVERIFY(e.reason() == std::make_error_code(std::errc::no_such_file_or_directory));
      QCOMPARE(std::string(e.what()),
               e.path().string() + ": cannot create the temporary file: No such file or directory");
    }
    QVERIFY(entries(dir.path().toStdString()).empty());
    try {
      syncDirectory(path.parent_path());
      QFAIL("synced a missing directory");
    } catch (const DurableWriteError& e) {
      QCOMPARE(std::string(e.what()),
               path.parent_path().string() + ": cannot open directory to sync it: No such file or directory");
    }
  }
};

QTEST_APPLESS_MAIN(TestDurableFile)
#include "test_durable_file.moc"
