// Shared by the GUI tests: user folders of the test's own (settings never reach the user's ~/.config), a small
// session config, and sampling a heat-map panel's pixels against the values a snapshot holds (the panel must show
// exactly the colour of each cell's value).
#pragma once

#include "heatmap_panel.h"
#include "main_window.h"

#include "infosearch/core/grid_slice.h"
#include "infosearch/core/session.h"
#include "infosearch/core/training_loop.h"
#include "infosearch/sim/environment_factory.h"
#include "infosearch/widgets/colour_map.h"
#include "infosearch/widgets/heatmap_view.h"

#include <QAction>
#include <QtTest>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <set>
#include <string>
#include <system_error>
#include <utility>

#include <unistd.h>

namespace infosearch::test {

// Every process that includes this header keeps its settings (Open recent, the dialogs' folders), caches and data
// in a folder of its own, made before main() and removed at exit: XDG_CONFIG_HOME, XDG_CACHE_HOME, XDG_DATA_HOME
// and XDG_STATE_HOME point into it, so neither the test nor a program it starts (`infosearch --screenshot`, which
// inherits the environment) writes to the user's ~/.config (issue: Open recent listed the tests' folders). It must
// come before the first QSettings, which reads XDG_CONFIG_HOME once. INFOSEARCH_TEST_REAL_SETTINGS=1 turns it off,
// for test_gui_settings_isolation's control run only.
class IsolatedUserFolders {
public:
  IsolatedUserFolders() {
    m_originalHome = valueOf("HOME");
    m_originalConfigHome = valueOf("XDG_CONFIG_HOME");
    if (valueOf("INFOSEARCH_TEST_REAL_SETTINGS") == "1") return;
    const std::string base = valueOf("TMPDIR").empty() ? std::string("/tmp") : valueOf("TMPDIR");
    std::string pattern = base + "/infosearch-test-user-XXXXXX";
    if (::mkdtemp(pattern.data()) == nullptr) return;  // then the settings check of each test fails loudly
    m_root = pattern;
    for (const auto& [variable, folder] : {std::pair{"XDG_CONFIG_HOME", "config"}, std::pair{"XDG_CACHE_HOME", "cache"},
                                           std::pair{"XDG_DATA_HOME", "data"}, std::pair{"XDG_STATE_HOME", "state"}}) {
      const std::string path = m_root + "/" + folder;
      std::filesystem::create_directory(path);
      ::setenv(variable, path.c_str(), 1);
    }
  }
  ~IsolatedUserFolders() {
    std::error_code ignored;
    if (!m_root.empty()) std::filesystem::remove_all(m_root, ignored);
  }
  IsolatedUserFolders(const IsolatedUserFolders&) = delete;
  IsolatedUserFolders& operator=(const IsolatedUserFolders&) = delete;

  // The folder (empty when isolation is off) and what HOME / XDG_CONFIG_HOME were before.
  const std::string& root() const { return m_root; }
  const std::string& originalHome() const { return m_originalHome; }
  const std::string& originalConfigHome() const { return m_originalConfigHome; }

private:
  static std::string valueOf(const char* variable) {
    const char* value = std::getenv(variable);
    return value ? value : "";
  }

  std::string m_root;
  std::string m_originalHome;
  std::string m_originalConfigHome;
};

inline const IsolatedUserFolders isolatedUserFolders;

// Lines in a session's trials.jsonl, read without its lock (the worker holds it).
inline std::size_t loggedLines(const QString& directory) {
  std::ifstream in((directory + "/trials.jsonl").toStdString());
  std::size_t lines = 0;
  for (std::string line; std::getline(in, line);) lines += line.empty() ? 0 : 1;
  return lines;
}

// A file's bytes, exactly (the tests compare logs byte for byte).
inline std::string readBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A session trained headless in `directory` (the training loop without a worker); returns the learner that ran it.
inline std::unique_ptr<core::Learner> trainHeadless(const QString& directory, const core::SessionConfig& requested) {
  core::SessionConfig config = requested;
  auto environment = sim::EnvironmentFactory::create(config);
  config.space = environment->space();
  core::Session session = core::Session::create(directory.toStdString(), config);
  auto learner = std::make_unique<core::Learner>(config.space, config.learner);
  core::TrainingLoop(session, *learner, *environment).run();
  return learner;
}

// The window's action whose text, without its mnemonic '&', is `text` (null if none).
inline QAction* actionNamed(const QWidget& window, const QString& text) {
  for (QAction* action : window.findChildren<QAction*>()) {
    if (QString(action->text()).remove('&') == text) return action;
  }
  return nullptr;
}

inline core::SessionConfig smallSession(const char* environment, int resolution, std::size_t trials,
                                        std::size_t evalEvery = 0) {
  core::SessionConfig config;
  config.environment = environment;
  config.environmentOptions["resolution"] = nlohmann::json::array({resolution});
  config.learner.kernel.lengthscaleSq = 0.05;
  config.learner.penalisation.cov = 0.5;
  config.learner.stopping.maxTrials = trials;
  config.learner.seed = 3;
  config.evalSchedule = core::EvalSchedule::every(evalEvery);
  return config;
}

// Cells that carry a marker (their pixels are covered), to skip in colour checks.
// Small cells: a marker may reach over its neighbours' centres too.
inline std::set<std::pair<int, int>> markedCells(const widgets::HeatmapView& view) {
  std::set<std::pair<int, int>> out;
  const double cell = view.mapRect().width() / std::max(1, view.columns());
  const int reach = cell > 24.0 ? 0 : 1;
  for (const auto& m : view.markers()) {
    for (int dc = -reach; dc <= reach; ++dc) {
      for (int dr = -reach; dr <= reach; ++dr) out.insert({m.column + dc, m.row + dr});
    }
  }
  return out;
}

// Every unmarked cell's centre pixel has the colour map's colour for the snapshot's value there. Returns the number
// of cells checked.
inline int checkPanelPixels(app::HeatmapPanel& panel, const core::Snapshot& snapshot, const core::SliceSpec& spec) {
  widgets::HeatmapView& view = *panel.view();
  std::vector<double> slice;
  core::sliceField(*snapshot.space, spec, snapshot.field(panel.function()), slice);
  const auto range = core::finiteRange(slice);
  if (!range) return 0;
  const QImage shot = view.grab().toImage();
  const auto marked = markedCells(view);
  const core::SliceShape shape = core::sliceShape(*snapshot.space, spec);
  int checked = 0;
  for (int row = 0; row < shape.rows; ++row) {
    for (int column = 0; column < shape.columns; ++column) {
      if (marked.count({column, row})) continue;
      const QPointF centre = view.cellCentre(column, row);
      const QRgb expected = widgets::ColourMap::colour(slice[static_cast<std::size_t>(row * shape.columns + column)],
                                                       range->lo, range->hi);
      const QRgb actual = shot.pixel(static_cast<int>(centre.x()), static_cast<int>(centre.y()));
      if (qRed(actual) != qRed(expected) || qGreen(actual) != qGreen(expected) || qBlue(actual) != qBlue(expected)) {
        qWarning("cell (%d, %d): pixel #%06x, expected #%06x", column, row, actual & 0xffffff, expected & 0xffffff);
        return -1;
      }
      ++checked;
    }
  }
  return checked;
}

}  // namespace infosearch::test
