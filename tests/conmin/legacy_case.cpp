#include "legacy_case.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace conmin_test {

std::string legacy_dir() { return std::string(PROPOPT_SOURCE_DIR) + "/reference/conmin-legacy"; }

namespace {

std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

double num(const std::string& s) { return std::strtod(s.c_str(), nullptr); }

}  // namespace

LegacyCase load_legacy_case(const std::string& name, bool r8) {
  LegacyCase lc;
  lc.name = name;
  const std::string dir = legacy_dir() + "/" + name + "/";
  std::ifstream rj(dir + (r8 ? "result.r8.json" : "result.json"));
  if (!rj) throw std::runtime_error("cannot open result json of " + name);
  const auto r = nlohmann::json::parse(rj);
  const auto& p = r.at("parameters");
  lc.setup.ndv = p.at("NDV");
  lc.setup.ncon = p.at("NCON");
  lc.setup.x0 = p.at("x0").get<std::vector<double>>();
  if (p.at("NSIDE").get<int>() != 0) {
    lc.setup.lower = p.at("vlb").get<std::vector<double>>();
    lc.setup.upper = p.at("vub").get<std::vector<double>>();
  }
  if (p.contains("isc")) lc.setup.isc = p.at("isc").get<std::vector<int>>();
  for (const char* key :
       {"NFDG",   "ITMAX",  "ICNDIR", "NSCAL", "FDCH",   "FDCHM",  "CT",     "CTMIN",
        "CTL",    "CTLMIN", "THETA",  "PHI",   "DELFUN", "DABFUN", "LINOBJ", "ITRM",
        "ALPHAX", "ABOBJ1", "N1",     "N2",    "N3",     "N4",     "N5"})
    if (p.contains(key)) conmin::set_by_name(lc.options, key, p.at(key).get<double>());
  if (p.contains("scal")) lc.options.scal = p.at("scal").get<std::vector<double>>();
  lc.options.constants =
      r8 ? conmin::Constants::double_literals : conmin::Constants::single_literals;
  lc.final_x = r.at("final").at("x").get<std::vector<double>>();
  lc.final_obj = r.at("final").at("obj").get<double>();
  lc.final_g = r.at("final").at("g").get<std::vector<double>>();
  lc.iterations = r.at("iterations");
  lc.termination = r.at("termination").get<std::vector<std::string>>();

  read_trace(lc, dir, r8);
  return lc;
}

void read_trace(LegacyCase& lc, const std::string& dir, bool r8) {
  const auto n = static_cast<std::size_t>(lc.setup.ndv);
  const auto m = static_cast<std::size_t>(lc.setup.ncon);
  for (const auto& row : read_csv(dir + "/" + (r8 ? "calls.r8.csv" : "calls.csv"))) {
    LegacyCall c;
    c.gradient = row.at(1) == "grad";
    for (std::size_t i = 0; i < n; ++i) c.x.push_back(num(row.at(2 + i)));
    c.obj = num(row.at(2 + n));
    for (std::size_t j = 0; j < m; ++j) c.g.push_back(num(row.at(3 + n + j)));
    c.finite_difference = row.at(3 + n + m) == "1";
    c.iter = std::stoi(row.at(4 + n + m));
    lc.calls.push_back(c);
  }
  for (const auto& row : read_csv(dir + "/" + (r8 ? "gradients.r8.csv" : "gradients.csv"))) {
    std::vector<double> df;
    for (std::size_t i = 0; i < n; ++i) df.push_back(num(row.at(2 + i)));
    lc.gradients.push_back(df);
    std::vector<int> ids;
    if (lc.options.nfdg == 1 && row.size() > 2 + n) {
      const auto nac = static_cast<std::size_t>(std::stoi(row.at(2 + n)));
      for (std::size_t k = 0; k < nac; ++k) ids.push_back(std::stoi(row.at(3 + n + k)));
    }
    lc.reported.push_back(ids);
  }
}

