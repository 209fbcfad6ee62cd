// `propopt reproduce`: everything the paper reports, for the proxy propeller as documented and for
// the proxy calibrated to the paper's metallic values: the theta sweeps of Figs. 5-7, the nine
// CONMIN optimizations of Tables 1-3, the objective landscapes over the whole square (the oracle
// that says whether a better optimum exists than the one CONMIN found from its start), and the
// side-by-side comparison with the published numbers.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "propopt/case_formats/comparison_paper.hpp"
#include "propopt/coupling/aeroelastic.hpp"
#include "propopt/studies/optimize/constrained_study.hpp"
#include "propopt/studies/optimize/evaluation_memo.hpp"
#include "propopt/studies/optimize/optimize.hpp"
#include "propopt/studies/optimize/optimize_case.hpp"
#include "propopt/studies/paper/calibration.hpp"
#include "propopt/studies/paper/comparison.hpp"
#include "propopt/studies/paper/identifiability.hpp"
#include "propopt/studies/paper/sensitivity.hpp"
#include "propopt/studies/paper/significance.hpp"
#include "propopt/studies/paper/variant_score.hpp"
#include "propopt/studies/paper/variants.hpp"
#include "propopt/studies/sweep/landscape.hpp"
#include "propopt/studies/sweep/sweep.hpp"

