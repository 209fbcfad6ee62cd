// What a constrained ply-angle optimization records of each CONMIN iteration (optimize.hpp's
// ConstrainedIteration): the active set and the kind of direction when CONMIN has chosen it, the
// iterate when the iteration ends. It reads CONMIN's read-only observer events and changes nothing
// of the run. Internal to optimize_plies.
#pragma once

#include <utility>
#include <vector>

#include "propopt/studies/optimize/optimize.hpp"

namespace propopt {

class IterationRecorder {
 public:
  // `form` converts the iterates to degrees; `ncon` design constraints (rows above are bounds).
  IterationRecorder(const ObjectiveFormulation& form, int ncon) : form_(form), ncon_(ncon) {}

  void see(const conmin::IterationState& state);
  std::vector<ConstrainedIteration> take() { return std::move(iterations_); }

 private:
  void direction_chosen(const conmin::IterationState& state);
  void iteration_ended(const conmin::IterationState& state);

  const ObjectiveFormulation& form_;
  int ncon_;
  ConstrainedIteration current_;
  std::vector<ConstrainedIteration> iterations_;
};

}  // namespace propopt
