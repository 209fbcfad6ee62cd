// The record of a constrained run's iterations (optimize_observer.hpp).
#include "propopt/studies/optimize/optimize_observer.hpp"

#include "propopt/studies/optimize/optimize_setup.hpp"

namespace propopt {
namespace {

const char* direction_name(conmin::DirectionKind k) {
  switch (k) {
    case conmin::DirectionKind::steepest_descent: return "steepest_descent";
    case conmin::DirectionKind::conjugate: return "conjugate";
    case conmin::DirectionKind::feasible: return "feasible";
    case conmin::DirectionKind::none: break;
  }
  return "none";
}

}  // namespace

void IterationRecorder::see(const conmin::IterationState& state) {
  if (state.event == conmin::SolverEvent::direction) direction_chosen(state);
  else if (state.event == conmin::SolverEvent::iteration) iteration_ended(state);
}

void IterationRecorder::direction_chosen(const conmin::IterationState& state) {
  current_ = {};
  current_.iter = state.iter;
  for (int j : state.active)
    if (j <= ncon_) current_.active.push_back(j);
  current_.side = state.side;
  current_.direction = direction_name(state.direction_kind);
  current_.beta = state.beta;
  current_.violated = state.violated;
}

void IterationRecorder::iteration_ended(const conmin::IterationState& state) {
  current_.iter = state.iter;
  current_.x_deg = in_degrees(form_, state.x);
  current_.F = state.obj;
  current_.g = state.g;
  iterations_.push_back(current_);
  current_ = {};
}

}  // namespace propopt
