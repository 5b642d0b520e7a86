#pragma once
// The uuvsim binary as the tests run it: one command line in a folder, its exit code and
// its output (stdout and stderr as written, in one text), and a fresh temporary folder per
// test. For the tests that define UUVSIM_EXE (test_sim: the path of the built binary).
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>

namespace uuvtrack_test {

/// A fresh folder <temporary directory>/uuvsim_<tag>_<pid>, removed with its contents at
/// the end of its scope.
class TempFolder {
 public:
  explicit TempFolder(const std::string& tag)
      : dir(std::filesystem::temp_directory_path() /
            ("uuvsim_" + tag + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  ~TempFolder() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;

  /// Writes `text`, byte for byte, to the file `name` in the folder; returns its path.
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name, std::ios::binary) << text;
    return dir / name;
  }

  std::filesystem::path dir;
};

/// The bytes of a file (empty when it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Runs `cmd` with /bin/sh; returns its exit code, -1 when it did not exit normally.
inline int shell(const std::string& cmd) {
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

#ifdef UUVSIM_EXE
/// What one uuvsim command gave.
struct UuvsimResult {
  int code = -1;       ///< exit code, -1 when it did not exit normally (a signal)
  std::string output;  ///< stdout and stderr, in the order written
};

/// Runs `uuvsim ARGS` in the folder `cwd`. ARGS is shell text, pasted as given (quote paths
/// that need it; it may go on with more commands, as in "... & p=$!; kill -9 $p").
/// `prefix` goes before the binary in the same subshell, e.g. limits: "ulimit -v N; ".
/// The output is captured in the file `log` (cwd/log.txt when empty), which stays.
inline UuvsimResult callUuvsim(const std::filesystem::path& cwd, const std::string& args,
                               const std::filesystem::path& log = {},
                               const std::string& prefix = {}) {
  const std::filesystem::path out = log.empty() ? cwd / "log.txt" : log;
  UuvsimResult r;
  r.code = shell("cd '" + cwd.string() + "' && (" + prefix + "'" + UUVSIM_EXE + "' " + args +
                 ") > '" + out.string() + "' 2>&1");
  r.output = slurp(out);
  return r;
}

/// callUuvsim in the form most CLI tests assert on: the exit code, the output in `output`.
inline int uuvsim(const std::filesystem::path& cwd, const std::string& args, std::string& output) {
  UuvsimResult r = callUuvsim(cwd, args);
  output = std::move(r.output);
  return r.code;
}
#endif

}  // namespace uuvtrack_test
