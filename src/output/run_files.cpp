#include "output/run_files.hpp"

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <stdexcept>
#include <system_error>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace uuvtrack::sim {

namespace fs = std::filesystem;

namespace {

const char* const kEta[6] = {"x[m]", "y[m]", "z[m]", "phi[rad]", "theta[rad]", "psi[rad]"};
const char* const kEtaD[6] = {"x_d[m]",     "y_d[m]",       "z_d[m]",
                              "phi_d[rad]", "theta_d[rad]", "psi_d[rad]"};
const char* const kNu[6] = {"u[m/s]", "v[m/s]", "w[m/s]", "p[rad/s]", "q[rad/s]", "r[rad/s]"};
const char* const kNuD[6] = {"u_d[m/s]",   "v_d[m/s]",   "w_d[m/s]",
                             "p_d[rad/s]", "q_d[rad/s]", "r_d[rad/s]"};
const char* const kTau[6] = {"tau_u[N]",  "tau_v[N]",  "tau_w[N]",
                             "tau_p[Nm]", "tau_q[Nm]", "tau_r[Nm]"};
const char* const kSent[6] = {"sent_u[N]",  "sent_v[N]",  "sent_w[N]",
                              "sent_p[Nm]", "sent_q[Nm]", "sent_r[Nm]"};
const char* const kTrig[6] = {"trig_u", "trig_v", "trig_w", "trig_p", "trig_q", "trig_r"};
const char* const kSLoc[6] = {"S_x", "S_y", "S_z", "S_phi", "S_theta", "S_psi"};
const char* const kSSpd[6] = {"S_u", "S_v", "S_w", "S_p", "S_q", "S_r"};
const char* const kENu[6] = {"e_u[m/s]",   "e_v[m/s]",   "e_w[m/s]",
                             "e_p[rad/s]", "e_q[rad/s]", "e_r[rad/s]"};
const char* const kChannel[6] = {"u", "v", "w", "p", "q", "r"};

/// True when `pid` is a live process (or one this process may not signal).
bool processAlive(long pid) {
  if (pid <= 0) return false;
  if (::kill(static_cast<pid_t>(pid), 0) == 0) return true;
  return errno == EPERM;
}

/// "123" -> 123; -1 unless `s` is 1 to 9 decimal digits.
long parsePid(const std::string& s) {
  if (s.empty() || s.size() > 9) return -1;
  for (const char c : s)
    if (c < '0' || c > '9') return -1;
  return std::stol(s);
}

/// For ".<base>.<tag>.<pid>" (tag "tmp" or "old"): base, tag and pid. False for other names.
bool parseRunTemporary(const std::string& name, std::string& base, std::string& tag, long& pid) {
  const std::size_t dot = name.rfind('.');
  if (name.empty() || name[0] != '.' || dot == std::string::npos) return false;
  pid = parsePid(name.substr(dot + 1));
  if (pid < 0) return false;
  const std::string head = name.substr(0, dot);  // ".<base>.<tag>"
  for (const char* t : {"tmp", "old"}) {
    const std::string suffix = std::string(".") + t;
    if (head.size() > suffix.size() + 1 &&
        head.compare(head.size() - suffix.size(), suffix.size(), suffix) == 0) {
      base = head.substr(1, head.size() - suffix.size() - 1);
      tag = t;
      return true;
    }
  }
  return false;
}

/// What a killed writeRunAtomically leaves in `parent` (= out_root/<scenario>):
/// .<controller>.tmp.<pid> (removed) and .<controller>.old.<pid> (the older result, put back
/// when <controller> is missing, else removed), for every <pid> that is not a live process.
/// Temporaries of live processes (this one included: other threads) are left alone.
/// Never throws: a leftover that cannot be removed stays.
void removeStaleRunTemporaries(const fs::path& parent) {
  std::error_code ec;
  std::vector<fs::path> found;
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec))
    found.push_back(it->path());
  for (const fs::path& p : found) {
    std::string base, tag;
    long pid = -1;
    if (!parseRunTemporary(p.filename().string(), base, tag, pid) || processAlive(pid)) continue;
    if (tag == "old" && !fs::exists(parent / base, ec)) {
      fs::rename(p, parent / base, ec);
      if (!ec) continue;
    }
    fs::remove_all(p, ec);
  }
}

