// Setting the CONMIN controls by their legacy names.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <conmin/options.hpp>
#include <stdexcept>
#include <string>

namespace conmin {

namespace {

// A value as a message shows it: 6 significant digits, never the 300 of std::to_string(1e300).
std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string upper(std::string_view name) {
  std::string out(name);
  for (char& ch : out) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return out;
}

int* integer_option(Options& o, const std::string& key) {
  if (key == "IPRINT") return &o.iprint;
  if (key == "ITMAX") return &o.itmax;
  if (key == "ICNDIR") return &o.icndir;
  if (key == "NSCAL") return &o.nscal;
  if (key == "NFDG") return &o.nfdg;
  if (key == "LINOBJ") return &o.linobj;
  if (key == "ITRM") return &o.itrm;
  if (key == "N1") return &o.n1;
  if (key == "N2") return &o.n2;
  if (key == "N3") return &o.n3;
  if (key == "N4") return &o.n4;
  if (key == "N5") return &o.n5;
  return nullptr;
}

double* real_option(Options& o, const std::string& key) {
  if (key == "DELFUN") return &o.delfun;
  if (key == "DABFUN") return &o.dabfun;
  if (key == "FDCH") return &o.fdch;
  if (key == "FDCHM") return &o.fdchm;
  if (key == "CT") return &o.ct;
  if (key == "CTMIN") return &o.ctmin;
  if (key == "CTL") return &o.ctl;
  if (key == "CTLMIN") return &o.ctlmin;
  if (key == "ALPHAX") return &o.alphax;
  if (key == "ABOBJ1") return &o.abobj1;
  if (key == "THETA") return &o.theta;
  if (key == "PHI") return &o.phi;
  return nullptr;
}

}  // namespace

const std::vector<std::string>& option_names() {
  static const std::vector<std::string> names = {
      "DELFUN", "DABFUN", "FDCH", "FDCHM",  "CT",   "CTMIN", "CTL",      "CTLMIN", "ALPHAX",
      "ABOBJ1", "THETA",  "PHI",  "IPRINT", "NFDG", "NSCAL", "LINOBJ",   "ITMAX",  "ITRM",
      "ICNDIR", "N1",     "N2",   "N3",     "N4",   "N5",    "CONSTANTS"};
  return names;
}

void set_by_name(Options& options, std::string_view name, double value) {
  const std::string key = upper(name);
  if (!std::isfinite(value)) throw std::invalid_argument("option " + key + " must be finite");
  if (key == "CONSTANTS") {
    if (value != 0 && value != 1)
      throw std::invalid_argument("option CONSTANTS must be 0 (legacy) or 1 (double)");
    options.constants = value == 0 ? Constants::single_literals : Constants::double_literals;
    return;
  }
  if (int* target = integer_option(options, key)) {
    if (value != std::floor(value) || std::abs(value) > 1e9)
      throw std::invalid_argument("option " + key + " must be an integer in [-1e9, 1e9], got " +
                                  short_number(value));
    *target = static_cast<int>(value);
    return;
  }
  if (double* target = real_option(options, key)) {
    *target = value;
    return;
  }
  throw std::invalid_argument("unknown CONMIN option \"" + std::string(name) +
                              "\" (known: DELFUN, DABFUN, FDCH, FDCHM, CT, CTMIN, CTL, CTLMIN, "
                              "ALPHAX, ABOBJ1, THETA, PHI, IPRINT, NFDG, NSCAL, LINOBJ, ITMAX, "
                              "ITRM, ICNDIR, N1..N5, CONSTANTS)");
}

void check_controls(const Options& options) {
  if (options.iprint < 0 || options.iprint > 5)
    throw std::invalid_argument("IPRINT must be in 0..5, got " + std::to_string(options.iprint));
  if (options.nfdg < 0 || options.nfdg > 2)
    throw std::invalid_argument("NFDG must be 0, 1 or 2, got " + std::to_string(options.nfdg));
}

void set_constants_by_name(Options& options, std::string_view value) {
  const std::string v = upper(value);
  if (v == "LEGACY" || v == "SINGLE") {
    options.constants = Constants::single_literals;
  } else if (v == "DOUBLE") {
    options.constants = Constants::double_literals;
  } else {
    throw std::invalid_argument("option constants must be \"legacy\" or \"double\", got \"" +
                                std::string(value) + "\"");
  }
}

double get_by_name(const Options& options, std::string_view name) {
  Options copy = options;
  const std::string key = upper(name);
  if (key == "CONSTANTS") return options.constants == Constants::single_literals ? 0 : 1;
  if (int* target = integer_option(copy, key)) return *target;
  if (double* target = real_option(copy, key)) return *target;
  throw std::invalid_argument("unknown CONMIN option \"" + std::string(name) + "\"");
}

}  // namespace conmin
