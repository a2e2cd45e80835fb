// Fuzz/property test of users' MuJoCo striker models (docs/environments.md "conventions"): a copy of reacher2 and its
// parts, one file mutated per case (bytes, numbers, NaN/Inf, deleted elements, i.e. missing conventions), loaded with
// StrikerEnvironment::fromFile. Each case loads (and then runs a trial that ends) or is refused with an error naming
// the model file. Loading takes milliseconds, so this runs 2 000 cases rather than 10 000.
#include "infosearch/sim/mujoco_error.h"
#include "infosearch/sim/striker_environment.h"

#include "mutator.h"

#include <QTemporaryDir>
#include <QtTest>

#include <fstream>
#include <iterator>

using infosearch::sim::MujocoError;
using infosearch::sim::StrikerEnvironment;
using infosearch::test::Mutator;
namespace fs = std::filesystem;

namespace {

const std::size_t kCases = infosearch::test::fuzzCases(2000);

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

// Deletes one element: a random line holding a start tag (so a convention such as a wall geom, the puck's joint or a
// custom numeric goes missing), or one "<...>" span if the line is not one.
std::string deleteElement(Mutator& mutator, const std::string& text) {
  std::vector<std::size_t> starts;
  for (std::size_t at = text.find('<'); at != std::string::npos; at = text.find('<', at + 1)) starts.push_back(at);
  if (starts.empty()) return text;
  const std::size_t at = starts[mutator.below(starts.size())];
  const std::size_t end = text.find('>', at);
  if (end == std::string::npos) return text.substr(0, at);
  return text.substr(0, at) + text.substr(end + 1);
}

}  // namespace

class TestFuzzModel : public QObject {
  Q_OBJECT

private slots:
  void mutatedModelsLoadOrNameTheFile() {
    QTemporaryDir tmp;
    QVERIFY(tmp.isValid());
    const fs::path dir = tmp.path().toStdString();
    const fs::path models = fs::path(INFOSEARCH_RESOURCE_DIR) / "models";
    fs::copy(models / "reacher_parts", dir / "reacher_parts", fs::copy_options::recursive);
    fs::copy_file(models / "reacher2.xml", dir / "user.xml");
    const std::vector<fs::path> files = {dir / "user.xml", dir / "reacher_parts/arena.xml",
                                         dir / "reacher_parts/arm2.xml", dir / "reacher_parts/puck_basic.xml",
                                         dir / "reacher_parts/contact_whole_arm.xml"};
    std::vector<std::string> originals;
    for (const auto& file : files) originals.push_back(readText(file));

    Mutator mutator(8675309);
    std::size_t loaded = 0, ran = 0, mujocoRefused = 0, conventionRefused = 0;
    for (std::size_t i = 0; i < kCases; ++i) {
      const std::size_t f = mutator.below(files.size());
      std::string kinds = files[f].filename().string() + ": ";
      std::string text = originals[f];
      if (mutator.below(3) == 0) {
        text = deleteElement(mutator, text);
        kinds += "delete-element";
      } else {
        text = mutator.mutate(text, &kinds, 100);
      }
      writeText(files[f], text);
      const std::string where = "case " + std::to_string(i) + " (" + kinds + ")";
      try {
        auto environment = StrikerEnvironment::fromFile(files.front());
        ++loaded;
        // A model that loads runs a trial to its end (bounded control steps) with some outcome.
        if (environment->spec().controlSteps() <= 2000 && loaded % 4 == 1) {
          std::vector<double> params(environment->space().dimensions(), 0.3);
          const auto outcome = environment->execute(params);
          QVERIFY2(!outcome.status().empty(), where.c_str());
          ++ran;
        }
      } catch (const MujocoError& e) {
        ++mujocoRefused;
        const std::string message = e.what();
        QVERIFY2(message.find("user.xml") != std::string::npos && message.size() < 4000,
                 (where + ": " + message.substr(0, 300)).c_str());
      } catch (const std::invalid_argument& e) {
        ++conventionRefused;
        const std::string message = e.what();
        QVERIFY2(message.find("user") != std::string::npos && message.size() < 4000,
                 (where + ": " + message.substr(0, 300)).c_str());
      } catch (const std::exception& e) {
        QFAIL((where + ": unexpected exception: " + std::string(e.what()).substr(0, 300)).c_str());
      }
      writeText(files[f], originals[f]);
    }
    qInfo("models: %zu loaded (%zu ran a trial), %zu refused by MuJoCo, %zu refused by the conventions", loaded, ran,
          mujocoRefused, conventionRefused);
    QVERIFY(conventionRefused > 0);
    QVERIFY(mujocoRefused > 0);
    QVERIFY(loaded > 0);
  }
};

QTEST_APPLESS_MAIN(TestFuzzModel)
#include "test_fuzz_model.moc"
