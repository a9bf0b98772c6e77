/* ----------------------------------------------------------------------
   USER-FLUIDBED package for LAMMPS: CFD-DEM of fluidized beds.
   FixNeighHistory that tells periodic images of one partner apart by the contact's separation vector.
------------------------------------------------------------------------- */

#include "fix_fluidbed_neigh_history.h"

#include "atom.h"
#include "contact/periodic_images.h"
#include "domain.h"
#include "error.h"
#include "my_page.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair.h"

#include <cstring>

using namespace LAMMPS_NS;
namespace ct = fluidbed::contact;

/* ---------------------------------------------------------------------- */

FixFluidbedNeighHistory::FixFluidbedNeighHistory(LAMMPS *lmp, int narg, char **arg) :
    FixNeighHistory(lmp, narg, arg), nrematched(0), nunmatched(0)
{
  if (dnum < 4) error->all(FLERR, "fix FLUIDBED_NEIGH_HISTORY needs the 3 separation values per contact");
}

/* ----------------------------------------------------------------------
   the neighbour list was just built: FixNeighHistory gives every neighbour whose ID has a stored
   contact the first such contact; here each neighbour image takes the contact with its own separation
   (the nearest stored one, within half the shortest period), or none
------------------------------------------------------------------------- */

void FixFluidbedNeighHistory::post_neighbor()
{
  FixNeighHistory::post_neighbor();

  const double tolerance = ct::image_tolerance(domain->prd, domain->periodicity);
  if (tolerance < 0.0) return;
  const int offset = separation_offset();
  tagint *tag = atom->tag;
  double **x = atom->x;
  NeighList *list = pair->list;
  const int inum = list->inum;
  int *ilist = list->ilist;
  int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;

  std::vector<ct::StoredSeparation> stored;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int np = npartner[i];
    if (np == 0) continue;
    int *flags = firstflag[i];
    double *values = firstvalue[i];
    int *jlist = firstneigh[i];  // the special and history bits are stripped by the base class
    const int jnum = numneigh[i];
    for (int jj = 0; jj < jnum; jj++) {
      if (!flags[jj]) continue;
      const int j = jlist[jj] & NEIGHMASK;
      stored.clear();
      for (int m = 0; m < np; m++)
        if (partner[i][m] == tag[j]) stored.push_back({m, &valuepartner[i][dnum * m + offset]});
      const double d[3] = {x[j][0] - x[i][0], x[j][1] - x[i][1], x[j][2] - x[i][2]};
      const int m = ct::continued_contact(d, stored.data(), stored.size(), tolerance);
      double *mine = &values[dnum * jj];
      if (m < 0) {  // the contact with this ID was another image's
        flags[jj] = 0;
        memset(mine, 0, dnumbytes);
        nunmatched++;
      } else if (m != stored.front().index) {  // the base class gave it another image's contact
        memcpy(mine, &valuepartner[i][dnum * m], dnumbytes);
        nrematched++;
      }
    }
  }
}
