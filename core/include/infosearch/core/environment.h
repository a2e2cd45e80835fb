// The abstract environment a learner trains against: a MuJoCo simulation, a robot link, or an analytic model.
//
// Thread rules:
// - space() and name() are immutable and may be called from any thread.
// - execute() is called by one thread at a time (the learner's worker), unless concurrentExecution() returns
//   true, in which case any number of threads may call it at once (e.g. test-set evaluation on a pool).
// - abort() may be called from any thread at any time. A running execute() then returns promptly with an
//   Outcome of kind Unknown and reason "aborted"; every later execute() does the same until clearAbort().
#pragma once

#include "infosearch/core/outcome.h"
#include "infosearch/core/parameter_space.h"

#include <atomic>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

namespace infosearch::core {

// Thrown by Environment::execute() when no trial took place at all, so there is nothing to log: the robot cannot be
// reached (nothing was sent), or it is held by its e-stop. The training loop then returns End::Unavailable with
// code() and what(); an evaluation in flight is cut short and not logged (made up on resume).
class EnvironmentUnavailable : public std::runtime_error {
public:
  // `code`: a word for the caller to act on, e.g. "unreachable" or "estopped".
  EnvironmentUnavailable(std::string code, const std::string& message)
      : std::runtime_error(message), m_code(std::move(code)) {}
  const std::string& code() const { return m_code; }

private:
  std::string m_code;
};

class Environment {
public:
  virtual ~Environment() = default;
  Environment(const Environment&) = delete;
  Environment& operator=(const Environment&) = delete;

  virtual std::string name() const = 0;
  virtual const ParameterSpace& space() const = 0;

  // Executes one trial with the given parameter values (one per dimension of space()). The target, when given,
  // is only shown (in the scene or to the operator); it never changes the physics.
  virtual Outcome execute(std::span<const double> parameters, std::optional<Target> target = std::nullopt) = 0;

  virtual bool concurrentExecution() const { return false; }

  // Whether the puck can physically come to rest at `target` at all (e.g. inside its slide range), or nullopt
  // when the environment cannot tell. Only used to report failed tests on reachable and unreachable targets apart.
  virtual std::optional<bool> canReach(const Target& target) const {
    (void)target;
    return std::nullopt;
  }

  virtual void abort() { m_abortRequested.store(true, std::memory_order_release); }
  void clearAbort() { m_abortRequested.store(false, std::memory_order_release); }
  bool abortRequested() const { return m_abortRequested.load(std::memory_order_acquire); }

protected:
  Environment() = default;

private:
  std::atomic<bool> m_abortRequested{false};
};

}  // namespace infosearch::core