/// What a killed writeFileAtomically leaves next to `path`: .<file>.tmp.<pid>.<n> of dead
/// processes. Never throws.
void removeStaleFileTemporaries(const fs::path& dir, const std::string& file) {
  const std::string prefix = "." + file + ".tmp.";
  std::error_code ec;
  std::vector<fs::path> stale;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = name.substr(prefix.size());  // "<pid>.<n>"
    const std::size_t dot = rest.find('.');
    if (dot == std::string::npos || parsePid(rest.substr(dot + 1)) < 0) continue;
    const long pid = parsePid(rest.substr(0, dot));
    if (pid >= 0 && !processAlive(pid)) stale.push_back(it->path());
  }
  for (const fs::path& p : stale) fs::remove(p, ec);
}

/// "a folder", "a character device", ... for an lstat mode.
const char* kindOf(mode_t mode) {
  if (S_ISREG(mode)) return "a regular file";
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISLNK(mode)) return "a symbolic link";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a file";
}

/// lstat(2): false when `p` does not exist; throws for other failures.
bool lstatOf(const fs::path& p, struct stat& st) {
  if (::lstat(p.c_str(), &st) == 0) return true;
  if (errno == ENOENT) return false;
  throw std::runtime_error("cannot inspect " + p.string() + ": " + std::strerror(errno));
}

/// The files a run folder holds (writeRunFiles), and the temporaries of writing them.
bool isRunFileName(const std::string& name) {
  for (const char* f : {"timeseries.csv", "summary.json"}) {
    const std::string file = f, tmp = "." + file + ".tmp.";
    if (name == file || name.compare(0, tmp.size(), tmp) == 0) return true;
  }
  return false;
}

/// Throws OutputPathError unless `dir` is absent or a folder (not a link) of run files only.
void checkRunFolder(const fs::path& dir) {
  struct stat st {};
  if (!lstatOf(dir, st)) return;
  if (!S_ISDIR(st.st_mode))
    throw OutputPathError(dir.string() + " is " + kindOf(st.st_mode) +
                          ", not a run folder; not replacing it");
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (!isRunFileName(name))
      throw OutputPathError(dir.string() + " holds '" + name +
                            "', which uuvsim does not write; not replacing the folder");
  }
  // Gone meanwhile: another writer moved it aside under the folder's lock (the check before
  // the lock races with that writer's two renames; the check under the lock decides).
  if (ec == std::errc::no_such_file_or_directory) return;
  if (ec) throw std::runtime_error("cannot list " + dir.string() + ": " + ec.message());
}

/// An exclusive flock(2) of a folder, released when destroyed (or when the process dies).
class FolderLock {
 public:
  explicit FolderLock(const fs::path& dir)
      : fd_(::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC)) {
    if (fd_ < 0)
      throw std::runtime_error("cannot open " + dir.string() + ": " + std::strerror(errno));
    while (::flock(fd_, LOCK_EX) != 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd_);
      throw std::runtime_error("cannot lock " + dir.string() + ": " + std::strerror(err));
    }
  }
  ~FolderLock() { ::close(fd_); }  // closing the last descriptor releases the lock
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_;
};

long systemWrite(int fd, const void* data, std::size_t size) { return ::write(fd, data, size); }
int systemFsync(int fd) { return ::fsync(fd); }
int systemClose(int fd) { return ::close(fd); }

/// fsync(2) of fd; EINTR retried. EINVAL (POSIX: a file that cannot be synchronised, e.g. on
/// some FUSE or pseudo file systems) means there is nothing to make durable: not an error.
int syncFd(int fd) {
  int rc = 0;
  do rc = writeSyscalls().fsync(fd);
  while (rc != 0 && errno == EINTR);
  return rc != 0 && errno == EINVAL ? 0 : rc;
}

/// fsync(2) of the folder `dir`, so that a rename into it is on the disk; 0 or an errno.
int syncFolder(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return errno;
  const int err = syncFd(fd) != 0 ? errno : 0;
  ::close(fd);  // read-only: nothing of ours to lose
  return err;
}

fs::path folderOf(const fs::path& path) {
  return path.has_parent_path() ? path.parent_path() : fs::path(".");
}

