#include "propopt/studies/search/search_write.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "propopt/common/number_text.hpp"
#include "propopt/plot/plot.hpp"
#include "propopt/runtime/atomic_output.hpp"

namespace propopt {
namespace {

using propopt_common::csv_number;
using propopt_common::decimals;
using propopt_common::significant;
using propopt_common::signed_decimals;

// A fraction as a percentage of search.md, one decimal (empty when there is none, as in search.csv).
std::string pct(double fraction) { return csv_number(100.0 * fraction, decimals(1)); }

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : (c == '\n' ? std::string(" ") : std::string(1, c));
  return q + "\"";
}

// A Markdown table cell: no '|' or line break inside.
std::string cell(std::string s) {
  for (char& c : s)
    if (c == '|' || c == '\n') c = c == '|' ? '/' : ' ';
  return s;
}

// "max C_T" -> "max_CT": a column name without blanks.
std::string column_word(const std::string& objective) {
  std::string w;
  for (char c : objective) {
    if (c == ' ') w += '_';
    else if (c != '_') w += c;
  }
  return w;
}

std::string fitted_text(const CombinationRecord& r) {
  std::string s;
  for (const auto& [key, value] : r.fitted) s += (s.empty() ? "" : "; ") + key + "=" + csv_number(value, significant(6));
  return s.empty() ? "nothing" : s;
}

std::string tally_text(const Tally& t) { return std::to_string(t.within) + "/" + std::to_string(t.total); }

std::string number_name(const ScoredNumber& n) { return "Table " + n.table + " " + n.objective + " " + n.quantity; }

std::string tables_text(const std::vector<std::string>& tables) {
  std::string s;
  for (const auto& t : tables) s += (s.empty() ? "" : "+") + t;
  return s;
}

// "Table 2", "Tables 1+3": the tables a held-out choice was made on, or scored on.
std::string tables_name(const std::vector<std::string>& tables) {
  return (tables.size() == 1 ? "Table " : "Tables ") + tables_text(tables);
}

// The optimizations of the space's tables as the records hold them: (table, objective, angles).
struct Optimization {
  std::string table, objective;
  int angles = 0;
};
std::vector<Optimization> optimizations(const SearchReport& r) {
  std::vector<Optimization> out;
  for (const std::string table : {"1", "2", "3"}) {
    if (std::find(r.space->tables.begin(), r.space->tables.end(), table) == r.space->tables.end()) continue;
    for (const std::string objective : {"max C_T", "min C_P", "max eta"}) {
      const PaperRow& row = r.paper->optimization(table, objective);
      out.push_back({table, objective, row.theta2_deg ? 2 : (row.theta1_deg ? 1 : 0)});
    }
  }
  return out;
}

const CombinationScore& score_of(const SearchReport& r, std::size_t i) { return r.analysis->scores[i]; }
Tally total_of(const SearchReport& r, std::size_t i, ScoreKind kind) {
  return r.analysis->tallies[0][i].over(r.space->tables, true, kind);
}

}  // namespace

