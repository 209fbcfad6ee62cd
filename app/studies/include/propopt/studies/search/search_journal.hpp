// The journal of a search: every finished combination is appended, as one line of JSON, to a file
// of its rank in the folder <DIR>.journal beside --out (outside --out, whose files appear all at
// once at the end: a kill before then leaves --out as it was and the journal as far as it got).
// `--resume` reads every rank's file (any number of ranks, any earlier run with the same inputs),
// recomputes only the combinations missing, and the outputs are written from the records read back,
// so a resumed search writes the bytes of an uninterrupted one. The first line of each file is a
// header with the fingerprint of the inputs (space, case, paper, options): a journal of other
// inputs is refused. A line cut short by a kill is ignored (its combination is run again). The
// journal stays after the end: `--resume` on a complete one writes DIR again without computing.
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <mutex>
#include <string>

#include <nlohmann/json.hpp>

#include "propopt/studies/search/search_run.hpp"

namespace propopt {

nlohmann::json record_json(const CombinationRecord& r);
CombinationRecord record_from_json(const nlohmann::json& j);  // throws nlohmann::json::exception

// FNV-1a 64 of a text, as 16 hex digits (the same on every machine).
std::string fingerprint_of(const std::string& text);

// <DIR>.journal, beside DIR.
std::filesystem::path journal_folder(const std::filesystem::path& out);

// Every record of the journal's files (by combination; a combination in two files: the first read).
// InputError when a file's header names other inputs. An absent folder: no records.
std::map<std::size_t, CombinationRecord> read_journal(const std::filesystem::path& folder, const std::string& fingerprint);

// Appends to <folder>/rank-<rank>.jsonl (created with its header), one durable line per record;
// thread-safe. OutputError naming the file on an I/O failure.
class JournalWriter {
 public:
  JournalWriter(const std::filesystem::path& folder, int rank, const std::string& fingerprint);
  ~JournalWriter();
  JournalWriter(const JournalWriter&) = delete;
  JournalWriter& operator=(const JournalWriter&) = delete;
  void append(const CombinationRecord& r);

 private:
  void write_line(const std::string& line);
  std::filesystem::path path_;
  int fd_ = -1;
  std::mutex mutex_;
};

}  // namespace propopt
