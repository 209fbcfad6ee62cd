// The default case of the coupled analysis (reference/cases/default.json: the proxy propeller
// Navy 5868-9, the paper's carbon/epoxy, [0/90/theta]s, 1000 rpm) built in code, so that the
// coupling tests link only propopt_coupling; tests/io checks that reading default.json gives it.
#pragma once

#include <memory>
#include <vector>

#include "bem_test_support.hpp"  // the proxy's stations and section table, read without app/io
#include "propopt/coupling/case.hpp"
#include "propopt/coupling/case_settings.hpp"

namespace coupling_test {

inline propopt::Case default_case() {
  propopt::Case c;
  c.propeller = bem_test::proxy_propeller(2, 15.0);
  c.airfoil_unscaled = bem_test::proxy_airfoil();
  c.airfoil = c.airfoil_unscaled;
  c.operating.J = {0.45, 0.5, 0.55};
  c.operating.rpm = 1000.0;
  c.operating.rho = 1.225;
  c.operating.kinematic_viscosity = 1.46e-5;
  c.material.E11 = 153e9;
  c.material.E22 = 10.9e9;
  c.material.G12 = 5.9e9;
  c.material.G13 = 5.9e9;
  c.material.G23 = 3.89e9;
  c.material.nu12 = 0.3;
  c.metal.name = "aluminium alloy (2024-T3 class)";
  c.metal.E = 71e9;
  c.metal.nu = 0.33;
  c.set_laminate("[0/90/theta]s");
  c.validate();
  return c;
}

// The default case with typed edits (case_settings.hpp).
inline propopt::Case edited(const std::vector<propopt::CaseSetting>& settings) {
  propopt::Case c = default_case();
  for (const auto& s : settings) propopt::apply_setting(c, s);
  return c;
}

}  // namespace coupling_test
