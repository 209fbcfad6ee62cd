// Parser of the stacking-sequence notation (laminate_spec.hpp).
#include "propopt/coupling/laminate_spec.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>

#include "propopt/base/errors.hpp"
#include "propopt/common/output_text.hpp"
#include "propopt/common/printable.hpp"

namespace propopt {
namespace {

[[noreturn]] void fail(std::string_view text, const std::string& why) {
  throw InputError("laminate \"" + std::string(text) + "\": " + why +
                   " (expected e.g. \"[0/90/theta]s\", \"[0/90/theta1/theta2]s\", \"[45/-45/0]\")");
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

bool is_identifier(std::string_view s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s.front())) || s.front() == '_')) return false;
  for (const char ch : s)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_')) return false;
  return true;
}

LaminatePly parse_ply(std::string_view text, std::string_view token, std::vector<std::string>& variables) {
  token = trim(token);
  if (token.empty()) fail(text, "empty ply between '/'");
  LaminatePly ply;
  std::string_view body = token;
  if (body.front() == '-' || body.front() == '+') {
    ply.sign = body.front() == '-' ? -1.0 : 1.0;
    body = trim(body.substr(1));
  }
  if (is_identifier(body)) {
    const std::string name(body);
    auto it = std::find(variables.begin(), variables.end(), name);
    if (it == variables.end()) it = variables.insert(variables.end(), name);
    ply.variable = static_cast<int>(it - variables.begin());
    return ply;
  }
  double value = 0.0;
  const auto [end, ec] = std::from_chars(body.data(), body.data() + body.size(), value);
  if (ec != std::errc{} || end != body.data() + body.size() || !std::isfinite(value))
    fail(text, "ply \"" + std::string(token) + "\" is neither a number nor a variable name");
  ply.angle_deg = ply.sign * value;
  ply.sign = 1.0;
  if (ply.angle_deg < -90.0 || ply.angle_deg > 90.0)
    fail(text, "ply angle " + std::string(token) + " is outside [-90, 90] degrees");
  return ply;
}

}  // namespace

LaminateSpec parse_laminate(std::string_view text) {
  LaminateSpec spec;
  spec.text = std::string(trim(text));
  std::string_view s = trim(text);
  // A newline or escape would end up in a report line or a picture's title: never part of a stack.
  if (propopt_common::has_control_character(text)) fail(text, "contains a control character (a newline, tab or escape)");
  if (s.empty() || s.front() != '[') fail(text, "must start with '['");
  const auto close = s.find(']');
  if (close == std::string_view::npos) fail(text, "missing ']'");
  const std::string_view suffix = trim(s.substr(close + 1));
  if (suffix == "s" || suffix == "S") {
    spec.symmetric = true;
  } else if (!suffix.empty()) {
    fail(text, "unexpected \"" + std::string(suffix) + "\" after ']' (only \"s\" = symmetric is allowed)");
  }
  std::string_view body = s.substr(1, close - 1);
  if (trim(body).empty()) fail(text, "no plies");
  while (true) {
    const auto slash = body.find('/');
    spec.half.push_back(parse_ply(text, body.substr(0, slash), spec.variables));
    if (slash == std::string_view::npos) break;
    body.remove_prefix(slash + 1);
  }
  return spec;
}

std::vector<double> LaminateSpec::ply_angles(std::span<const double> values) const {
  if (values.size() != variables.size()) {
    std::ostringstream msg;
    msg << "laminate \"" << text << "\" has " << variables.size() << " variable(s)";
    for (const auto& v : variables) msg << ' ' << v;
    msg << " but " << values.size() << " value(s) were given";
    throw InputError(msg.str());
  }
  std::vector<double> stack;
  stack.reserve(static_cast<std::size_t>(ply_count()));
  for (const auto& ply : half)
    stack.push_back(ply.variable < 0 ? ply.angle_deg : ply.sign * values[static_cast<std::size_t>(ply.variable)]);
  if (symmetric)
    for (auto it = half.rbegin(); it != half.rend(); ++it)
      stack.push_back(stack[static_cast<std::size_t>(half.rend() - it - 1)]);
  return stack;
}

std::string format_stack(std::span<const double> ply_angles_deg) {
  propopt_common::OutputText out;
  out << '[';
  for (std::size_t i = 0; i < ply_angles_deg.size(); ++i) out << (i ? "/" : "") << ply_angles_deg[i];
  out << ']';
  return out.str();
}

}  // namespace propopt
