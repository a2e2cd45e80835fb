#include "execute_check.h"

#include <algorithm>
#include <sstream>

namespace infosearch::hardware::detail {

namespace {

std::string number(double v) {
  std::ostringstream out;
  out.precision(17);
  out << v;
  return out.str();
}

std::string names(const std::vector<std::string>& list) {
  std::string out;
  for (const std::string& name : list) out += (out.empty() ? "" : ", ") + name;
  return out;
}

}  // namespace

std::optional<protocol::Error> checkExecute(const RobotInfo& welcome, const protocol::Execute& request) {
  const auto refuse = [&](std::string code, std::string message) {
    return protocol::Error{request.id, std::move(code), std::move(message)};
  };
  for (const auto& [name, value] : request.parameters) {
    if (std::find(welcome.parameters.begin(), welcome.parameters.end(), name) == welcome.parameters.end()) {
      return refuse("bad_request", "execute: field \"parameters." + name +
                                       "\": not a parameter of this bridge (expected exactly " +
                                       names(welcome.parameters) + ")");
    }
  }
  for (const std::string& name : welcome.parameters) {
    if (!request.parameters.contains(name)) {
      return refuse("bad_request", "execute: field \"parameters." + name +
                                       "\": expected a finite number, got nothing (the field is missing; expected "
                                       "exactly " +
                                       names(welcome.parameters) + ")");
    }
  }
  for (const auto& [name, value] : request.parameters) {
    const auto limit = welcome.limits.parameters.find(name);
    if (limit == welcome.limits.parameters.end()) continue;  // the welcome could not be sent without it
    if (!limit->second.contains(value)) {
      return refuse("out_of_limits", "execute: parameter \"" + name + "\" = " + number(value) +
                                         " is outside the bridge's limits [" + number(limit->second.lo) + ", " +
                                         number(limit->second.hi) + "]");
    }
  }
  return std::nullopt;
}

}  // namespace infosearch::hardware::detail
