// The coupled analysis (aeroelastic.hpp) seen as a function of a laminate's free ply angles, the
// form in which CONMIN and the landscape grid call it.
#pragma once

#include "propopt/coupling/aeroelastic.hpp"
#include "propopt/studies/optimize/evaluation_memo.hpp"
#include "propopt/studies/sweep/landscape.hpp"

namespace propopt {

PropellerCoefficients coefficients_of(const CoupledResult& r);

// theta values (degrees, in the order of laminate.variables) -> the full ply stack -> the coupled
// analysis at `op`. The analysis and the laminate must outlive the evaluator. Thread-safe.
// With a memo of the analyses already run on this `analysis` (evaluation_memo.hpp), a stored
// value is returned without a new analysis and a new one is stored; the memo must outlive the
// evaluator and serve one CoupledAnalysis only.
PlyEvaluator ply_evaluator(const CoupledAnalysis& analysis, const LaminateSpec& laminate, OperatingCondition op,
                           EvaluationMemo* memo = nullptr);

// The same at several operating points: the plate of each laminate is factored once (and only
// when the memo lacks a point) and run at every point (CoupledAnalysis::run(angles, op) is
// run(*structure(angles), op), so each value is the bits ply_evaluator gives). A point whose
// analysis fails, or a plate that cannot be factored, gives nullopt.
PlyEvaluatorAtPoints ply_evaluator(const CoupledAnalysis& analysis, const LaminateSpec& laminate,
                                   std::vector<OperatingCondition> ops, EvaluationMemo* memo = nullptr);

}  // namespace propopt
