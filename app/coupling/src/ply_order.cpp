#include "propopt/coupling/ply_order.hpp"

#include <algorithm>

#include "propopt/base/errors.hpp"

namespace propopt {

const char* to_string(PlyOrder order) {
  return order == PlyOrder::outer_first ? "outer_first" : "midplane_first";
}

PlyOrder ply_order_from(std::string_view name, const std::string& field) {
  if (name == "outer_first") return PlyOrder::outer_first;
  if (name == "midplane_first") return PlyOrder::midplane_first;
  throw InputError(field + " must be one of outer_first, midplane_first (got \"" + std::string(name) + "\")");
}

LaminateSpec with_ply_order(const LaminateSpec& spec, PlyOrder order) {
  if (order == PlyOrder::outer_first) return spec;
  if (!spec.symmetric)
    throw InputError("ply order midplane_first needs a symmetric stack (\"[...]s\"); \"" + spec.text + "\" is not");
  LaminateSpec out = spec;
  std::reverse(out.half.begin(), out.half.end());
  out.text = spec.text + " (mid-plane first)";
  return out;
}

}  // namespace propopt
