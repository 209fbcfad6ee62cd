// The theta sweeps of Figs. 5-7 (sweep.hpp).
#include "propopt/studies/sweep/sweep.hpp"

#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <exception>
#include <iomanip>
#include <map>
#include <sstream>
#include <thread>

#include "propopt/base/errors.hpp"
#include "propopt/base/input_limits.hpp"
#include "propopt/base/input_ranges.hpp"
#include "propopt/common/number_text.hpp"
#include "propopt/common/output_text.hpp"
#include "propopt/coupling/laminate_spec.hpp"
#include "propopt/plot/plot.hpp"
#include "propopt/plot/plot_batch.hpp"
#include "propopt/runtime/atomic_output.hpp"
#include "propopt/studies/parallel.hpp"

namespace propopt {
namespace {

double parse_number(std::string_view s, const std::string& field) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc{} || end != s.data() + s.size() || !std::isfinite(v))
    throw InputError(field + ": \"" + std::string(s) + "\" is not a number");
  return v;
}

// theta and theta +- 180 are the same ply: -90 is stored as +90.
double canonical_theta(double theta) { return theta <= -90.0 ? 90.0 : theta; }

void validate(const SweepSpec& s, const LaminateSpec& laminate) {
  if (laminate.variables.size() != 1)
    throw InputError("sweep laminate \"" + laminate.text + "\" must have exactly one variable (e.g. [0/90/theta]s)");
  if (s.theta_deg.empty() || s.J.empty() || s.beta75_deg.empty())
    throw InputError("sweep: " + s.theta_name + ", " + s.J_name + " and " + s.beta75_name + " need at least one value each");
  const double points = static_cast<double>(s.theta_deg.size()) * static_cast<double>(s.J.size()) *
                        static_cast<double>(s.beta75_deg.size());
  if (points > limits::kMaxSweepPoints && !s.allow_large)
    throw InputError("sweep: " + s.theta_name + " x " + s.J_name + " x " + s.beta75_name + " is " + number_text(points) +
                     " points, more than the limit of " + number_text(limits::kMaxSweepPoints) +
                     " (--allow-large runs it anyway)");
  for (const double t : s.theta_deg)
    if (!ranges::ply_angle_deg.contains(t))
      throw InputError(s.theta_name + ": " + number_text(t) + " is outside " + ranges::ply_angle_deg.text() + " degrees");
  for (const double j : s.J)
    if (!ranges::analysis_advance_ratio.contains(j))
      throw InputError(s.J_name + ": " + number_text(j) + " is outside " + ranges::analysis_advance_ratio.text());
  for (const double b : s.beta75_deg)
    if (!ranges::analysis_beta75_deg.contains(b))
      throw InputError(s.beta75_name + ": " + number_text(b) + " is outside " + ranges::analysis_beta75_deg.text() + " degrees");
}

using propopt_common::formatted;
using propopt_common::shown_number;
using propopt_common::significant;

}  // namespace

