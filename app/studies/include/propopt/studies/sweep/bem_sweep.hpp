// The J sweep of `propopt bem`: one bem::Performance per advance ratio, and its CSV tables.
#pragma once

#include <iosfwd>
#include <vector>

#include "propopt/case_formats/bem_case.hpp"

namespace propopt {

struct BemSweep {
  std::vector<double> J;
  std::vector<bem::Performance> points;
};

// Runs the analysis at every J of the case. Throws InputError for bad input the library finds
// (std::invalid_argument) and AnalysisError for numerical trouble (std::runtime_error), naming J.
BemSweep run_bem_sweep(const BemCase& c);

// performance.csv: J,CT,CP,eta,eta_meaningful,T_N,Q_Nm,P_W,V_m_s (eta NaN where not meaningful).
void write_performance_csv(std::ostream& out, const BemSweep& sweep);
// stations.csv: one row per J and blade element.
void write_stations_csv(std::ostream& out, const BemSweep& sweep, double radius);

}  // namespace propopt
