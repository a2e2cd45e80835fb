#include "infosearch/core/snapshot_file.h"

#include "infosearch/core/durable_file.h"

#include <array>
#include <atomic>
#include <bit>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include <fcntl.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace infosearch::core {

// The words are written as the machine holds them: this build assumes a little-endian machine (docs/sessions.md).
static_assert(std::endian::native == std::endian::little, "snapshot.bin is written little-endian");

namespace {

constexpr std::array<char, 8> kMagic{'I', 'S', 'S', 'N', 'A', 'P', 'S', 'H'};
constexpr std::size_t kHeaderWords = 6;  // magic, version, cells, trials, digest, checksum
constexpr std::size_t kStateWords = 11;
constexpr std::size_t kFieldCount = kGridFunctions.size();
constexpr std::uint64_t kFnvPrime = 0x100000001b3ULL;

// Four interleaved FNV-1a lanes over 64-bit words (word k goes to lane k mod 4), so the O(M) pass is not one long
// chain of dependent multiplies; the lanes and the word count are folded into one value at the end.
class BodyChecksum {
public:
  void add(const unsigned char* bytes, std::size_t words) {
    std::size_t k = 0;
    for (; k < words && (m_count & 3) != 0; ++k) addWord(load(bytes + 8 * k));
    for (; k + 4 <= words; k += 4) {
      for (std::size_t lane = 0; lane < 4; ++lane)
        m_lanes[lane] = (m_lanes[lane] ^ load(bytes + 8 * (k + lane))) * kFnvPrime;
      m_count += 4;
    }
    for (; k < words; ++k) addWord(load(bytes + 8 * k));
  }
  std::uint64_t value() const {
    std::uint64_t hash = 0xcbf29ce484222325ULL;
    for (const std::uint64_t word : {m_lanes[0], m_lanes[1], m_lanes[2], m_lanes[3], m_count}) {
      hash = (hash ^ word) * kFnvPrime;
    }
    return hash;
  }

private:
  static std::uint64_t load(const unsigned char* p) {
    std::uint64_t word;
    std::memcpy(&word, p, sizeof word);
    return word;
  }
  void addWord(std::uint64_t word) {
    m_lanes[m_count & 3] = (m_lanes[m_count & 3] ^ word) * kFnvPrime;
    ++m_count;
  }
  std::array<std::uint64_t, 4> m_lanes{0xcbf29ce484222325ULL, 0x84222325cbf29ce4ULL, 0x9ce484222325cbf2ULL,
                                       0x2325cbf29ce48422ULL};
  std::uint64_t m_count = 0;
};

std::uint64_t bitsOf(double value) {
  return std::bit_cast<std::uint64_t>(value);
}

std::array<std::uint64_t, kStateWords> snapshotStateWords(const Snapshot& s) {
  return {s.counted,
          s.successes,
          s.failures,
          s.lastIndex.has_value(),
          s.lastIndex.value_or(0),
          s.nextPick.has_value(),
          s.nextPick.value_or(0),
          bitsOf(s.meanUncertainty),
          s.selectionDegenerate,
          s.stopReason.has_value(),
          s.stopReason ? static_cast<std::uint64_t>(*s.stopReason) : 0};
}

std::string readSessionFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot read");
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string_view wordBytes(const std::uint64_t& word) {
  return {reinterpret_cast<const char*>(&word), sizeof word};
}

// The open file of a read, closed on every way out.
class SnapshotReader {
public:
  explicit SnapshotReader(const std::filesystem::path& path) : m_fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC)) {}
  SnapshotReader(const SnapshotReader&) = delete;
  SnapshotReader& operator=(const SnapshotReader&) = delete;
  ~SnapshotReader() {
    if (m_fd >= 0) ::close(m_fd);
  }
  bool open() const { return m_fd >= 0; }
  std::uint64_t size() const {
    struct stat st {};
    return ::fstat(m_fd, &st) == 0 ? static_cast<std::uint64_t>(st.st_size) : 0;
  }
  // False on an error or an early end.
  bool read(void* into, std::size_t bytes) {
    auto* out = static_cast<char*>(into);
    while (bytes > 0) {
      const ssize_t n = ::read(m_fd, out, bytes);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return false;
      out += n;
      bytes -= static_cast<std::size_t>(n);
    }
    return true;
  }

