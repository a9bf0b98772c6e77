// Particle-to-grid mapping kernels; see void_fraction_mapping.h.
#include "void_fraction_mapping.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <mutex>

namespace fluidbed::fluid {

namespace {

int clamp_or_wrap(const Grid &g, int d, int i)
{
  if (g.periodic[d]) {
    i %= g.n[d];
    return i < 0 ? i + g.n[d] : i;
  }
  return std::min(std::max(i, 0), g.n[d] - 1);
}

// add w to cell c of out, merging duplicates (lists are short)
void add(std::vector<CellWeight> &out, std::size_t c, double w)
{
  for (auto &cw : out)
    if (cw.cell == c) {
      cw.w += w;
      return;
    }
  out.push_back({c, w});
}

}  // namespace

// 1-D Gaussian weights of the cells in direction d: cell index -> integral of the normal density over the
// cell, with the mass beyond a wall mirrored back into the domain (reflecting boundary) or wrapped (periodic).
// The normal CDF is evaluated once per cell face (a face is shared by two cells).
void kernel_weights_1d(const Grid &g, int d, double x, double sigma, double cutoff,
                       std::vector<std::pair<int, double>> &w)
{
  w.clear();
  const double h = g.h[d], lo = g.lo[d];
  const int i0 = int(std::floor((x - cutoff * sigma - lo) / h));
  const int i1 = int(std::floor((x + cutoff * sigma - lo) / h));
  const double s = 1.0 / (std::sqrt(2.0) * sigma);
  auto cdf = [&](double z) { return 0.5 * std::erfc(-(z - x) * s); };
  double total = 0.0;
  double a = 0.0;  // truncated tails go to the end cells so the weights sum to 1 exactly
  for (int i = i0; i <= i1; i++) {
    const double b = (i == i1) ? 1.0 : cdf(lo + (i + 1) * h);
    double wi = b - a;
    a = b;
    int c = i;
    if (g.periodic[d]) {
      c = clamp_or_wrap(g, d, i);
    } else {
      // reflect about the walls until inside (cell i < 0 mirrors to -1 - i)
      const int n = g.n[d];
      while (c < 0 || c >= n) c = (c < 0) ? -1 - c : 2 * n - 1 - c;
    }
    bool merged = false;
    for (auto &p : w)
      if (p.first == c) {
        p.second += wi;
        merged = true;
        break;
      }
    if (!merged) w.push_back({c, wi});
    total += wi;
  }
  for (auto &p : w) p.second /= total;
}

double auto_kernel_sigma(const Grid &g)
{
  double h_multi = 0.0, h_any = g.h[0];
  for (int d = 0; d < 3; d++) {
    h_any = std::min(h_any, g.h[d]);
    if (g.n[d] > 1) h_multi = h_multi > 0.0 ? std::min(h_multi, g.h[d]) : g.h[d];
  }
  return h_multi > 0.0 ? h_multi : h_any;
}

const std::vector<std::array<double, 3>> &satellite_points(int per_axis)
{
  static std::mutex m;
  static std::map<int, std::vector<std::array<double, 3>>> cache;
  std::lock_guard<std::mutex> lock(m);
  auto it = cache.find(per_axis);
  if (it != cache.end()) return it->second;
  std::vector<std::array<double, 3>> pts;
  const double s = 2.0 / per_axis;  // cubic lattice of spacing s, cell centres, inside the unit ball
  for (int i = 0; i < per_axis; i++)
    for (int j = 0; j < per_axis; j++)
      for (int k = 0; k < per_axis; k++) {
        std::array<double, 3> q{{-1 + (i + 0.5) * s, -1 + (j + 0.5) * s, -1 + (k + 0.5) * s}};
        if (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] <= 1.0) pts.push_back(q);
      }
  // rescale so that the second moment equals the ball's, <x^2> = 1/5: the satellites then spread the volume
  // over the same extent as the particle
  double m2 = 0.0;
  for (const auto &q : pts) m2 += q[0] * q[0];
  m2 /= double(pts.size());
  const double scale = std::sqrt(0.2 / m2);
  for (auto &q : pts)
    for (double &v : q) v *= scale;
  return cache.emplace(per_axis, std::move(pts)).first->second;
}

void map_particle(const Grid &g, const MappingParams &p, const double x[3], const double semi[3], const double rot[9],
                  std::vector<CellWeight> &out)
{
  out.clear();
  if (p.kind == Mapping::Centre) {
    int ijk[3];
    for (int d = 0; d < 3; d++) ijk[d] = clamp_or_wrap(g, d, g.coord(d, x[d]));
    out.push_back({g.index(ijk[0], ijk[1], ijk[2]), 1.0});
    return;
  }
  if (p.kind == Mapping::Divided) {
    const auto &pts = satellite_points(p.satellites_per_axis);
    const double w = 1.0 / double(pts.size());
    for (const auto &q : pts) {
      const double b[3] = {semi[0] * q[0], semi[1] * q[1], semi[2] * q[2]};
      int ijk[3];
      for (int d = 0; d < 3; d++) {
        const double xd = x[d] + rot[3 * d] * b[0] + rot[3 * d + 1] * b[1] + rot[3 * d + 2] * b[2];
        ijk[d] = clamp_or_wrap(g, d, g.coord(d, xd));
      }
      add(out, g.index(ijk[0], ijk[1], ijk[2]), w);
    }
    return;
  }
  // Kernel: separable Gaussian, exact cell integrals
  thread_local std::vector<std::pair<int, double>> w1[3];
  for (int d = 0; d < 3; d++) kernel_weights_1d(g, d, x[d], p.sigma, p.cutoff, w1[d]);
  for (const auto &a : w1[2])
    for (const auto &b : w1[1])
      for (const auto &c : w1[0]) out.push_back({g.index(c.first, b.first, a.first), a.second * b.second * c.second});
}

}  // namespace fluidbed::fluid
