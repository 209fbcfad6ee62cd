// The chance baseline of the search: the same search scored against published numbers replaced by
// random ones. Draw d replaces every Table 1-3 row's angles by angles uniform on [-90, 90) deg and
// its optimum and initial values by the published value times (1 + u), u uniform on
// [-spread, spread]; Fig. 5 is kept (it is only a fit target, never scored). The draws are only
// ever scored against, never fitted to (a fit reads the real paper). The generator is SplitMix64 on
// (seed, draw): the same draws on every machine and standard library.
#pragma once

#include <cstdint>

#include "propopt/case_formats/comparison_paper.hpp"

namespace propopt {

struct NullSettings {
  int draws = 10;              // --null-draws (0: no baseline)
  std::uint64_t seed = 1;      // --null-seed
  double value_spread = 0.25;  // the values' random factor is 1 + U(-spread, spread)
};

// Draw `draw` (0-based) of the random papers of `settings`.
PaperTables null_paper(const PaperTables& paper, const NullSettings& settings, int draw);

}  // namespace propopt
