#include "infosearch/experiments/slurm_array_script.h"

#include <algorithm>
#include <charconv>
#include <map>
#include <sstream>
#include <stdexcept>

namespace infosearch::app {

std::vector<SlurmArrayJob> slurmArrayChunks(const SlurmArrayJob& job, std::size_t maxArraySize) {
  if (maxArraySize == 0) throw std::invalid_argument("slurm array job: MaxArraySize must be at least 1");
  std::map<std::size_t, SlurmArrayJob> chunks;
  for (const std::size_t index : job.indices) {
    const std::size_t base = index / maxArraySize * maxArraySize;
    auto [it, added] = chunks.try_emplace(base, job);
    if (added) {
      it->second.indices.clear();
      it->second.indexBase = base;
    }
    it->second.indices.push_back(index);
  }
  std::vector<SlurmArrayJob> out;
  for (auto& [base, chunk] : chunks) out.push_back(std::move(chunk));
  return out;
}

std::string slurmArraySpec(std::vector<std::size_t> indices) {
  std::sort(indices.begin(), indices.end());
  indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
  std::string spec;
  for (std::size_t i = 0; i < indices.size();) {
    std::size_t j = i;
    while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1) ++j;
    if (!spec.empty()) spec += ',';
    spec += std::to_string(indices[i]);
    if (j > i) spec += '-' + std::to_string(indices[j]);
    i = j + 1;
  }
  return spec;
}

namespace {

std::size_t parseIndex(std::string_view text, std::string_view piece) {
  std::size_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) {
    throw std::invalid_argument("array spec: expected an index or a range a-b, got '" + std::string(piece) + "'");
  }
  return value;
}

}  // namespace

std::vector<std::size_t> parseSlurmArraySpec(std::string_view spec) {
  std::vector<std::size_t> out;
  while (!spec.empty()) {
    const std::size_t comma = spec.find(',');
    const std::string_view piece = spec.substr(0, comma);
    const std::size_t dash = piece.find('-');
    if (dash == std::string_view::npos) {
      out.push_back(parseIndex(piece, piece));
    } else {
      const std::size_t lo = parseIndex(piece.substr(0, dash), piece);
      const std::size_t hi = parseIndex(piece.substr(dash + 1), piece);
      if (hi < lo) throw std::invalid_argument("array spec: range '" + std::string(piece) + "' runs backwards");
      for (std::size_t k = lo; k <= hi; ++k) out.push_back(k);
    }
    if (comma == std::string_view::npos) break;
    spec.remove_prefix(comma + 1);
    if (spec.empty()) throw std::invalid_argument("array spec: ends with ','");
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::string shellQuote(std::string_view text) {
  std::string out = "'";
  for (const char c : text) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

namespace {

void checkOption(const std::string& option, const std::string& what) {
  if (option.empty() || option.front() != '-' || option.find_first_of("\n\r") != std::string::npos) {
    throw std::invalid_argument(what + ": expected one sbatch option starting with '-' on one line, got '" + option +
                                "'");
  }
}

}  // namespace

std::string slurmArrayScript(const SlurmArrayJob& job) {
  if (job.indices.empty()) throw std::invalid_argument("slurm array job: no runs to submit");
  if (!job.executable.is_absolute()) {
    throw std::invalid_argument("slurm array job: executable path must be absolute, got '" + job.executable.string() +
                                "'");
  }
  if (!job.sweepDir.is_absolute()) {
    throw std::invalid_argument("slurm array job: sweep folder must be absolute, got '" + job.sweepDir.string() + "'");
  }
  // #SBATCH lines take a double-quoted value (so folders may hold spaces), but nothing can escape a quote there.
  for (const std::filesystem::path& path : {job.sweepDir, job.executable}) {
    if (path.string().find_first_of("\"\n\r") != std::string::npos) {
      throw std::invalid_argument("slurm array job: '" + path.string() +
                                  "' holds a quote or line break, which an "
                                  "sbatch script cannot carry; use another folder");
    }
  }
  if (job.sweepDir.string().find('%') != std::string::npos) {
    throw std::invalid_argument("slurm array job: '" + job.sweepDir.string() +
                                "' holds a '%', which sbatch reads "
                                "as a file name pattern; use another folder");
  }
  if (job.cpusPerTask < 1) throw std::invalid_argument("slurm array job: cpus per task must be at least 1");
  for (const std::string& text : {job.jobName, job.partition, job.timeLimit}) {
    if (text.find_first_of(" \t\n\r") != std::string::npos) {
      throw std::invalid_argument("slurm array job: '" + text + "' must be one word");
    }
  }
  for (const std::string& option : job.extraArgs) checkOption(option, "--sbatch-arg");

  std::vector<std::size_t> taskIds;
  for (const std::size_t index : job.indices) {
    if (index < job.indexBase) throw std::invalid_argument("slurm array job: run index below the array's base");
    taskIds.push_back(index - job.indexBase);
  }
  const std::filesystem::path slurmDir = job.sweepDir / "slurm";
  std::ostringstream s;
  s << "#!/bin/bash\n";
  s << "#SBATCH --job-name=" << job.jobName << '\n';
  s << "#SBATCH --array=" << slurmArraySpec(taskIds) << '\n';
  // One log per run index; appended so a cancelled task's log survives its resubmission. With a base, Slurm's %a
  // is not the run index: Slurm's own lines go to a per-job file and the task redirects itself below.
  if (job.indexBase == 0) {
    s << "#SBATCH --output=\"" << (slurmDir / "task-%a.log").string() << "\"\n";
  } else {
    s << "#SBATCH --output=\"" << (slurmDir / ("slurm-%A_%a+" + std::to_string(job.indexBase) + ".log")).string()
      << "\"\n";
  }
  s << "#SBATCH --open-mode=append\n";
  s << "#SBATCH --chdir=\"" << job.sweepDir.string() << "\"\n";
  s << "#SBATCH --ntasks=1\n";
  s << "#SBATCH --cpus-per-task=" << job.cpusPerTask << '\n';
  if (!job.partition.empty()) s << "#SBATCH --partition=" << job.partition << '\n';
  if (!job.timeLimit.empty()) s << "#SBATCH --time=" << job.timeLimit << '\n';
  for (const std::string& option : job.extraArgs) s << "#SBATCH " << option << '\n';
  s << "# Written by infosearch-cli sweep --scheduler slurm: one array task per unfinished run of the sweep.\n";
  s << "# sweep-run is idempotent: a finished run does nothing, a half-finished one resumes.\n";
  std::string index = "\"$SLURM_ARRAY_TASK_ID\"";
  if (job.indexBase > 0) {
    s << "index=$((" << job.indexBase << " + SLURM_ARRAY_TASK_ID))\n";
    s << "exec >>" << shellQuote((slurmDir / "task-").string()) << "\"$index\".log 2>&1\n";
    index = "\"$index\"";
  }
  s << "exec " << shellQuote(job.executable.string()) << " sweep-run " << shellQuote(job.sweepDir.string())
    << " --index " << index;
  for (const std::string& arg : job.runArgs) s << ' ' << shellQuote(arg);
  s << '\n';
  return s.str();
}

}  // namespace infosearch::app