std::string search_csv(const SearchReport& r) {
  const auto opts = optimizations(r);
  std::string s =
      "combination,settings,fitted,fit_residual,scored_within_tolerance,value_equivalent_within,scored_total,status,"
      "value_equivalent_total";
  // Per table: within / scored of both scores (the held-out selection's parts).
  for (const auto& t : r.space->tables)
    s += ",table" + t + "_within,table" + t + "_scored,table" + t + "_value_equivalent,table" + t + "_value_scored";
  for (const auto& o : opts) {
    const std::string p = "table" + o.table + "_" + column_word(o.objective) + "_";
    for (int a = 1; a <= o.angles; ++a) s += "," + p + "theta" + std::to_string(a) + "_deg";
    s += "," + p + "optimum," + p + "initial," + p + "at_published";
  }
  s += "\n";
  for (std::size_t i = 0; i < r.records->size(); ++i) {
    const CombinationRecord& c = (*r.records)[i];
    const bool ok = c.ok();
    const Tally w = ok ? total_of(r, i, ScoreKind::within_tolerance) : Tally{};
    const Tally v = ok ? total_of(r, i, ScoreKind::value_equivalent) : Tally{};
    s += std::to_string(c.index) + "," + csv_field(c.settings) + "," + csv_field(fitted_text(c)) + "," +
         csv_number(c.fit_residual) + "," + (ok ? std::to_string(w.within) : "") + "," + (ok ? std::to_string(v.within) : "") +
         "," + (ok ? std::to_string(w.total) : "") + "," + csv_field(c.status) + "," +
         (ok ? std::to_string(v.total) : "");
    for (const auto& t : r.space->tables) {
      const TableTallies& tt = r.analysis->tallies[0][i];
      const Tally tw = tt.over({t}, true, ScoreKind::within_tolerance), tv = tt.over({t}, true, ScoreKind::value_equivalent);
      for (int n : {tw.within, tw.total, tv.within, tv.total}) s += "," + (ok ? std::to_string(n) : "");
    }
    for (std::size_t k = 0; k < opts.size(); ++k) {
      const RunRecord* run = ok && k < c.runs.size() ? &c.runs[k] : nullptr;
      for (int a = 0; a < opts[k].angles; ++a)
        s += "," + (run && static_cast<std::size_t>(a) < run->theta_deg.size() ? csv_number(run->theta_deg[static_cast<std::size_t>(a)]) : "");
      s += "," + (run ? csv_number(run->optimum) : "") + "," + (run ? csv_number(run->initial) : "") + "," +
           (run ? csv_number(run->at_published) : "");
    }
    s += "\n";
  }
  return s;
}

