// API-STATUS: stable
// The theta sweeps of the paper's Figs. 5-7: a one-variable laminate (default [0/90/theta]s) over
// a list of theta values, J values and beta75 settings, with the metal blade at every operating
// point as the reference line. theta = -90 and +90 are the same laminate: it is computed once and
// reported at both ends. One factorization per laminate; laminates run in parallel threads.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "propopt/coupling/aeroelastic.hpp"

namespace propopt {

struct SweepSpec {
  std::string laminate = "[0/90/theta]s";  // exactly one variable
  std::vector<double> theta_deg;           // each in [-90, 90]
  std::vector<double> J;
  std::vector<double> beta75_deg;
  bool keep_going = false;  // a diverging/non-converging point becomes a row with converged = 0
  int threads = 0;          // 0: std::thread::hardware_concurrency()
  bool allow_large = false; // more than limits::kMaxSweepPoints points (`propopt sweep --allow-large`)
  std::function<void(int done, int total)> progress;  // called from the calling thread only
  // How a message names the three lists: the command line's options, or the caller's argument
  // names (the Python package: theta, J, beta75).
  std::string theta_name = "--theta", J_name = "--J", beta75_name = "--beta75";
};

struct SweepRow {
  double theta_deg = 0, J = 0, beta75_deg = 0;
  bool converged = false;
  std::string error;  // why not converged (keep_going only)
  CoupledResult composite;
  CoupledResult metal;
};

struct SweepResult {
  SweepSpec spec;
  std::vector<SweepRow> rows;  // order: beta75, J, theta (as given)
  int laminates_factored = 0;  // distinct laminates (theta = -90 and 90 count once)
  double seconds = 0;
};

// "a:b:step" (inclusive of b within step/1000) or "v1,v2,...". Throws InputError naming `field`.
std::vector<double> parse_value_list(std::string_view text, const std::string& field);

// Throws InputError for bad spec values (before any analysis), DivergenceError etc. from the
// analysis unless keep_going.
SweepResult run_sweep(const CoupledAnalysis& analysis, const SweepSpec& spec);

// DIR/sweep.csv and the figures fig5_CT.png, fig6_CP.png, fig7_eta.png (one panel per beta75
// setting, a curve per J, each J's metal blade dashed in its colour; with several beta75 settings
// also fig5_CT_beta<b>.png etc., one setting alone). Everything is written under temporary names and renamed at the end.
// Returns the warnings of the plot helper (e.g. gnuplot missing), empty when all images were made.
std::vector<std::string> write_sweep_outputs(const SweepResult& result, const std::filesystem::path& dir);

// The CSV text alone (header theta_deg,J,beta75_deg,CT,CP,eta,converged,passes,tip_twist_deg,
// CT_metal,CP_metal,eta_metal,tip_twist_metal_deg,CT_rigid,CP_rigid,eta_rigid).
std::string sweep_csv(const SweepResult& result);

}  // namespace propopt
