// Element checks: rigid-body modes and the zero-energy modes of the integration rule, the patch
// test, and the absence of shear locking in a thin plate (Kirchhoff theory, Timoshenko &
// Woinowsky-Krieger, Theory of Plates and Shells, Table 8: w = 0.00406 q a^4/D for a simply
// supported square plate, 0.00126 q a^4/D clamped, nu = 0.3).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "fem/element.hpp"
#include "fem_test_support.hpp"

namespace {

const fem::Layup kGeneralLayup{{30, -45, 0}, {}};  // unsymmetric: B != 0, D16 != 0, A45 != 0

// Eigenvalues of a symmetric K below 1e-10 of the largest: the zero-energy modes.
int zero_energy_modes(const Eigen::MatrixXd& K) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(K);
  const double largest = eig.eigenvalues().cwiseAbs().maxCoeff();
  int count = 0;
  for (Eigen::Index i = 0; i < eig.eigenvalues().size(); ++i) count += std::abs(eig.eigenvalues()(i)) < 1e-10 * largest;
  return count;
}

fem::Mesh one_element(double a, double b, double h) {
  auto mesh = fem::rectangle_mesh(a, b, 1, 1);
  mesh.set_uniform_thickness(h);
  return mesh;
}

// The six rigid motions of FSDT: u, v, in-plane rotation, w, and the two out-of-plane rotations
// (w = x with phi_x = -1, w = y with phi_y = -1, so that the transverse shear strains vanish).
Eigen::MatrixXd rigid_modes(const fem::Mesh& mesh) {
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(5 * mesh.num_nodes(), 6);
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    const double x = mesh.nodes[static_cast<std::size_t>(n)].x(), y = mesh.nodes[static_cast<std::size_t>(n)].y();
    R(fem::dof_index(n, fem::kU), 0) = 1.0;
    R(fem::dof_index(n, fem::kV), 1) = 1.0;
    R(fem::dof_index(n, fem::kU), 2) = -y;
    R(fem::dof_index(n, fem::kV), 2) = x;
    R(fem::dof_index(n, fem::kW), 3) = 1.0;
    R(fem::dof_index(n, fem::kW), 4) = x;
    R(fem::dof_index(n, fem::kPhiX), 4) = -1.0;
    R(fem::dof_index(n, fem::kW), 5) = y;
    R(fem::dof_index(n, fem::kPhiY), 5) = -1.0;
  }
  return R;
}

TEST(ElementModes, RigidMotionsHaveZeroEnergy) {
  const auto mesh = one_element(0.3, 0.2, 0.01);
  for (auto rule : {fem::PlateSettings::ShearIntegration::selective, fem::PlateSettings::ShearIntegration::full}) {
    fem::PlateSettings settings;
    settings.shear_integration = rule;
    // Global node numbering (the rigid modes are built per global node).
    const auto K = fem::assembled_stiffness(mesh, fem_test::carbon_epoxy(), kGeneralLayup, settings);
    const auto R = rigid_modes(mesh);
    EXPECT_LT((K * R).norm(), 1e-12 * K.norm() * R.norm());
  }
}

// Full 3x3 integration: exactly the six rigid modes. Selective 2x2 shear: the six rigid modes
// plus one spurious zero-energy mode of the single free element (documented in ASSUMPTIONS.md).
TEST(ElementModes, ZeroEnergyModeCountPerIntegrationRule) {
  const auto mesh = one_element(0.3, 0.2, 0.01);
  fem::PlateSettings full;
  full.shear_integration = fem::PlateSettings::ShearIntegration::full;
  EXPECT_EQ(zero_energy_modes(fem::element_stiffness(mesh, 0, fem_test::carbon_epoxy(), kGeneralLayup, full)), 6);
  EXPECT_EQ(zero_energy_modes(fem::element_stiffness(mesh, 0, fem_test::carbon_epoxy(), kGeneralLayup)), 7);
}

