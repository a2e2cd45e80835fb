// Benchmark of a heat-map panel (widgets/heatmap_view.h) on the offscreen platform: for a 150×150 and a 1000×1000
// slice, the slice itself (core::sliceField), the colour mapping alone (ColourMap::fill), HeatmapView::setData
// (range + colour map), the first paint after new data (scales the image once), a repaint, a repaint with 300
// markers, and the whole slice + map + paint. Paints render the widget into a QImage, as the screen would.
// Prints lines "bench: <case> <metric> = <value> <unit>".
#include "infosearch/core/grid_slice.h"
#include "infosearch/widgets/colour_map.h"
#include "infosearch/widgets/heatmap_view.h"

#include <QApplication>
#include <QImage>
#include <QPainter>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <vector>

using namespace infosearch;

namespace {

using Clock = std::chrono::steady_clock;

void report(const std::string& name, const std::string& metric, double value, const char* unit) {
  std::printf("bench: %s %s = %.4g %s\n", name.c_str(), metric.c_str(), value, unit);
  std::fflush(stdout);
}

// Median of repeated runs of `f`, in ms (at least 5 runs, up to ~300 ms of them).
double medianMs(const std::function<void()>& f) {
  std::vector<double> times;
  const auto budget = Clock::now() + std::chrono::milliseconds(300);
  while (times.size() < 5 || (Clock::now() < budget && times.size() < 500)) {
    const auto start = Clock::now();
    f();
    times.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
  }
  std::nth_element(times.begin(), times.begin() + times.size() / 2, times.end());
  return times[times.size() / 2];
}

void run(int n, QSize panel) {
  const std::string name = "heatmap_" + std::to_string(n) + "x" + std::to_string(n) + "_" +
                           std::to_string(panel.width()) + "x" + std::to_string(panel.height());
  const core::ParameterSpace space({{"q0", "rad", -1.0, 1.0, n}, {"q1", "rad", -0.5, 0.5, n}});
  std::vector<double> field(space.size());
  for (std::size_t i = 0; i < field.size(); ++i) {
    field[i] = std::sin(3.0 * space.value(i, 0)) * std::cos(5.0 * space.value(i, 1));
  }
  const core::SliceSpec spec = core::defaultSliceSpec(space);
  std::vector<double> slice;
  core::sliceField(space, spec, field, slice);

  widgets::HeatmapView view;
  view.resize(panel);
  QImage target(panel, QImage::Format_ARGB32_Premultiplied);
  const widgets::HeatmapAxis x{"q0", "rad", -1.0, 1.0, n};
  const widgets::HeatmapAxis y{"q1", "rad", -0.5, 0.5, n};
  auto paint = [&] {
    QPainter painter(&target);
    view.render(&painter);
  };

  report(name, "slice", medianMs([&] { core::sliceField(space, spec, field, slice); }), "ms");
  QImage mapped(n, n, QImage::Format_RGB32);
  report(name, "colour_map_only", medianMs([&] { widgets::ColourMap::fill(slice, -1.0, 1.0, mapped); }), "ms");
  report(name, "set_data", medianMs([&] { view.setData(n, n, slice, x, y, "Penalisation", "P"); }), "ms");
  {
    // The first paint after new data also scales the image to the map once; time only the paint.
    std::vector<double> times;
    for (int i = 0; i < 30; ++i) {
      view.setImage(mapped, -1.0, 1.0, x, y, "Penalisation", "P");
      const auto start = Clock::now();
      paint();
      times.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    }
    std::nth_element(times.begin(), times.begin() + times.size() / 2, times.end());
    report(name, "first_paint_after_data", times[times.size() / 2], "ms");
  }
  view.setData(n, n, slice, x, y, "Penalisation", "P");
  paint();
  report(name, "repaint_only", medianMs(paint), "ms");

  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> cell(0, n - 1);
  std::vector<widgets::HeatmapMarker> markers;
  for (int i = 0; i < 300; ++i) {
    markers.push_back({cell(rng), cell(rng),
                       i % 3 == 0 ? widgets::HeatmapMarker::Kind::Failure : widgets::HeatmapMarker::Kind::Success,
                       i % 2 == 0});
  }
  markers.push_back({cell(rng), cell(rng), widgets::HeatmapMarker::Kind::NextPick, false});
  view.setMarkers(markers);
  paint();
  report(name, "repaint_300_markers", medianMs(paint), "ms");
  view.setMarkers({});

  report(name, "slice_map_paint_total", medianMs([&] {
           core::sliceField(space, spec, field, slice);
           view.setData(n, n, slice, x, y, "Penalisation", "P");
           paint();
         }),
         "ms");
}

}  // namespace

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  run(150, QSize(440, 380));
  run(1000, QSize(440, 380));
  run(1000, QSize(1200, 1000));
  return 0;
}
