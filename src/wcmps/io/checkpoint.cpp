#include "wcmps/io/checkpoint.hpp"

#include "wcmps/io/atomic_file.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>

namespace wcmps {

namespace fs = std::filesystem;

namespace {
constexpr char kMagic[8] = {'W', 'C', 'M', 'P', 'S', 'C', 'K', 'P'};
constexpr char kEnd[4] = {'E', 'N', 'D', '!'};

class Writer {
 public:
  explicit Writer(std::ofstream& out) : out_(out) {}
  template <class T>
  void value(const T& v) {
    out_.write(reinterpret_cast<const char*>(&v), sizeof v);
  }
  template <class T>
  void array(const std::vector<T>& a) {
    value(static_cast<std::uint64_t>(a.size()));
    out_.write(reinterpret_cast<const char*>(a.data()), static_cast<std::streamsize>(a.size() * sizeof(T)));
  }
  void string(const std::string& s) {
    value(static_cast<std::uint64_t>(s.size()));
    out_.write(s.data(), static_cast<std::streamsize>(s.size()));
  }

 private:
  std::ofstream& out_;
};

class Reader {
 public:
  Reader(std::ifstream& in, const fs::path& file) : in_(in), file_(file) {}
  template <class T>
  void value(T& v) {
    in_.read(reinterpret_cast<char*>(&v), sizeof v);
    check();
  }
  template <class T>
  void array(std::vector<T>& a) {
    std::uint64_t n = 0;
    value(n);
    if (n > (1ull << 34) / sizeof(T)) fail("implausible array length");
    a.resize(n);
    in_.read(reinterpret_cast<char*>(a.data()), static_cast<std::streamsize>(n * sizeof(T)));
    check();
  }
  void string(std::string& s) {
    std::uint64_t n = 0;
    value(n);
    if (n > 4096) fail("implausible string length");
    s.resize(n);
    in_.read(s.data(), static_cast<std::streamsize>(n));
    check();
  }
  [[noreturn]] void fail(const std::string& why) const { throw CheckpointError(file_.string() + ": " + why); }

 private:
  void check() const {
    if (!in_) fail("truncated checkpoint");
  }
  std::ifstream& in_;
  fs::path file_;
};

template <class IO, class P>
void particles(IO& io, P& ps) {
  io.array(ps.x), io.array(ps.y), io.array(ps.u), io.array(ps.v), io.array(ps.p), io.array(ps.n);
  io.array(ps.kind), io.array(ps.surface), io.array(ps.id), io.array(ps.nx), io.array(ps.ny);
  io.array(ps.apx), io.array(ps.apy);
}

template <class IO, class S>
void solverState(IO& io, S& s) {
  particles(io, s.particles);
  io.value(s.time), io.value(s.steps), io.value(s.dt), io.value(s.flow),
      io.value(s.runMaxDensityError);
  auto& b = s.boundaries;
  io.value(b.inflow.depth), io.value(b.inflow.rows), io.value(b.inflow.heldBack), io.array(b.inflow.travelled);
  io.value(b.available), io.value(b.fewest), io.value(b.inflowTotal), io.value(b.outflowTotal), io.array(b.history);
}

long stepsOf(const fs::path& file) {
  long steps = -1;
  return std::sscanf(file.filename().c_str(), "checkpoint_%ld.bin", &steps) == 1 ? steps : -1;
}

std::vector<fs::path> checkpointsNewestFirst(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (stepsOf(e.path()) >= 0 && e.path().extension() == ".bin") files.push_back(e.path());
  std::sort(files.begin(), files.end(), [](const fs::path& a, const fs::path& b) { return stepsOf(a) > stepsOf(b); });
  return files;
}
}  // namespace

fs::path writeCheckpoint(const fs::path& dir, const Checkpoint& c) {
  char name[64];
  std::snprintf(name, sizeof name, "checkpoint_%09ld.bin", c.solver.steps);
  const fs::path file = dir / name;
  writeAtomically(file, [&](const fs::path& temporary) {
    std::ofstream out(temporary, std::ios::binary);
    Writer w(out);
    out.write(kMagic, sizeof kMagic);
    w.value(kCheckpointVersion);
    w.value(c.caseHash);
    solverState(w, c.solver);
    w.value(c.schedule.nextOutput), w.value(c.schedule.nextProbe), w.value(c.schedule.nextCheckpoint);
    w.value(static_cast<std::uint64_t>(c.schedule.series.size()));
    for (const auto& [t, f] : c.schedule.series) w.value(t), w.string(f);
    out.write(kEnd, sizeof kEnd);
    out.flush();
    if (!out) throw OutputError(file.string() + ": cannot write the checkpoint (disk full?)");
  });
  return file;
}

Checkpoint readCheckpoint(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CheckpointError(file.string() + ": cannot open the checkpoint");
  Reader r(in, file);
  char magic[8];
  in.read(magic, sizeof magic);
  if (!in || std::memcmp(magic, kMagic, sizeof kMagic) != 0) r.fail("not a wcmps checkpoint");
  std::uint32_t version = 0;
  r.value(version);
  if (version != kCheckpointVersion)
    r.fail("checkpoint format version " + std::to_string(version) + ", this wcmps reads version " +
           std::to_string(kCheckpointVersion));
  Checkpoint c;
  r.value(c.caseHash);
  solverState(r, c.solver);
  r.value(c.schedule.nextOutput), r.value(c.schedule.nextProbe), r.value(c.schedule.nextCheckpoint);
  std::uint64_t entries = 0;
  r.value(entries);
  if (entries > 10000000) r.fail("implausible output count");
  for (std::uint64_t i = 0; i < entries; ++i) {
    double t = 0.0;
    std::string f;
    r.value(t), r.string(f);
    c.schedule.series.emplace_back(t, f);
  }
  char end[4];
  in.read(end, sizeof end);
  if (!in || std::memcmp(end, kEnd, sizeof kEnd) != 0) r.fail("truncated checkpoint");
  const auto n = c.solver.particles.x.size();
  for (std::size_t size : {c.solver.particles.y.size(), c.solver.particles.kind.size(), c.solver.particles.id.size(),
                           c.solver.particles.nx.size(), c.solver.particles.apx.size()})
    if (size != n) r.fail("inconsistent particle arrays");
  return c;
}

std::pair<fs::path, Checkpoint> newestCheckpoint(const fs::path& dir) {
  std::string problems;
  for (const auto& file : checkpointsNewestFirst(dir)) {
    try {
      return {file, readCheckpoint(file)};
    } catch (const CheckpointError& e) {
      problems += std::string("\n  ") + e.what();
    }
  }
  throw CheckpointError(dir.string() + ": no complete checkpoint to restart from" + problems);
}

void pruneCheckpoints(const fs::path& dir, std::size_t keep) {
  const auto files = checkpointsNewestFirst(dir);
  std::error_code ec;
  for (std::size_t i = keep; i < files.size(); ++i) fs::remove(files[i], ec);
}

std::uint64_t caseHash(const CaseConfig& config) {
  // FNV-1a over the canonical case text and the checkpoint format.
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](const std::string& s) {
    for (unsigned char ch : s) {
      h ^= ch;
      h *= 1099511628211ull;
    }
  };
  mix(config.canonical);
  mix("checkpoint v" + std::to_string(kCheckpointVersion));
  return h;
}

}  // namespace wcmps
