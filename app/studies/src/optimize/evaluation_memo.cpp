// Stored coefficients of a variant's analyses (evaluation_memo.hpp).
#include "propopt/studies/optimize/evaluation_memo.hpp"

#include <bit>

namespace propopt {

EvaluationMemo::Key EvaluationMemo::key_of(std::span<const double> plies_deg, const OperatingCondition& op) {
  Key k;
  k.reserve(plies_deg.size() + 2);
  k.push_back(std::bit_cast<std::uint64_t>(op.J));
  k.push_back(std::bit_cast<std::uint64_t>(op.beta75_deg));
  for (const double a : plies_deg) k.push_back(std::bit_cast<std::uint64_t>(a));
  return k;
}

std::optional<PropellerCoefficients> EvaluationMemo::find(std::span<const double> plies_deg,
                                                          const OperatingCondition& op) const {
  const Key k = key_of(plies_deg, op);
  const std::lock_guard lock(mutex_);
  const auto it = values_.find(k);
  if (it == values_.end()) return std::nullopt;
  ++hits_;
  return it->second;
}

void EvaluationMemo::store(std::span<const double> plies_deg, const OperatingCondition& op,
                           const PropellerCoefficients& c) {
  Key k = key_of(plies_deg, op);
  const std::lock_guard lock(mutex_);
  values_.emplace(std::move(k), c);
}

std::size_t EvaluationMemo::hits() const {
  const std::lock_guard lock(mutex_);
  return hits_;
}

}  // namespace propopt
