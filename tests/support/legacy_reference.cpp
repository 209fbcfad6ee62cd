#include "legacy_reference.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace legacy {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream s(line);
  std::string f;
  while (std::getline(s, f, ',')) fields.push_back(f);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

double number(const std::string& text, const std::filesystem::path& path) {
  std::size_t used = 0;
  const double v = std::stod(text, &used);
  if (text.find_first_not_of(' ', used) != std::string::npos)
    throw std::runtime_error(path.string() + ": not a number: \"" + text + "\"");
  return v;
}

}  // namespace

Trace read_trace(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path.string());
  std::string line;
  std::getline(in, line);
  const auto header = split(line);
  Trace t;
  for (const auto& h : header) {
    t.ndv += h.size() > 1 && h[0] == 'x' ? 1 : 0;
    t.ncon += h.size() > 1 && h[0] == 'g' ? 1 : 0;
  }
  const std::size_t expected = 2 + t.ndv + 1 + t.ncon + 2;
  if (header.size() != expected || header[0] != "call" || header[1] != "kind")
    throw std::runtime_error(path.string() + ": unexpected header \"" + line + "\"");
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto f = split(line);
    if (f.size() != expected) throw std::runtime_error(path.string() + ": bad row \"" + line + "\"");
    TraceRow r;
    std::size_t k = 0;
    r.call = std::stoi(f[k++]);
    r.kind = f[k++];
    for (std::size_t i = 0; i < t.ndv; ++i) r.x.push_back(number(f[k++], path));
    r.obj = number(f[k++], path);
    for (std::size_t j = 0; j < t.ncon; ++j) r.g.push_back(number(f[k++], path));
    r.infog = std::stoi(f[k++]);
    r.iter = std::stoi(f[k++]);
    t.rows.push_back(std::move(r));
  }
  return t;
}

std::vector<GradientRow> read_gradients(const std::filesystem::path& path, std::size_t ndv) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path.string());
  std::string line;
  std::getline(in, line);  // header
  std::vector<GradientRow> rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto f = split(line);
    if (f.size() < 2 + ndv) throw std::runtime_error(path.string() + ": bad row \"" + line + "\"");
    GradientRow r;
    r.call = std::stoi(f[0]);
    r.iter = std::stoi(f[1]);
    for (std::size_t i = 0; i < ndv; ++i) r.df.push_back(number(f[2 + i], path));
    if (f.size() > 2 + ndv && f[2 + ndv] != "na" && !f[2 + ndv].empty()) r.nac = std::stoi(f[2 + ndv]);
    for (std::size_t k = 3 + ndv; k < f.size(); ++k)
      if (!f[k].empty()) r.active.push_back(std::stoi(f[k]));
    rows.push_back(std::move(r));
  }
  return rows;
}

bool close_relative(double a, double b, double tol) {
  if (a == b) return true;
  return std::abs(a - b) <= tol * std::max(std::abs(a), std::abs(b));
}

std::vector<std::string> legacy_case_names(const std::filesystem::path& root) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(root))
    if (entry.is_directory() && std::filesystem::exists(entry.path() / "problem.json"))
      names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path.string());
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace legacy
