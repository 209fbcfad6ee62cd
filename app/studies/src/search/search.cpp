#include "propopt/studies/search/search.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>

#include "propopt/base/errors.hpp"
#include "propopt/formats/input_file.hpp"
#include "propopt/runtime/atomic_output.hpp"
#include "propopt/studies/parallel.hpp"
#include "propopt/studies/search/search_journal.hpp"
#include "propopt/studies/search/search_reuse.hpp"
#include "propopt/studies/search/search_select.hpp"
#include "propopt/studies/search/search_write.hpp"

namespace propopt {
namespace {

using Clock = std::chrono::steady_clock;

void check(const SearchRunSettings& s, int threads) {
  if (s.landscape_points < 3 || s.landscape_points > 721)
    throw InputError("--grid must be in 3..721 points per axis (got " + std::to_string(s.landscape_points) + ")");
  if (s.line_points < 3 || s.line_points > 3601)
    throw InputError("--line must be in 3..3601 points (got " + std::to_string(s.line_points) + ")");
  if (s.null.draws < 0 || s.null.draws > 1000)
    throw InputError("--null-draws must be in 0..1000 (got " + std::to_string(s.null.draws) + ")");
  if (threads < 0) throw InputError("--threads must be >= 0 (0 = the hardware's)");
}

// Everything the records depend on: a journal of other inputs is not resumed.
std::string inputs_text(const std::string& space, const OptimizationCase& base, const std::string& paper,
                        const SearchRunSettings& s) {
  char opts[256];
  std::snprintf(opts, sizeof opts, "beta1=%.17g grid=%d line=%d restart=%d draws=%d seed=%llu spread=%.17g",
                s.table1_beta75_deg, s.landscape_points, s.line_points, s.restart_from_grid_best ? 1 : 0, s.null.draws,
                static_cast<unsigned long long>(s.null.seed), s.null.value_spread);
  return space + "\n" + written_case_json(base).dump() + "\n" + paper + "\n" + opts;
}

std::string duration_text(double seconds) {
  char buf[64];
  if (seconds < 120) std::snprintf(buf, sizeof buf, "%.0f s", seconds);
  else if (seconds < 7200) std::snprintf(buf, sizeof buf, "%.0f min", seconds / 60);
  else std::snprintf(buf, sizeof buf, "%.1f h", seconds / 3600);
  return buf;
}

// This rank's share of the missing combinations. Combinations with the same analysis key
// (search_reuse.hpp) go to one rank together, in order, so that they share their fits and analysis;
// the groups are dealt round-robin in the order of their first combination. Without shared keys
// (no optimization.* setting in the space) that is every size-th combination from the rank's own.
std::vector<std::size_t> share_of(const SearchSpace& space, const std::map<std::size_t, CombinationRecord>& done,
                                  const SearchRanks& r) {
  std::vector<std::string> order;
  std::map<std::string, std::vector<std::size_t>> groups;
  for (std::size_t k = 0; k < space.size(); ++k) {
    if (done.count(k)) continue;
    const std::string key = analysis_key(space.combination(k));
    auto& g = groups[key];
    if (g.empty()) order.push_back(key);
    g.push_back(k);
  }
  std::vector<std::size_t> mine;
  for (std::size_t j = static_cast<std::size_t>(r.rank); j < order.size(); j += static_cast<std::size_t>(r.size))
    for (std::size_t k : groups.at(order[j])) mine.push_back(k);
  return mine;
}

// The order the threads take a rank's share in: `threads` analysis keys at a time, one combination of
// each in turn, so that the threads start on different keys and a key's later combinations come when
// its first has filled the memo (the combinations of one key run one at a time: search_reuse.hpp);
// at most `threads` keys are held at once.
std::vector<std::size_t> thread_order(const std::vector<std::size_t>& grouped, const SearchSpace& space, int threads) {
  std::vector<std::vector<std::size_t>> groups;  // consecutive runs of one key
  std::string last;
  for (std::size_t k : grouped) {
    const std::string key = analysis_key(space.combination(k));
    if (groups.empty() || key != last) groups.emplace_back();
    groups.back().push_back(k);
    last = key;
  }
  std::vector<std::size_t> order;
  const std::size_t window = static_cast<std::size_t>(std::max(1, threads));
  for (std::size_t g0 = 0; g0 < groups.size(); g0 += window) {
    const std::size_t g1 = std::min(groups.size(), g0 + window);
    for (std::size_t m = 0;; ++m) {
      bool any = false;
      for (std::size_t g = g0; g < g1; ++g)
        if (m < groups[g].size()) {
          order.push_back(groups[g][m]);
          any = true;
        }
      if (!any) break;
    }
  }
  return order;
}

std::size_t compute_share(const std::vector<std::size_t>& grouped, const SearchSpace& space, const OptimizationCase& base,
                          const PaperTables& paper, const SearchSettings& s, const SearchRanks& ranks, JournalWriter& journal,
                          std::size_t before) {
  const int threads = worker_count(s.threads, grouped.size());
  const std::vector<std::size_t> mine = thread_order(grouped, space, threads);
  std::vector<std::string> keys;
  for (std::size_t k : mine) keys.push_back(analysis_key(space.combination(k)));
  SearchReuse reuse(keys);
  std::mutex progress_mutex;
  std::size_t finished = 0;
  const auto t0 = Clock::now();
  const std::string who = ranks.size > 1 ? "[rank " + std::to_string(ranks.rank) + "/" + std::to_string(ranks.size) + "] " : "";
  parallel_for(mine.size(), threads, [&](std::size_t j) {
    const CombinationRecord rec = run_combination(space, mine[j], base, paper, s.run, s.run.reuse ? &reuse : nullptr);
    journal.append(rec);
    std::lock_guard lock(progress_mutex);
    ++finished;
    if (!s.progress) return;
    const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
    const double left = elapsed / static_cast<double>(finished) * static_cast<double>(mine.size() - finished);
    s.progress(who + std::to_string(finished) + "/" + std::to_string(mine.size()) + " combinations of this rank (" +
               std::to_string(before) + " of " + std::to_string(space.size()) + " from the journal), combination " +
               std::to_string(mine[j]) + ": " + rec.status + "; " + duration_text(elapsed) + " so far, about " +
               duration_text(left) + " left");
  });
  return reuse.reused();
}

std::vector<CombinationRecord> all_records(const std::filesystem::path& journal, const std::string& fingerprint,
                                           std::size_t n) {
  std::map<std::size_t, CombinationRecord> done = read_journal(journal, fingerprint);
  std::vector<CombinationRecord> records;
  for (std::size_t k = 0; k < n; ++k) {
    auto it = done.find(k);
    if (it == done.end()) throw OutputError(journal.string() + ": combination " + std::to_string(k) + " is missing after the run");
    records.push_back(std::move(it->second));
  }
  return records;
}

}  // namespace

SearchOutcome run_search(const SearchSettings& s, const SearchRanks& ranks) {
  const auto t0 = Clock::now();
  check(s.run, s.threads);
  const std::string paper_text = read_input_file(s.paper_tables, "--paper-tables");
  const PaperTables paper = parse_paper_tables(paper_text);
  OptimizationCase base = load_optimization_case(s.case_source);
  const std::string space_text = read_input_file(s.space_file, "--space");
  const SearchSpace space = parse_search_space(space_text, base);
  const std::string fingerprint = fingerprint_of(inputs_text(space_text, base, paper_text, s.run));
  const std::filesystem::path journal = journal_folder(s.out);

  // Rank 0 holds --out for the whole run (a second search on it is refused at once); nothing
  // reaches it before the end.
  std::optional<OutputDir> out;
  if (ranks.rank == 0) out.emplace(s.out);
  std::error_code ec;
  if (!s.resume && std::filesystem::exists(journal, ec))
    throw InputError("--out: the journal " + journal.string() +
                     " of an earlier search exists: pass --resume to continue it (or to write DIR again from it), or "
                     "remove it to start again");
  const std::map<std::size_t, CombinationRecord> done = s.resume ? read_journal(journal, fingerprint)
                                                                 : std::map<std::size_t, CombinationRecord>{};
  ranks.barrier();  // every rank has read the journal before any appends to it

  SearchOutcome outcome;
  outcome.combinations = space.size();
  outcome.from_journal = done.size();
  const std::vector<std::size_t> mine = share_of(space, done, ranks);
  if (s.progress)
    s.progress((ranks.size > 1 ? "[rank " + std::to_string(ranks.rank) + "/" + std::to_string(ranks.size) + "] " : std::string()) +
               std::to_string(space.size()) + " combinations, " + std::to_string(done.size()) + " from the journal, " +
               std::to_string(mine.size()) + " to run here");
  {
    JournalWriter writer(journal, ranks.rank, fingerprint);
    outcome.reused = compute_share(mine, space, base, paper, s, ranks, writer, done.size());
  }
  outcome.computed = mine.size();
  ranks.barrier();  // every rank's records are in the journal

  if (ranks.rank == 0) {
    const std::vector<CombinationRecord> records = all_records(journal, fingerprint, space.size());
    const SearchAnalysis analysis = analyse_search(records, paper, space, s.run, case_combination(space, base));
    SearchReport report{s.space_file.filename().string(), &space, &s.run, &records, &analysis, &paper};
    outcome.plot_warnings = write_search(report, s.out, s.figures);
    out->commit();
    outcome.ok = analysis.ok.size();
    outcome.wrote = true;  // the journal stays: `--resume` on it writes DIR again without computing
  }
  outcome.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return outcome;
}

}  // namespace propopt