namespace {

void md_space(std::string& md, const SearchReport& r) {
  const SearchSpace& sp = *r.space;
  md += "Space `" + r.space_file + "`: " + std::to_string(sp.size()) + " combinations (row-major in the settings as written), tables " +
        tables_text(sp.tables) + ".\n\n";
  for (const auto& a : sp.axes) {
    std::string levels;
    for (const auto& l : a.levels) levels += (levels.empty() ? "" : ", ") + setting_text(l);
    md += "- `" + cell(a.key) + "`: " + cell(levels) + "\n";
  }
  for (std::size_t i = 0; i < sp.fit.size(); ++i) {
    std::string keys;
    for (const auto& p : sp.fit[i].parameters) keys += (keys.empty() ? "" : ", ") + p.key;
    md += "- fit stage " + std::to_string(i + 1) + ": " + keys + " to `" + to_string(sp.fit[i].target) + "`\n";
  }
  const NullSettings& n = r.settings->null;
  md += "\nChance baseline: " + std::to_string(n.draws) + " random papers (seed " + std::to_string(n.seed) +
        "; angles uniform on [-90, 90) deg, values x (1 + U(-" + csv_number(n.value_spread, significant(6)) + ", " +
        csv_number(n.value_spread, significant(6)) + "))).\n\n";
}

void md_best(std::string& md, const SearchReport& r) {
  md += "## The ten best\n\nBy the share of scored numbers within tolerance (+-3 deg / +-3 %), then the value-equivalent "
        "optima. The best of many is chosen on the numbers it is scored on: see the next section before reading "
        "anything into it.\n\n| rank | combination | settings | fitted | within tolerance | value-equivalent |\n"
        "|---|---|---|---|---|---|\n";
  const auto& ranking = r.analysis->ranking;
  for (std::size_t k = 0; k < std::min<std::size_t>(10, ranking.size()); ++k) {
    const std::size_t i = ranking[k];
    const CombinationRecord& c = (*r.records)[i];
    md += "| " + std::to_string(k + 1) + " | " + std::to_string(c.index) + " | " + cell(c.settings) + " | " +
          cell(fitted_text(c)) + " | " + tally_text(total_of(r, i, ScoreKind::within_tolerance)) + " | " +
          tally_text(total_of(r, i, ScoreKind::value_equivalent)) + " |\n";
  }
  md += "\n";
}

std::string spread_text(const std::vector<double>& f) {
  if (f.empty()) return "none";
  std::vector<double> s = f;
  std::sort(s.begin(), s.end());
  double mean = 0.0;
  for (double x : s) mean += x / static_cast<double>(s.size());
  return "median " + pct(s[s.size() / 2]) + " %, max " + pct(s.back()) + " %, mean " + pct(mean) + " %";
}

void md_chance(std::string& md, const SearchReport& r) {
  const SearchAnalysis& a = *r.analysis;
  md += "## Chance and held-out selection\n\nThe best score against the paper beside the best score each random paper "
        "gives (the null distribution of the best):\n\n| score | best combination | its score | null best (per draw) |\n"
        "|---|---|---|---|\n";
  for (const auto& nb : a.null_best)
    md += "| " + std::string(to_string(nb.kind)) + " | " + std::to_string(nb.best) + " | " + tally_text(nb.real) + " (" +
          pct(nb.real.fraction()) + " %) | " + spread_text(nb.draw_best) + " |\n";
  if (a.held_out.empty()) {
    md += "\nHeld-out selection needs two tables or more in the space: not done.\n\n";
    return;
  }
  md += "\nChosen on one table, scored on the others (numbers it was neither fitted to nor chosen on), and with three "
        "tables the reverse, chosen on two and scored on the third; against the same "
        "procedure on the random papers, and beside every combination's held-out score (does choosing on one table "
        "pick a combination better than the others on the rest?):\n\n| score | chosen on | combination | on the choice | "
        "held out | null held out | beats the null | all combinations held out | better held out |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& h : a.held_out)
    md += "| " + std::string(to_string(h.kind)) + " | " + tables_name(h.chosen_on) + " | " + std::to_string(h.chosen) + " | " +
          tally_text(h.on_choice) + " | " + tables_name(h.scored_on) + ": " + tally_text(h.held_out) + " (" +
          pct(h.held_out.fraction()) + " %) | " + spread_text(h.null_held_out) + " | " + (h.beats_null ? "yes" : "no") +
          " | " + spread_text(h.all_held_out) + " | " + std::to_string(h.rank_held_out) + " of " +
          std::to_string(h.all_held_out.size()) + " |\n";
  md += "\nThe random papers' angles and values are spread far wider than the paper's, so beating them says the model "
        "is closer to the paper than uninformed numbers are; whether the *choice* of settings matters is the last two "
        "columns: a chosen combination no better held out than the typical one was picked by chance.\n\n";
}

std::string fits_text(const SearchSpace& sp) {
  std::string s;
  for (const auto& f : sp.fit) s += (s.empty() ? "" : " then ") + std::string(to_string(f.target));
  return s.empty() ? "without fits" : "with this space's fits " + s;
}

bool figure5_band_fits(const SearchSpace& sp) {
  return sp.fit.size() == 2 && sp.fit[0].target == SearchTarget::metal && sp.fit[1].target == SearchTarget::figure5_band;
}

// Every held-out choice against the case's own combination on the same held-out numbers.
void md_reference(std::string& md, const SearchReport& r) {
  const SearchAnalysis& a = *r.analysis;
  if (a.held_out.empty()) return;
  md += "## Held out, against the case's own settings\n\n";
  if (!a.reference) {
    md += "The space has no combination (that ran to a score) at the case's own value of every setting: no reference "
          "to compare the held-out choices with.\n\n";
    return;
  }
  const std::size_t ref = *a.reference;
  md += "The reference is combination " + std::to_string(ref) + " (" + cell((*r.records)[ref].settings) +
        "): the case as given, " + fits_text(*r.space) +
        (figure5_band_fits(*r.space) ? " (the variant `figure5_band` of `propopt reproduce`)" : "") +
        ". Each held-out choice against it on the same numbers: those of the held-out tables that both scored (a row "
        "without a significant optimum in one is left out of both).\n\n| score | chosen on | combination | held out | "
        "reference held out | same numbers: chosen / reference | beats the reference | beats the null |\n"
        "|---|---|---|---|---|---|---|---|\n";
  for (const auto& h : a.held_out)
    md += "| " + std::string(to_string(h.kind)) + " | " + tables_name(h.chosen_on) + " | " + std::to_string(h.chosen) +
          " | " + tables_name(h.scored_on) + ": " + tally_text(h.held_out) + " | " + tally_text(h.reference_held_out) +
          " | " + std::to_string(h.chosen_within) + " / " + std::to_string(h.reference_within) + " of " +
          std::to_string(h.same_numbers) + " | " + (h.beats_reference ? "yes" : "no") + " | " +
          (h.beats_null ? "yes" : "no") + " |\n";
  md += "\n";
}

// The level means of one kind: mean fraction of the combinations at the level, minus the mean of the others.
struct Effect {
  std::string key, level;
  int count = 0;
  double mean[2] = {0, 0}, effect[2] = {0, 0};
};
std::vector<Effect> main_effects(const SearchReport& r) {
  std::vector<Effect> out;
  const auto& ok = r.analysis->ok;
  for (std::size_t ax = 0; ax < r.space->axes.size(); ++ax) {
    const SearchAxis& axis = r.space->axes[ax];
    for (const auto& level : axis.levels) {
      Effect e{axis.key, setting_text(level), 0, {0, 0}, {0, 0}};
      double others[2] = {0, 0};
      int n_others = 0;
      for (std::size_t i : ok) {
        const bool at = r.space->combination((*r.records)[i].index)[ax].value == level;
        for (int k = 0; k < 2; ++k) (at ? e.mean[k] : others[k]) += total_of(r, i, static_cast<ScoreKind>(k)).fraction();
        at ? ++e.count : ++n_others;
      }
      for (int k = 0; k < 2; ++k) {
        e.mean[k] = e.count ? e.mean[k] / e.count : std::nan("");
        e.effect[k] = e.count && n_others ? e.mean[k] - others[k] / n_others : std::nan("");
      }
      out.push_back(e);
    }
  }
  return out;
}

void md_effects(std::string& md, const std::vector<Effect>& effects) {
  md += "## Main effects\n\nPer setting level: the mean share of its combinations' scored numbers within tolerance (and of "
        "value-equivalent optima), and the difference from the mean of the combinations at the setting's other levels "
        "(percentage points). `main_effects.png` draws the first.\n\n| setting | level | combinations | within tolerance "
        "| effect (pp) | value-equivalent | effect (pp) |\n|---|---|---|---|---|---|---|\n";
  for (const auto& e : effects)
    md += "| " + cell(e.key) + " | " + cell(e.level) + " | " + std::to_string(e.count) + " | " + pct(e.mean[0]) + " % | " +
          csv_number(100.0 * e.effect[0], signed_decimals(1)) + " | " + pct(e.mean[1]) + " % | " + csv_number(100.0 * e.effect[1], signed_decimals(1)) + " |\n";
  md += "\n";
}

// Published numbers (scored somewhere) that no combination reaches; pairs reached only separately.
struct Reach {
  std::vector<std::string> never, reached;
  std::vector<std::pair<std::string, std::string>> apart;
  std::size_t apart_total = 0;
};
Reach reach(const SearchReport& r) {
  Reach out;
  std::map<std::string, std::set<std::size_t>> hits;  // number -> combinations within tolerance
  std::vector<std::string> order;
  for (std::size_t i : r.analysis->ok)
    for (const auto& n : score_of(r, i).numbers) {
      if (!n.scored) continue;
      const std::string name = number_name(n);
      if (!hits.count(name)) order.push_back(name);
      if (n.within) hits[name].insert(i);
      else hits[name];
    }
  for (const auto& name : order) (hits[name].empty() ? out.never : out.reached).push_back(name);
  for (std::size_t a = 0; a < out.reached.size(); ++a)
    for (std::size_t b = a + 1; b < out.reached.size(); ++b) {
      const auto& ha = hits[out.reached[a]];
      const auto& hb = hits[out.reached[b]];
      const bool together = std::any_of(ha.begin(), ha.end(), [&](std::size_t i) { return hb.count(i) > 0; });
      if (together) continue;
      ++out.apart_total;
      if (out.apart.size() < 40) out.apart.push_back({out.reached[a], out.reached[b]});
    }
  return out;
}

void md_reach(std::string& md, const Reach& re) {
  md += "## Published numbers no combination reaches\n\n";
  if (re.never.empty()) md += "None: every scored number is within tolerance in at least one combination.\n";
  for (const auto& n : re.never) md += "- " + n + "\n";
  md += "\n## Pairs no single combination reaches together\n\n" + std::to_string(re.apart_total) + " pairs of the " +
        std::to_string(re.reached.size()) + " numbers some combination reaches are never reached by the same one" +
        (re.apart_total > re.apart.size() ? " (the first " + std::to_string(re.apart.size()) + ")" : "") +
        (re.apart_total ? ":\n\n" : ".\n");
  for (const auto& [a, b] : re.apart) md += "- " + a + " / " + b + "\n";
  md += "\n";
}

// The verdict's line on the held-out choices that beat both the random papers and the reference.
void md_beyond_reference(std::string& md, const SearchAnalysis& a) {
  if (!a.reference || a.held_out.empty()) return;
  std::string both;
  for (const auto& h : a.held_out)
    if (h.beats_null && h.beats_reference)
      both += (both.empty() ? "" : "; ") + std::string("combination ") + std::to_string(h.chosen) + " chosen on " +
              tables_name(h.chosen_on) + " (" + to_string(h.kind) + ": " + std::to_string(h.chosen_within) + " against " +
              std::to_string(h.reference_within) + " of the same " + std::to_string(h.same_numbers) + ")";
  md += both.empty() ? "- No held-out choice beats both the random papers and the reference (combination " +
                           std::to_string(*a.reference) + ", the case's own settings) on the numbers it was not chosen on.\n"
                     : "- Beyond chance and beyond the reference (combination " + std::to_string(*a.reference) +
                           ", the case's own settings) on the same held-out numbers: " + both + ".\n";
}

void md_verdict(std::string& md, const SearchReport& r, const Reach& re) {
  const SearchAnalysis& a = *r.analysis;
  md += "## What that says\n\n";
  std::size_t failed = r.records->size() - a.ok.size();
  md += "- " + std::to_string(a.ok.size()) + " of " + std::to_string(r.records->size()) + " combinations ran to a score" +
        (failed ? " (" + std::to_string(failed) + " failed: their status is in search.csv)" : "") + ".\n";
  bool any = false;
  for (const auto& h : a.held_out)
    if (h.beats_null) {
      any = true;
      md += "- Combination " + std::to_string(h.chosen) + " (" + cell((*r.records)[h.chosen].settings) + "), chosen on " +
            tables_name(h.chosen_on) + ", scores " + tally_text(h.held_out) + " " + to_string(h.kind) + " on " +
            tables_name(h.scored_on) + ", above every random paper's held-out score (" + spread_text(h.null_held_out) +
            "): it explains those numbers beyond chance, at the 1/(draws + 1) level; " +
            std::to_string(h.rank_held_out) + " of " + std::to_string(h.all_held_out.size()) +
            " combinations score better than it there (all combinations: " + spread_text(h.all_held_out) + ").\n";
    }
  md_beyond_reference(md, a);
  if (!any)
    md += std::string("- No combination explains the paper beyond chance: ") +
          (a.held_out.empty() ? "the space has one table, so nothing is held out"
                              : "no held-out score beats every random paper's held-out score") +
          ". The best scores above are what choosing the best of these combinations gives, not evidence for it.\n";
  if (!re.never.empty())
    md += "- " + std::to_string(re.never.size()) +
          " published numbers are reached by no combination: within these levels the model does not produce them, "
          "whatever the settings.\n";
  if (re.apart_total)
    md += "- " + std::to_string(re.apart_total) +
          " pairs are reached only by different combinations: within these levels the settings that reach one move the "
          "other away.\n";
  md += "\n";
}

void plot_distribution(const SearchReport& r, const std::filesystem::path& png, std::vector<std::string>& warnings) {
  std::map<int, int> counts;  // within-tolerance percent (rounded) -> combinations
  for (std::size_t i : r.analysis->ok)
    ++counts[static_cast<int>(std::lround(100.0 * total_of(r, i, ScoreKind::within_tolerance).fraction()))];
  if (counts.empty()) return;
  plot::LinePlot p;
  p.title = "Search: combinations by their share of scored numbers within tolerance";
  p.x_label = "scored numbers within +-3 deg / +-3 % (%)";
  p.y_label = "combinations";
  plot::Curve c{"combinations", {}, {}, "impulses lw 6", false, {}};
  for (const auto& [x, n] : counts) {
    c.x.push_back(x);
    c.y.push_back(n);
  }
  p.curves.push_back(c);
  p.x_padding = 0.05;
  p.y_min = 0.0;
  p.y_max = 1.05 * c.y[static_cast<std::size_t>(std::max_element(c.y.begin(), c.y.end()) - c.y.begin())];
  p.key = plot::KeyPlace::none;
  for (const auto& nb : r.analysis->null_best)
    if (nb.kind == ScoreKind::within_tolerance && !nb.draw_best.empty()) {
      const double m = *std::max_element(nb.draw_best.begin(), nb.draw_best.end());
      p.curves.push_back({"best of a random paper (max over draws)", {100.0 * m, 100.0 * m}, {0.0, p.y_max}, "lines dt 2", false, {}});
      p.key = plot::KeyPlace::below;
    }
  const plot::Result res = plot::render(p, png);
  if (res.failed()) warnings.push_back(png.filename().string() + ": " + res.message);
}

void plot_effects(const std::vector<Effect>& effects, const std::filesystem::path& png, std::vector<std::string>& warnings) {
  if (effects.empty()) return;
  plot::LinePlot p;
  p.title = "Search: main effect of each setting level (within-tolerance share)";
  p.x_label = "mean share at the level minus at the other levels (pp)";
  p.key = plot::KeyPlace::none;
  p.x_padding = 0.05;
  p.x_zero_line = true;
  p.y_min = 0.5;
  p.y_max = static_cast<double>(effects.size()) + 0.5;
  p.height = std::max(300, 120 + 30 * static_cast<int>(effects.size()));
  for (std::size_t i = 0; i < effects.size(); ++i) {
    const double y = static_cast<double>(effects.size() - i);
    const double e = std::isfinite(effects[i].effect[0]) ? 100.0 * effects[i].effect[0] : 0.0;
    const std::string label = effects[i].key + " = " + effects[i].level;
    p.curves.push_back({label, {std::min(e, 0.0), std::max(e, 0.0)}, {y, y}, "linespoints pt 7 ps 1.2", false, {}});
    p.y_tic_labels.push_back({y, label});
  }
  const plot::Result res = plot::render(p, png);
  if (res.failed()) warnings.push_back(png.filename().string() + ": " + res.message);
}

}  // namespace

std::string search_md(const SearchReport& r) {
  std::string md = "# propopt study search\n\n";
  md_space(md, r);
  md_best(md, r);
  md_chance(md, r);
  md_reference(md, r);
  const Reach re = reach(r);
  md_verdict(md, r, re);
  md_effects(md, main_effects(r));
  md_reach(md, re);
  return md;
}

std::vector<std::string> write_search(const SearchReport& r, const std::filesystem::path& out, bool figures) {
  OutputDir dir(out);
  dir.write("search.csv", search_csv(r));
  dir.write("search.md", search_md(r));
  std::vector<std::string> warnings;
  if (figures) {
    plot_distribution(r, out / "score_distribution.png", warnings);
    plot_effects(main_effects(r), out / "main_effects.png", warnings);
  }
  dir.commit();
  return warnings;
}

}  // namespace propopt
