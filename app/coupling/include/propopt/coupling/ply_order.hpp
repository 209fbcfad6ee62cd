// The ply-order hypothesis: in which direction the plies of a symmetric stacking sequence such as
// the paper's "[0/90/theta]s" are listed. The paper does not say. Read with the first listed ply on
// the outer face (the common convention, laminate_spec.hpp), theta lies at the mid-plane, where it
// contributes little to the bending stiffnesses D16, D26 that make the bending-twisting coupling;
// read from the mid-plane out, theta is on the faces and the coupling is strongest
// (reference/ASSUMPTIONS.md, "Model hypotheses").
#pragma once

#include <string>
#include <string_view>

#include "propopt/coupling/laminate_spec.hpp"

namespace propopt {

enum class PlyOrder {
  outer_first,     // "[0/90/theta]s" = 0/90/theta/theta/90/0 bottom to top (the default)
  midplane_first,  // "[0/90/theta]s" = theta/90/0/0/90/theta: the listed plies go from the mid-plane out
};

const char* to_string(PlyOrder order);                 // "outer_first" | "midplane_first"
PlyOrder ply_order_from(std::string_view name, const std::string& field);  // throws InputError naming field

// The same laminate read in `order`: midplane_first reverses the listed half of a symmetric stack
// (the variables keep their names and order, so theta1 stays the first design variable). A
// non-symmetric stack has no mid-plane to start from: InputError for midplane_first.
LaminateSpec with_ply_order(const LaminateSpec& spec, PlyOrder order);

}  // namespace propopt
