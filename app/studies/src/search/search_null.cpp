#include "propopt/studies/search/search_null.hpp"

namespace propopt {
namespace {

// SplitMix64 (Steele, Lea, Flood 2014): a full-period 64-bit generator, fully specified.
struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform on [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

}  // namespace

PaperTables null_paper(const PaperTables& paper, const NullSettings& s, int draw) {
  SplitMix64 rng{s.seed * 0x100000001B3ull + static_cast<std::uint64_t>(draw) + 1};
  PaperTables out = paper;
  for (auto& row : out.rows) {
    if (row.table != "1" && row.table != "2" && row.table != "3") continue;
    auto angle = [&](std::optional<double>& a) {
      if (a) a = -90.0 + 180.0 * rng.uniform();
    };
    auto value = [&](std::optional<double>& v) {
      if (v) *v *= 1.0 + s.value_spread * (2.0 * rng.uniform() - 1.0);
    };
    angle(row.theta1_deg);
    angle(row.theta2_deg);
    value(row.optimum);
    value(row.initial);
  }
  return out;
}

}  // namespace propopt
