// Tabulated section data: one block of (alpha, cl, cd, cm) per thickness ratio on a shared angle
// grid, interpolated linearly in alpha and then in t/c; a documented rule past the table's angles.
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>

#include "bem/section.hpp"
#include "propopt/common/number_text.hpp"

namespace bem {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr double kDegToRad = std::numbers::pi / 180.0;

std::string row_name(std::size_t i) { return "airfoil table row " + std::to_string(i + 1); }

// Index lo with grid[lo] <= x <= grid[lo+1] (x inside the grid) and the weight of grid[lo+1].
std::pair<std::size_t, double> bracket(const std::vector<double>& grid, double x) {
  const auto hi = std::upper_bound(grid.begin() + 1, grid.end() - 1, x);
  const auto lo = static_cast<std::size_t>(hi - grid.begin()) - 1;
  return {lo, (x - grid[lo]) / (grid[lo + 1] - grid[lo])};
}

SectionCoefficients mix(const SectionCoefficients& a, const SectionCoefficients& b, double w) {
  return {(1 - w) * a.cl + w * b.cl, (1 - w) * a.cd + w * b.cd, (1 - w) * a.cm + w * b.cm};
}

// Flat plate: normal force cd90 sin(alpha) at mid chord, so cm about c/4 = -cn/4.
SectionCoefficients flat_plate(double alpha_rad, double cd90) {
  const double s = std::sin(alpha_rad), c = std::cos(alpha_rad);
  return {cd90 * s * c, cd90 * s * s, -0.25 * cd90 * s};
}

}  // namespace

TabulatedSection::TabulatedSection(std::vector<Row> rows, TableSettings settings) : settings_(settings) {
  if (!(settings_.blend_deg > 0.0 && settings_.blend_deg <= 90.0))
    throw std::invalid_argument("blend_deg must be in (0, 90] (got " + propopt_common::shown_number(settings_.blend_deg) + ")");
  if (!(settings_.cd90 > 0.0 && settings_.cd90 <= 3.0))
    throw std::invalid_argument("cd90 must be in (0, 3] (got " + propopt_common::shown_number(settings_.cd90) + ")");
  if (rows.empty()) throw std::invalid_argument("airfoil table has no rows");
  std::map<double, std::vector<std::size_t>> blocks;  // t/c -> row indices in file order
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    if (!(std::isfinite(r.t_over_c) && std::isfinite(r.alpha_deg) && std::isfinite(r.cl) &&
          std::isfinite(r.cd) && std::isfinite(r.cm)))
      throw std::invalid_argument(row_name(i) + ": every value must be a finite number");
    if (!(r.t_over_c > 0.0 && r.t_over_c < 1.0))
      throw std::invalid_argument(row_name(i) + ": t_over_c must be in (0, 1) (got " + propopt_common::shown_number(r.t_over_c) + ")");
    if (!(r.alpha_deg >= -180.0 && r.alpha_deg <= 180.0))
      throw std::invalid_argument(row_name(i) + ": alpha_deg must be in [-180, 180] (got " + propopt_common::shown_number(r.alpha_deg) + ")");
    if (r.cd < 0.0) throw std::invalid_argument(row_name(i) + ": cd must be >= 0 (got " + propopt_common::shown_number(r.cd) + ")");
    blocks[r.t_over_c].push_back(i);
  }
  for (const auto& [tc, idx] : blocks) {
    if (idx.size() < 2)
      throw std::invalid_argument("airfoil table: t_over_c = " + std::to_string(tc) + " has fewer than 2 angles");
    for (std::size_t k = 1; k < idx.size(); ++k)
      if (!(rows[idx[k]].alpha_deg > rows[idx[k - 1]].alpha_deg))
        throw std::invalid_argument(row_name(idx[k]) + ": alpha_deg must increase within t_over_c = " +
                                    std::to_string(tc));
  }
  // The first block defines the angle grid; every other block must have exactly the same angles,
  // otherwise one has a gap the interpolation in t/c would silently bridge.
  const auto& first = blocks.begin()->second;
  for (std::size_t k : first) alpha_deg_.push_back(rows[k].alpha_deg);
  for (const auto& [tc, idx] : blocks) {
    thickness_.push_back(tc);
    if (idx.size() != alpha_deg_.size())
      throw std::invalid_argument("airfoil table has a gap: t_over_c = " + std::to_string(tc) + " has " +
                                  std::to_string(idx.size()) + " angles, t_over_c = " +
                                  std::to_string(blocks.begin()->first) + " has " + std::to_string(alpha_deg_.size()) +
                                  " (every thickness needs the same alpha_deg values)");
    for (std::size_t k = 0; k < idx.size(); ++k) {
      const Row& r = rows[idx[k]];
      if (std::abs(r.alpha_deg - alpha_deg_[k]) > 1e-9)
        throw std::invalid_argument("airfoil table has a gap: " + row_name(idx[k]) + " has alpha_deg = " +
                                    std::to_string(r.alpha_deg) + " where the other thicknesses have " +
                                    std::to_string(alpha_deg_[k]));
      cl_.push_back(r.cl);
      cd_.push_back(r.cd);
      cm_.push_back(r.cm);
    }
  }
}

SectionCoefficients TabulatedSection::at_block(std::size_t block, double alpha_deg) const {
  const std::size_t n = alpha_deg_.size();
  const std::size_t base = block * n;
  auto node = [&](std::size_t i) { return SectionCoefficients{cl_[base + i], cd_[base + i], cm_[base + i]}; };
  const double a_lo = alpha_deg_.front(), a_hi = alpha_deg_.back();
  if (alpha_deg >= a_lo && alpha_deg <= a_hi) {
    const auto [i, w] = bracket(alpha_deg_, alpha_deg);
    return mix(node(i), node(i + 1), w);
  }
  const bool above = alpha_deg > a_hi;
  const SectionCoefficients edge = node(above ? n - 1 : 0);
  if (settings_.beyond == BeyondTable::clip) return edge;
  // Flat-plate rule: linear blend from the table's end value to the flat plate over blend_deg.
  const double excess = above ? alpha_deg - a_hi : a_lo - alpha_deg;
  const double w = std::min(1.0, excess / settings_.blend_deg);
  return mix(edge, flat_plate(alpha_deg * kDegToRad, settings_.cd90), w);
}

SectionCoefficients TabulatedSection::evaluate(double alpha_rad, double t_over_c, double /*reynolds*/) const {
  const double alpha_deg = alpha_rad * kRadToDeg;
  if (thickness_.size() == 1 || t_over_c <= thickness_.front()) return at_block(0, alpha_deg);
  if (t_over_c >= thickness_.back()) return at_block(thickness_.size() - 1, alpha_deg);
  const auto [k, w] = bracket(thickness_, t_over_c);
  return mix(at_block(k, alpha_deg), at_block(k + 1, alpha_deg), w);
}

}  // namespace bem
