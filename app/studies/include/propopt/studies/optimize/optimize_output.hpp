// The files of `propopt optimize`: result.json (optimum angles, objective, the initial = metallic
// and the optimum C_T/C_P/eta, percent change, iterations, analyses, termination reason) and
// history.csv (every request CONMIN made, as trace.csv of `propopt conmin`, with the coefficients).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "propopt/coupling/aeroelastic.hpp"
#include "propopt/studies/optimize/optimize.hpp"

namespace propopt {

struct OptimizationContext {
  std::string laminate;                // as written, e.g. "[0/90/theta1/theta2]s"
  OperatingCondition op{0.0, 0.0};
  PropellerCoefficients metal;         // the paper's "initial": the metallic blade at op
  OptimizationSettings settings;
};

nlohmann::json result_json(const PlyOptimizationResult& r, const OptimizationContext& context);

// call,kind,<variables>,obj,CT,CP,eta,infog,iter (17 significant digits); kind is obj or grad.
std::string history_csv(const PlyOptimizationResult& r);

}  // namespace propopt
