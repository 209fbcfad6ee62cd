// Model "linear": a lift line with a clipped maximum and a parabolic drag polar.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "bem/section.hpp"
#include "propopt/common/number_text.hpp"

namespace bem {
namespace {

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

}  // namespace

LinearSection::LinearSection(const Parameters& parameters) : p_(parameters) {
  require(std::isfinite(p_.cl_alpha_per_rad) && p_.cl_alpha_per_rad > 0.0 && p_.cl_alpha_per_rad < 20.0,
          "cl_alpha_per_rad must be in (0, 20) (got " + propopt_common::shown_number(p_.cl_alpha_per_rad) + ")");
  require(std::isfinite(p_.alpha0_rad) && std::abs(p_.alpha0_rad) < 0.5,
          "alpha0_deg must be in (-28.6, 28.6) deg (got " + propopt_common::shown_number(p_.alpha0_rad * 180.0 / 3.141592653589793) + ")");
  require(std::isfinite(p_.cl_max) && p_.cl_max > 0.0 && p_.cl_max < 5.0,
          "cl_max must be in (0, 5) (got " + propopt_common::shown_number(p_.cl_max) + ")");
  require(std::isfinite(p_.cl_min) && p_.cl_min < 0.0 && p_.cl_min > -5.0,
          "cl_min must be in (-5, 0) (got " + propopt_common::shown_number(p_.cl_min) + ")");
  require(std::isfinite(p_.cd0) && p_.cd0 >= 0.0 && p_.cd0 < 1.0,
          "cd0 must be in [0, 1) (got " + propopt_common::shown_number(p_.cd0) + ")");
  require(std::isfinite(p_.cd2) && p_.cd2 >= 0.0 && p_.cd2 < 10.0,
          "cd2 must be in [0, 10) (got " + propopt_common::shown_number(p_.cd2) + ")");
  require(std::isfinite(p_.cl_at_cd0) && std::abs(p_.cl_at_cd0) < 5.0,
          "cl_at_cd0 must be in (-5, 5) (got " + propopt_common::shown_number(p_.cl_at_cd0) + ")");
  require(std::isfinite(p_.cm) && std::abs(p_.cm) < 1.0, "cm must be in (-1, 1) (got " + propopt_common::shown_number(p_.cm) + ")");
}

SectionCoefficients LinearSection::evaluate(double alpha_rad, double /*t_over_c*/, double /*reynolds*/) const {
  // Thin-airfoil lift line, clipped at cl_max / cl_min (the stall rule of this model).
  const double cl = std::clamp(p_.cl_alpha_per_rad * (alpha_rad - p_.alpha0_rad), p_.cl_min, p_.cl_max);
  const double dcl = cl - p_.cl_at_cd0;
  return {cl, p_.cd0 + p_.cd2 * dcl * dcl, p_.cm};
}

}  // namespace bem

namespace bem {

DragScaledSection::DragScaledSection(std::shared_ptr<const SectionModel> inner, double cd_scale)
    : inner_(std::move(inner)), cd_scale_(cd_scale) {
  if (!inner_) throw std::invalid_argument("DragScaledSection needs a section model");
  if (!(std::isfinite(cd_scale_) && cd_scale_ > 0.0 && cd_scale_ < 100.0))
    throw std::invalid_argument("cd_scale must be in (0, 100) (got " + propopt_common::shown_number(cd_scale_) + ")");
}

SectionCoefficients DragScaledSection::evaluate(double alpha_rad, double t_over_c, double reynolds) const {
  SectionCoefficients c = inner_->evaluate(alpha_rad, t_over_c, reynolds);
  c.cd *= cd_scale_;
  return c;
}

}  // namespace bem
