// The constrained study of `propopt reproduce`: minimum C_P of the two-variable laminate
// subject to C_T at least the metal blade's and the largest Tsai-Wu index at most 1/1.5, at the
// paper's two operating points (Tables 2 and 3), on one variant's case with the ply strengths and
// density of reference/constrained-study.json written in. CONMIN from the default start with the
// method of feasible directions, and a grid over the square with every constraint (the oracle: the
// best feasible grid point, and the infeasible region of the map).
#pragma once

#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "propopt/case_formats/comparison_paper.hpp"
#include "propopt/studies/optimize/optimize.hpp"
#include "propopt/studies/optimize/optimize_case.hpp"
#include "propopt/studies/sweep/landscape.hpp"

namespace propopt {

struct ConstrainedStudySpec {
  std::filesystem::path file;              // reference/constrained-study.json
  Objective objective = Objective::min_CP;
  std::string laminate = "[0/90/theta1/theta2]s";
  std::vector<std::string> tables{"2", "3"};
  std::optional<fem::Strengths> strengths;  // "material.strengths": set on the variant's case
  std::optional<double> density;            // "material.density" (kg/m^3): set on the variant's case
  nlohmann::json material;                  // the "material" block as written (recorded in constrained.json)
  std::vector<DesignConstraint> constraints;
};

std::filesystem::path default_constrained_study_path();  // <reference>/constrained-study.json
// Throws InputError naming the file and field.
ConstrainedStudySpec load_constrained_study(const std::filesystem::path& file);

struct ConstrainedPoint {
  std::string table;
  OperatingCondition op{0.0, 0.0};
  PropellerCoefficients metal;
  PlyOptimizationResult conmin;                 // constrained, from the default start
  std::vector<double> axis;                     // grid values per axis (deg)
  std::vector<DesignPoint> grid;                // grid[j * axis.size() + i] at (axis[i], axis[j])
  std::vector<bool> failed;
  std::optional<GridPoint> best_feasible;       // the best grid point with every g <= 0
  std::size_t feasible_points = 0;
};

struct ConstrainedStudy {
  std::string variant;
  ConstrainedStudySpec spec;
  std::vector<ConstrainedPoint> points;
  double seconds = 0.0;
};

// The study on `case_json` (a variant's case, relative paths against base's folder) at the
// operating points of `tables` (those of spec.tables that are among them; none: nullopt).
std::optional<ConstrainedStudy> run_constrained_study(const std::string& variant, const Case& variant_case,
                                                      const PaperTables& paper,
                                                      const std::vector<std::string>& tables,
                                                      const OptimizationSettings& settings, int grid_points, int threads);

// constrained.json: per operating point the constraints at the optimum, the active set, the
// iterations with their active constraints and the best feasible grid point.
nlohmann::json constrained_json(const ConstrainedStudy& study);
// The map of C_P over the square with each constraint's infeasible side shaded, its g = 0 line,
// CONMIN's path and the best feasible grid point. Returns a warning, empty when the image is written.
std::string plot_constrained(const ConstrainedStudy& study, const ConstrainedPoint& point, const std::filesystem::path& png);
std::string constrained_png_name(const ConstrainedPoint& point);  // landscape_constrained_<table>_min-CP.png
// The report.md section "Constrained designs".
void section_constrained(std::ostringstream& md, const ConstrainedStudy& study);

}  // namespace propopt
