// Expressions of a CONMIN problem file (muparser), evaluated the way the legacy Fortran driver
// computed them, so that traces can match the reference runs to the last bit:
//   * no bytecode optimizer: muparser's optimizer folds and reassociates, e.g. (x+1)*3 becomes
//     x*3+3, which rounds differently from what the Fortran compiler emits;
//   * an integral power is a chain of multiplications in the order gfortran -O0 uses for x**n with
//     an integer n (libgcc's __powidf2: x**2 = x*x, x**3 = x*(x*x), x**5 = x*((x*x)*(x*x))),
//     instead of libm's pow.
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace propopt {

// Exponents up to this magnitude are expanded into multiplications (see fortran_power).
inline constexpr int kMaxExpandedPower = 1 << 30;

// x^e as gfortran -O0 evaluates x**n: for an integral e with |e| <= kMaxExpandedPower, the
// right-to-left binary method of libgcc's __powidf2 (checked bit for bit against gfortran 12 for
// n = 2..8 and -3), and 1/x^|n| for n < 0. Any other exponent (e.g. 0.5) uses std::pow, as
// Fortran's x**0.5d0 does.
double fortran_power(double base, double exponent);

// A set of expressions over one list of design variables. Compiling checks the syntax and that
// every name is a variable, the constant `pi` or a function; errors name the field.
// Not thread-safe: evaluate from one thread at a time (the problem wrapper serializes).
class ExpressionSet {
 public:
  explicit ExpressionSet(std::vector<std::string> variable_names);
  ~ExpressionSet();
  ExpressionSet(const ExpressionSet&) = delete;
  ExpressionSet& operator=(const ExpressionSet&) = delete;

  // Compiles `text`; `field` (e.g. "constraints[2].gradient[1]") names it in error messages.
  // Throws std::invalid_argument when the text does not parse or names an unknown variable.
  std::size_t add(const std::string& text, const std::string& field);

  std::size_t size() const;
  const std::string& field(std::size_t index) const;
  const std::string& text(std::size_t index) const;

  // Sets the point at which the following evaluations are made (size = number of variables).
  void set_point(std::span<const double> x);
  // Value of expression `index` at the current point (may be NaN or Inf: the caller checks).
  double evaluate(std::size_t index);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace propopt
