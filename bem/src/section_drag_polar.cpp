// The drag-shape setting: a parabolic polar added to a section model's drag (section.hpp).
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "bem/section.hpp"
#include "propopt/common/number_text.hpp"

namespace bem {

DragPolarSection::DragPolarSection(std::shared_ptr<const SectionModel> inner, double k, double cl0)
    : inner_(std::move(inner)), k_(k), cl0_(cl0) {
  if (!inner_) throw std::invalid_argument("DragPolarSection needs a section model");
  if (!(std::isfinite(k_) && k_ >= 0.0))
    throw std::invalid_argument("cd_polar_k must be finite and >= 0 (got " + propopt_common::shown_number(k_) + ")");
  if (!std::isfinite(cl0_))
    throw std::invalid_argument("cd_polar_cl0 must be finite (got " + propopt_common::shown_number(cl0_) + ")");
}

SectionCoefficients DragPolarSection::evaluate(double alpha_rad, double t_over_c, double reynolds) const {
  SectionCoefficients c = inner_->evaluate(alpha_rad, t_over_c, reynolds);
  const double dcl = c.cl - cl0_;
  c.cd += k_ * dcl * dcl;
  return c;
}

}  // namespace bem
