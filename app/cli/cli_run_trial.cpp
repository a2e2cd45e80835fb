// `run-trial`: execute trials on request and answer in JSON, so other tools can drive our simulator.
#include "cli_error.h"
#include "cli_verbs.h"
#include "environment_flags.h"
#include "verb_parser.h"

#include <nlohmann/json.hpp>

#include <QTextStream>

#include <iostream>
#include <string>

namespace infosearch::app {

namespace {

nlohmann::json outcomeJson(const std::vector<double>& params, const core::Outcome& outcome) {
  nlohmann::json json = {{"params", params}, {"status", outcome.status()}};
  if (outcome.isSuccess()) {
    json["angle"] = outcome.angle;
    json["distance"] = outcome.distance;
  }
  if (!outcome.isSuccess()) json["reason"] = outcome.reason;
  json["extras"] = outcome.extras;
  return json;
}

std::vector<double> checkedParams(const QString& text, const core::ParameterSpace& space, const QString& what) {
  std::vector<double> params = parseNumberList(text, what);
  if (params.size() != space.dimensions()) {
    throw UsageError(what.toStdString() + ": expected " + std::to_string(space.dimensions()) + " values, got " +
                     std::to_string(params.size()));
  }
  return params;
}

}  // namespace

int runRunTrial(const QStringList& args) {
  VerbParser verb("run-trial",
                  "Execute one trial and print its outcome as one JSON object; with --params - read one parameter "
                  "vector per line from stdin and answer one JSON line each.");
  verb.addValue("env", "Environment name (see `envs`).", "NAME");
  verb.addValue("env-file", "A user's MuJoCo striker model instead of --env.", "FILE.xml");
  verb.addValue("params", "Comma-separated parameter values, or - for stdin.", "V1,V2,...");
  verb.addValue("target", "Target to show in the scene: angle,distance.", "A,L");
  if (!verb.parse(args)) return kExitOk;
  EnvironmentChoice choice = environmentChoiceFromFlags(verb.value("env").toStdString(), verb.value("env-file").toStdString());
  std::optional<core::Target> target;
  if (verb.isSet("target")) {
    const auto values = parseNumberList(verb.value("target"), "--target");
    if (values.size() != 2) throw UsageError("--target: expected angle,distance");
    target = core::Target{values[0], values[1]};
  }
  const QString params = verb.requiredValue("params");
  auto environment = createEnvironment(choice);
  if (params != "-") {
    const auto values = checkedParams(params, environment->space(), "--params");
    std::cout << outcomeJson(values, environment->execute(values, target)).dump() << std::endl;
    return kExitOk;
  }
  // Stream mode: a bad line gets an error object and the stream goes on; the exit status says it happened.
  int status = kExitOk;
  std::string line;
  std::size_t number = 0;
  while (std::getline(std::cin, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      const auto values = checkedParams(QString::fromStdString(line), environment->space(),
                                        QString("stdin line %1").arg(number));
      std::cout << outcomeJson(values, environment->execute(values, target)).dump() << std::endl;
    } catch (const UsageError& error) {
      std::cout << nlohmann::json{{"error", error.what()}, {"line", number}}.dump() << std::endl;
      status = kExitUsage;
    }
  }
  return status;
}

}  // namespace infosearch::app
