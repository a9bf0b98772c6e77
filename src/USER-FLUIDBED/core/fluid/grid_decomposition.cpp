// The fluid grid over the particles' domain decomposition; see grid_decomposition.h.
#include "grid_decomposition.h"

#include <algorithm>
#include <cmath>

namespace fluidbed::fluid {

CellBox owned_box(const Grid &g, const double sublo[3], const double subhi[3], const bool first[3],
                  const bool last[3])
{
  CellBox b;
  for (int d = 0; d < 3; d++) {
    auto first_at_or_above = [&](double x) {
      const double q = std::ceil((x - g.lo[d]) / g.h[d] - 0.5);
      return int(std::max(0.0, std::min(double(g.n[d]), q)));
    };
    b.lo[d] = first_at_or_above(sublo[d]);
    b.hi[d] = first_at_or_above(subhi[d]);
    if (last[d]) b.hi[d] = g.n[d];
    if (first[d]) b.lo[d] = 0;
    if (b.hi[d] < b.lo[d]) b.hi[d] = b.lo[d];
  }
  return b;
}

std::array<int, 3> mapping_halo(const Grid &g, const MappingParams &m, double rmax, double skin)
{
  double reach = 0.0;
  if (m.kind == Mapping::Divided) reach = rmax;
  else if (m.kind == Mapping::Kernel) reach = m.cutoff * m.sigma;
  reach += skin;
  std::array<int, 3> h;
  for (int d = 0; d < 3; d++) h[d] = 1 + int(std::ceil(reach / g.h[d]));
  return h;
}

std::array<int, 3> trim_uncut_halo(const Grid &g, const std::vector<CellBox> &boxes, std::array<int, 3> halo)
{
  for (int d = 0; d < 3; d++) {
    bool uncut = true;
    for (const CellBox &b : boxes) uncut = uncut && b.lo[d] == 0 && b.hi[d] == g.n[d];
    if (uncut) halo[d] = 1;
  }
  return halo;
}

std::vector<double> owned_to_global(const Grid &g, const std::vector<CellBox> &boxes, const double *concatenated,
                                    int nfields)
{
  const std::size_t nc = g.ncells();
  std::vector<double> global(std::size_t(nfields) * nc, 0.0);
  const double *src = concatenated;
  for (const CellBox &b : boxes) {
    const std::size_t no = b.count();
    for (int f = 0; f < nfields; f++) {
      std::size_t m = 0;
      for (int k = b.lo[2]; k < b.hi[2]; k++)
        for (int j = b.lo[1]; j < b.hi[1]; j++)
          for (int i = b.lo[0]; i < b.hi[0]; i++) global[f * nc + g.index(i, j, k)] = src[f * no + m++];
    }
    src += std::size_t(nfields) * no;
  }
  return global;
}

}  // namespace fluidbed::fluid
