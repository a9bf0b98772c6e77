/* -*- c++ -*- ----------------------------------------------------------
   USER-FLUIDBED package for LAMMPS: CFD-DEM of fluidized beds.
   Internal fix of pair fluidbed/hertz/ellipsoid (not for direct use): LAMMPS' FixNeighHistory for a
   periodic box shorter than twice the contact range, where a particle can touch another particle and
   that particle's periodic image at once. The last 3 history values of each contact are its
   separation x_partner - x_self; after each neighbour-list build every neighbour image takes the
   stored contact it continues (core/contact/periodic_images.h) instead of the first one with the
   partner's ID. See doc/pair_fluidbed_hertz_ellipsoid.rst (Restrictions).
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(FLUIDBED_NEIGH_HISTORY,FixFluidbedNeighHistory);
// clang-format on
#else

#ifndef LMP_FIX_FLUIDBED_NEIGH_HISTORY_H
#define LMP_FIX_FLUIDBED_NEIGH_HISTORY_H

#include "fix_neigh_history.h"

#include <vector>

namespace LAMMPS_NS {

class FixFluidbedNeighHistory : public FixNeighHistory {
 public:
  FixFluidbedNeighHistory(class LAMMPS *, int, char **);
  void post_neighbor() override;

  // offset of the separation vector within one contact's values (the last 3 of dnum)
  int separation_offset() const { return dnum - 3; }
  // neighbour images whose inherited history was replaced by the contact they continue, and those
  // that inherited a history of another image and were reset (cumulative, this rank)
  bigint rematched() const { return nrematched; }
  bigint unmatched() const { return nunmatched; }

 private:
  bigint nrematched, nunmatched;
};

}    // namespace LAMMPS_NS

#endif
#endif
