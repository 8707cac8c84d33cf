#include "ilc/sim/draws.hpp"

#include "ilc/io/csv.hpp"

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

namespace ilc {

Draws draw_uniform(int n, int iterations, std::uint64_t seed) {
  std::mt19937_64 gen(seed);
  Draws d;
  d.n = n;
  d.r.resize(static_cast<size_t>(iterations));
  for (auto& r : d.r) {
    r.resize(3 * n);
    for (int i = 0; i < 3 * n; ++i) r[i] = static_cast<double>(gen() >> 11) * 0x1.0p-53;
  }
  return d;
}

void initial_state(const InitialStateSpec& spec, const Vec& r, Vec& q0, Vec& dq0) {
  const Eigen::Index n = spec.q_base.size();
  q0.resize(n);
  dq0.resize(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    q0[j] = spec.q_base[j] + spec.q_spread[j] * r[n + 2 * j];         // (45)
    dq0[j] = spec.dq_base[j] + spec.dq_spread[j] * r[n + 2 * j + 1];
  }
}

Vec disturbance_scales(const Vec& r, int n) { return r.head(n); }

std::string draws_csv(const Draws& d) {
  std::string os = "k";
  for (int i = 1; i <= 3 * d.n; ++i) os += ",r" + std::to_string(i);
  os += '\n';
  for (size_t k = 0; k < d.r.size(); ++k) {
    os += std::to_string(k);
    for (Eigen::Index i = 0; i < d.r[k].size(); ++i) {
      os += ',';
      append_number(os, d.r[k][i]);  // shortest exact text: a replay is bit-identical
    }
    os += '\n';
  }
  return os;
}

Draws read_draws_csv(const std::string& path, int n, int iterations) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the draws file");
  auto fail = [&](int row, const std::string& col, const std::string& what) -> void {
    throw InputError(path + ": row " + std::to_string(row) + ", column " + col + ": " + what);
  };
  std::string line;
  std::getline(in, line);
  std::string expect = "k";
  for (int i = 1; i <= 3 * n; ++i) expect += ",r" + std::to_string(i);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != expect) fail(1, "header", "expected '" + expect + "', got '" + line + "'");
  Draws d;
  d.n = n;
  int row = 1;
  while (std::getline(in, line) && static_cast<int>(d.r.size()) < iterations) {
    ++row;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (static_cast<int>(cells.size()) != 3 * n + 1)
      fail(row, "-", "expected " + std::to_string(3 * n + 1) + " columns, got " +
                         std::to_string(cells.size()));
    auto number = [&](size_t c) {
      const std::string name = c == 0 ? "k" : "r" + std::to_string(c);
      try {
        size_t used = 0;
        const double v = std::stod(cells[c], &used);
        if (used != cells[c].size() || !std::isfinite(v)) throw std::invalid_argument("");
        return v;
      } catch (const std::exception&) {
        fail(row, name, "'" + cells[c] + "' is not a finite number");
      }
      return 0.0;
    };
    const double k = number(0);
    if (k != static_cast<double>(d.r.size()))
      fail(row, "k", "expected iteration " + std::to_string(d.r.size()) + ", got " + cells[0]);
    Vec r(3 * n);
    for (int i = 0; i < 3 * n; ++i) {
      r[i] = number(static_cast<size_t>(i + 1));
      if (r[i] < 0.0 || r[i] > 1.0)
        fail(row, "r" + std::to_string(i + 1), "= " + cells[static_cast<size_t>(i + 1)] +
                                                   ": must be in [0, 1], the range of (45)");
    }
    d.r.push_back(r);
  }
  if (static_cast<int>(d.r.size()) < iterations)
    throw InputError(path + ": has draws for " + std::to_string(d.r.size()) +
                     " iterations, the run needs " + std::to_string(iterations));
  return d;
}

}  // namespace ilc
