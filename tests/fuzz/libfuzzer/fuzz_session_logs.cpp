// libFuzzer target: the input is trials.jsonl of a session directory with a valid config and evaluations.jsonl is a
// copy of it; Session::open must accept it or throw SessionError, and never change a byte (docs/sessions.md).
// assert() reports a broken property to libFuzzer (abort → a finding with its input); never compiled out here.
#undef NDEBUG
#include <cassert>

#include "infosearch/core/session.h"

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace {

namespace fs = std::filesystem;
using namespace infosearch::core;

fs::path sessionDirectory() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("infosearch-fuzz-" + std::to_string(::getpid()));
    SessionConfig config;
    config.environment = "fuzz";
    config.space = ParameterSpace({Dimension{"a", "rad", -1.0, 1.0, 8}, Dimension{"b", "rad", -2.0, 2.0, 8}});
    Session::create(d, config, true);
    return d;
  }();
  return dir;
}

void write(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
}

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fs::path dir = sessionDirectory();
  const std::string log(reinterpret_cast<const char*>(data), size);
  write(dir / "trials.jsonl", log);
  write(dir / "evaluations.jsonl", log);
  try {
    const Session session = Session::open(dir);
    (void)session.loggedTrials().size();
  } catch (const SessionError& e) {
    assert(!std::string(e.what()).empty() && "a refused log says why");
  }
  assert(read(dir / "trials.jsonl") == log && read(dir / "evaluations.jsonl") == log &&
         "opening a session never changes its logs");
  return 0;
}