// The spurious mode of the selective rule is communicable: a free 2 x 2 mesh still has it (7 zero
// eigenvalues), but no support condition leaves any zero-energy mode in the mesh.
TEST(ElementModes, NoZeroEnergyModeInSupportedMesh) {
  auto mesh = fem::rectangle_mesh(0.6, 0.4, 2, 2);
  mesh.set_uniform_thickness(0.01);
  const auto K = fem::assembled_stiffness(mesh, fem_test::carbon_epoxy(), kGeneralLayup);
  EXPECT_EQ(zero_energy_modes(K), 7);  // free assembled mesh: rigid motions + the spurious mode
  fem::PlateSettings full;
  full.shear_integration = fem::PlateSettings::ShearIntegration::full;
  EXPECT_EQ(zero_energy_modes(fem::assembled_stiffness(mesh, fem_test::carbon_epoxy(), kGeneralLayup, full)), 6);
  for (auto bc : {fem::Boundary::clamped_root, fem::Boundary::simply_supported_ss1, fem::Boundary::simply_supported_ss2}) {
    const auto fixed = fem::constrained_dofs(mesh, bc);
    std::vector<int> free;
    for (int d = 0; d < K.rows(); ++d)
      if (!std::binary_search(fixed.begin(), fixed.end(), d)) free.push_back(d);
    Eigen::MatrixXd Kr(free.size(), free.size());
    for (std::size_t i = 0; i < free.size(); ++i)
      for (std::size_t j = 0; j < free.size(); ++j) Kr(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = K(free[i], free[j]);
    EXPECT_EQ(zero_energy_modes(Kr), 0) << static_cast<int>(bc);
  }
}

// Patch test (residual form) on a distorted 2 x 2 patch: a state of constant membrane strain
// and constant curvature with zero transverse shear is reproduced exactly, i.e. K u_exact has
// no force at the interior node, for an unsymmetric laminate (B != 0) and both shear rules.
TEST(PatchTest, ConstantStrainAndCurvatureOnDistortedMesh) {
  auto mesh = fem::rectangle_mesh(1.0, 1.0, 2, 2);
  // Move the central corner node and re-place the mid-side and centre nodes of the four
  // elements on their (now bilinear) maps.
  const Eigen::Vector2d c(0.58, 0.43);
  auto corner = [&](int i, int j) -> Eigen::Vector2d {
    if (i == 2 && j == 2) return c;
    return Eigen::Vector2d(i / 4.0, j / 4.0);
  };
  for (int i = 0; i <= 4; ++i)
    for (int j = 0; j <= 4; ++j) {
      const int i0 = (i / 2) * 2 - (i == 4 ? 2 : 0), j0 = (j / 2) * 2 - (j == 4 ? 2 : 0);
      const double s = (i - i0) / 2.0, t = (j - j0) / 2.0;
      mesh.nodes[static_cast<std::size_t>(mesh.node_at(i, j))] =
          (1 - s) * (1 - t) * corner(i0, j0) + s * (1 - t) * corner(i0 + 2, j0) + (1 - s) * t * corner(i0, j0 + 2) +
          s * t * corner(i0 + 2, j0 + 2);
    }
  mesh.set_uniform_thickness(0.02);
  Eigen::VectorXd u(5 * mesh.num_nodes());
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    const double x = mesh.nodes[static_cast<std::size_t>(n)].x(), y = mesh.nodes[static_cast<std::size_t>(n)].y();
    const double al = 0.3, be = -0.2, ga = 0.5, de = 0.1, ep = -0.4;
    u(fem::dof_index(n, fem::kU)) = 1e-3 * (2 * x - y);
    u(fem::dof_index(n, fem::kV)) = 1e-3 * (0.5 * x + 3 * y);
    u(fem::dof_index(n, fem::kW)) = al * x * x + be * x * y + ga * y * y + de * x + ep * y;
    u(fem::dof_index(n, fem::kPhiX)) = -(2 * al * x + be * y) - de;
    u(fem::dof_index(n, fem::kPhiY)) = -(be * x + 2 * ga * y) - ep;
  }
  for (auto rule : {fem::PlateSettings::ShearIntegration::selective, fem::PlateSettings::ShearIntegration::full}) {
    fem::PlateSettings settings;
    settings.shear_integration = rule;
    const auto K = fem::assembled_stiffness(mesh, fem_test::carbon_epoxy(), kGeneralLayup, settings);
    const Eigen::VectorXd r = K * u;
    // Interior nodes: everything not on the outer boundary of the unit square.
    double interior = 0.0, scale = 0.0;
    for (int n = 0; n < mesh.num_nodes(); ++n) {
      const auto& p = mesh.nodes[static_cast<std::size_t>(n)];
      const bool boundary = p.x() < 1e-12 || p.x() > 1 - 1e-12 || p.y() < 1e-12 || p.y() > 1 - 1e-12;
      const double rn = r.segment<5>(5 * n).norm();
      if (boundary) scale = std::max(scale, rn); else interior = std::max(interior, rn);
    }
    EXPECT_GT(scale, 0.0);
    EXPECT_LT(interior, 1e-9 * scale);
  }
}

// Shear locking: an isotropic square plate with a/h = 1000 under uniform load, n x n elements.
double thin_plate_centre_coefficient(fem::Boundary bc, const fem::PlateSettings& settings, int n = 8) {
  const double a = 1.0, h = 1e-3, E = 1e9, nu = 0.3, q = 1.0;
  auto mesh = fem::rectangle_mesh(a, a, n, n);
  mesh.set_uniform_thickness(h);
  fem::PlateModel model(mesh, fem::Material::isotropic(E, nu), fem::Layup::single_layer(), bc, settings);
  const auto w = model.w_at(model.solve(model.pressure_load([q](double, double) { return q; })), a / 2, a / 2);
  const double D = E * h * h * h / (12.0 * (1.0 - nu * nu));
  return w * D / (q * a * a * a * a);
}

TEST(ShearLocking, ThinSimplySupportedPlateMatchesKirchhoff) {
  EXPECT_NEAR(thin_plate_centre_coefficient(fem::Boundary::simply_supported_ss1, {}) / 0.00406, 1.0, 0.01);
}

// On a coarse 2 x 2 mesh the fully integrated element locks (12.5 % too stiff in a run of this
// code) while the selective rule stays within 5 % of Kirchhoff's 0.00406.
TEST(ShearLocking, FullIntegrationLocksOnCoarseMeshWhereSelectiveDoesNot) {
  fem::PlateSettings full;
  full.shear_integration = fem::PlateSettings::ShearIntegration::full;
  EXPECT_LT(thin_plate_centre_coefficient(fem::Boundary::simply_supported_ss1, full, 2) / 0.00406, 0.9);
  EXPECT_NEAR(thin_plate_centre_coefficient(fem::Boundary::simply_supported_ss1, {}, 2) / 0.00406, 1.0, 0.05);
}

}  // namespace
