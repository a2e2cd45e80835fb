#include "infosearch/experiments/slurm_jobs_file.h"

#include "infosearch/core/durable_file.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace infosearch::app {

namespace {

constexpr int kFormat = 1;

std::string fieldString(const nlohmann::json& object, const char* key, const std::string& where) {
  const auto found = object.find(key);
  if (found == object.end() || !found->is_string()) {
    throw std::runtime_error(where + "." + key + ": expected a string");
  }
  return found->get<std::string>();
}

}  // namespace

std::filesystem::path SlurmJobsFile::pathIn(const std::filesystem::path& sweepDir) {
  return sweepDir / "slurm" / "jobs.json";
}

std::vector<SlurmJobRecord> SlurmJobsFile::load(const std::filesystem::path& sweepDir) {
  const std::filesystem::path path = pathIn(sweepDir);
  std::ifstream in(path);
  if (!in) return {};
  std::ostringstream text;
  text << in.rdbuf();
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::parse_error& error) {
    throw std::runtime_error(path.string() + ": not valid JSON: " + error.what());
  }
  const std::string where = path.string() + ": ";
  if (!root.is_object() || !root.contains("format") || root["format"] != kFormat) {
    throw std::runtime_error(where + "format: expected 1");
  }
  if (!root.contains("jobs") || !root["jobs"].is_array()) throw std::runtime_error(where + "jobs: expected a list");
  std::vector<SlurmJobRecord> jobs;
  for (std::size_t i = 0; i < root["jobs"].size(); ++i) {
    const nlohmann::json& job = root["jobs"][i];
    const std::string at = where + "jobs[" + std::to_string(i) + "]";
    if (!job.is_object()) throw std::runtime_error(at + ": expected an object");
    const auto base = job.find("index_base");
    if (base == job.end() || !base->is_number_unsigned()) {
      throw std::runtime_error(at + ".index_base: expected an integer >= 0");
    }
    jobs.push_back({fieldString(job, "job_id", at), fieldString(job, "array", at), base->get<std::size_t>(),
                    fieldString(job, "submitted_at", at), fieldString(job, "script", at)});
  }
  return jobs;
}

void SlurmJobsFile::save(const std::filesystem::path& sweepDir, const std::vector<SlurmJobRecord>& jobs) {
  nlohmann::json list = nlohmann::json::array();
  for (const SlurmJobRecord& job : jobs) {
    list.push_back({{"job_id", job.jobId},
                    {"array", job.array},
                    {"index_base", job.indexBase},
                    {"submitted_at", job.submittedAt},
                    {"script", job.script}});
  }
  const nlohmann::json root = {{"format", kFormat}, {"jobs", list}};
  core::writeFileDurably(pathIn(sweepDir), root.dump(2) + "\n");
}

}  // namespace infosearch::app