/// One file written through a hidden temporary sibling (.<file>.tmp.<pid>.<n>, created with
/// O_EXCL): write() checks every write(2) (a short write is retried, an error such as EFBIG
/// or ENOSPC throws naming `path`), commit() flushes, fsyncs and closes the file (each
/// checked), renames it over `path` and fsyncs the folder (checked; skipped with
/// kNoFolderSync when a later commit into the same folder does it). Destroyed uncommitted, it
/// removes the temporary.
class AtomicFile {
 public:
  explicit AtomicFile(fs::path path) : path_(std::move(path)) {
    static std::atomic<unsigned> counter{0};
    checkOutputFile(path_);
    const fs::path dir = folderOf(path_);
    removeStaleFileTemporaries(dir, path_.filename().string());
    tmp_ = dir / ("." + path_.filename().string() + ".tmp." + std::to_string(::getpid()) + "." +
                  std::to_string(counter++));
    fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd_ < 0) fail("cannot create a temporary file", errno);
    buf_.reserve(kBuffer);
  }
  ~AtomicFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!committed_) ::unlink(tmp_.c_str());
  }
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(const std::string& text) {
    if (buf_.size() + text.size() < kBuffer) {
      buf_ += text;
      return;
    }
    flush();
    writeAll(text.data(), text.size());  // a large piece (a whole document) is not copied
  }

  static constexpr bool kNoFolderSync = false;

  void commit(bool sync_folder = true) {
    flush();
    if (syncFd(fd_) != 0) fail("fsync failed", errno);
    const int fd = fd_;
    fd_ = -1;
    if (writeSyscalls().close(fd) != 0) fail("error closing", errno);
    checkOutputFile(path_);  // nothing else took the name meanwhile
    if (::rename(tmp_.c_str(), path_.c_str()) != 0) fail("cannot rename the temporary file", errno);
    committed_ = true;
    if (!sync_folder) return;
    if (const int err = syncFolder(folderOf(path_)); err != 0)
      fail("the new file is in place, but the fsync of its folder failed", err);
  }

 private:
  static constexpr std::size_t kBuffer = std::size_t{1} << 16;

  [[noreturn]] void fail(const char* what, int err) const {
    throw std::runtime_error("cannot write " + path_.string() + ": " + what + ": " +
                             std::strerror(err));
  }

  void flush() {
    writeAll(buf_.data(), buf_.size());
    buf_.clear();
  }

  void writeAll(const char* data, std::size_t size) {
    std::size_t done = 0;
    while (done < size) {
      const long n = writeSyscalls().write(fd_, data + done, size - done);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) fail("write failed", errno);
      if (n == 0) fail("short write", EIO);
      done += static_cast<std::size_t>(n);  // a short write: the rest on the next turn
    }
  }

  fs::path path_, tmp_;
  int fd_ = -1;
  bool committed_ = false;
  std::string buf_;
};

}  // namespace

