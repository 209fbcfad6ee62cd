#include "conmin_lab/explain.hpp"
#include "propopt/common/number_text.hpp"
#include "propopt/common/output_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace propopt {

namespace {

using propopt_common::shown_number;

std::string vec(const std::vector<double>& v) {
  std::string s = "(";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + shown_number(v[i]);
  return s + ")";
}

std::string point(const ConminProblem& p, const std::vector<double>& x) {
  std::string s;
  for (std::size_t i = 0; i < x.size(); ++i) s += (i ? ", " : "") + p.variable_names[i] + " = " + shown_number(x[i]);
  return s;
}

// The constraints in words: violated (g > 0), active (CT <= g <= 0) or satisfied.
std::string constraint_status(const ConminProblem& p, const std::vector<double>& g, double ct, double ctl,
                              double ctmin, double ctlmin) {
  if (g.empty()) return "no constraints";
  std::vector<std::string> violated, active;
  for (std::size_t j = 0; j < g.size(); ++j) {
    const std::string name = conmin::constraint_label(static_cast<int>(j), p.constraint_names) + " = " + shown_number(g[j]);
    const double thickness = p.isc[j] > 0 ? ctl : ct;
    const double tolerated = p.isc[j] > 0 ? ctlmin : ctmin;
    if (g[j] > 0)
      violated.push_back(name + " (violated by " + shown_number(g[j]) +
                         (g[j] <= tolerated ? ", inside CTMIN = " + shown_number(tolerated) + ": CONMIN counts it as satisfied)"
                                            : ")"));
    else if (g[j] >= thickness) active.push_back(name);
  }
  std::string s;
  if (!violated.empty()) {
    s += "violated: ";
    for (std::size_t k = 0; k < violated.size(); ++k) s += (k ? ", " : "") + violated[k];
  }
  if (!active.empty()) {
    s += std::string(s.empty() ? "" : "; ") + "active (inside the thickness CT = " + shown_number(ct) + "): ";
    for (std::size_t k = 0; k < active.size(); ++k) s += (k ? ", " : "") + active[k];
  }
  const auto others = g.size() - violated.size() - active.size();
  if (others > 0) s += std::string(s.empty() ? "" : "; ") + std::to_string(others) + " satisfied with margin";
  return s;
}

std::string restart_reason(const IterationView& v, const conmin::Summary& s) {
  const int before = v.gradients ? v.gradients->kcount : 0;
  if (before == 0)
    return "it is the first unconstrained iteration (the start, or the previous iteration had active constraints, or "
           "the variables were just rescaled), so there is no previous direction to build on";
  if (before + 1 > s.effective_options.icndir)
    return "the conjugate sequence restarts every ICNDIR = " + std::to_string(s.effective_options.icndir) +
           " iterations";
  if (v.direction && v.direction->slow_progress == 2)
    return "the objective changed by less than DELFUN in the last iterations (IOBJ = 2), which restarts the method";
  return "the previous direction could not be used";
}

void explain_direction(std::ostringstream& out, const ConminProblem& p, const IterationView& v,
                       const conmin::Summary& s) {
  const auto& d = *v.direction;
  switch (d.direction_kind) {
    case conmin::DirectionKind::steepest_descent:
      out << "- **Direction: steepest descent**, s = -grad f scaled to a largest component of 1, because "
          << restart_reason(v, s) << ".\n";
      break;
    case conmin::DirectionKind::conjugate:
      out << "- **Direction: conjugate (Fletcher-Reeves)**, s = -grad f + beta s_previous with beta = "
             "|grad f|^2 / |grad f_previous|^2: iteration "
          << d.kcount << " of the sequence (restart after ICNDIR = " << s.effective_options.icndir << ").\n";
      break;
    case conmin::DirectionKind::feasible: {
      out << "- **Direction: feasible direction (Zoutendijk)**: with active constraints CONMIN solves the sub-problem "
             "max beta subject to s.grad f + beta <= 0 (the objective decreases) and s.grad g_j + theta_j beta <= 0 "
             "(s points away from each active g_j, pushed off by theta_j), |s_i| <= 1.\n";
      out << "  - push-off factors theta_j = THETA (1 - g_j/CT)^2 (0 for a satisfied linear constraint, at most 50): ";
      for (std::size_t k = 0; k < d.push_off.size() && v.gradients && k < v.gradients->active.size(); ++k)
        out << (k ? ", " : "") << active_row_name(p, v.gradients->active[k], *v.gradients) << ": " << shown_number(d.push_off[k]);
      out << ".\n";
      if (d.violated > 0)
        out << "  - " << d.violated
            << " active constraint(s) are violated beyond CTMIN: the modified sub-problem puts feasibility first "
               "(the objective enters with the weight PHI) and the step is sized to reach g = 0.\n";
      out << "  - the sub-problem's answer: beta = " << shown_number(d.beta)
          << (d.no_move ? " < 1e-6: no direction both decreases f and keeps the active constraints satisfied, so "
                          "CONMIN does not move this iteration (a Kuhn-Tucker point in its sense, or a corner it cannot "
                          "leave).\n"
                        : " > 0: s decreases f and moves into the feasible side.\n");
      break;
    }
    case conmin::DirectionKind::none:
      break;
  }
  if (d.no_move) return;
  out << "- s = " << vec(d.direction) << "; slope s.grad f = " << shown_number(d.slope)
      << (d.slope < 0 ? " (downhill)" : " (not downhill)") << "; the first trial step is alpha = " << shown_number(d.proposed_alpha)
      << " (limited so that f changes by about ABOBJ1 and no variable by more than ALPHAX).\n";
}

std::string trial_fate(const ConminProblem& p, const LineSearchTrial& t, const IterationView& v, double ctam) {
  if (t.accepted) return "**accepted**: the search ends here";
  for (std::size_t j = 0; j < t.g.size(); ++j)
    if (t.g[j] > ctam && p.isc[j] == 0)
      return "not kept: " + conmin::constraint_label(static_cast<int>(j), p.constraint_names) + " = " + shown_number(t.g[j]) +
             " is beyond CTMIN (" + shown_number(ctam) +
             "), so the search steps back towards g = 0";
  if (t.f >= v.f_start) return "not kept: f is not below the start (" + shown_number(v.f_start) + "), so the step is reduced";
  if (t.f > v.f) return "not kept: a later trial is lower";
  return "not kept: the search interpolates for a better step";
}

void explain_iteration(std::ostringstream& out, const ConminProblem& p, const IterationView& v,
                       const conmin::Summary& s) {
  out << "\n## Iteration " << v.iter << "\n\n";
  const double ct = v.gradients ? v.gradients->ct : s.effective_options.ct;
  const double ctl = v.gradients ? v.gradients->ctl : s.effective_options.ctl;
  out << "- Start: " << point(p, v.x_start) << "; f = " << shown_number(v.f_start) << ".\n";
  const double ctmin = std::abs(s.effective_options.ctmin), ctlmin = std::abs(s.effective_options.ctlmin);
  if (!p.isc.empty()) out << "- Constraints: " << constraint_status(p, v.g_start, ct, ctl, ctmin, ctlmin) << ".\n";
  if (v.gradients) {
    out << "- grad f = " << vec(v.gradients->df) << ".\n";
    if (!v.gradients->side.empty()) {
      out << "- At a bound:";
      for (const int b : v.gradients->side)
        out << ' ' << p.variable_names[static_cast<std::size_t>(std::abs(b) - 1)] << (b < 0 ? " (lower)" : " (upper)");
      out << ".\n";
    }
  }
  if (v.direction) explain_direction(out, p, v, s);
  const double ctam = v.direction ? v.direction->ctam : std::abs(s.effective_options.ctmin);
  if (!v.trials.empty()) {
    out << "\n| trial | alpha | f | largest g | what became of it |\n| ---: | ---: | ---: | ---: | --- |\n";
    for (std::size_t k = 0; k < v.trials.size(); ++k) {
      const auto& t = v.trials[k];
      out << "| " << k + 1 << " | " << shown_number(t.alpha) << " | " << shown_number(t.f) << " | "
          << (t.g.empty() ? std::string("-") : shown_number(*std::max_element(t.g.begin(), t.g.end()))) << " | "
          << trial_fate(p, t, v, ctam) << " |\n";
    }
    out << "\n";
  }
  if (v.x == v.x_start) {
    out << "- No move: " << (v.trials.empty() ? "there was no line search" : "no trial point was kept")
        << ", so the iteration ends where it started (f = " << shown_number(v.f) << ").\n";
    return;
  }
  out << "- Step: alpha = " << shown_number(v.alpha) << " to " << point(p, v.x) << "; f " << shown_number(v.f_start) << " -> "
      << shown_number(v.f) << " (change " << shown_number(v.f - v.f_start) << ")";
  if (!v.g.empty()) out << "; largest g = " << shown_number(*std::max_element(v.g.begin(), v.g.end()));
  out << ".\n";
}

// "CONMIN moved x1 = 5 onto its upper bound 3": a start outside its bounds, which CONMIN moves
// before its first request without a word in the legacy report.
std::string moved_start(const ConminProblem& p) {
  const auto inside = p.initial_in_bounds();
  std::string moves;
  for (std::size_t i = 0; i < inside.size(); ++i)
    if (inside[i] != p.initial[i])
      moves += std::string(moves.empty() ? "" : ", ") + p.variable_names[i] + " = " + shown_number(p.initial[i]) + " onto its " +
               (inside[i] < p.initial[i] ? "upper" : "lower") + " bound " + shown_number(inside[i]);
  if (moves.empty()) return "";
  return "\nThe start was outside its bounds: CONMIN moved " + moves + " before its first evaluation.\n";
}

// Plain words for what the legacy stop lines and CTMIN mean at the final point.
void explain_stop_details(std::ostringstream& out, const ConminProblem& p, const conmin::Summary& s) {
  const bool nfeasct_line = std::find(s.termination_messages.begin(), s.termination_messages.end(),
                                      "NFEASCT CONSECUTIVE ITERATIONS FAILED TO PRODUCE A   FEASIBLE DESIGN") !=
                            s.termination_messages.end();
  if (nfeasct_line && p.ncon() == 0)
    out << "- The line \"NFEASCT CONSECUTIVE ITERATIONS FAILED TO PRODUCE A FEASIBLE DESIGN\" is a quirk of the "
           "legacy code, not a reason for the stop: this problem has no constraints, so every design is feasible. "
           "CONMIN only sets its limit NFEASCT when there are constraints, and the legacy build prints the line when "
           "the count of infeasible iterations (0) reaches that unset limit (0) (conmin/README.md, 12.5).\n";
  const double ctmin = std::abs(s.effective_options.ctmin), ctlmin = std::abs(s.effective_options.ctlmin);
  for (std::size_t j = 0; j < s.g.size(); ++j) {
    const double tolerated = j < p.isc.size() && p.isc[j] > 0 ? ctlmin : ctmin;
    if (s.g[j] > 0 && s.g[j] <= tolerated)
      out << "- " << conmin::constraint_label(static_cast<int>(j), p.constraint_names) << " ends at g = " << shown_number(s.g[j])
          << ", between 0 and " << (p.isc[j] > 0 ? "CTLMIN" : "CTMIN") << " = " << shown_number(tolerated)
          << ": CONMIN counts it as satisfied although it is violated. For a design with g <= 0, lower "
          << (p.isc[j] > 0 ? "CTLMIN" : "CTMIN") << " (options." << (p.isc[j] > 0 ? "CTLMIN" : "CTMIN")
          << " in the problem file) or tighten the constraint by that margin.\n";
  }
}

}  // namespace

