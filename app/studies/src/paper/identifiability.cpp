#include "propopt/studies/paper/identifiability.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Dense>

namespace propopt {
namespace {

Eigen::MatrixXd as_matrix(const std::vector<std::vector<double>>& rows, std::size_t columns, const char* what) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(columns));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].size() != columns) throw std::invalid_argument(std::string(what) + ": a row has the wrong length");
    for (std::size_t k = 0; k < columns; ++k)
      m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = rows[i][k];
  }
  return m;
}

}  // namespace

IdentifiabilityResult analyse_identifiability(const IdentifiabilityInput& in) {
  const std::size_t n = in.parameters.size();
  if (n == 0 || in.residual_jacobian.empty()) throw std::invalid_argument("identifiability: no parameters or targets");
  if (in.effect_jacobian.size() != in.effects.size()) throw std::invalid_argument("identifiability: effects and rows differ");
  const Eigen::MatrixXd R = as_matrix(in.residual_jacobian, n, "residual_jacobian");
  const Eigen::MatrixXd E = as_matrix(in.effect_jacobian, n, "effect_jacobian");
  // Full V even when there are fewer targets than parameters (then the weakest singular value is 0).
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(R, Eigen::ComputeFullV);
  IdentifiabilityResult out;
  const Eigen::VectorXd s = svd.singularValues();
  for (Eigen::Index i = 0; i < s.size(); ++i) out.singular_values.push_back(s(i));
  while (out.singular_values.size() < n) out.singular_values.push_back(0.0);
  const Eigen::VectorXd v = svd.matrixV().col(static_cast<Eigen::Index>(n) - 1);
  for (Eigen::Index k = 0; k < v.size(); ++k) out.weakest_direction.push_back(v(k));
  const double s_min = out.singular_values.back();
  for (Eigen::Index e = 0; e < E.rows(); ++e) {
    const double along = std::abs(E.row(e).dot(v));
    out.effect_per_residual.push_back(s_min > 0.0 ? along / s_min : std::numeric_limits<double>::infinity());
    Eigen::Index best = 0;
    E.row(e).cwiseAbs().maxCoeff(&best);
    out.dominant_parameter.push_back(static_cast<int>(best));
  }
  return out;
}

}  // namespace propopt
