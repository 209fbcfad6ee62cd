// The matrices of one ply that are the same at every point of a plate (its angle and material
// only): computed once per ply, not once per point and face, for the stress recovery of a whole
// plate (PlateModel::max_over_plies). The values are those ply_state computes at each point, so
// the stresses are bit-identical either way.
#pragma once

#include <vector>

#include "fem/laminate.hpp"

namespace fem {

struct PlyMatrices {
  Eigen::Matrix3d strain_to_material;  // Te: eps_12 = Te eps_xy
  Eigen::Matrix3d reduced;             // Q, material axes
  Eigen::Matrix3d rotated;             // Qbar, plate axes
  Eigen::Matrix2d rotated_shear;       // (Q44, Q45; Q45, Q55), plate axes
};

// Every ply's matrices, bottom ply first.
std::vector<PlyMatrices> ply_matrices(const Material& m, const Layup& layup);

// ply_states (laminate.hpp) with the plies' matrices given; `out` is cleared and refilled, so that
// one buffer serves every point.
void ply_states(const Material& m, const std::vector<double>& fractions, const std::vector<PlyMatrices>& plies,
                double h, const GeneralizedStrains& strains, std::vector<PlyPointState>& out);

}  // namespace fem
