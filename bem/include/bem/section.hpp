// Section (airfoil) aerodynamics: cl, cd, cm versus angle of attack and thickness ratio.
// Two models: `linear` (parametric, for teaching and validation) and a table per thickness ratio
// interpolated in both angle and thickness. Past the data, a documented rule applies (never blind
// extrapolation): `clip` holds the end values, `flat_plate` blends to flat-plate coefficients.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace bem {

struct SectionCoefficients {
  double cl, cd, cm;  // cm about the quarter chord, nose-up positive
};

// Implementations hold no mutable state: evaluate() may be called concurrently from several threads.
class SectionModel {
 public:
  virtual ~SectionModel() = default;
  // alpha in radians, measured from the blade-angle datum (the chord line of the stations' beta).
  virtual SectionCoefficients evaluate(double alpha_rad, double t_over_c, double reynolds) const = 0;
};

// Model "linear": cl = cl_alpha (alpha - alpha0) clipped to [cl_min, cl_max] (the clip is the
// stall rule); cd = cd0 + cd2 (cl - cl_at_cd0)^2 with the clipped cl; cm constant.
// Thickness ratio and Reynolds number do not enter.
class LinearSection final : public SectionModel {
 public:
  struct Parameters {
    double cl_alpha_per_rad = 6.283185307179586;
    double alpha0_rad = 0.0;
    double cl_max = 1.2;
    double cl_min = -1.2;
    double cd0 = 0.0;
    double cl_at_cd0 = 0.0;
    double cd2 = 0.0;
    double cm = 0.0;
  };
  explicit LinearSection(const Parameters& parameters);  // throws std::invalid_argument naming the field
  SectionCoefficients evaluate(double alpha_rad, double t_over_c, double reynolds) const override;
  const Parameters& parameters() const { return p_; }

 private:
  Parameters p_;
};

// What a table does with an angle of attack outside its range.
enum class BeyondTable {
  clip,        // hold the coefficients of the nearest end of the table
  flat_plate,  // blend linearly over `blend_deg` from the end values to a flat plate:
               // cl = cd90 sin(a) cos(a), cd = cd90 sin^2(a), cm = -cd90 sin(a) (x_cp at c/2) / 4
};

struct TableSettings {
  BeyondTable beyond = BeyondTable::clip;
  double blend_deg = 10.0;  // width of the flat-plate blend
  double cd90 = 2.0;        // flat-plate normal force coefficient at 90 degrees (Hoerner)
};

// Tables of cl, cd (and cm) versus alpha, one block per thickness ratio. Every block must have the
// same angle grid (a missing row is a "gap" and is rejected). Interpolation is linear in alpha
// within a block, then linear in t/c between blocks; t/c outside the tabulated range is held at the
// nearest block (documented in reference/ASSUMPTIONS.md). Reynolds number does not enter.
class TabulatedSection final : public SectionModel {
 public:
  struct Row {
    double t_over_c, alpha_deg, cl, cd, cm;
  };
  // Rows in any order grouped by t_over_c; throws std::invalid_argument on a gap, a non-increasing
  // angle, a non-finite value or cd < 0, naming the row.
  // (The library reads no files: app/io/case_formats/include/propopt/case_formats/airfoil_table.hpp reads the CSV form into rows.)
  explicit TabulatedSection(std::vector<Row> rows, TableSettings settings = {});

  SectionCoefficients evaluate(double alpha_rad, double t_over_c, double reynolds) const override;
  const std::vector<double>& thickness_ratios() const { return thickness_; }
  const std::vector<double>& angles_deg() const { return alpha_deg_; }

 private:
  SectionCoefficients at_block(std::size_t block, double alpha_deg) const;
  std::vector<double> thickness_;  // ascending
  std::vector<double> alpha_deg_;  // ascending, shared by all blocks
  std::vector<double> cl_, cd_, cm_;  // [block * n_alpha + i]
  TableSettings settings_;
};

// A section model with its drag multiplied by cd_scale (> 0): a named calibration setting for a
// higher section drag / lower Reynolds number than the model's (reference/ASSUMPTIONS.md).
class DragScaledSection final : public SectionModel {
 public:
  DragScaledSection(std::shared_ptr<const SectionModel> inner, double cd_scale);  // throws std::invalid_argument
  SectionCoefficients evaluate(double alpha_rad, double t_over_c, double reynolds) const override;
  double cd_scale() const { return cd_scale_; }

 private:
  std::shared_ptr<const SectionModel> inner_;
  double cd_scale_;
};

// A section model with a parabolic drag polar added to its drag: cd + k (cl - cl0)^2, with the
// inner model's cl. Scaling the drag (DragScaledSection) keeps the shape of cd(cl), and with it
// where the best L/D lies; this term moves it, and so sets how an elastic twist that changes the
// sections' cl changes the efficiency (the drag-shape setting, reference/ASSUMPTIONS.md).
// k = 0 returns the inner model's coefficients bit for bit.
class DragPolarSection final : public SectionModel {
 public:
  // throws std::invalid_argument unless k >= 0 and both are finite
  DragPolarSection(std::shared_ptr<const SectionModel> inner, double k, double cl0);
  SectionCoefficients evaluate(double alpha_rad, double t_over_c, double reynolds) const override;
  double k() const { return k_; }
  double cl0() const { return cl0_; }

 private:
  std::shared_ptr<const SectionModel> inner_;
  double k_, cl0_;
};

}  // namespace bem
