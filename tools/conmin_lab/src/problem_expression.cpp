// muparser set-up for CONMIN problem files: Fortran-faithful arithmetic (see the header).
#include "conmin_lab/problem_expression.hpp"

#include <muParser.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>

namespace propopt {

namespace {

// x^n for n >= 1 by the right-to-left binary method: the squares x, x^2, x^4, ... are formed in
// turn and multiplied into the result for every set bit of n, lowest first. This is the order of
// libgcc's __powidf2, which gfortran -O0 calls for x**n with an integer n (x**5 = x*((x*x)*(x*x))).
double positive_integer_power(double base, unsigned n) {
  double result = (n % 2 != 0) ? base : 1.0;
  while ((n >>= 1) != 0) {
    base = base * base;
    if (n % 2 != 0) result = result * base;
  }
  return result;
}

// Arithmetic of the Fortran driver: one IEEE operation each, in the order written.
double plus(double a, double b) { return a + b; }
double subtract(double a, double b) { return a - b; }
double multiply(double a, double b) { return a * b; }
double divide(double a, double b) { return a / b; }

bool is_identifier(const std::string& name) {
  if (name.empty() || !(std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_'))
    return false;
  for (const char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

double fortran_power(double base, double exponent) {
  if (std::trunc(exponent) == exponent && std::abs(exponent) <= kMaxExpandedPower) {
    const int n = static_cast<int>(exponent);
    if (n == 0) return 1.0;  // gfortran: x**0 = 1 for every x
    const double magnitude = positive_integer_power(base, static_cast<unsigned>(std::abs(n)));
    return n > 0 ? magnitude : 1.0 / magnitude;
  }
  return std::pow(base, exponent);
}

struct ExpressionSet::Impl {
  std::vector<std::string> names;
  // muparser binds variables by address: one storage shared by every parser of the set.
  std::unique_ptr<double[]> values;
  std::vector<std::unique_ptr<mu::Parser>> parsers;
  std::vector<std::string> fields;
  std::vector<std::string> texts;

  std::unique_ptr<mu::Parser> make_parser() const {
    auto p = std::make_unique<mu::Parser>();
    p->EnableOptimizer(false);
    // Replace the built-in binary operators (whose ^ calls pow) by Fortran's; the unary signs
    // stay muparser's. Precedence and associativity as in Fortran (** binds right).
    p->EnableBuiltInOprt(false);
    p->DefineOprt("+", plus, mu::prADD_SUB, mu::oaLEFT);
    p->DefineOprt("-", subtract, mu::prADD_SUB, mu::oaLEFT);
    p->DefineOprt("*", multiply, mu::prMUL_DIV, mu::oaLEFT);
    p->DefineOprt("/", divide, mu::prMUL_DIV, mu::oaLEFT);
    p->DefineOprt("^", fortran_power, mu::prPOW, mu::oaRIGHT);
    p->DefineConst("pi", std::numbers::pi);
    for (std::size_t i = 0; i < names.size(); ++i) p->DefineVar(names[i], &values[i]);
    return p;
  }
};

ExpressionSet::ExpressionSet(std::vector<std::string> variable_names) : impl_(std::make_unique<Impl>()) {
  std::set<std::string> seen;
  for (const auto& name : variable_names) {
    if (!is_identifier(name))
      throw std::invalid_argument("variables: name \"" + name +
                                  "\" is not an identifier (letters, digits, _; not starting with a digit)");
    if (!seen.insert(name).second)
      throw std::invalid_argument("variables: name \"" + name + "\" is used twice");
    if (name == "pi" || name == "_pi" || name == "_e")
      throw std::invalid_argument("variables: name \"" + name + "\" is a reserved constant");
  }
  impl_->names = std::move(variable_names);
  impl_->values = std::make_unique<double[]>(impl_->names.size());
  // Reject names that collide with muparser functions (e.g. a variable called "sin"). muparser's
  // own objection (a name too long, ...) is a mu::ParserError, no std::exception: mapped here.
  std::unique_ptr<mu::Parser> probe;
  try {
    probe = impl_->make_parser();
  } catch (const mu::Parser::exception_type& e) {
    throw std::invalid_argument("variables: name \"" + e.GetToken() + "\" is not accepted: " + e.GetMsg());
  }
  for (const auto& name : impl_->names)
    if (probe->GetFunDef().count(name) != 0)
      throw std::invalid_argument("variables: name \"" + name + "\" is the name of a function");
}

ExpressionSet::~ExpressionSet() = default;

std::size_t ExpressionSet::add(const std::string& text, const std::string& field) {
  auto parser = impl_->make_parser();
  try {
    parser->SetExpr(text);
    for (const auto& [name, address] : parser->GetUsedVar()) {
      (void)address;
      if (std::find(impl_->names.begin(), impl_->names.end(), name) == impl_->names.end())
        throw std::invalid_argument(field + ": \"" + text + "\" names an unknown variable \"" + name +
                                    "\" (the variables are " + joined(impl_->names) + ")");
    }
    (void)parser->Eval();  // forces the full parse; the value is not used
    // muparser reads "a, b" as two expressions and returns the last: one field, one expression.
    if (parser->GetNumResults() != 1)
      throw std::invalid_argument(field + ": \"" + text + "\" holds " + std::to_string(parser->GetNumResults()) +
                                  " comma-separated expressions; a field is one expression");
  } catch (const mu::Parser::exception_type& e) {
    throw std::invalid_argument(field + ": cannot parse \"" + text + "\": " + e.GetMsg());
  }
  impl_->parsers.push_back(std::move(parser));
  impl_->fields.push_back(field);
  impl_->texts.push_back(text);
  return impl_->parsers.size() - 1;
}

std::size_t ExpressionSet::size() const { return impl_->parsers.size(); }
const std::string& ExpressionSet::field(std::size_t index) const { return impl_->fields.at(index); }
const std::string& ExpressionSet::text(std::size_t index) const { return impl_->texts.at(index); }

void ExpressionSet::set_point(std::span<const double> x) {
  if (x.size() != impl_->names.size())
    throw std::invalid_argument("point has " + std::to_string(x.size()) + " values, expected " +
                                std::to_string(impl_->names.size()));
  for (std::size_t i = 0; i < x.size(); ++i) impl_->values[i] = x[i];
}

double ExpressionSet::evaluate(std::size_t index) {
  try {
    return impl_->parsers.at(index)->Eval();
  } catch (const mu::Parser::exception_type& e) {
    throw std::runtime_error(impl_->fields.at(index) + ": evaluation failed: " + e.GetMsg());
  }
}

}  // namespace propopt
