// The views the window's panels show (a grid function cut by a slice each), handed to the learning worker so that
// it records those slices after every trial (slice_trail.h). The window sets them whenever a panel's function or
// the slice changes; the worker reads them between trials. Thread-safe.
#pragma once

#include "infosearch/core/grid_slice.h"
#include "infosearch/core/snapshot.h"

#include <mutex>
#include <vector>

namespace infosearch::app {

struct TrailView {
  core::GridFunction function = core::GridFunction::Selection;
  core::SliceSpec spec;
  bool operator==(const TrailView&) const = default;
};

class TrailViews {
public:
  void set(std::vector<TrailView> views) {
    const std::lock_guard lock(m_mutex);
    m_views = std::move(views);
  }
  std::vector<TrailView> get() const {
    const std::lock_guard lock(m_mutex);
    return m_views;
  }

private:
  mutable std::mutex m_mutex;
  std::vector<TrailView> m_views;
};

}  // namespace infosearch::app
