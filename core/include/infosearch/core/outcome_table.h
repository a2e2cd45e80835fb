// Every grid cell's outcome, executed once (docs/sweeps.md "Outcome tables"). The simulated environments are
// deterministic — the same parameters give the same outcome — so a table answers a sweep's training and test trials
// by lookup with bit-identical results, and it gives the floor: the best error any grid cell can achieve for a
// target, i.e. what the grid allows at all.
//
// File (JSON Lines): a header {"format": 1, "kind": "outcome_table", "environment": name, "space": {...},
// "cells": M, "successes": S}, then M lines in grid order, each in the form of a trials.jsonl line with
// "trial" = index + 1 (docs/sessions.md), so one reader validates both.
//
// Thread rule: an OutcomeTable is immutable after construction; any number of threads may read it.
#pragma once

#include "infosearch/core/environment.h"
#include "infosearch/core/outcome.h"
#include "infosearch/core/parameter_space.h"
#include "infosearch/core/test_set.h"

#include <cstddef>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace infosearch::core {

class OutcomeTableError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

class OutcomeTable {
public:
  // Throws std::invalid_argument if the counts differ or an outcome is unknown (a table holds observed outcomes).
  OutcomeTable(std::string environment, ParameterSpace space, std::vector<Outcome> outcomes);

  // Executes every cell of environment.space() once, on `threads` threads when the environment allows concurrent
  // execution. `progress(done, total)` is called from one thread at a time. Throws OutcomeTableError if a cell's
  // outcome is unknown (e.g. the environment was aborted).
  static OutcomeTable build(Environment& environment, int threads,
                            const std::function<void(std::size_t, std::size_t)>& progress = {});
  // Throws OutcomeTableError "<path> line K: ..." (or "<path>: ..." for the file as a whole).
  static OutcomeTable load(const std::filesystem::path& path);
  // Written to a temporary file, fsync'd and renamed into place. Throws OutcomeTableError.
  void save(const std::filesystem::path& path) const;

  const std::string& environment() const { return m_environment; }
  const ParameterSpace& space() const { return m_space; }
  std::size_t size() const { return m_outcomes.size(); }
  std::size_t successes() const;
  const Outcome& outcome(std::size_t index) const { return m_outcomes.at(index); }

private:
  std::string m_environment;
  ParameterSpace m_space;
  std::vector<Outcome> m_outcomes;
};

// Per target of `tests`: the smallest error (cm, polarDistance) that any successful cell of the table achieves,
// NaN if no cell succeeds.
std::vector<double> floorErrors(const OutcomeTable& table, const TestSet& tests);

}  // namespace infosearch::core