std::string explain_run(const ConminProblem& p, const conmin::Summary& s, const std::vector<IterationView>& views,
                        const ConminVerdict& verdict) {
  propopt_common::OutputText out;
  out << "# How CONMIN solved " << p.name << "\n\n"
      << "Method of feasible directions (Vanderplaats 1973): with no active constraint each iteration is an "
         "unconstrained step (steepest descent or Fletcher-Reeves conjugate directions); with active constraints "
         "(g_j >= CT, the constraint thickness) it solves Zoutendijk's direction-finding sub-problem. Then a line "
         "search along s picks the step alpha.\n\n";
  if (!views.empty()) {
    out << "Start: " << point(p, views.front().x) << "; f = " << shown_number(views.front().f);
    if (!views.front().g.empty())
      out << "; " << constraint_status(p, views.front().g, s.effective_options.ct, s.effective_options.ctl,
                                       std::abs(s.effective_options.ctmin), std::abs(s.effective_options.ctlmin));
    out << ".\n";
  }
  out << moved_start(p);
  for (const auto& v : views)
    if (v.iter > 0) explain_iteration(out, p, v, s);
  out << "\n## Why it stopped\n\n- " << verdict.stop << " (CONMIN's own words:";
  for (const auto& m : s.termination_messages) out << " \"" << m << "\"";
  if (s.termination_messages.empty()) out << " " << s.reason_text;
  out << ").\n";
  explain_stop_details(out, p, s);
  out << "- Verdict of the first-order check at the final point: **" << verdict.verdict.text << "**.\n";
  if (verdict.checked) {
    const auto& k = verdict.verdict.kkt;
    out << "- stationarity residual " << shown_number(k.stationarity) << " (" << shown_number(100 * k.stationarity_relative)
        << "% of the objective's sensitivity), largest violation " << shown_number(k.max_violation) << ", complementarity "
        << shown_number(k.complementarity) << "; gradients: " << verdict.gradients_used << ".\n";
  }
  return out.str();
}

}  // namespace propopt
