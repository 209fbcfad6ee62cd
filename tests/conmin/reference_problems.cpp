#include "reference_problems.hpp"

#include <cmath>
#include <stdexcept>

namespace conmin_test {

namespace {

using Span = std::span<const double>;
using Out = std::span<double>;

void rosen_suzuki(Span x, double& f, Out g) {
  const double x1 = x[0], x2 = x[1], x3 = x[2], x4 = x[3];
  f = x1 * x1 - 5 * x1 + x2 * x2 - 5 * x2 + 2 * x3 * x3 - 21 * x3 + x4 * x4 + 7 * x4 + 50;
  g[0] = x1 * x1 + x1 + x2 * x2 - x2 + x3 * x3 + x3 + x4 * x4 - x4 - 8;
  g[1] = x1 * x1 - x1 + 2 * x2 * x2 + x3 * x3 + 2 * x4 * x4 - x4 - 10;
  g[2] = 2 * x1 * x1 + 2 * x1 + x2 * x2 - x2 + x3 * x3 - x4 - 5;
}

void rosen_suzuki_gradient(Span x, Out df, Out dg, std::span<const int>) {
  const double x1 = x[0], x2 = x[1], x3 = x[2], x4 = x[3];
  df[0] = 2 * x1 - 5;
  df[1] = 2 * x2 - 5;
  df[2] = 4 * x3 - 21;
  df[3] = 2 * x4 + 7;
  if (dg.empty()) return;
  const double j[12] = {2 * x1 + 1, 2 * x2 - 1, 2 * x3 + 1, 2 * x4 - 1, 2 * x1 - 1, 4 * x2,
                        2 * x3,     4 * x4 - 1, 4 * x1 + 2, 2 * x2 - 1, 2 * x3,     -1.};
  for (int k = 0; k < 12; ++k) dg[static_cast<std::size_t>(k)] = j[k];
}

// 100*(b-a^2)^2 + (1-a)^2, with the squares formed first as Fortran's ** does.
double rosenbrock_pair(double a, double b) {
  const double t = b - a * a;
  return 100 * (t * t) + (1 - a) * (1 - a);
}

}  // namespace

ReferenceProblem reference_problem(const std::string& name) {
  ReferenceProblem r;
  auto& p = r.problem;
  if (name == "rosen_suzuki") {
    p.ndv = 4;
    p.ncon = 3;
    p.values = rosen_suzuki;
    p.gradient = rosen_suzuki_gradient;
    r.x0 = {1, 1, 1, 1};
  } else if (name == "tp37") {
    p.ndv = 3;
    p.ncon = 2;
    p.lower = {0, 0, 0};
    p.upper = {42, 42, 42};
    p.values = [](Span x, double& f, Out g) {
      f = -x[0] * x[1] * x[2];
      g[0] = x[0] + 2 * x[1] + 2 * x[2] - 72;
      g[1] = -x[0] - 2 * x[1] - 2 * x[2];
    };
    p.gradient = [](Span x, Out df, Out dg, std::span<const int>) {
      df[0] = -x[1] * x[2];
      df[1] = -x[0] * x[2];
      df[2] = -x[0] * x[1];
      if (dg.empty()) return;
      const double j[6] = {1, 2, 2, -1, -2, -2};
      for (int k = 0; k < 6; ++k) dg[static_cast<std::size_t>(k)] = j[k];
    };
    r.x0 = {10, 10, 10};
  } else if (name == "rosenbrock2d" || name == "extrosen10") {
    p.ndv = name == "rosenbrock2d" ? 2 : 10;
    p.values = [](Span x, double& f, Out) {
      f = 0;
      for (std::size_t i = 0; i + 1 < x.size(); i += 2) f += rosenbrock_pair(x[i], x[i + 1]);
    };
    p.gradient = [](Span x, Out df, Out, std::span<const int>) {
      for (std::size_t i = 0; i + 1 < x.size(); i += 2) {
        df[i] = -400 * x[i] * (x[i + 1] - x[i] * x[i]) - 2 * (1 - x[i]);
        df[i + 1] = 200 * (x[i + 1] - x[i] * x[i]);
      }
    };
    for (int i = 0; i < p.ndv; ++i) r.x0.push_back(i % 2 == 0 ? -1.2 : 1.0);
  } else if (name == "quad5") {
    // f = 0.5 x'Qx - b'x, Q tridiagonal with diagonal 2,4,6,8,10 and off-diagonal 1, b = 1..5.
    p.ndv = 5;
    p.values = [](Span x, double& f, Out) {
      // Summed term by term in the order of problem.json: 0.5*x_i*Q_ij*x_j over j, then -b_i*x_i.
      const double d[5] = {2, 4, 6, 8, 10};
      f = 0;
      for (std::size_t i = 0; i < 5; ++i) {
        if (i > 0) f = f + 0.5 * x[i] * 1 * x[i - 1];
        f = f + 0.5 * x[i] * d[i] * x[i];
        if (i < 4) f = f + 0.5 * x[i] * 1 * x[i + 1];
        f = f - static_cast<double>(i + 1) * x[i];
      }
    };
    p.gradient = [](Span x, Out df, Out, std::span<const int>) {
      const double d[5] = {2, 4, 6, 8, 10};
      for (std::size_t i = 0; i < 5; ++i) {
        double qx = d[i] * x[i];
        if (i > 0) qx += x[i - 1];
        if (i < 4) qx += x[i + 1];
        df[i] = -static_cast<double>(i + 1) + qx;
      }
    };
    r.x0 = {1, 1, 1, 1, 1};
  } else if (name == "hs21") {
    p.ndv = 2;
    p.ncon = 1;
    p.lower = {2, -50};
    p.upper = {50, 50};
    p.values = [](Span x, double& f, Out g) {
      f = 0.01 * x[0] * x[0] + x[1] * x[1] - 100;
      g[0] = 1 - x[0] + 0.1 * x[1];
    };
    p.gradient = [](Span x, Out df, Out dg, std::span<const int>) {
      df[0] = 0.02 * x[0];
      df[1] = 2 * x[1];
      if (!dg.empty()) {
        dg[0] = -1;
        dg[1] = 0.1;
      }
    };
    r.x0 = {-1, -1};
  } else if (name == "hs35") {
    p.ndv = 3;
    p.ncon = 1;
    p.lower = {0, 0, 0};
    p.upper = {1e10, 1e10, 1e10};
    p.values = [](Span x, double& f, Out g) {
      f = 9 - 8 * x[0] - 6 * x[1] - 4 * x[2] + 2 * x[0] * x[0] + 2 * x[1] * x[1] + x[2] * x[2] +
          2 * x[0] * x[1] + 2 * x[0] * x[2];
      g[0] = (x[0] + x[1] + 2 * x[2] - 3) / 3;
    };
    p.gradient = [](Span x, Out df, Out dg, std::span<const int>) {
      df[0] = -8 + 4 * x[0] + 2 * x[1] + 2 * x[2];
      df[1] = -6 + 4 * x[1] + 2 * x[0];
      df[2] = -4 + 2 * x[2] + 2 * x[0];
      if (!dg.empty()) {
        dg[0] = 1. / 3.;
        dg[1] = 1. / 3.;
        dg[2] = 2. / 3.;
      }
    };
    r.x0 = {0.5, 0.5, 0.5};
  } else if (name == "three_bar_truss") {
    p.ndv = 2;
    p.ncon = 6;
    p.lower = {0.001, 0.001};
    p.upper = {1e10, 1e10};
    p.values = [](Span x, double& f, Out g) {
      const double rho = 0.1, r2 = std::sqrt(2.0);
      f = 10 * rho * (2 * r2 * x[0] + x[1]);
      const double d = 2 * x[0] * x[1] + r2 * x[0] * x[0];
      const double s1 = 20 * (r2 * x[0] + x[1]) / d, s2 = 20 * r2 * x[0] / d, s3 = -20 * x[1] / d;
      g[0] = -s1 / 15 - 1;
      g[1] = s1 / 20 - 1;
      g[2] = -s2 / 15 - 1;
      g[3] = s2 / 20 - 1;
      g[4] = -s3 / 15 - 1;
      g[5] = s3 / 20 - 1;
    };
    p.gradient = [](Span, Out df, Out, std::span<const int>) {
      df[0] = 20 * std::sqrt(2.0) * 0.1;
      df[1] = 10 * 0.1;
    };
    r.x0 = {1, 1};
  } else {
    throw std::invalid_argument("unknown reference problem " + name);
  }
  return r;
}

}  // namespace conmin_test
