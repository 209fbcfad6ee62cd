// Blade form interpolation, the rigid rotation to the 0.75 R setting, and the blade elements.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "bem/propeller.hpp"
#include "propopt/common/number_text.hpp"

namespace bem {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

std::string field(std::size_t i, const char* name) {
  return "stations[" + std::to_string(i) + "]." + name;
}

// Linear interpolation of station member `m` at r/R; beyond the first/last station the end value
// is held (never extrapolated: a linear extrapolation of chord can turn negative).
template <class Member>
double interpolate(const std::vector<Station>& s, double x, Member m) {
  if (s.empty()) throw std::invalid_argument("stations must not be empty");
  if (x <= s.front().r_over_R) return s.front().*m;
  if (x >= s.back().r_over_R) return s.back().*m;
  const auto hi = std::upper_bound(s.begin(), s.end(), x,
                                   [](double v, const Station& st) { return v < st.r_over_R; });
  const auto lo = hi - 1;
  const double w = (x - lo->r_over_R) / (hi->r_over_R - lo->r_over_R);
  return (1.0 - w) * ((*lo).*m) + w * ((*hi).*m);
}

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

}  // namespace

double Propeller::chord_over_D(double x) const {
  return chord_scale * interpolate(stations, x, &Station::chord_over_D);
}
double Propeller::t_over_c(double x) const { return interpolate(stations, x, &Station::t_over_c); }

double Propeller::beta_rotation_deg() const {
  if (!beta75_deg) return 0.0;
  return *beta75_deg - interpolate(stations, 0.75, &Station::beta_deg);
}

double Propeller::beta_deg(double x) const {
  return interpolate(stations, x, &Station::beta_deg) + beta_rotation_deg() + datum_offset_deg;
}

void Propeller::validate() const {
  require(std::isfinite(diameter) && diameter > 0.0,
          "diameter must be > 0 m (got " + propopt_common::shown_number(diameter) + ")");
  require(blades >= 1 && blades <= 500, "blades must be in 1..500 (got " + propopt_common::shown_number(blades) + ")");
  require(std::isfinite(hub_radius_over_R) && hub_radius_over_R >= 0.0 && hub_radius_over_R < 0.95,
          "hub_radius_over_R must be in [0, 0.95) (got " + propopt_common::shown_number(hub_radius_over_R) + ")");
  require(stations.size() >= 2, "stations must have at least 2 entries (got " +
                                    std::to_string(stations.size()) + ")");
  for (std::size_t i = 0; i < stations.size(); ++i) {
    const Station& s = stations[i];
    require(std::isfinite(s.r_over_R) && s.r_over_R >= 0.0 && s.r_over_R <= 1.0,
            field(i, "r_over_R") + " must be in [0, 1] (got " + propopt_common::shown_number(s.r_over_R) + ")");
    if (i > 0)
      require(s.r_over_R > stations[i - 1].r_over_R,
              field(i, "r_over_R") + " must be greater than " + field(i - 1, "r_over_R") +
                  " (stations strictly increasing in r/R; got " + std::to_string(s.r_over_R) + ")");
    require(std::isfinite(s.chord_over_D) && s.chord_over_D > 0.0 && s.chord_over_D < 1.0,
            field(i, "chord_over_D") + " must be > 0 and < 1 (got " + propopt_common::shown_number(s.chord_over_D) + ")");
    require(std::isfinite(s.beta_deg) && s.beta_deg > -90.0 && s.beta_deg < 90.0,
            field(i, "beta_deg") + " must be in (-90, 90) (got " + propopt_common::shown_number(s.beta_deg) + ")");
    require(std::isfinite(s.t_over_c) && s.t_over_c > 0.0 && s.t_over_c < 1.0,
            field(i, "t_over_c") + " must be > 0 and < 1 (got " + propopt_common::shown_number(s.t_over_c) + ")");
  }
  // Stations need not reach the hub or the tip: beyond them the end values are held (the blade form
  // of many drawings starts outside the hub and ends at a rounded tip); see ASSUMPTIONS.md.
  require(std::isfinite(chord_scale) && chord_scale > 0.0 && chord_scale <= 10.0,
          "chord_scale must be in (0, 10] (got " + propopt_common::shown_number(chord_scale) + ")");
  require(std::isfinite(datum_offset_deg) && datum_offset_deg >= -15.0 && datum_offset_deg <= 15.0,
          "datum_offset_deg must be in [-15, 15] (got " + propopt_common::shown_number(datum_offset_deg) + ")");
  if (beta75_deg) {
    require(std::isfinite(*beta75_deg) && *beta75_deg > -90.0 && *beta75_deg < 90.0,
            "beta75_deg must be in (-90, 90) (got " + propopt_common::shown_number(*beta75_deg) + ")");
  }
  for (std::size_t i = 0; i < stations.size(); ++i) {
    const double b = stations[i].beta_deg + beta_rotation_deg() + datum_offset_deg;
    require(b > -90.0 && b < 90.0, field(i, "beta_deg") + " rotated to beta75_deg lies outside (-90, 90)");
  }
}

std::vector<BladeElement> blade_elements(const Propeller& propeller, int count) {
  if (count < 1 || count > 10000)
    throw std::invalid_argument("elements must be in 1..10000 (got " + propopt_common::shown_number(count) + ")");
  const double R = propeller.radius();
  const double r_hub = propeller.hub_radius_over_R * R;
  const double dr = (R - r_hub) / count;
  std::vector<BladeElement> out;
  out.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    BladeElement e{};
    e.r_inner = r_hub + i * dr;
    e.r_outer = (i + 1 == count) ? R : r_hub + (i + 1) * dr;
    e.r = 0.5 * (e.r_inner + e.r_outer);
    e.dr = e.r_outer - e.r_inner;
    const double x = e.r / R;
    e.chord = propeller.chord_over_D(x) * propeller.diameter;
    e.beta_rad = propeller.beta_deg(x) * kDegToRad;
    e.t_over_c = propeller.t_over_c(x);
    out.push_back(e);
  }
  return out;
}

}  // namespace bem
