// What combinations of a search share when their analysis is the same. A combination's settings
// that are not optimization.* keys (search_space.hpp: CONMIN's controls, the start, the angle unit,
// the objective scale) make the case its fit stages read (calibration.hpp and figure5_band.hpp read
// only the analysis case) and so its fitted case, its coupled analysis (the mesh, the load transfer,
// the metal blade's factored plate) and every coupled analysis of a ply stack at an operating point
// (evaluation_memo.hpp). Combinations with the same such settings (their analysis key) differ only
// in how CONMIN searches: the first of them runs the fits and builds the analysis and its memo; the
// others take the fitted values and the analysis as they are and find every landscape point, metal
// run and repeated laminate already analysed. Everything is deterministic, so a shared value is the
// bits a separate run gives: search.csv does not change, only the work (test
// StudySearchCli.SharedAnalysesWriteTheBytesOfSeparateOnes).
//
// What is not shared: the factored plates of combinations whose structure is the same but whose
// aerodynamics differ. With the chord and the thickness fitted per combination (every fitted space
// of reference/search/), no two such combinations have the same structure; without fits, one
// blade's landscapes alone factor 19 x 19 + 61 laminates, too many to keep between combinations
// (docs/search.md, "What combinations share").
#pragma once

#include <cstddef>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "propopt/coupling/aeroelastic.hpp"
#include "propopt/coupling/case_settings.hpp"
#include "propopt/studies/optimize/evaluation_memo.hpp"
#include "propopt/studies/search/search_run.hpp"

namespace propopt {

// "key=value; ..." of the settings that change the analysis (all but the optimization.* keys).
std::string analysis_key(const std::vector<CaseSetting>& settings);

// The fits and the analysis of one analysis key, built once (SearchReuse::acquire).
struct SharedAnalysis {
  std::exception_ptr fit_error;       // what the fit stages threw (a record's status), or null
  FitOutcome fit;                     // the first combination's: only the values and residuals are taken
  std::exception_ptr analysis_error;  // what building the analysis threw, or null
  std::unique_ptr<const CoupledAnalysis> analysis;  // null unless the fit converged and it was built
  EvaluationMemo memo;
  // The combinations of one key run their optimizations one at a time: a second one started beside
  // the first would analyse the same landscape points again before the first has stored them.
  std::mutex tables;
};

// The shared analyses of one process's combinations, each kept while a combination of its key is
// still to run or running (memory: the keys in flight, not the whole space). Thread-safe.
class SearchReuse {
 public:
  // The analysis key of every combination this process will run, once per combination.
  explicit SearchReuse(const std::vector<std::string>& keys);
  // The key's shared analysis, built by `build` by the first caller (the others wait for it).
  std::shared_ptr<SharedAnalysis> acquire(const std::string& key, const std::function<void(SharedAnalysis&)>& build);
  // One combination of the key has finished: the last one lets it go.
  void release(const std::string& key);
  // Combinations that found their key's fits and analysis already built.
  std::size_t reused() const;

 private:
  struct Entry {
    std::once_flag built;
    std::shared_ptr<SharedAnalysis> shared = std::make_shared<SharedAnalysis>();
    std::size_t pending = 0;
  };
  mutable std::mutex mutex_;
  std::map<std::string, std::shared_ptr<Entry>> entries_;
  std::size_t reused_ = 0;
};

}  // namespace propopt