namespace propopt {

struct ReproduceSettings {
  CaseSource case_source;  // the case file, the command line's overrides, --allow-large
  std::filesystem::path paper_tables = default_paper_tables_path();  // reference/paper-tables.csv
  // variants.hpp names; "all" (the default) = the whole catalogue, run concurrently when threads > 1
  // (each variant's numbers are the bits of running it alone).
  std::vector<std::string> variants{"all"};
  // The fitted settings of the variant `calibrated` (--calibrate); the other variants fit their own.
  std::vector<std::string> calibration_parameters{"chord_scale", "cd_scale"};
  // The paper's text gives Table 1 beta75 = 15 deg, but its initial values are Table 3's (25 deg);
  // see reference/ASSUMPTIONS.md.
  double table1_beta75_deg = 25.0;
  std::vector<std::string> tables{"1", "2", "3"};  // a reduced reproduction runs fewer
  int landscape_points = 19;          // per axis over -90..90: 10 deg (CONMIN restarted from the best point refines it)
  int line_points = 61;               // Table 1's one-variable line: 3 deg
  double oracle_radius_deg = 1.0;     // the local grid around CONMIN's optimum...
  int oracle_points = 5;              // ...with this many points per axis (0.5 deg)
  double better_tolerance = 1e-3;     // relative improvement that counts as "a better optimum exists"
  // An optimization is "flat" when at least this fraction of its landscape's converged points lie
  // within CONMIN's stopping threshold of the best (significance.hpp; --flat-fraction).
  double flat_fraction = 0.25;
  bool restart_from_grid_best = true; // run CONMIN again from the best point of the whole grid
  bool sweep = true;                  // Figs. 5-7
  // The constrained study (constrained_study.hpp) on the proxy variant (else the first), at the
  // operating points of Tables 2 and 3 among `tables`.
  bool constrained_study = true;
  bool figures = true;                // PNG images (gnuplot)
  // The variants whose figures (sweeps, landscapes) are drawn; "all" = every variant. The others'
  // numbers are in comparison.csv, variants.csv and report.md (images cost about 0.1 s each).
  std::vector<std::string> figure_variants{"proxy", "calibrated"};
  // --sensitivity[=VARIANT]: `propopt study sensitivity` around this variant's case, run as one more
  // concurrent task; DIR/sensitivity.csv, DIR/tornado_*.png and report.md's "Sensitivity" section.
  std::optional<std::string> sensitivity_variant;
  int threads = 0;                    // 0 = the hardware's
  std::function<void(const std::string&)> progress;  // one line per step (terminal)
};

// Table 1's beta75 (the paper's text says 15 deg, its numbers fit 25): [0, 80] deg, else InputError
// naming --table1-beta75.
void check_table1_beta75(double deg);

// One optimization of the paper: table, objective, operating point and laminate.
struct TableCase {
  std::string table;
  Objective objective = Objective::max_CT;
  OperatingCondition op{0.0, 0.0};
  std::string laminate;  // "[0/90/theta]s" (Table 1) or "[0/90/theta1/theta2]s"
};

// The nine optimizations of Tables 1-3 with J and beta75 from the paper's tables (Table 1's beta
// replaced by table1_beta75_deg), restricted to `tables`.
std::vector<TableCase> paper_cases(const PaperTables& paper, double table1_beta75_deg,
                                   const std::vector<std::string>& tables = {"1", "2", "3"});

// CONMIN's problem for a table case from the default start (every angle at the case's start, side
// constraints -90..90) and its settings: one thread for the finite differences, because the
// table's runs go in parallel.
struct TableOptimization {
  PlyOptimizationProblem problem;
  OptimizationSettings settings;
};
TableOptimization table_optimization(const TableCase& tc, const LaminateSpec& laminate, const OptimizationSettings& base);

struct OptimizationRun {
  TableCase spec;
  PropellerCoefficients metal;            // the paper's "initial"
  PlyOptimizationResult conmin;           // from the default start
  GridPoint grid_near;                    // best oracle point near CONMIN's optimum
  GridPoint grid_global;                  // best point of the whole square / line
  std::optional<PlyOptimizationResult> from_grid_best;  // CONMIN restarted at grid_global
  std::vector<double> published_deg;      // the paper's optimum angles
  std::optional<PropellerCoefficients> at_published;  // our model there (nullopt: analysis failed)
  bool better_optimum_exists = false;     // somewhere in the square, by more than better_tolerance
  Significance significance;              // the flat-objective rule (significance.hpp)
  double best_quantity() const;           // the best of CONMIN, the restart and the grid
};

// Wall time of one phase of the reproduction (propopt reproduce --timings).
struct PhaseTime {
  std::string phase;
  double seconds = 0.0;
};

struct VariantResult {
  std::string name;                       // a name of variants.hpp
  VariantDefinition definition;
  nlohmann::json case_json;               // the case the variant ran (hypothesis and fitted values written in)
  Case fitted_case;                       // the same, typed (what its analyses ran)
  std::optional<CalibrationResult> calibration;   // to the metal values
  std::optional<CalibrationResult> flexibility;   // to Fig. 5's composite band (figure5_band.hpp)
  VariantScore score;                     // on the Table 1-3 numbers it was not fitted to
  std::optional<IdentifiabilityInput> probes;     // derivatives w.r.t. the fitted settings
  std::optional<IdentifiabilityResult> identifiability;
  std::vector<OptimizationRun> runs;      // in the order of paper_cases
  std::map<std::string, Landscape> landscapes;  // per table: the line (1) or the square (2, 3)
  std::optional<SweepResult> sweep;
  std::vector<ComputedFigure5> figure5;
  std::vector<ComparisonRow> comparison;
  std::string inflow, propeller_summary;  // for the report
  double seconds = 0.0;
  std::vector<PhaseTime> timings;         // calibration, sweep, landscapes, optimizations, probes
};

struct ReproductionResult {
  PaperTables paper;
  OptimizationSettings settings;          // CONMIN controls and start used by every optimization
  std::vector<VariantResult> variants;
  std::optional<ConstrainedStudy> constrained;  // report.md's "Constrained designs"
  std::optional<SensitivityResult> sensitivity;  // --sensitivity (report.md's "Sensitivity")
  std::vector<std::string> plot_warnings;
  double seconds = 0.0;
  std::vector<PhaseTime> timings;  // the constrained study; write_reproduction adds writing and figures
  int threads = 1;
};

// The case of a variant (v.definition set): its hypothesis written into `base`, then its
// calibration(s), recorded in v (calibration, flexibility, case_json).
OptimizationCase prepare_variant(VariantResult& v, const OptimizationCase& base, const PaperTables& paper,
                                 const ReproduceSettings& s, int threads);

// The optimizations of s.tables on a prepared case (prepare_variant) and their score: v.landscapes,
// v.runs, v.comparison (no Fig. 5 rows) and v.score; no sweep, no probes. What `propopt study
// search` runs for each combination (app/studies/src/search/).
void run_variant_tables(VariantResult& v, const OptimizationCase& fitted, const CoupledAnalysis& analysis,
                        const PaperTables& paper, const ReproduceSettings& s, int threads, EvaluationMemo& memo);

// Validates the settings (InputError), then runs everything. Numerical trouble in one optimization
// is recorded in its run ("analysis failed"), not thrown.
ReproductionResult run_reproduction(const ReproduceSettings& settings);

// Writes DIR/comparison.csv, DIR/report.md, DIR/optimizations.json, DIR/histories/*.csv, the
// figures (proxy at the top level, calibrated in DIR/calibrated/). Returns plot warnings.
std::vector<std::string> write_reproduction(ReproductionResult& result, const ReproduceSettings& settings,
                                            const std::filesystem::path& out);

}  // namespace propopt