private:
  int m_fd;
};

// The temporary file a write streams into, removed on every way out before it is renamed into place.
class StreamedTemporary {
public:
  explicit StreamedTemporary(const std::filesystem::path& target) {
    static std::atomic<std::uint64_t> counter{0};
    for (int attempt = 0;; ++attempt) {
      m_path = target;
      m_path += ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter.fetch_add(1));
      m_fd = ::open(m_path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
      if (m_fd >= 0) return;
      if (errno != EEXIST || attempt == 100) fail("cannot create the temporary file", errno);
    }
  }
  StreamedTemporary(const StreamedTemporary&) = delete;
  StreamedTemporary& operator=(const StreamedTemporary&) = delete;
  ~StreamedTemporary() {
    if (m_fd >= 0) ::close(m_fd);
    if (!m_renamed) ::unlink(m_path.c_str());
  }
  void write(const void* data, std::size_t bytes) {
    const auto* in = static_cast<const char*>(data);
    while (bytes > 0) {
      const ssize_t n = ::write(m_fd, in, bytes);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) fail("cannot write", n < 0 ? errno : EIO);
      in += n;
      bytes -= static_cast<std::size_t>(n);
    }
  }
  void commit(const std::filesystem::path& target) {
    if (::fsync(m_fd) != 0) fail("cannot sync", errno);
    const int fd = m_fd;
    m_fd = -1;
    if (::close(fd) != 0) fail("cannot close", errno);
    if (::rename(m_path.c_str(), target.c_str()) != 0) fail("cannot rename the temporary file into place", errno);
    m_renamed = true;
    syncDirectory(target.parent_path());
  }

private:
  [[noreturn]] void fail(const std::string& step, int error) const {
    throw DurableWriteError(m_path, step, std::error_code(error, std::generic_category()));
  }
  std::filesystem::path m_path;
  int m_fd = -1;
  bool m_renamed = false;
};

// A 10⁷-cell field is 80 MB: faulted in by 2 MB pages rather than 4 kB ones, the zero fill and the copy from the
// file cost a fraction (a hint: without transparent huge pages nothing changes).
void adviseHugePages(void* data, std::size_t bytes) {
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHuge - 1);
  if (end > begin) (void)::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

// Temporary files a writer that died mid-write left beside `target` ("<name>.tmp.<pid>.<n>" of a process that no
// longer exists): the session's writer lock means no one else writes here, so they are only litter (a live
// process's, this one's included, is left alone).
void removeLeftoverTemporaries(const std::filesystem::path& target) {
  const std::string prefix = target.filename().string() + ".tmp.";
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(target.parent_path(), error)) {
    const std::string name = entry.path().filename().string();
    if (!name.starts_with(prefix)) continue;
    const std::string rest = name.substr(prefix.size());
    const std::size_t dot = rest.find('.');
    if (dot == 0 || dot == std::string::npos) continue;
    pid_t pid = 0;
    try {
      pid = static_cast<pid_t>(std::stol(rest.substr(0, dot)));
    } catch (const std::exception&) {
      continue;
    }
    if (pid <= 0 || pid == ::getpid() || ::kill(pid, 0) == 0 || errno != ESRCH) continue;
    std::filesystem::remove(entry.path(), error);
  }
}

SnapshotFile::Loaded cacheNotUsable(std::string reason) {
  return SnapshotFile::Loaded{nullptr, std::move(reason)};
}

}  // namespace

std::uint64_t SnapshotFile::fnv1a(std::string_view bytes, std::uint64_t hash) {
  for (const char c : bytes) hash = (hash ^ static_cast<unsigned char>(c)) * kFnvPrime;
  return hash;
}

std::uint64_t SnapshotFile::logDigest(const std::filesystem::path& directory) {
  std::uint64_t hash = fnv1a({});
  for (const char* name : {"config.json", "trials.jsonl"}) {
    const std::string bytes = readSessionFile(directory / name);
    const std::uint64_t length = bytes.size();
    hash = fnv1a(bytes, fnv1a(wordBytes(length), hash));
  }
  return hash;
}