nlohmann::ordered_json summaryJson(const Scenario& sc, const RunResult& run) {
  using nlohmann::ordered_json;
  ordered_json j;
  j["scenario"] = sc.name;
  j["controller"] = run.controller;
  j["status"] = run.ok ? "ok" : "failed";
  if (!run.ok) j["failure"] = {{"time_s", run.failure_time}, {"message", run.failure_message}};
  j["duration_s"] = sc.duration;
  j["control_period_s"] = sc.control_period;
  j["samples"] = run.samples;
  ordered_json trig, intervals, sat;
  for (std::size_t c = 0; c < 6; ++c) {
    trig[kChannel[c]] = run.triggers[c];
    const IntervalFigure& f = run.trigger_interval[c];
    intervals[kChannel[c]] = {{"min", f.min}, {"max", f.max}, {"mean", f.mean}};
    sat[kChannel[c]] = run.saturated_fraction[c];
  }
  j["triggers"] = trig;
  j["trigger_interval_s"] = intervals;
  ordered_json errors;
  for (const ErrorFigure f : kAllErrorFigures)
    errors[errorFigureName(f).key] = {{"rms", run.errors[f].rms},
                                      {"final_max", run.errors[f].final_max}};
  j["errors"] = errors;
  j["final_window_s"] = kFinalWindow;
  j["saturated_fraction"] = sat;
  j["vehicle_model"] = sc.vehicle_model == VehicleModelKind::kPaper ? "paper" : "general";
  if (run.has_current)
    j["current"] = {{"type", findEnum(kCurrentKindNames, sc.current.type)->name},
                    {"speed_mps", sc.current.speed},
                    {"direction_rad", sc.current.direction},
                    {"vertical_mps", sc.current.vertical}};
  if (run.has_thrusters) {
    ordered_json th;
    th["count"] = run.thruster_count;
    th["trigger"] = findEnum(kThrusterTriggerNames, sc.thrusters.trigger)->name;
    th["allocation"] = findEnum(kSaturationMethodNames, sc.thrusters.allocation)->name;
    const auto n = static_cast<std::ptrdiff_t>(run.thruster_count);
    th["triggers"] =
        std::vector<int>(run.thruster_commands.begin(), run.thruster_commands.begin() + n);
    th["command_fraction"] = run.thrusterCommandFraction();
    if (run.out_of_service_slots > 0)
      th["command_fraction_in_service"] = run.inServiceCommandFraction();
    th["saturated_fraction"] = std::vector<double>(run.thruster_saturated_fraction.begin(),
                                                   run.thruster_saturated_fraction.begin() + n);
    if (!run.faults.empty()) {
      ordered_json faults = ordered_json::array();
      for (const AppliedFault& f : run.faults) {
        ordered_json e;
        e["thruster"] = f.thruster;
        e["kind"] = findEnum(kFaultKindNames, f.kind)->name;
        if (f.kind == FaultKind::kFraction) e["fraction"] = f.fraction;
        e["from_s"] = f.from;
        e["applied_s"] = f.applied < 0 ? ordered_json() : ordered_json(f.applied);
        if (f.kind == FaultKind::kStuck && f.applied >= 0) e["stuck_thrust_n"] = f.stuck_thrust;
        e["told"] = f.told;
        if (f.told) e["remaining_full_rank"] = f.full_rank;
        faults.push_back(e);
      }
      th["faults"] = faults;
    }
    j["thrusters"] = th;
  }
  j["solver"] = {
      {"steps", run.solver.steps},
      {"rhs_evals", run.solver.rhs_evals},
      {"wall_s", run.wall_s},
      {"integrator", sc.solver.method == SolverMethod::kErk ? "ARKODE ERKStep" : "CVODE"},
      {"method", solverMethodName(sc.solver.method)},
      {"table", sc.solver.method == SolverMethod::kErk ? ordered_json(erkTableName(sc.solver.table))
                                                       : ordered_json()},
      {"rtol", sc.solver.rtol},
      {"atol", sc.solver.atol},
      {"error_test_fails", run.solver.error_test_fails},
      {"nonlinear_iters", run.solver.nonlinear_iters},
      {"nonlinear_conv_fails", run.solver.nonlinear_conv_fails},
      {"linear_setups", run.solver.linear_setups},
      {"jac_evals", run.solver.jac_evals},
      {"rhs_evals_jac", run.solver.rhs_evals_jac}};
  std::vector<double> eta(run.final_state.data(), run.final_state.data() + 6);
  std::vector<double> nu(run.final_state.data() + 6, run.final_state.data() + 12);
  j["final_state"] = {{"t_s", run.final_time}, {"eta", eta}, {"nu", nu}};
  j["controller_rejected_samples"] = run.rejected_samples;
  j["first_rejected_time_s"] =
      run.first_rejected_time < 0 ? ordered_json() : ordered_json(run.first_rejected_time);
  j["attitude"] = {
      {"min_abs_cos_theta", run.min_abs_cos_theta},
      {"near_singularity", run.theta_warning_time >= 0},
      {"first_near_singularity_time_s",
       run.theta_warning_time < 0 ? ordered_json() : ordered_json(run.theta_warning_time)}};
  j["warnings"] = run.warnings;
  j["scenario_warnings"] = sc.warnings;  // the reader's (Scenario::warnings)
  j["scenario_file"] = sc.file;
  if (sc.has_claims) {  // the scenario's `claims:` block, so reports need no copy of it
    ordered_json claims;
    for (const ErrorFigure f : kAllErrorFigures) claims[errorFigureName(f).key] = sc.claims[f];
    j["claims"] = claims;
    // The verdict: final_max (the last kFinalWindow seconds) within each claim; NaN is not.
    // A failed run is judged on the samples it reached, and claims_all_met is false for it.
    ordered_json met;
    const PerErrorFigure<bool> m = claimsMet(run.errors, sc.claims);
    for (const ErrorFigure f : kAllErrorFigures) met[errorFigureName(f).key] = m[f];
    j["claims_met"] = met;
    j["claims_all_met"] = run.ok && withinClaims(run.errors, sc.claims);
  }
  return j;
}

