// Legacy-VTK output of cell fields on the uniform fluid grid (plain C++): a STRUCTURED_POINTS data set with
// CELL_DATA (ParaView and VisIt read it), and the running mean of fields for the time-averaged files.
#pragma once

#include "grid.h"

#include <cstddef>
#include <string>
#include <vector>

namespace fluidbed::fluid {

struct VtkScalar {
  std::string name;
  const double *values;  // one value per cell, in the grid's global cell order (Grid::index)
};

// Write one file: title line, the grid (n+1 points per axis, origin, spacing), the scalars in the given order,
// then the vector field (vx, vy, vz per cell; nullptr: none). Returns false (errno set) if the file cannot be
// opened.
bool write_vtk(const std::string &path, const Grid &g, const std::string &title, const std::vector<VtkScalar> &scalars,
               const std::string &vector_name, const double *vx, const double *vy, const double *vz);

// Running mean of a fixed-size block of values (one sample per call to add).
class RunningMean {
 public:
  void add(const double *values, std::size_t n);  // a new size starts the mean again
  std::vector<double> mean() const;
  std::size_t samples() const { return count_; }
  void reset() { sum_.assign(sum_.size(), 0.0), count_ = 0; }
  void clear() { sum_.clear(), count_ = 0; }

 private:
  std::vector<double> sum_;
  std::size_t count_ = 0;
};

}  // namespace fluidbed::fluid
