#include "propopt/studies/search/search_select.hpp"

#include <algorithm>

#include "propopt/studies/search/search_null.hpp"

namespace propopt {
namespace {

int table_slot(const std::string& t) { return t == "1" ? 0 : (t == "2" ? 1 : 2); }

TableTallies tallies_of(const CombinationScore& s) {
  TableTallies t;
  for (const std::string table : {"1", "2", "3"})
    for (ScoreKind k : {ScoreKind::within_tolerance, ScoreKind::value_equivalent})
      t.by[table_slot(table)][static_cast<int>(k)] = tally(s, {table}, true, k == ScoreKind::value_equivalent);
  return t;
}

// a better than b: a larger fraction, then more within, then (by the caller's order) the lower index.
bool better(const Tally& a, const Tally& b) {
  if (a.fraction() != b.fraction()) return a.fraction() > b.fraction();
  return a.within > b.within;
}

// The position of the ok record best on `tables` (in) by `kind`, ties to the lower index.
std::size_t best_on(const std::vector<TableTallies>& t, const std::vector<std::size_t>& ok,
                    const std::vector<std::string>& tables, ScoreKind kind) {
  std::size_t best = ok.front();
  for (std::size_t i : ok)
    if (better(t[i].over(tables, true, kind), t[best].over(tables, true, kind))) best = i;
  return best;
}

// The held-out numbers (of a table not in h.chosen_on) that both the chosen combination and the
// reference scored, and how many of them each has within.
void compare_with_reference(HeldOut& h, const CombinationScore& chosen, const CombinationScore& reference) {
  const auto held = [&](const std::string& table) {
    return std::find(h.chosen_on.begin(), h.chosen_on.end(), table) == h.chosen_on.end();
  };
  if (h.kind == ScoreKind::within_tolerance) {
    for (const auto& a : chosen.numbers)
      for (const auto& b : reference.numbers)
        if (a.scored && b.scored && held(a.table) && a.table == b.table && a.objective == b.objective &&
            a.quantity == b.quantity) {
          ++h.same_numbers;
          h.chosen_within += a.within;
          h.reference_within += b.within;
        }
  } else {
    for (const auto& a : chosen.optima)
      for (const auto& b : reference.optima)
        if (a.scored && b.scored && held(a.table) && a.table == b.table && a.objective == b.objective) {
          ++h.same_numbers;
          h.chosen_within += a.within;
          h.reference_within += b.within;
        }
  }
  h.beats_reference = h.chosen_within > h.reference_within;
}

}  // namespace

const char* to_string(ScoreKind k) {
  return k == ScoreKind::within_tolerance ? "within tolerance (+-3 deg / +-3 %)" : "value-equivalent";
}

Tally TableTallies::over(const std::vector<std::string>& tables, bool in, ScoreKind kind) const {
  Tally sum;
  for (const std::string table : {"1", "2", "3"}) {
    if ((std::find(tables.begin(), tables.end(), table) != tables.end()) != in) continue;
    const Tally& t = by[table_slot(table)][static_cast<int>(kind)];
    sum.within += t.within;
    sum.total += t.total;
  }
  return sum;
}

namespace {

// The combination best on the numbers of `chosen` tables, scored on the space's other tables.
HeldOut held_out_split(const SearchAnalysis& a, ScoreKind kind, const std::vector<std::string>& chosen,
                       const std::vector<std::string>& all, int draws) {
  HeldOut h;
  h.kind = kind;
  h.chosen_on = chosen;
  for (const auto& t : all)
    if (std::find(chosen.begin(), chosen.end(), t) == chosen.end()) h.scored_on.push_back(t);
  h.chosen = best_on(a.tallies[0], a.ok, chosen, kind);
  h.on_choice = a.tallies[0][h.chosen].over(chosen, true, kind);
  h.held_out = a.tallies[0][h.chosen].over(chosen, false, kind);
  for (std::size_t i : a.ok) {
    const Tally t = a.tallies[0][i].over(chosen, false, kind);
    h.all_held_out.push_back(t.fraction());
    h.rank_held_out += t.fraction() > h.held_out.fraction();
  }
  double null_max = -1.0;
  for (int d = 0; d < draws; ++d) {
    const auto& t = a.tallies[static_cast<std::size_t>(d) + 1];
    const double f = t[best_on(t, a.ok, chosen, kind)].over(chosen, false, kind).fraction();
    h.null_held_out.push_back(f);
    null_max = std::max(null_max, f);
  }
  h.beats_null = draws > 0 && h.held_out.total > 0 && h.held_out.fraction() > null_max;
  if (a.reference) {
    h.reference_held_out = a.tallies[0][*a.reference].over(chosen, false, kind);
    compare_with_reference(h, a.scores[h.chosen], a.scores[*a.reference]);
  }
  return h;
}

}  // namespace

SearchAnalysis analyse_search(const std::vector<CombinationRecord>& records, const PaperTables& paper,
                              const SearchSpace& space, const SearchRunSettings& s,
                              std::optional<std::size_t> reference) {
  SearchAnalysis a;
  const auto determined = search_determined_numbers(space, paper, s.table1_beta75_deg);
  const int draws = s.null.draws;
  a.tallies.assign(static_cast<std::size_t>(draws) + 1, std::vector<TableTallies>(records.size()));
  a.scores.resize(records.size());
  for (std::size_t i = 0; i < records.size(); ++i) {
    if (!records[i].ok()) continue;
    a.ok.push_back(i);
    a.scores[i] = score_combination(records[i], paper, -1, determined);
    a.tallies[0][i] = tallies_of(a.scores[i]);
  }
  for (int d = 0; d < draws; ++d) {
    const PaperTables random = null_paper(paper, s.null, d);
    for (std::size_t i : a.ok)
      a.tallies[static_cast<std::size_t>(d) + 1][i] = tallies_of(score_combination(records[i], random, d, determined));
  }
  if (reference && *reference < records.size() && records[*reference].ok()) a.reference = reference;
  const std::vector<std::string> all = space.tables;
  a.ranking = a.ok;
  std::stable_sort(a.ranking.begin(), a.ranking.end(), [&](std::size_t x, std::size_t y) {
    const TableTallies& tx = a.tallies[0][x];
    const TableTallies& ty = a.tallies[0][y];
    const Tally wx = tx.over(all, true, ScoreKind::within_tolerance), wy = ty.over(all, true, ScoreKind::within_tolerance);
    if (better(wx, wy) || better(wy, wx)) return better(wx, wy);
    return better(tx.over(all, true, ScoreKind::value_equivalent), ty.over(all, true, ScoreKind::value_equivalent));
  });
  if (a.ok.empty()) return a;
  for (ScoreKind kind : {ScoreKind::within_tolerance, ScoreKind::value_equivalent}) {
    NullBest nb{kind, best_on(a.tallies[0], a.ok, all, kind), {}, {}};
    nb.real = a.tallies[0][nb.best].over(all, true, kind);
    for (int d = 0; d < draws; ++d) {
      const auto& t = a.tallies[static_cast<std::size_t>(d) + 1];
      nb.draw_best.push_back(t[best_on(t, a.ok, all, kind)].over(all, true, kind).fraction());
    }
    a.null_best.push_back(nb);
    if (all.size() < 2) continue;  // nothing to hold out
    for (const auto& table : all) a.held_out.push_back(held_out_split(a, kind, {table}, all, draws));
    if (all.size() < 3) continue;  // the reverse of one of two tables is the other
    for (const auto& table : all) {
      std::vector<std::string> others;
      for (const auto& t : all)
        if (t != table) others.push_back(t);
      a.held_out.push_back(held_out_split(a, kind, others, all, draws));
    }
  }
  return a;
}

}  // namespace propopt
