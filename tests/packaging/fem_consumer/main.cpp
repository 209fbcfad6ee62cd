// A program of another project using the installed fem: an aluminium cantilever strip (1 m x
// 0.1 m, 4 mm, nu = 0) clamped at the root under a 1 N tip line load. Exit 0 when the tip
// deflection is the Timoshenko beam's, F L^3/(3 E I) + F L/(K G B h), within 0.5 % (the tolerance
// of tests/fem/cantilever_test.cpp, CantileverStrip.IsotropicTipDeflectionMatchesTimoshenkoBeam).
#include <cmath>
#include <cstdio>
#include <fem/fem.hpp>

int main() {
  const double length = 1.0, width = 0.1, h = 0.004, E = 70e9, force = 1.0;
  auto mesh = fem::rectangle_mesh(length, width, 40, 4);
  mesh.set_uniform_thickness(h);
  const fem::PlateModel model(mesh, fem::Material::isotropic(E, 0.0), fem::Layup::single_layer(),
                              fem::Boundary::clamped_root);
  const auto u = model.solve(model.tip_line_load(force));
  const double w = model.w_at(u, length, width / 2);
  const double inertia = width * h * h * h / 12.0, shear_modulus = E / 2.0;
  const double beam = force * length * length * length / (3.0 * E * inertia) +
                      force * length / (5.0 / 6.0 * shear_modulus * width * h);
  std::printf("tip deflection %.6e m, Timoshenko beam %.6e m\n", w, beam);
  return std::abs(w / beam - 1.0) < 0.005 ? 0 : 1;
}
