#include "conmin_lab/history.hpp"

#include <conmin/verdict.hpp>

#include "propopt/formats/json_numbers.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace propopt {

using nlohmann::json;

namespace {

// The step alpha with x = x0 + alpha*d (least squares: exact when x is on the line).
double step_along(const std::vector<double>& x, const std::vector<double>& x0, const std::vector<double>& d) {
  double num = 0, den = 0;
  for (std::size_t i = 0; i < d.size(); ++i) num += (x[i] - x0[i]) * d[i], den += d[i] * d[i];
  return den > 0 ? num / den : 0.0;
}

const char* kind_name(conmin::DirectionKind k) {
  switch (k) {
    case conmin::DirectionKind::steepest_descent: return "steepest descent";
    case conmin::DirectionKind::conjugate: return "conjugate (Fletcher-Reeves)";
    case conmin::DirectionKind::feasible: return "feasible direction (Zoutendijk)";
    case conmin::DirectionKind::none: return "none";
  }
  return "";
}

}  // namespace

double largest_violation(const std::vector<double>& g) {
  double m = 0;
  for (double v : g) m = std::max(m, v);
  return m;
}

std::vector<IterationView> iteration_views(const conmin::Summary& s, const std::vector<conmin::IterationState>& events) {
  std::vector<IterationView> views;
  for (const auto& h : s.history) {
    IterationView v;
    v.iter = h.iter;
    v.x = h.x, v.f = h.obj, v.g = h.g, v.alpha = h.alpha, v.active = h.active, v.violated = h.violated;
    if (!views.empty()) v.x_start = views.back().x, v.f_start = views.back().f, v.g_start = views.back().g;
    views.push_back(std::move(v));
  }
  for (const auto& e : events) {
    if (e.iter < 1 || static_cast<std::size_t>(e.iter) >= views.size()) continue;  // an unfinished iteration
    auto& v = views[static_cast<std::size_t>(e.iter)];
    if (e.event == conmin::SolverEvent::gradients) v.gradients = e;
    if (e.event == conmin::SolverEvent::direction) v.direction = e;
  }
  // Line-search trial points: the evaluations of iteration k that are not finite differences.
  for (const auto& c : s.calls) {
    if (c.gradient || c.finite_difference || c.iter < 1 || static_cast<std::size_t>(c.iter) >= views.size()) continue;
    auto& v = views[static_cast<std::size_t>(c.iter)];
    LineSearchTrial t;
    t.x = c.x, t.f = c.obj, t.g = c.g;
    t.alpha = v.direction ? step_along(c.x, v.x_start, v.direction->direction) : 0.0;
    v.trials.push_back(std::move(t));
  }
  for (auto& v : views) {
    // The iteration ends at the last trial evaluated at its final x (CONMIN may re-evaluate it).
    for (auto it = v.trials.rbegin(); it != v.trials.rend(); ++it)
      if (it->x == v.x) {
        it->accepted = true;
        break;
      }
  }
  return views;
}

std::string active_row_name(const ConminProblem& p, int ic, const conmin::IterationState& st) {
  const int ncon = static_cast<int>(p.ncon());
  if (ic <= ncon) return conmin::constraint_label(ic - 1, p.constraint_names);  // "g1 (stress in bar 1)"
  // Side rows follow the constraints in the order MS1 lists them.
  int k = 0;
  for (int entry : st.active) {
    if (entry <= ncon) continue;
    if (entry == ic) break;
    ++k;
  }
  if (static_cast<std::size_t>(k) >= st.side.size()) return "bound";
  const int b = st.side[static_cast<std::size_t>(k)];
  const auto& name = p.variable_names[static_cast<std::size_t>(std::abs(b) - 1)];
  return b < 0 ? name + " >= lower" : name + " <= upper";
}

std::string history_json(const ConminProblem& p, const std::vector<IterationView>& views) {
  json its = json::array();
  for (const auto& v : views) {
    json j = {{"iter", v.iter}, {"x", numbers(v.x)}, {"f", v.f}, {"g", numbers(v.g)},
              {"max_violation", largest_violation(v.g)}};
    if (v.iter > 0) {
      j["alpha"] = v.alpha;
      j["nac"] = v.active;
      j["nvc"] = v.violated;
      j["start"] = {{"x", numbers(v.x_start)}, {"f", v.f_start}, {"g", numbers(v.g_start)}};
    }
    if (v.gradients) {
      const auto& st = *v.gradients;
      json active = json::array();
      for (std::size_t k = 0; k < st.active.size(); ++k)
        active.push_back({{"name", active_row_name(p, st.active[k], st)},
                          {"g", st.active[k] <= static_cast<int>(p.ncon()) ? json(v.g_start[static_cast<std::size_t>(st.active[k] - 1)]) : json(nullptr)},
                          {"gradient", numbers(st.active_gradients[k])}});
      j["gradient_f"] = numbers(st.df);
      j["active"] = active;
      j["ct"] = st.ct;
      j["ctl"] = st.ctl;
    }
    if (v.direction) {
      const auto& d = *v.direction;
      json dir = {{"kind", kind_name(d.direction_kind)}, {"s", numbers(d.direction)}, {"slope", d.slope},
                  {"proposed_alpha", d.no_move ? json(nullptr) : json(d.proposed_alpha)}, {"no_move", d.no_move}};
      if (d.direction_kind == conmin::DirectionKind::feasible) {
        dir["push_off"] = numbers(d.push_off);
        dir["beta"] = d.beta;
        dir["violated_active"] = d.violated;
      }
      j["direction"] = dir;
    }
    json trials = json::array();
    for (const auto& t : v.trials)
      trials.push_back({{"alpha", t.alpha}, {"x", numbers(t.x)}, {"f", number_or_null(t.f)},
                        {"g", numbers(t.g)}, {"accepted", t.accepted}});
    if (v.iter > 0) j["trials"] = trials;
    its.push_back(j);
  }
  json root = {{"problem", p.name}, {"variables", p.variable_names},
               {"note", "x, gradients and directions in the problem's variables (unscaled); a direction s is the change "
                        "of x per unit step alpha, trial x = start x + alpha*s; active rows g_j >= CT (linear: CTL), "
                        "bounds as 'x >= lower'"},
               {"iterations", its}};
  return root.dump(1) + "\n";
}

}  // namespace propopt
