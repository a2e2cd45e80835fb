// Benchmark of grid slicing (core/grid_slice.h): Cut / Max / Mean slices of a 150×150 and a 1000×1000 2-D field
// and of 7^5, 25^5 and 15^6 fields, for an axis order that reads rows sequentially (x = last dimension) and one
// that reads across them (x = first dimension). Reports the median time per slice and the field bandwidth it
// implies. Prints lines "bench: <case> <metric> = <value> <unit>".
#include "infosearch/core/grid_slice.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

using namespace infosearch::core;

namespace {

using Clock = std::chrono::steady_clock;

void report(const std::string& name, const std::string& metric, double value, const char* unit) {
  std::printf("bench: %s %s = %.4g %s\n", name.c_str(), metric.c_str(), value, unit);
  std::fflush(stdout);
}

ParameterSpace space(const std::vector<int>& counts) {
  std::vector<Dimension> dims;
  for (std::size_t d = 0; d < counts.size(); ++d) {
    std::string name = std::to_string(d);
    name.insert(name.begin(), 'q');
    dims.push_back({name, "rad", -1.0, 1.0, counts[d]});
  }
  return ParameterSpace(std::move(dims));
}

const char* modeName(SliceMode mode) {
  return mode == SliceMode::Cut ? "cut" : (mode == SliceMode::Max ? "max" : "mean");
}

void run(const std::string& label, const std::vector<int>& counts, std::size_t xDim, std::size_t yDim) {
  const ParameterSpace s = space(counts);
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> field(s.size());
  for (double& v : field) v = u(rng);
  SliceSpec spec = defaultSliceSpec(s);
  spec.xDim = xDim;
  spec.yDim = yDim;
  std::vector<double> out;
  double checksum = 0.0;
  for (const SliceMode mode : {SliceMode::Cut, SliceMode::Max, SliceMode::Mean}) {
    spec.mode = mode;
    sliceField(s, spec, field, out);  // warm-up, sizes `out`
    std::vector<double> times;
    const auto budget = Clock::now() + std::chrono::milliseconds(400);
    while (times.size() < 5 || (Clock::now() < budget && times.size() < 2000)) {
      const auto start = Clock::now();
      sliceField(s, spec, field, out);
      times.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
      checksum += out[out.size() / 2];
    }
    std::nth_element(times.begin(), times.begin() + times.size() / 2, times.end());
    const double ms = times[times.size() / 2];
    const std::string name =
        "slice_" + label + "_x" + std::to_string(xDim) + "y" + std::to_string(yDim) + "_" + modeName(mode);
    report(name, "time", ms, "ms");
    // Cut reads only the slice's cells; Max/Mean read the whole field.
    const double bytes = 8.0 * static_cast<double>(mode == SliceMode::Cut ? out.size() : field.size());
    report(name, "read_bandwidth", bytes / (ms * 1e-3) / 1e9, "GB/s");
  }
  if (std::isnan(checksum)) std::printf("(checksum NaN)\n");
}

}  // namespace

int main() {
  run("150x150", {150, 150}, 0, 1);
  run("150x150", {150, 150}, 1, 0);
  run("1000x1000", {1000, 1000}, 0, 1);
  run("1000x1000", {1000, 1000}, 1, 0);
  run("7^5", {7, 7, 7, 7, 7}, 0, 1);
  run("7^5", {7, 7, 7, 7, 7}, 3, 4);
  run("7^5", {7, 7, 7, 7, 7}, 4, 2);
  // The fine grids of docs/method.md "Rows recomputed instead of stored": what a panel's slice costs at 10^7 cells.
  run("25^5", {25, 25, 25, 25, 25}, 0, 1);
  run("25^5", {25, 25, 25, 25, 25}, 3, 4);
  run("15^6", {15, 15, 15, 15, 15, 15}, 0, 1);
  run("15^6", {15, 15, 15, 15, 15, 15}, 4, 5);
  return 0;
}