void SnapshotFile::write(const std::filesystem::path& directory, const Snapshot& snapshot) {
  const std::uint64_t cells = snapshot.space ? snapshot.space->size() : 0;
  const auto state = snapshotStateWords(snapshot);
  std::array<std::uint64_t, kFieldCount> lengths{};
  std::array<const double*, kFieldCount> data{};
  for (std::size_t f = 0; f < kFieldCount; ++f) {
    const SharedField& field = snapshot.field(kGridFunctions[f]);
    lengths[f] = field.size();
    data[f] = field.data();  // computes a lazy selection
    if (lengths[f] != 0 && lengths[f] != cells)
      throw std::logic_error("snapshot.bin: a field's size is not the grid's");
  }
  BodyChecksum checksum;
  checksum.add(reinterpret_cast<const unsigned char*>(state.data()), state.size());
  checksum.add(reinterpret_cast<const unsigned char*>(lengths.data()), lengths.size());
  for (std::size_t f = 0; f < kFieldCount; ++f) {
    checksum.add(reinterpret_cast<const unsigned char*>(data[f]), lengths[f]);
  }
  std::array<std::uint64_t, kHeaderWords> header{};
  std::memcpy(&header[0], kMagic.data(), kMagic.size());
  header[1] = kFormatVersion;
  header[2] = cells;
  header[3] = snapshot.trials.size();
  header[4] = logDigest(directory);
  header[5] = checksum.value();

  const std::filesystem::path target = pathIn(directory);
  removeLeftoverTemporaries(target);
  StreamedTemporary temporary(target);
  temporary.write(header.data(), sizeof header);
  temporary.write(state.data(), sizeof state);
  temporary.write(lengths.data(), sizeof lengths);
  for (std::size_t f = 0; f < kFieldCount; ++f) temporary.write(data[f], lengths[f] * sizeof(double));
  temporary.commit(target);
}

