#include "infosearch/hardware/robot_environment_config.h"

#include "infosearch/core/json_value_text.h"

#include "infosearch/hardware/robot_parameter_space.h"

#include <cstdint>
#include <stdexcept>

namespace infosearch::hardware {

namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& field, const std::string& expected, const json& got) {
  throw std::invalid_argument("field \"environment_options." + field + "\": expected " + expected + ", got " +
                              core::describeJsonValue(got));
}

long long integer(const json& value, const std::string& field, long long lo, long long hi) {
  if (!value.is_number_integer() || (value.is_number_unsigned() && value.get<std::uint64_t>() > 1'000'000'000ull) ||
      value.get<long long>() < lo || value.get<long long>() > hi) {
    fail(field, "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]", value);
  }
  return value.get<long long>();
}

void readLink(const json& link, TcpRobotLinkOptions& options) {
  if (!link.is_object()) fail("link", "an object", link);
  const std::pair<const char*, std::chrono::milliseconds*> durations[] = {
      {"connect_timeout_ms", &options.connectTimeout},
      {"request_timeout_ms", &options.requestTimeout},
      {"execute_timeout_ms", &options.executeTimeout},
      {"heartbeat_interval_ms", &options.heartbeatInterval},
      {"heartbeat_timeout_ms", &options.heartbeatTimeout}};
  for (const auto& [key, value] : link.items()) {
    bool known = false;
    for (const auto& [name, target] : durations) {
      if (key == name) {
        *target = std::chrono::milliseconds(integer(value, "link." + key, 1, 86'400'000));
        known = true;
      }
    }
    if (key == "reconnect_attempts") {
      options.reconnectAttempts = static_cast<int>(integer(value, "link." + key, 1, 1000));
      known = true;
    }
    if (!known) {
      fail("link." + key,
           "no such field (connect_timeout_ms, request_timeout_ms, execute_timeout_ms, heartbeat_interval_ms, "
           "heartbeat_timeout_ms, reconnect_attempts)",
           value);
    }
  }
}

}  // namespace

RobotEnvironmentConfig RobotEnvironmentConfig::fromJson(const nlohmann::json& environmentOptions) {
  const json& o = environmentOptions;
  if (!o.is_object()) {
    throw std::invalid_argument("field \"environment_options\": expected an object, got " + core::describeJsonValue(o));
  }
  RobotEnvironmentConfig config{{}, {}, {}, robotParameterSpace(o)};
  if (o.contains("host")) {
    if (!o["host"].is_string() || o["host"].get_ref<const std::string&>().empty()) {
      fail("host", "a host name or address", o["host"]);
    }
    config.link.host = o["host"].get<std::string>();
  }
  if (o.contains("port")) config.link.port = static_cast<std::uint16_t>(integer(o["port"], "port", 1, 65535));
  if (o.contains("link")) readLink(o["link"], config.link);
  if (o.contains("reset_each_trial")) {
    if (!o["reset_each_trial"].is_boolean()) fail("reset_each_trial", "true or false", o["reset_each_trial"]);
    config.options.resetEachTrial = o["reset_each_trial"].get<bool>();
  }
  if (o.contains("safety")) config.safety = SafetyLimits::fromJson(o["safety"]);
  return config;
}

std::unique_ptr<RobotEnvironment> makeRobotEnvironment(const RobotEnvironmentConfig& config,
                                                       std::shared_ptr<const PuckObserver> observer) {
  if (config.link.port == 0) throw std::invalid_argument("robot: no port given (environment_options.port)");
  return std::make_unique<RobotEnvironment>(std::make_shared<TcpRobotLink>(config.link), std::move(observer),
                                            SafetyGuard(config.safety), config.space, config.options);
}

}  // namespace infosearch::hardware
