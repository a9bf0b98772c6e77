// Legacy-VTK output; see vtk_writer.h.
#include "vtk_writer.h"

#include <cstdio>

namespace fluidbed::fluid {

bool write_vtk(const std::string &path, const Grid &g, const std::string &title, const std::vector<VtkScalar> &scalars,
               const std::string &vector_name, const double *vx, const double *vy, const double *vz)
{
  FILE *fp = fopen(path.c_str(), "w");
  if (!fp) return false;
  const std::size_t nc = g.ncells();
  fprintf(fp, "# vtk DataFile Version 3.0\n%s\nASCII\n", title.c_str());
  fprintf(fp, "DATASET STRUCTURED_POINTS\nDIMENSIONS %d %d %d\n", g.n[0] + 1, g.n[1] + 1, g.n[2] + 1);
  fprintf(fp, "ORIGIN %.10g %.10g %.10g\nSPACING %.10g %.10g %.10g\nCELL_DATA %zu\n", g.lo[0], g.lo[1], g.lo[2],
          g.h[0], g.h[1], g.h[2], nc);
  for (const VtkScalar &s : scalars) {
    fprintf(fp, "SCALARS %s double 1\nLOOKUP_TABLE default\n", s.name.c_str());
    for (std::size_t c = 0; c < nc; c++) fprintf(fp, "%.8g\n", s.values[c]);
  }
  if (vx && vy && vz) {
    fprintf(fp, "VECTORS %s double\n", vector_name.c_str());
    for (std::size_t c = 0; c < nc; c++) fprintf(fp, "%.8g %.8g %.8g\n", vx[c], vy[c], vz[c]);
  }
  fclose(fp);
  return true;
}

void RunningMean::add(const double *values, std::size_t n)
{
  if (sum_.size() != n) {
    sum_.assign(n, 0.0);
    count_ = 0;
  }
  for (std::size_t q = 0; q < n; q++) sum_[q] += values[q];
  count_++;
}

std::vector<double> RunningMean::mean() const
{
  std::vector<double> m(sum_);
  for (double &a : m) a /= double(count_);
  return m;
}

}  // namespace fluidbed::fluid