SnapshotFile::Loaded SnapshotFile::read(const std::filesystem::path& directory,
                                        std::shared_ptr<const ParameterSpace> space,
                                        std::shared_ptr<const LearnerConfig> config,
                                        const std::vector<TrialRecord>& trials) {
  const std::filesystem::path path = pathIn(directory);
  SnapshotReader file(path);
  if (!file.open()) return cacheNotUsable(std::string(kFileName) + " is missing");
  const std::uint64_t fileSize = file.size();
  std::array<std::uint64_t, kHeaderWords> header{};
  if (!file.read(header.data(), sizeof header)) return cacheNotUsable(std::string(kFileName) + " is truncated");
  if (std::memcmp(&header[0], kMagic.data(), kMagic.size()) != 0) {
    return cacheNotUsable(std::string(kFileName) + " is not a snapshot file");
  }
  if (header[1] != kFormatVersion) {
    return cacheNotUsable(std::string(kFileName) + " has format version " + std::to_string(header[1]) +
                          ", this build reads " + std::to_string(kFormatVersion));
  }
  const std::uint64_t cells = space->size();
  if (header[2] != cells) {
    return cacheNotUsable(std::string(kFileName) + " is for " + std::to_string(header[2]) + " cells, the session has " +
                          std::to_string(cells));
  }
  if (header[3] != trials.size()) {
    return cacheNotUsable(std::string(kFileName) + " was written after " + std::to_string(header[3]) +
                          " trials, the log has " + std::to_string(trials.size()));
  }
  try {
    if (header[4] != logDigest(directory)) {
      return cacheNotUsable(std::string(kFileName) +
                            " is stale: config.json or trials.jsonl changed since it was written");
    }
  } catch (const std::exception& error) {
    return cacheNotUsable(error.what());
  }
  std::array<std::uint64_t, kStateWords> state{};
  std::array<std::uint64_t, kFieldCount> lengths{};
  if (!file.read(state.data(), sizeof state) || !file.read(lengths.data(), sizeof lengths)) {
    return cacheNotUsable(std::string(kFileName) + " is truncated");
  }
  std::uint64_t expected = sizeof header + sizeof state + sizeof lengths;
  for (const std::uint64_t length : lengths) {
    if (length != 0 && length != cells)
      return cacheNotUsable(std::string(kFileName) + " has a field of the wrong size");
    expected += length * sizeof(double);
  }
  if (fileSize < expected) return cacheNotUsable(std::string(kFileName) + " is truncated");
  if (fileSize > expected) return cacheNotUsable(std::string(kFileName) + " is longer than its contents");

  BodyChecksum checksum;
  checksum.add(reinterpret_cast<const unsigned char*>(state.data()), state.size());
  checksum.add(reinterpret_cast<const unsigned char*>(lengths.data()), lengths.size());
  std::array<std::vector<double>, kFieldCount> fields;
  for (std::size_t f = 0; f < kFieldCount; ++f) {
    fields[f].reserve(lengths[f]);
    adviseHugePages(fields[f].data(), lengths[f] * sizeof(double));
    fields[f].resize(lengths[f]);
    if (!file.read(fields[f].data(), lengths[f] * sizeof(double))) {
      return cacheNotUsable(std::string(kFileName) + " is truncated");
    }
    checksum.add(reinterpret_cast<const unsigned char*>(fields[f].data()), lengths[f]);
  }
  if (checksum.value() != header[5]) return cacheNotUsable(std::string(kFileName) + " fails its checksum");
  if (state[10] > static_cast<std::uint64_t>(StopReason::GridExhausted)) {
    return cacheNotUsable(std::string(kFileName) + " names an unknown stop reason");
  }

  auto snapshot = std::make_shared<Snapshot>();
  snapshot->space = std::move(space);
  snapshot->config = std::move(config);
  snapshot->trials = trials;
  snapshot->counted = state[0];
  snapshot->successes = state[1];
  snapshot->failures = state[2];
  if (state[3] != 0) snapshot->lastIndex = state[4];
  if (state[5] != 0) snapshot->nextPick = state[6];
  snapshot->meanUncertainty = std::bit_cast<double>(state[7]);
  snapshot->selectionDegenerate = state[8] != 0;
  if (state[9] != 0) snapshot->stopReason = static_cast<StopReason>(state[10]);
  SharedField* targets[] = {&snapshot->penalisation, &snapshot->uncertainty, &snapshot->selection,
                            &snapshot->angle,        &snapshot->distance,    &snapshot->modelVariance};
  static_assert(std::size(targets) == kFieldCount);
  for (std::size_t f = 0; f < kFieldCount; ++f) {
    if (lengths[f] != 0) *targets[f] = SharedField(std::move(fields[f]));
  }
  // The tried mask as the learner's snapshot builds it: the counted trials' indices, on the first read.
  std::vector<std::size_t> indices;
  for (const TrialRecord& record : trials) {
    if (!record.outcome.isUnknown()) indices.push_back(record.index);
  }
  const std::size_t m = cells;
  snapshot->tried = SharedArray<unsigned char>::lazy(m, [m, indices = std::move(indices)] {
    std::vector<unsigned char> mask(m, 0);
    for (const std::size_t index : indices) {
      if (index < m) mask[index] = 1;
    }
    return mask;
  });
  return Loaded{std::move(snapshot), {}};
}

std::string SnapshotFile::difference(const Snapshot& a, const Snapshot& b) {
  static constexpr std::array<const char*, kStateWords> kStateNames{
      "counted",         "successes",           "failures",   "lastIndex", "lastIndex", "nextPick", "nextPick",
      "meanUncertainty", "selectionDegenerate", "stopReason", "stopReason"};
  const auto wa = snapshotStateWords(a);
  const auto wb = snapshotStateWords(b);
  for (std::size_t k = 0; k < kStateWords; ++k) {
    if (wa[k] != wb[k]) return kStateNames[k];
  }
  if (a.trials.size() != b.trials.size()) return "trials";
  for (const GridFunction function : kGridFunctions) {
    const SharedField& fa = a.field(function);
    const SharedField& fb = b.field(function);
    if (fa.size() != fb.size() ||
        (fa.size() != 0 && std::memcmp(fa.data(), fb.data(), fa.size() * sizeof(double)) != 0)) {
      return toString(function);
    }
  }
  return {};
}

}  // namespace infosearch::core