std::vector<double> constraint_jacobian(const std::string& name, const std::vector<double>& x) {
  if (name.rfind("hs21", 0) == 0) return {-1., 0.1};
  if (name.rfind("hs35", 0) == 0) return {1. / 3., 1. / 3., 2. / 3.};
  if (name == "tp37") return {1., 2., 2., -1., -2., -2.};
  if (name.rfind("manual_ex2", 0) == 0) {
    const double x1 = x[0], x2 = x[1], x3 = x[2], x4 = x[3];
    return {2 * x1 + 1, 2 * x2 - 1, 2 * x3 + 1, 2 * x4 - 1,  //
            2 * x1 - 1, 4 * x2,     2 * x3,     4 * x4 - 1,  //
            4 * x1 + 2, 2 * x2 - 1, 2 * x3,     -1.};
  }
  return {};
}

std::string read_case_file(const std::string& name, const std::string& file) {
  std::ifstream in(legacy_dir() + "/" + name + "/" + file);
  if (!in) throw std::runtime_error("cannot open " + name + "/" + file);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

ReplayResult replay(const LegacyCase& lc, double tol, std::ostream* report, int iprint,
                    const JacobianFunction& jacobian) {
  ReplayResult out;
  out.legacy_calls = lc.calls.size();
  conmin::Options options = lc.options;
  options.iprint = iprint;
  conmin::Solver solver(lc.setup, options, report);
  const auto n = static_cast<std::size_t>(lc.setup.ndv);
  std::size_t k = 0, grad_k = 0;
  for (auto r = solver.next(); r != conmin::Request::finished; r = solver.next()) {
    ++out.port_calls;
    const auto x = solver.x();
    if (k >= lc.calls.size()) {
      if (out.first_mismatch.empty()) out.first_mismatch = "port makes more calls than legacy";
      break;
    }
    const LegacyCall& c = lc.calls[k];
    const bool is_grad = r == conmin::Request::gradient;
    double worst = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double scale = std::max(std::abs(c.x[i]), 1e-300);
      worst = std::max(worst, std::abs(x[i] - c.x[i]) / scale);
    }
    if (is_grad != c.gradient || !(worst <= tol) || solver.iteration() != c.iter) {
      std::ostringstream msg;
      msg.precision(17);
      msg << "call " << k + 1 << ": legacy " << (c.gradient ? "grad" : "obj") << " iter " << c.iter
          << ", port " << (is_grad ? "grad" : "obj") << " iter " << solver.iteration()
          << ", rel dx " << worst << "; port x =";
      for (double v : x) msg << ' ' << v;
      msg << "; legacy x =";
      for (double v : c.x) msg << ' ' << v;
      out.first_mismatch = msg.str();
      break;
    }
    out.worst_relative_x = std::max(out.worst_relative_x, worst);
    ++out.matched_calls;
    if (is_grad) {
      const auto& df = lc.gradients.at(grad_k++);
      std::vector<double> dg;
      if (lc.options.nfdg == 1) {
        std::vector<int> wanted;
        for (int j : solver.wanted_constraint_gradients()) wanted.push_back(j + 1);
        if (wanted != lc.reported.at(grad_k - 1)) {
          out.first_mismatch = "call " + std::to_string(k + 1) + ": wanted constraint list differs";
          break;
        }
        const std::vector<double> xv(x.begin(), x.end());
        const auto jac = jacobian ? jacobian(xv) : constraint_jacobian(lc.name, xv);
        for (int j : solver.wanted_constraint_gradients())
          for (std::size_t i = 0; i < n; ++i)
            dg.push_back(jac[static_cast<std::size_t>(j) * n + i]);
      }
      solver.set_gradient(df, dg);
    } else {
      solver.set_values(c.obj, c.g);
    }
    ++k;
  }
  if (out.first_mismatch.empty() && k != lc.calls.size())
    out.first_mismatch =
        "port made " + std::to_string(k) + " calls, legacy " + std::to_string(lc.calls.size());
  out.x.assign(solver.x().begin(), solver.x().end());
  out.obj = solver.obj();
  out.g.assign(solver.g().begin(), solver.g().end());
  out.iterations = solver.iteration();
  out.termination = solver.termination_messages();
  return out;
}

ReferenceProblem reference_problem_of(const LegacyCase& lc, const std::string& problem) {
  auto rp = reference_problem(problem);
  rp.problem.lower = lc.setup.lower;
  rp.problem.upper = lc.setup.upper;
  rp.problem.isc = lc.setup.isc;
  return rp;
}

}  // namespace conmin_test