std::string csvHeader(int thrusters, bool current) {
  std::string h = "t[s]";
  for (const char* const* names : {kEta, kEtaD, kNu, kNuD, kTau, kSent, kTrig, kSLoc, kSSpd, kENu})
    for (int i = 0; i < 6; ++i) h += std::string(",") + names[i];
  for (const char* name : {"u", "thrust"})
    for (int i = 1; i <= thrusters; ++i) h += "," + std::string(name) + std::to_string(i) + "[N]";
  for (int i = 1; i <= thrusters; ++i) h += ",trig_t" + std::to_string(i);
  if (current) h += ",current_n[m/s],current_e[m/s],current_d[m/s]";
  return h;
}

void checkOutputFolder(const fs::path& dir, const std::string& what) {
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);             // follows a link to a folder
  if (ec || !fs::exists(st) || fs::is_directory(st)) return;  // absent: created later
  struct stat lst {};
  const char* kind = ::stat(dir.c_str(), &lst) == 0 ? kindOf(lst.st_mode) : "not a folder";
  throw OutputPathError(what + " " + dir.string() + " is " + kind + ", not a folder");
}

void checkOutputFile(const fs::path& path) {
  if (path.has_parent_path()) checkOutputFolder(path.parent_path(), "the folder");
  struct stat st {};
  if (lstatOf(path, st) && !S_ISREG(st.st_mode))
    throw OutputPathError(path.string() + " is " + kindOf(st.st_mode) +
                          ", not a regular file; not replacing it");
}

void writeRunFiles(const Scenario& sc, const RunResult& run, const fs::path& dir) {
  checkOutputFolder(dir, "the run folder");
  for (const char* file : {"timeseries.csv", "summary.json"}) checkOutputFile(dir / file);
  fs::create_directories(dir);
  {
    AtomicFile csv(dir / "timeseries.csv");
    csv.write(csvHeader(run.thruster_count, run.has_current) + '\n');
    char buf[32];
    std::string line;
    for (const SampleRow& r : run.rows) {
      line.clear();
      forEachColumn(r, run.thruster_count, run.has_current, [&](double v, bool flag) {
        if (!line.empty()) line += ',';
        if (flag) {
          line += v != 0.0 ? '1' : '0';
        } else {
          std::snprintf(buf, sizeof buf, "%.10g", v);
          line += buf;
        }
      });
      line += '\n';
      csv.write(line);
    }
    csv.commit(AtomicFile::kNoFolderSync);  // summary.json's commit syncs the folder
  }
  AtomicFile js(dir / "summary.json");
  // replace: a scenario path that is not UTF-8 must not make the writer throw.
  js.write(
      summaryJson(sc, run).dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) +
      '\n');
  js.commit();
}

WriteSyscalls systemWriteSyscalls() { return {systemWrite, systemFsync, systemClose}; }

WriteSyscalls& writeSyscalls() {
  static WriteSyscalls calls = systemWriteSyscalls();
  return calls;
}

void writeFileAtomically(const fs::path& path, const std::string& content) {
  AtomicFile out(path);
  out.write(content);
  out.commit();
}

fs::path writeRunAtomically(const Scenario& sc, const RunResult& run, const fs::path& out_root,
                            const BeforeCommitHook& before_commit) {
  checkOutputFolder(out_root);
  const fs::path parent = out_root / sc.name;
  checkOutputFolder(parent, "the scenario folder");
  fs::path final_dir = parent / run.controller;  // not const: returned by move
  checkRunFolder(final_dir);  // before the work: a folder that is not ours is refused
  const std::string tag = std::to_string(::getpid());
  const fs::path tmp = parent / ("." + run.controller + ".tmp." + tag);
  const fs::path old = parent / ("." + run.controller + ".old." + tag);
  fs::create_directories(parent);
  fs::remove_all(tmp);
  try {
    writeRunFiles(sc, run, tmp);
    if (before_commit) before_commit(tmp);
    // Another process may write this result at the same time: the clean-up and the two
    // renames are one step under the folder's lock.
    const FolderLock lock(parent);
    removeStaleRunTemporaries(parent);
    checkRunFolder(final_dir);
    if (fs::exists(final_dir)) fs::rename(final_dir, old);
    fs::rename(tmp, final_dir);
    fs::remove_all(old);
    if (const int err = syncFolder(parent); err != 0)
      throw std::runtime_error("cannot write " + final_dir.string() +
                               ": the new result is in place, but the fsync of " + parent.string() +
                               " failed: " + std::strerror(err));
  } catch (...) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
    if (!fs::exists(final_dir, ec) && fs::exists(old, ec))
      fs::rename(old, final_dir, ec);  // put it back
    throw;
  }
  return final_dir;
}

}  // namespace uuvtrack::sim
