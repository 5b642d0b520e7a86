// What the tools read and write, at the edges: only regular files under a size limit are
// read (src/config/input_file.hpp); every write is checked to the end, only our own files
// and folders are replaced, and concurrent writers into one folder each leave a whole result
// (src/output/run_files.hpp). docs/reliability.md, "Bounded reads" and "Checked writes".
#include <catch2/catch.hpp>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "config/input_file.hpp"
#include "config/scenario.hpp"
#include "output/run_files.hpp"
#include "run/run.hpp"
#include "uuvsim_runner.hpp"

using namespace uuvtrack;
using namespace uuvtrack::sim;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using uuvtrack_test::slurp;
using uuvtrack_test::uuvsim;

namespace {

namespace fs = std::filesystem;

const std::string kSmall =
    "name: io\n"
    "duration: 2\n"
    "control_period: 0.1\n"
    "trajectory: {type: setpoint, pose: [1, 0, 0, 0, 0, 0]}\n";

/// A test's folder (tests/support/uuvsim_runner.hpp), and FIFOs in it.
struct Box : uuvtrack_test::TempFolder {
  explicit Box(const std::string& tag) : TempFolder("io_" + tag) {}
  fs::path fifo(const std::string& name) const {
    REQUIRE(::mkfifo((dir / name).c_str(), 0600) == 0);
    return dir / name;
  }
};

std::string scenarioError(const std::string& path) {
  try {
    loadScenario(path);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

bool isFifo(const fs::path& p) {
  struct stat st {};
  return ::lstat(p.c_str(), &st) == 0 && S_ISFIFO(st.st_mode);
}

/// The names in a folder.
std::set<std::string> entries(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

/// Sets the soft RLIMIT_FSIZE (SIGXFSZ ignored, so write(2) fails with EFBIG) for its life.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    REQUIRE(::getrlimit(RLIMIT_FSIZE, &saved_) == 0);
    old_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    rlimit r = saved_;
    r.rlim_cur = bytes;
    REQUIRE(::setrlimit(RLIMIT_FSIZE, &r) == 0);
  }
  ~FileSizeLimit() {
    ::setrlimit(RLIMIT_FSIZE, &saved_);
    std::signal(SIGXFSZ, old_handler_);
  }

 private:
  rlimit saved_{};
  void (*old_handler_)(int) = nullptr;
};

/// Injected system calls (WriteSyscalls): write(2) gives at most kChunk bytes per call and,
/// after `write_budget` bytes, fails with ENOSPC; the n-th close(2) or fsync(2) (counting
/// from 1; 0: none) closes or syncs and then fails with EIO, as a deferred write error would.
struct Faults {
  static constexpr std::size_t kChunk = 7;
  std::size_t write_budget = static_cast<std::size_t>(-1);
  int fail_close = 0, fail_fsync = 0;
  int closes = 0, fsyncs = 0, writes = 0;
};
Faults g_faults;

long shortWrite(int fd, const void* data, std::size_t size) {
  ++g_faults.writes;
  if (g_faults.write_budget == 0) {
    errno = ENOSPC;
    return -1;
  }
  const std::size_t n = std::min({size, Faults::kChunk, g_faults.write_budget});
  const long done = ::write(fd, data, n);
  if (done > 0) g_faults.write_budget -= static_cast<std::size_t>(done);
  return done;
}
int failingClose(int fd) {
  const int rc = ::close(fd);
  if (++g_faults.closes != g_faults.fail_close) return rc;
  errno = EIO;
  return -1;
}
int failingFsync(int fd) {
  const int rc = ::fsync(fd);
  if (++g_faults.fsyncs != g_faults.fail_fsync) return rc;
  errno = EIO;
  return -1;
}

/// Installs the injected calls with `faults` for its life.
class InjectedWrites {
 public:
  explicit InjectedWrites(const Faults& faults) {
    g_faults = faults;
    writeSyscalls() = {shortWrite, failingFsync, failingClose};
  }
  ~InjectedWrites() { writeSyscalls() = systemWriteSyscalls(); }
  InjectedWrites(const InjectedWrites&) = delete;
  InjectedWrites& operator=(const InjectedWrites&) = delete;
};

}  // namespace

TEST_CASE("bounded reads: only a regular file under the limit is read", "[sim][io]") {
  Box box("read");
  const fs::path ok = box.write("ten.txt", "0123456789");
  CHECK(readInputFile(ok, 10) == "0123456789");  // exactly at the limit
  CHECK_THROWS_WITH(readInputFile(ok, 9), Contains("larger than the limit of 9 bytes"));
  CHECK(readInputFile(box.write("empty.txt", "")).empty());
  const fs::path fifo = box.fifo("fifo.yaml");  // no writer: the open must not block
  struct Case {
    fs::path path;
    const char* reason;
  };
  const std::vector<Case> refused = {{"/dev/zero", "not a regular file (a character device)"},
                                     {"/dev/urandom", "not a regular file (a character device)"},
                                     {box.dir, "not a regular file (a folder)"},
                                     {fifo, "not a regular file (a FIFO)"},
                                     {box.dir / "missing.yaml", "No such file or directory"}};
  for (const Case& c : refused) {
    INFO(c.path);
    try {
      readInputFile(c.path);
      FAIL("read");
    } catch (const InputFileError& e) {
      CHECK(e.reason() == c.reason);
      CHECK_THAT(e.what(), StartsWith(c.path.string() + ": "));
    }
    // A scenario file of that kind, and a vehicle file.
    CHECK_THAT(scenarioError(c.path.string()),
               StartsWith(c.path.string() + ":1: key '(document)': cannot open the file: ") &&
                   Contains(c.reason));
    const fs::path sc = box.write(
        "vehicle.yaml", kSmall + "# the vehicle\nvehicle_file: " + c.path.string() + "\n");
    CHECK_THAT(scenarioError(sc.string()),
               StartsWith(sc.string() + ":6: key 'vehicle_file': cannot open the vehicle file " +
                          c.path.string() + ": ") &&
                   Contains(c.reason));
  }
  // Over the limit: refused from its size, before a byte is read (a sparse file).
  const fs::path big = box.dir / "big.yaml";
  std::ofstream(big).close();
  fs::resize_file(big, kMaxInputFileBytes + 1);
  CHECK_THAT(scenarioError(big.string()),
             StartsWith(big.string() +
                        ":1: key '(document)': cannot open the file: larger than "
                        "the limit of " +
                        std::to_string(kMaxInputFileBytes) + " bytes (kMaxInputFileBytes)"));
  const fs::path sc = box.write("big_vehicle.yaml", kSmall + "vehicle_file: big.yaml\n");
  CHECK_THAT(scenarioError(sc.string()), Contains(":5: key 'vehicle_file': cannot open the "
                                                  "vehicle file " +
                                                  big.string() + ": larger than the limit"));
}

TEST_CASE("bounded reads: uuvsim refuses devices and FIFOs with exit 2, promptly",
          "[sim][io][cli]") {
  Box box("read_cli");
  box.write("zero.yaml", kSmall + "vehicle_file: /dev/zero\n");
  box.fifo("fifo.json");
  std::string log;
  // A memory and time cap, so that a reader without the bound fails instead of filling memory
  // (no address-space cap under AddressSanitizer, which reserves terabytes of shadow memory).
#if defined(__SANITIZE_ADDRESS__)
  const std::string cap = "timeout 30 ";
#else
  const std::string cap = "ulimit -v 4000000; timeout 30 ";
#endif
  CHECK(uuvsim(box.dir, "validate zero.yaml", log) == 2);
  CHECK_THAT(log, Contains("zero.yaml:5: key 'vehicle_file': cannot open the vehicle file "
                           "/dev/zero: not a regular file (a character device)"));
  const uuvtrack_test::UuvsimResult urandom =
      uuvtrack_test::callUuvsim(box.dir, "run /dev/urandom --out out", {}, cap);
  CHECK(urandom.code == 2);
  CHECK_THAT(urandom.output, Contains("/dev/urandom:1: key '(document)': cannot open "
                                      "the file: not a regular file"));
  CHECK(uuvsim(box.dir, "merge fifo.json /dev/zero --out merged.json", log) == 2);
  CHECK_THAT(log, Contains("fifo.json: cannot open the file: not a regular file (a FIFO)"));
  CHECK_FALSE(fs::exists(box.dir / "out"));
  CHECK_FALSE(fs::exists(box.dir / "merged.json"));
}

TEST_CASE(
    "checked writes: short writes are continued, a failing write, close or fsync is "
    "reported and the old file stays",
    "[sim][io][output]") {
  Box box("inject");
  const fs::path f = box.dir / "doc.json";
  writeFileAtomically(f, "old\n");
  const std::string doc(100000, 'd');  // larger than the writer's 64 KiB buffer
  auto attempt = [&](const Faults& faults) {
    const InjectedWrites inject(faults);
    try {
      writeFileAtomically(f, doc);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  // Every write(2) short: the writer goes on until all is written.
  CHECK(attempt(Faults{}) == "(no error)");
  CHECK(g_faults.writes >= static_cast<int>(doc.size() / Faults::kChunk));
  CHECK(g_faults.fsyncs == 2);  // the file before the rename, the folder after it
  CHECK(slurp(f) == doc);
  writeFileAtomically(f, "old\n");
  // A full disk half-way, a failing close, a failing fsync of the file: reported with the
  // file's name, the old file as it was and no temporary left.
  Faults full;
  full.write_budget = doc.size() / 2;
  Faults close;
  close.fail_close = 1;
  Faults sync;
  sync.fail_fsync = 1;
  const std::pair<Faults, std::string> cases[] = {{full, "write failed: No space left on device"},
                                                  {close, "error closing: Input/output error"},
                                                  {sync, "fsync failed: Input/output error"}};
  for (const auto& [faults, message] : cases) {
    INFO(message);
    CHECK(attempt(faults) == "cannot write " + f.string() + ": " + message);
    CHECK(slurp(f) == "old\n");
    CHECK(entries(box.dir) == std::set<std::string>{"doc.json"});
  }
  // The folder's fsync after the rename fails: reported, and the new file is in place.
  Faults folder;
  folder.fail_fsync = 2;
  CHECK_THAT(attempt(folder), Contains("the new file is in place, but the fsync of its folder"));
  CHECK(slurp(f) == doc);

  // A run: the close of summary.json (the second file) fails; the older result stays whole.
  const Scenario sc = parseScenario(kSmall, "io.yaml");
  const RunResult r = runScenario(sc, ControllerKind::kPid);
  const fs::path dir = writeRunAtomically(sc, r, box.dir / "out");
  const std::string csv = slurp(dir / "timeseries.csv"), summary = slurp(dir / "summary.json");
  RunResult other = r;
  other.errors[ErrorFigure::kPosition].rms = 123.0;
  Faults second;
  second.fail_close = 2;
  {
    const InjectedWrites inject(second);
    CHECK_THROWS_WITH(writeRunAtomically(sc, other, box.dir / "out"),
                      Contains("summary.json: error closing: Input/output error"));
  }
  CHECK(slurp(dir / "timeseries.csv") == csv);
  CHECK(slurp(dir / "summary.json") == summary);
  CHECK(entries(box.dir / "out" / "io") == std::set<std::string>{"pid"});
}

TEST_CASE("checked writes: a write cut by a file size limit is an error, the old result stays",
          "[sim][io][output]") {
  Box box("fsize");
  const Scenario sc = parseScenario(kSmall, "io.yaml");
  const RunResult r = runScenario(sc, ControllerKind::kPid);
  const fs::path dir = writeRunAtomically(sc, r, box.dir);
  const std::string csv = slurp(dir / "timeseries.csv"), summary = slurp(dir / "summary.json");
  REQUIRE(csv.size() > 1000);
  RunResult other = r;
  other.errors[ErrorFigure::kPosition].rms = 123.0;  // a different result, same sizes or so
  // Limits inside the CSV's last bytes (the final flush) and at its start.
  for (const std::size_t limit : {csv.size() - 10, csv.size() / 2, std::size_t{100}}) {
    INFO("limit " << limit);
    std::string what = "(no error)";
    {
      const FileSizeLimit cap(limit);
      try {
        writeRunAtomically(sc, other, box.dir);
      } catch (const std::runtime_error& e) {
        what = e.what();
      }
    }
    CHECK_THAT(what, Contains("timeseries.csv") && Contains("File too large"));
    CHECK(slurp(dir / "timeseries.csv") == csv);
    CHECK(slurp(dir / "summary.json") == summary);
    CHECK(entries(box.dir / "io") == std::set<std::string>{"pid"});  // no temporary left
  }
  // writeFileAtomically: the same, the old file kept and no temporary left.
  const fs::path f = box.dir / "doc.json";
  writeFileAtomically(f, "old\n");
  {
    const FileSizeLimit cap(1000);
    CHECK_THROWS_WITH(writeFileAtomically(f, std::string(5000, 'x')),
                      Contains(f.string()) && Contains("File too large"));
  }
  CHECK(slurp(f) == "old\n");
  CHECK(entries(box.dir) == std::set<std::string>{"io", "doc.json"});
}

TEST_CASE("checked writes: only regular files and run folders of ours are replaced",
          "[sim][io][output]") {
  Box box("ours");
  const Scenario sc = parseScenario(kSmall, "io.yaml");
  const RunResult r = runScenario(sc, ControllerKind::kPid);
  // A FIFO, a link and a folder where a file goes: refused, left as they were.
  const fs::path fifo = box.fifo("fifo.json");
  CHECK_THROWS_AS(writeFileAtomically(fifo, "{}\n"), OutputPathError);
  CHECK(isFifo(fifo));
  const fs::path target = box.write("target.json", "target\n");
  fs::create_symlink(target, box.dir / "link.json");
  CHECK_THROWS_WITH(writeFileAtomically(box.dir / "link.json", "{}\n"),
                    Contains("link.json is a symbolic link, not a regular file"));
  CHECK(fs::is_symlink(box.dir / "link.json"));
  CHECK(slurp(target) == "target\n");
  fs::create_directories(box.dir / "folder.json");
  CHECK_THROWS_AS(writeFileAtomically(box.dir / "folder.json", "{}\n"), OutputPathError);
  CHECK_THROWS_WITH(writeFileAtomically(box.dir / "target.json" / "x.json", "{}\n"),
                    Contains("is a regular file, not a folder"));
  // Run folders: --out must be a folder; <scenario>/<controller> must hold only run files.
  CHECK_THROWS_WITH(writeRunAtomically(sc, r, target), Contains("--out " + target.string() +
                                                                " is a regular file, not a "
                                                                "folder"));
  CHECK_THROWS_WITH(writeRunAtomically(sc, r, "/dev/null"),
                    Contains("--out /dev/null is a character device, not a folder"));
  const fs::path root = box.dir / "out";
  fs::create_directories(root / "io" / "pid");
  std::ofstream(root / "io" / "pid" / "notes.txt") << "mine\n";
  CHECK_THROWS_WITH(writeRunAtomically(sc, r, root),
                    Contains("holds 'notes.txt', which uuvsim does not write"));
  CHECK(slurp(root / "io" / "pid" / "notes.txt") == "mine\n");
  fs::remove_all(root / "io" / "pid");
  std::ofstream(root / "io" / "pid") << "a file\n";
  CHECK_THROWS_AS(writeRunAtomically(sc, r, root), OutputPathError);
  CHECK(slurp(root / "io" / "pid") == "a file\n");
  fs::remove(root / "io" / "pid");
  fs::create_symlink(box.dir / "elsewhere", root / "io" / "pid");
  CHECK_THROWS_WITH(writeRunAtomically(sc, r, root), Contains("is a symbolic link"));
  fs::remove(root / "io" / "pid");
  // Our own folder is replaced.
  const fs::path dir = writeRunAtomically(sc, r, root);
  CHECK(writeRunAtomically(sc, r, root) == dir);
  CHECK(entries(dir) == std::set<std::string>{"summary.json", "timeseries.csv"});
}

TEST_CASE("checked writes: processes writing one run folder at once each leave a whole result",
          "[sim][io][output]") {
  // Four processes replace out/io/pid 60 times each. Without the folder lock one of them
  // finds the folder put back by another between its two renames ("cannot rename: Directory
  // not empty").
  Box box("race");
  const Scenario sc = parseScenario(kSmall, "io.yaml");
  const RunResult r = runScenario(sc, ControllerKind::kPid);
  const fs::path root = box.dir / "out";
  writeRunAtomically(sc, r, root);
  std::vector<pid_t> children;
  for (int k = 0; k < 4; ++k) {
    const pid_t pid = ::fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
      int failures = 0;
      for (int i = 0; i < 60; ++i) {
        try {
          writeRunAtomically(sc, r, root);
        } catch (const std::exception& e) {
          if (failures++ == 0) std::fprintf(stderr, "writer %d: %s\n", k, e.what());
        }
      }
      ::_exit(failures > 100 ? 100 : failures);
    }
    children.push_back(pid);
  }
  for (const pid_t pid : children) {
    int status = 0;
    REQUIRE(::waitpid(pid, &status, 0) == pid);
    CHECK(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 0);  // no writer failed
  }
  CHECK(entries(root / "io") == std::set<std::string>{"pid"});
  const nlohmann::json j = nlohmann::json::parse(slurp(root / "io" / "pid" / "summary.json"));
  CHECK(j["controller"] == "pid");
  CHECK(slurp(root / "io" / "pid" / "timeseries.csv").size() > 1000);
}

TEST_CASE("checked writes: uuvsim refuses an --out it must not replace (exit 2)",
          "[sim][io][cli]") {
  Box box("out_cli");
  box.write("a.yaml", kSmall);
  box.write("b.yaml", kSmall);  // the same name: io
  std::string log;
  CHECK(uuvsim(box.dir, "run a.yaml b.yaml -c pid --out out", log) == 2);
  CHECK_THAT(log, Contains("b.yaml: name 'io' is also used by a.yaml"));
  CHECK_FALSE(fs::exists(box.dir / "out"));
  CHECK(uuvsim(box.dir, "run a.yaml -c pid --out /dev/null", log) == 2);
  CHECK_THAT(log, Contains("--out /dev/null is a character device, not a folder"));
  box.write("file", "x\n");
  CHECK(uuvsim(box.dir, "run a.yaml -c pid --out file", log) == 2);
  CHECK_THAT(log, Contains("--out file is a regular file, not a folder"));
  CHECK(slurp(box.dir / "file") == "x\n");
  // merge --out: a FIFO stays a FIFO (a device node such as /dev/null is refused the same way).
  CHECK(uuvsim(box.dir, "montecarlo a.yaml --runs 2 --jobs 1 -c pid --out mc.json", log) == 0);
  const fs::path fifo = box.fifo("merged.json");
  CHECK(uuvsim(box.dir, "merge mc.json --out merged.json", log) == 2);
  CHECK_THAT(log, Contains("merged.json is a FIFO, not a regular file; not replacing it"));
  CHECK(isFifo(fifo));
}
