// The journal of a Monte-Carlo study (--resume): one JSON line per finished record,
// appended with one write(2) each, and its reading back after a kill (the header must
// match, a line cut short is dropped).
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "config/input_file.hpp"
#include "studies/montecarlo.hpp"
#include "studies/montecarlo_detail.hpp"

namespace uuvtrack::sim {

using montecarlo_detail::kVersion;
using montecarlo_detail::shardText;
using nlohmann::ordered_json;

std::string monteCarloJournalPath(const std::string& out) { return out + ".partial"; }

ordered_json monteCarloJournalHeader(const ordered_json& config_json, const Shard& shard) {
  return ordered_json{{"kind", "uuvsim-montecarlo-journal"},
                      {"version", kVersion},
                      {"shard", shardText(shard)},
                      {"config", config_json}};
}

std::vector<MonteCarloRecord> readMonteCarloJournal(const std::string& path,
                                                    const ordered_json& header,
                                                    const MonteCarloConfig& c, const Shard& shard) {
  auto fail = [&path](const std::string& what) {
    throw MonteCarloConfigError("montecarlo: --resume: " + path + ": " + what);
  };
  // A regular file under the study size limit (src/config/input_file.hpp), like `merge`.
  std::string text;
  try {
    text = readInputFile(path, kMaxStudyFileBytes, "kMaxStudyFileBytes");
  } catch (const InputFileError& e) {
    fail(e.reason());
  }
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || in.eof()) fail("no header line");
  ordered_json head;
  try {
    head = ordered_json::parse(line);
  } catch (const std::exception&) {
    fail("the header line is not JSON");
  }
  if (head != header)
    fail("written by another configuration or shard (" +
         (head.is_object() ? head.value("shard", std::string("?")) : std::string("?")) +
         "); rerun with the options it was started with, or remove it");
  std::vector<MonteCarloRecord> records;
  std::set<std::pair<int, std::string>> seen;
  std::set<std::string> names;
  for (ControllerKind k : c.controllers) names.insert(controllerKindName(k));
  auto good_end = static_cast<std::streamoff>(line.size() + 1);
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    // A line without its newline is the one a kill cut short: dropped, and cut off below.
    if (in.eof()) break;
    MonteCarloRecord r;
    try {
      r = ordered_json::parse(line).get<MonteCarloRecord>();
    } catch (const std::exception& e) {
      fail("line " + std::to_string(number) + " is not a record (" + e.what() + ")");
    }
    if (r.run < 0 || r.run >= c.runs || r.run % shard.count != shard.index - 1 ||
        names.count(r.controller) == 0 || !seen.emplace(r.run, r.controller).second)
      fail("line " + std::to_string(number) + ": run " + std::to_string(r.run) + " (" +
           r.controller + ") is not in the study or given twice");
    records.push_back(std::move(r));
    good_end += static_cast<std::streamoff>(line.size() + 1);
  }
  std::error_code ec;
  if (std::filesystem::file_size(path, ec) != static_cast<std::uintmax_t>(good_end) && !ec)
    std::filesystem::resize_file(path, static_cast<std::uintmax_t>(good_end), ec);
  if (ec) fail("cannot cut the unfinished last line: " + ec.message());
  return records;
}

MonteCarloJournal::MonteCarloJournal(const std::string& path, const ordered_json& header,
                                     bool resume)
    : path_(path) {
  const int flags = O_WRONLY | O_APPEND | O_CLOEXEC | (resume ? 0 : O_CREAT | O_TRUNC);
  fd_ = ::open(path.c_str(), flags, 0644);
  if (fd_ < 0)
    throw std::runtime_error(path + ": cannot open the journal: " +
                             std::error_code(errno, std::generic_category()).message());
  if (!resume) writeLine(header.dump());
}

MonteCarloJournal::~MonteCarloJournal() {
  if (fd_ >= 0) ::close(fd_);
}

void MonteCarloJournal::append(const MonteCarloRecord& record) {
  writeLine(ordered_json(record).dump());
}

void MonteCarloJournal::writeLine(const std::string& text) {
  // One write(2) per line with O_APPEND: a kill leaves whole lines and at most one cut
  // short at the end, which readMonteCarloJournal drops.
  const std::string line = text + "\n";
  std::size_t off = 0;
  while (off < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + off, line.size() - off);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      throw std::runtime_error(path_ + ": cannot write the journal: " +
                               std::error_code(errno, std::generic_category()).message());
    off += static_cast<std::size_t>(n);
  }
}

}  // namespace uuvtrack::sim
