// CNMN04 (minimum of an interpolating polynomial) and CNMN07 (first zero of one). Both return
// EPS-1 on failure and write back the mode they ended in; ill-conditioned fits fall back to a
// lower order as the legacy code does.
#include <cmath>

#include "state.hpp"

namespace conmin::detail {

namespace {

enum class Fit { quadratic_slope = 1, quadratic3 = 2, cubic_slope = 3, cubic4 = 4 };

}  // namespace

double interpolate_minimum(int& mode, double eps, double x1, double y1, double slope, double x2,
                           double y2, double x3, double y3, double x4, double y4) {
  const double failure = eps - 1.;
  double x21 = x2 - x1;
  if (std::abs(x21) < 1.0e-20) return failure;
  const bool has_slope = mode % 2 == 1;  // NSLOP: modes 1 and 3 know the slope at x1
  auto fit = static_cast<Fit>(mode);
  for (;;) {
    switch (fit) {
      case Fit::quadratic_slope: {
        // Quadratic through (x1, y1) with slope, and (x2, y2).
        mode = 1;
        const double d = x1 - x2;
        if (std::abs(d) < 1.0e-20) return failure;
        const double aa = (slope + (y2 - y1) / d) / d;
        if (aa < 1.0e-20) return failure;
        const double bb = slope - 2. * aa * x1;
        double xbar = -.5 * bb / aa;
        if (xbar < eps) xbar = failure;
        return xbar;
      }
      case Fit::quadratic3: {
        mode = 2;
        x21 = x2 - x1;
        const double x31 = x3 - x1;
        const double x32 = x3 - x2;
        const double qq = x21 * x31 * x32;
        if (std::abs(qq) < 1.0e-20) return failure;
        const double aa = (y1 * x32 - y2 * x31 + y3 * x21) / qq;
        if (aa < 1.0e-20) {
          if (!has_slope) return failure;
          fit = Fit::quadratic_slope;
          continue;
        }
        const double bb = (y2 - y1) / x21 - aa * (x1 + x2);
        double xbar = -.5 * bb / aa;
        if (xbar < eps) xbar = failure;
        return xbar;
      }
      case Fit::cubic_slope: {
        mode = 3;
        x21 = x2 - x1;
        const double x31 = x3 - x1;
        const double x32 = x3 - x2;
        const double qq = x21 * x31 * x32;
        if (std::abs(qq) < 1.0e-20) return failure;
        const double x11 = x1 * x1;
        const double dnom = x2 * x2 * x31 - x11 * x32 - x3 * x3 * x21;
        if (std::abs(dnom) < 1.0e-20) {
          fit = Fit::quadratic3;
          continue;
        }
        const double aa =
            ((x31 * x31 * (y2 - y1) - x21 * x21 * (y3 - y1)) / (x31 * x21) - slope * x32) / dnom;
        if (std::abs(aa) < 1.0e-20) {
          fit = Fit::quadratic3;
          continue;
        }
        const double bb = ((y2 - y1) / x21 - slope - aa * (x2 * x2 + x1 * x2 - 2. * x11)) / x21;
        const double cc = slope - 3. * aa * x11 - 2. * bb * x1;
        double bac = bb * bb - 3. * aa * cc;
        if (bac < 0.) {
          fit = Fit::quadratic3;
          continue;
        }
        bac = std::sqrt(bac);
        double xbar = (bac - bb) / (3. * aa);
        if (xbar < eps) xbar = eps;
        return xbar;
      }
      case Fit::cubic4: {
        x21 = x2 - x1;
        const double x31 = x3 - x1;
        const double x41 = x4 - x1;
        const double x32 = x3 - x2;
        const double x42 = x4 - x2;
        const double x11 = x1 * x1;
        const double x22 = x2 * x2;
        const double x33 = x3 * x3;
        const double x44 = x4 * x4;
        const double x111 = x1 * x11;
        const double x222 = x2 * x22;
        const double q2 = x31 * x21 * x32;
        if (std::abs(q2) < 1.0e-30) return failure;
        const double q1 = x111 * x32 - x222 * x31 + x3 * x33 * x21;
        const double q4 = x111 * x42 - x222 * x41 + x4 * x44 * x21;
        const double q5 = x41 * x21 * x42;
        const double dnom = q2 * q4 - q1 * q5;
        if (std::abs(dnom) < 1.0e-30) {
          fit = has_slope ? Fit::cubic_slope : Fit::quadratic3;
          continue;
        }
        const double q3 = y3 * x21 - y2 * x31 + y1 * x32;
        const double q6 = y4 * x21 - y2 * x41 + y1 * x42;
        const double aa = (q2 * q6 - q3 * q5) / dnom;
        const double bb = (q3 - q1 * aa) / q2;
        const double cc = (y2 - y1 - aa * (x222 - x111)) / x21 - bb * (x1 + x2);
        double bac = bb * bb - 3. * aa * cc;
        if (std::abs(aa) < 1.0e-20 || bac < 0.) {
          fit = has_slope ? Fit::cubic_slope : Fit::quadratic3;
          continue;
        }
        bac = std::sqrt(bac);
        double xbar = (bac - bb) / (3. * aa);
        if (xbar < eps) xbar = failure;
        return xbar;
      }
    }
    return failure;
  }
}

double interpolate_zero(int& mode, double eps, double x1, double y1, double x2, double y2,
                        double x3, double y3) {
  const double failure = eps - 1.;
  const double x21 = x2 - x1;
  if (std::abs(x21) < 1.0e-20) return failure;
  bool fallback = false;  // JJ = 1: entered mode 1 from a failed mode-2 fit
  if (mode == 2) {
    fallback = true;
    const double x31 = x3 - x1;
    const double x32 = x3 - x2;
    const double qq = x21 * x31 * x32;
    if (std::abs(qq) < 1.0e-20) return failure;
    double aa = (y1 * x32 - y2 * x31 + y3 * x21) / qq;
    if (std::abs(aa) >= 1.0e-20) {
      const double bb = (y2 - y1) / x21 - aa * (x1 + x2);
      const double cc = y1 - x1 * (aa * x1 + bb);
      double bac = bb * bb - 4. * aa * cc;
      if (bac >= 0.) {
        // Roots h*(sqrt(D)-b) and -h*(sqrt(D)+b), h = 0.5/a, in exactly this form.
        bac = std::sqrt(bac);
        aa = .5 / aa;
        double xbar = aa * (bac - bb);
        const double xb2 = -aa * (bac + bb);
        if (xbar < eps) xbar = xb2;
        if (xb2 < xbar && xb2 > eps) xbar = xb2;
        if (xbar < eps) xbar = failure;
        return xbar;
      }
    }
  }
  // Mode 1: linear interpolation.
  mode = 1;
  const double yy = y1 * y2;
  if (fallback && !(yy < 0.)) {
    // Interpolate between x2 and x3.
    const double dy = y3 - y2;
    if (!(std::abs(dy) < 1.0e-20)) {
      double xbar = x2 + y2 * (x2 - x3) / dy;
      if (xbar < eps) xbar = failure;
      return xbar;
    }
  }
  const double dy = y2 - y1;
  if (std::abs(dy) < 1.0e-20) return failure;
  double xbar = x1 + y1 * (x1 - x2) / dy;
  if (xbar < eps) xbar = failure;
  return xbar;
}

}  // namespace conmin::detail
