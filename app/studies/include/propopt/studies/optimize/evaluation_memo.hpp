// The coupled analyses one reproduction variant has already run, by their exact inputs. A laminate
// analysed again at the same operating point (the three objectives' common first CONMIN steps, a
// restart from a grid point, the oracle's centre, the published angles) gets the stored
// coefficients instead of a second factorization and aeroelastic loop. The analysis is
// deterministic, so a stored value is the bits a new run gives: outputs do not change, only the
// work (about 4 % of `propopt reproduce`'s analyses repeat one before them).
#pragma once

#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <span>
#include <vector>

#include "propopt/coupling/aeroelastic.hpp"
#include "propopt/studies/sweep/landscape.hpp"

namespace propopt {

class EvaluationMemo {
 public:
  // The coefficients stored for this ply stack at this operating point, if any. Thread-safe.
  std::optional<PropellerCoefficients> find(std::span<const double> plies_deg, const OperatingCondition& op) const;
  // Stores a successful analysis (a failed one is not stored: it is run again, and fails again).
  void store(std::span<const double> plies_deg, const OperatingCondition& op, const PropellerCoefficients& c);

  std::size_t hits() const;

 private:
  // The bit patterns of J, beta75 and every ply angle: equal keys are equal inputs (-0 and +0, which
  // the analysis may tell apart through atan2 or a sign, are different keys).
  using Key = std::vector<std::uint64_t>;
  static Key key_of(std::span<const double> plies_deg, const OperatingCondition& op);

  mutable std::mutex mutex_;
  std::map<Key, PropellerCoefficients> values_;
  mutable std::size_t hits_ = 0;
};

}  // namespace propopt