std::vector<double> parse_value_list(std::string_view text, const std::string& field) {
  std::vector<double> out;
  if (text.find(':') != std::string_view::npos) {
    std::vector<double> p;
    std::string_view rest = text;
    while (true) {
      const auto colon = rest.find(':');
      p.push_back(parse_number(rest.substr(0, colon), field));
      if (colon == std::string_view::npos) break;
      rest.remove_prefix(colon + 1);
    }
    if (p.size() != 3) throw InputError(field + ": a range is start:stop:step (got \"" + std::string(text) + "\")");
    const double step = p[2];
    if (!(step > 0.0) || p[1] < p[0]) throw InputError(field + ": a range needs step > 0 and stop >= start");
    // The length in double first (it may be huge or Inf: -1e308:1:5, 0:1:1e-320), checked
    // against the limit before it becomes an integer.
    const double steps = std::floor((p[1] - p[0]) / step + 1e-3);
    if (!(steps < limits::kMaxListValues))
      throw InputError(field + ": the range \"" + std::string(text) + "\" has " +
                       (std::isfinite(steps) ? number_text(steps + 1) : std::string("too many")) +
                       " values, more than the limit of " + number_text(limits::kMaxListValues));
    const auto count = static_cast<long>(steps);
    for (long k = 0; k <= count; ++k) out.push_back(p[0] + static_cast<double>(k) * step);
    return out;
  }
  std::string_view rest = text;
  while (true) {
    const auto comma = rest.find(',');
    if (static_cast<double>(out.size()) >= limits::kMaxListValues)
      throw InputError(field + ": more than " + number_text(limits::kMaxListValues) + " values (the limit)");
    out.push_back(parse_number(rest.substr(0, comma), field));
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  return out;
}

SweepResult run_sweep(const CoupledAnalysis& analysis, const SweepSpec& spec) {
  const auto start = std::chrono::steady_clock::now();
  const LaminateSpec laminate = analysis.config().stack(spec.laminate);
  validate(spec, laminate);
  std::vector<OperatingCondition> ops;
  for (const double b : spec.beta75_deg)
    for (const double j : spec.J) ops.push_back({j, b});
  for (const auto& op : ops) {  // a J without thrust is bad input: fail before any output
    const CoupledResult rigid = analysis.run_rigid(op);
    if (!(rigid.CT > 0.0))
      throw NoThrustError(spec.J_name + " " + shown_number(op.J) + ": the rigid blade produces no thrust (C_T = " + shown_number(rigid.CT) +
                          ") at beta75 = " + shown_number(op.beta75_deg) + " deg; choose a smaller J or a larger beta75");
  }

  std::map<double, std::size_t> laminate_of;  // canonical theta -> work index
  std::vector<double> thetas;
  for (const double t : spec.theta_deg)
    if (laminate_of.emplace(canonical_theta(t), thetas.size()).second) thetas.push_back(canonical_theta(t));

  // Work item k < thetas.size(): one laminate at every operating point; the last: the metal blade.
  const std::size_t items = thetas.size() + 1;
  struct Cell {
    CoupledResult result;
    std::string error;
    std::exception_ptr failure;
  };
  std::vector<std::vector<Cell>> cells(items, std::vector<Cell>(ops.size()));
  std::atomic<int> done{0};
  auto item = [&](std::size_t k) {
    std::shared_ptr<const BladeStructure> blade;
    try {
      if (k == thetas.size()) {
        blade = analysis.metal_structure();
      } else {
        const std::vector<double> value{thetas[k]};
        blade = analysis.structure(laminate.ply_angles(value));
      }
    } catch (...) {
      for (auto& c : cells[k]) c.failure = std::current_exception();
    }
    for (std::size_t o = 0; o < ops.size(); ++o) {
      throw_if_interrupted();  // a signal stops the sweep between two analyses (interrupt.hpp)
      if (blade) {
        try {
          cells[k][o].result = analysis.run(*blade, ops[o]);
        } catch (const DivergenceError& e) {
          cells[k][o].error = e.what();
          if (!spec.keep_going) cells[k][o].failure = std::current_exception();
        } catch (const NonConvergenceError& e) {
          cells[k][o].error = e.what();
          if (!spec.keep_going) cells[k][o].failure = std::current_exception();
        } catch (...) {
          cells[k][o].failure = std::current_exception();
        }
      }
      ++done;
    }
  };
  // Every failure is kept in its cell, so the loop itself throws only Interrupted (a signal).
  const auto all = [&] { parallel_for(items, spec.threads, item); };
  if (spec.progress) {
    // The calling thread reports progress while the pool works.
    const int total = static_cast<int>(items * ops.size());
    std::exception_ptr stopped;
    std::atomic<bool> finished{false};
    std::thread runner([&] {
      try {
        all();
      } catch (...) {
        stopped = std::current_exception();
      }
      finished = true;
    });
    int reported = -1;
    while (done.load() < total && !finished.load()) {
      if (done.load() != reported) spec.progress(reported = done.load(), total);
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    runner.join();
    if (stopped) std::rethrow_exception(stopped);
    spec.progress(total, total);
  } else {
    all();
  }
  for (const auto& per_item : cells)
    for (const auto& c : per_item)
      if (c.failure) std::rethrow_exception(c.failure);

  SweepResult out;
  out.spec = spec;
  out.laminates_factored = static_cast<int>(thetas.size());
  for (std::size_t o = 0; o < ops.size(); ++o) {
    for (const double t : spec.theta_deg) {
      const Cell& c = cells[laminate_of.at(canonical_theta(t))][o];
      const Cell& m = cells[thetas.size()][o];
      SweepRow row;
      row.theta_deg = t;
      row.J = ops[o].J;
      row.beta75_deg = ops[o].beta75_deg;
      row.converged = c.error.empty() && m.error.empty();
      row.error = c.error.empty() ? m.error : c.error;
      row.composite = c.result;
      row.metal = m.result;
      out.rows.push_back(std::move(row));
    }
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

std::string sweep_csv(const SweepResult& result) {
  propopt_common::OutputText csv;
  csv << "theta_deg,J,beta75_deg,CT,CP,eta,converged,passes,tip_twist_deg,CT_metal,CP_metal,eta_metal,"
         "tip_twist_metal_deg,CT_rigid,CP_rigid,eta_rigid\n";
  csv << std::setprecision(8);
  for (const auto& r : result.rows) {
    csv << r.theta_deg << ',' << r.J << ',' << r.beta75_deg << ',';
    const auto& c = r.composite;
    const auto& m = r.metal;
    if (r.converged) {
      csv << c.CT << ',' << c.CP << ',' << c.eta << ",1," << c.passes << ',' << c.tip_twist_deg << ',' << m.CT << ','
          << m.CP << ',' << m.eta << ',' << m.tip_twist_deg << ',' << c.CT_rigid << ',' << c.CP_rigid << ','
          << c.eta_rigid << '\n';
    } else {
      csv << ",,,0,,,,,,,,,\n";  // no numbers for a point that did not converge
    }
  }
  return csv.str();
}

namespace {

struct Quantity {
  const char* file;
  const char* label;
  double CoupledResult::*field;
};

// One frame of Figs. 5-7 at one blade angle: a curve per J and, dashed in the same colour, the
// metal blade at that J (the paper's Fig. 5 shows beta75 = 15 deg only, one curve per J).
plot::LinePlot frame(const SweepResult& r, const Quantity& q, double beta) {
  plot::LinePlot p;
  p.title = "beta75 = " + formatted(beta, significant(3)) + " deg";
  p.x_label = "theta (deg)";
  p.y_label = q.label;
  p.x_tic_step = 30;
  p.reference_key = "metal blade (dashed)";
  for (const double j : r.spec.J) {
    plot::Curve curve;
    curve.label = "J = " + formatted(j, significant(3));
    double metal = 0;
    bool have_metal = false;
    for (const auto& row : r.rows) {
      if (row.J != j || row.beta75_deg != beta || !row.converged) continue;
      curve.x.push_back(row.theta_deg);
      curve.y.push_back(row.composite.*q.field);
      metal = row.metal.*q.field;
      have_metal = true;
    }
    p.curves.push_back(std::move(curve));
    if (have_metal) p.reference_lines.push_back({"", metal, false, static_cast<int>(p.curves.size()) - 1});
  }
  return p;
}

std::string figure_title(const SweepResult& r, const Quantity& q) {
  return std::string(q.label) + " versus theta, " + r.spec.laminate;
}

// All blade angles in one image: one panel each, side by side (two per row beyond two), so that
// curves of different blade angles are never drawn in one frame.
plot::PanelPlot figure(const SweepResult& r, const Quantity& q) {
  plot::PanelPlot p;
  p.title = figure_title(r, q);
  for (const double b : r.spec.beta75_deg) p.panels.push_back(frame(r, q, b));
  p.columns = p.panels.size() > 2 ? 2 : static_cast<int>(p.panels.size());
  const int rows = (static_cast<int>(p.panels.size()) + p.columns - 1) / p.columns;
  p.width = 650 * p.columns;
  p.height = 560 * rows;
  return p;
}

// One blade angle alone (fig*_beta<b>.png).
plot::LinePlot single_figure(const SweepResult& r, const Quantity& q, double beta) {
  plot::LinePlot p = frame(r, q, beta);
  p.title = figure_title(r, q) + ", " + p.title;
  return p;
}

}  // namespace

std::vector<std::string> write_sweep_outputs(const SweepResult& result, const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  OutputDir out(dir);  // joins the command's run on --out (atomic_output.hpp)
  out.write("sweep.csv", sweep_csv(result));

  const Quantity quantities[] = {{"fig5_CT", "C_T", &CoupledResult::CT},
                                 {"fig6_CP", "C_P", &CoupledResult::CP},
                                 {"fig7_eta", "eta", &CoupledResult::eta}};
  std::vector<std::string> warnings;
  plot::Batch batch(2);  // its images by two gnuplot processes (joins the batch of reproduce)
  auto collect = [&](const plot::Result& r) {
    if (r.failed() && !r.message.empty()) warnings.push_back(r.message);
  };
  for (const auto& q : quantities) {
    const fs::path png = dir / (std::string(q.file) + ".png");
    if (result.spec.beta75_deg.size() == 1) {
      collect(plot::render(single_figure(result, q, result.spec.beta75_deg.front()), png));
      continue;
    }
    collect(plot::render(figure(result, q), png));
    for (const double b : result.spec.beta75_deg)
      collect(plot::render(single_figure(result, q, b), dir / (std::string(q.file) + "_beta" + formatted(b, significant(4)) + ".png")));
  }
  for (const auto& f : batch.finish()) warnings.push_back(f.message);
  out.commit();  // with the figures: all or nothing
  return warnings;
}

}  // namespace propopt
