// Outcome tables (outcome_table.h, docs/sweeps.md "Outcome tables").
#include "infosearch/core/outcome_table.h"

#include "infosearch/core/durable_file.h"
#include "infosearch/core/evaluation.h"
#include "infosearch/core/session_config.h"

#include "log_records.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>
#include <thread>

namespace infosearch::core {

namespace {

constexpr int kFormat = 1;
constexpr const char* kKind = "outcome_table";

TrialRecord cellRecord(const ParameterSpace& space, std::size_t index, const Outcome& outcome) {
  return TrialRecord{index + 1, index, space.values(index), outcome};
}

}  // namespace

OutcomeTable::OutcomeTable(std::string environment, ParameterSpace space, std::vector<Outcome> outcomes)
    : m_environment(std::move(environment)), m_space(std::move(space)), m_outcomes(std::move(outcomes)) {
  if (m_outcomes.size() != m_space.size()) {
    throw std::invalid_argument("outcome table: " + std::to_string(m_outcomes.size()) + " outcomes for a grid of " +
                                std::to_string(m_space.size()) + " points");
  }
  for (std::size_t i = 0; i < m_outcomes.size(); ++i) {
    if (m_outcomes[i].isUnknown()) {
      throw std::invalid_argument("outcome table: grid point " + std::to_string(i) + " has an unknown outcome (" +
                                  m_outcomes[i].reason + ")");
    }
  }
}

std::size_t OutcomeTable::successes() const {
  return static_cast<std::size_t>(
      std::count_if(m_outcomes.begin(), m_outcomes.end(), [](const Outcome& o) { return o.isSuccess(); }));
}

OutcomeTable OutcomeTable::build(Environment& environment, int threads,
                                 const std::function<void(std::size_t, std::size_t)>& progress) {
  const ParameterSpace& space = environment.space();
  const std::size_t total = space.size();
  std::vector<Outcome> outcomes(total);
  const std::size_t workers =
      environment.concurrentExecution() ? std::clamp<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)), 1,
                                                                   total)
                                        : 1;
  std::atomic<std::size_t> next{0};
  std::size_t done = 0;
  std::mutex mutex;  // guards `done`, `error` and the progress callback
  std::exception_ptr error;
  const auto work = [&] {
    for (std::size_t i = next++; i < total; i = next++) {
      try {
        outcomes[i] = environment.execute(space.values(i));
      } catch (...) {
        const std::lock_guard lock(mutex);
        if (!error) error = std::current_exception();
        next = total;  // the others stop at their next cell
        return;
      }
      const std::lock_guard lock(mutex);
      ++done;
      if (progress && (done % 256 == 0 || done == total)) progress(done, total);
    }
  };
  if (workers == 1) {
    work();
  } else {
    std::vector<std::thread> pool;
    for (std::size_t w = 0; w < workers; ++w) pool.emplace_back(work);
    for (std::thread& t : pool) t.join();
  }
  if (error) std::rethrow_exception(error);
  for (std::size_t i = 0; i < total; ++i) {
    if (outcomes[i].isUnknown()) {
      throw OutcomeTableError("outcome table of '" + environment.name() + "': grid point " + std::to_string(i) +
                              " gave an unknown outcome (" + outcomes[i].reason + "); nothing was saved");
    }
  }
  return OutcomeTable(environment.name(), space, std::move(outcomes));
}

OutcomeTable OutcomeTable::load(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw OutcomeTableError(path.string() + ": cannot be read (missing or no permission)");
  const auto fail = [&](std::size_t line, const std::string& what) -> OutcomeTableError {
    return OutcomeTableError(path.string() + " line " + std::to_string(line) + ": " + what);
  };
  std::string text;
  std::size_t lineNumber = 0;
  const auto nextJson = [&](const char* expected) {
    if (!std::getline(in, text)) throw fail(lineNumber + 1, std::string("missing (expected ") + expected + ")");
    ++lineNumber;
    try {
      return nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception&) {  // parse_error, or out_of_range for a number like 1e400
      throw fail(lineNumber, std::string("not valid JSON (expected ") + expected + ")");
    }
  };
  const nlohmann::json header = nextJson("the table header");
  if (!header.is_object() || header.value("kind", std::string()) != kKind) {
    throw fail(1, "not an outcome table header (expected {\"kind\": \"outcome_table\", ...})");
  }
  if (!header.contains("format") || header["format"] != kFormat) {
    throw fail(1, "\"format\": expected " + std::to_string(kFormat) + ", got " + header.value("format", nlohmann::json()).dump());
  }
  if (!header.contains("environment") || !header["environment"].is_string()) {
    throw fail(1, "\"environment\": expected a string");
  }
  ParameterSpace space = [&] {
    try {
      return parameterSpaceFromJson(header.value("space", nlohmann::json()));
    } catch (const std::exception& e) {
      throw fail(1, std::string("\"space\": ") + e.what());
    }
  }();
  if (!header.contains("cells") || header["cells"] != space.size()) {
    throw fail(1, "\"cells\": expected " + std::to_string(space.size()) + " (the grid's size)");
  }
  std::vector<Outcome> outcomes;
  outcomes.reserve(space.size());
  for (std::size_t i = 0; i < space.size(); ++i) {
    const nlohmann::json cell = nextJson("one line per grid point");
    try {
      TrialRecord record = detail::trialFromJson(cell, space, i + 1);
      if (record.index != i) throw std::invalid_argument("\"index\": expected " + std::to_string(i));
      if (record.outcome.isUnknown()) throw std::invalid_argument("\"status\": an observed outcome, got unknown");
      outcomes.push_back(std::move(record.outcome));
    } catch (const std::invalid_argument& e) {
      throw fail(lineNumber, e.what());
    }
  }
  if (std::getline(in, text) && !text.empty()) throw fail(lineNumber + 1, "unexpected line after the last grid point");
  return OutcomeTable(header["environment"].get<std::string>(), std::move(space), std::move(outcomes));
}

void OutcomeTable::save(const std::filesystem::path& path) const {
  std::ostringstream out;
  const nlohmann::json header = {{"format", kFormat},      {"kind", kKind},         {"environment", m_environment},
                                 {"space", toJson(m_space)}, {"cells", size()}, {"successes", successes()}};
  out << header.dump() << '\n';
  for (std::size_t i = 0; i < m_outcomes.size(); ++i) {
    out << detail::trialToJson(cellRecord(m_space, i, m_outcomes[i]), m_space).dump() << '\n';
  }
  try {
    writeFileDurably(path, out.str());
  } catch (const std::exception& e) {
    throw OutcomeTableError(e.what());
  }
}

std::vector<double> floorErrors(const OutcomeTable& table, const TestSet& tests) {
  std::vector<double> floor(tests.targets.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < table.size(); ++i) {
    const Outcome& outcome = table.outcome(i);
    if (!outcome.isSuccess()) continue;
    for (std::size_t t = 0; t < tests.targets.size(); ++t) {
      const Target& target = tests.targets[t];
      const double error = polarDistance(target.angle, target.distance, outcome.angle, outcome.distance);
      if (!(error >= floor[t])) floor[t] = error;  // also replaces the initial NaN
    }
  }
  return floor;
}

}  // namespace infosearch::core
