// API-STATUS: stable
// The fem module: FSDT laminated plate finite elements (9-node Lagrange quadrilaterals).
//   element.hpp      the element matrices of one 9-node quadrilateral
//   laminate.hpp     ply and laminate stiffness, ply stresses, Tsai-Wu
//   mesh.hpp         rectangle and blade-planform meshes
//   modal.hpp        mass matrix, natural frequencies and mode shapes
//   plate_model.hpp  assembly, supports, loads, factorization, solution fields
//   quad9.hpp        9-node shape functions and Gauss-Legendre rules
#pragma once

#include "fem/element.hpp"
#include "fem/laminate.hpp"
#include "fem/mesh.hpp"
#include "fem/modal.hpp"
#include "fem/plate_model.hpp"
#include "fem/quad9.hpp"
