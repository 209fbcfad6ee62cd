#include "propopt/studies/search/search_journal.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "propopt/base/errors.hpp"
#include "propopt/formats/json_numbers.hpp"

namespace propopt {
namespace {

using nlohmann::json;

constexpr const char* kJournalName = "propopt study search journal";

// JSON has no NaN: a number not computed is null (number_or_null of json_numbers.hpp; nlohmann
// writes every finite double so that it reads back to the same bits).
double number_of(const json& j) { return j.is_null() ? std::nan("") : j.get<double>(); }

std::vector<double> numbers_of(const json& j) {
  std::vector<double> v;
  for (const auto& x : j) v.push_back(number_of(x));
  return v;
}

json run_json(const RunRecord& r) {
  return {{"table", r.table},       {"objective", r.objective},         {"theta_deg", numbers(r.theta_deg)},
          {"optimum", number_or_null(r.optimum)}, {"initial", number_or_null(r.initial)}, {"best", number_or_null(r.best)},
          {"threshold", number_or_null(r.threshold)}, {"significant", r.significant},
          {"at_published", number_or_null(r.at_published)}, {"at_draws", numbers(r.at_draws)}};
}

RunRecord run_from_json(const json& j) {
  RunRecord r;
  r.table = j.at("table").get<std::string>();
  r.objective = j.at("objective").get<std::string>();
  r.theta_deg = numbers_of(j.at("theta_deg"));
  r.optimum = number_of(j.at("optimum"));
  r.initial = number_of(j.at("initial"));
  r.best = number_of(j.at("best"));
  r.threshold = number_of(j.at("threshold"));
  r.significant = j.at("significant").get<bool>();
  r.at_published = number_of(j.at("at_published"));
  r.at_draws = numbers_of(j.at("at_draws"));
  return r;
}

json header_json(const std::string& fingerprint) { return {{"journal", kJournalName}, {"fingerprint", fingerprint}}; }

void read_file(const std::filesystem::path& file, const std::string& fingerprint,
               std::map<std::size_t, CombinationRecord>& records) {
  std::ifstream in(file);
  std::string line;
  if (!std::getline(in, line) || in.eof()) return;  // killed before its header was complete: nothing in it
  json header = json::parse(line, nullptr, false);
  if (header.is_discarded() || header.value("journal", "") != kJournalName)
    throw InputError("--resume: " + file.string() + " is not a journal of propopt study search");
  if (header.value("fingerprint", "") != fingerprint)
    throw InputError("--resume: " + file.string() +
                     " is the journal of another search (space, case, paper tables or options differ); remove " +
                     file.parent_path().string() + " to start again");
  while (std::getline(in, line)) {
    const json j = json::parse(line, nullptr, false);
    if (j.is_discarded()) continue;  // a line cut short by a kill
    try {
      CombinationRecord r = record_from_json(j);
      records.emplace(r.index, std::move(r));
    } catch (const json::exception&) {
      continue;
    }
  }
}

bool has_complete_line(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  return std::getline(in, line) && !in.eof();
}

}  // namespace

json record_json(const CombinationRecord& r) {
  json fitted = json::array();
  for (const auto& [key, value] : r.fitted) fitted.push_back({{"key", key}, {"value", number_or_null(value)}});
  json runs = json::array();
  for (const auto& run : r.runs) runs.push_back(run_json(run));
  return {{"combination", r.index}, {"settings", r.settings}, {"fitted", fitted},
          {"fit_residual", number_or_null(r.fit_residual)}, {"status", r.status}, {"runs", runs}};
}

CombinationRecord record_from_json(const json& j) {
  CombinationRecord r;
  r.index = j.at("combination").get<std::size_t>();
  r.settings = j.at("settings").get<std::string>();
  for (const auto& f : j.at("fitted")) r.fitted.emplace_back(f.at("key").get<std::string>(), number_of(f.at("value")));
  r.fit_residual = number_of(j.at("fit_residual"));
  r.status = j.at("status").get<std::string>();
  for (const auto& run : j.at("runs")) r.runs.push_back(run_from_json(run));
  return r;
}

std::string fingerprint_of(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::filesystem::path journal_folder(const std::filesystem::path& out) {
  std::filesystem::path p = out;
  if (!p.has_filename()) p = p.parent_path();  // "DIR/" -> "DIR"
  return p.parent_path() / (p.filename().string() + ".journal");
}

std::map<std::size_t, CombinationRecord> read_journal(const std::filesystem::path& folder, const std::string& fingerprint) {
  std::map<std::size_t, CombinationRecord> records;
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) return records;
  std::vector<std::filesystem::path> files;
  // An unreadable journal folder is the output's trouble (exit 4), not an internal error.
  std::filesystem::directory_iterator it(folder, ec), end;
  for (; !ec && it != end; it.increment(ec))
    if (it->path().extension() == ".jsonl") files.push_back(it->path());
  if (ec) throw OutputError(folder.string() + ": cannot read the journal folder: " + ec.message());
  std::sort(files.begin(), files.end());  // the same reading order on every rank
  for (const auto& f : files) read_file(f, fingerprint, records);
  return records;
}

JournalWriter::JournalWriter(const std::filesystem::path& folder, int rank, const std::string& fingerprint)
    : path_(folder / ("rank-" + std::to_string(rank) + ".jsonl")) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) throw OutputError(folder.string() + ": cannot create the journal folder: " + ec.message());
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw OutputError(path_.string() + ": cannot open the journal: " + std::strerror(errno));
  const off_t size = ::lseek(fd_, 0, SEEK_END);
  if (size > 0 && !has_complete_line(path_) && ::ftruncate(fd_, 0) != 0)  // killed within its header
    throw OutputError(path_.string() + ": cannot reset the journal: " + std::strerror(errno));
  if (size == 0 || !has_complete_line(path_)) {
    write_line(header_json(fingerprint).dump());
    return;
  }
  // A line cut short by a kill has no end: end it, so that the next record starts a line of its own.
  char last = '\n';
  const int reader = ::open(path_.c_str(), O_RDONLY | O_CLOEXEC);
  if (reader >= 0) {
    if (::pread(reader, &last, 1, size - 1) != 1) last = '\n';
    ::close(reader);
  }
  if (last != '\n') write_line("");
}

JournalWriter::~JournalWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void JournalWriter::write_line(const std::string& text) {
  const std::string line = text + "\n";
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw OutputError(path_.string() + ": cannot append to the journal: " + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd_) != 0) throw OutputError(path_.string() + ": cannot sync the journal: " + std::strerror(errno));
}

void JournalWriter::append(const CombinationRecord& r) {
  std::lock_guard lock(mutex_);
  write_line(record_json(r).dump());
}

}  // namespace propopt
