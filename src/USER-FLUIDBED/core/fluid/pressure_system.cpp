// See pressure_system.h.
#include "pressure_system.h"

namespace fluidbed::fluid {

std::vector<int> owned_rows_of_ext_cells(const Block &blk)
{
  const std::vector<std::size_t> &owned = blk.owned_cells();
  std::vector<int> column(blk.size(), -1);
  for (std::size_t m = 0; m < owned.size(); m++) column[owned[m]] = int(m);
  for (std::size_t c = 0; c < blk.size(); c++) {
    int ijk[3], w[3];
    blk.coords(c, ijk);
    bool ok = true;
    for (int d = 0; d < 3 && ok; d++) ok = (w[d] = blk.wrap(d, ijk[d])) >= 0;
    if (ok && !blk.owns(ijk[0], ijk[1], ijk[2]) && blk.owns(w[0], w[1], w[2]))
      column[c] = column[blk.local(w[0], w[1], w[2])];  // a periodic image of an owned cell
  }
  return column;
}

}  // namespace fluidbed::fluid
