/* -*- c++ -*- ----------------------------------------------------------
   USER-FLUIDBED: the one place where the supported LAMMPS versions differ for the package.

   Supported: LAMMPS 4 Feb 2025 (default build) and 29 Sep 2021 (Update 2). LAMMPS has no numeric
   version macro (version.h holds the string LAMMPS_VERSION only), so the API generation is detected
   from the headers: src/grid3d.h (the distributed-grid class of 2023) exists in every LAMMPS that
   also has the 2022 neighbor-request API (Neighbor::add_request with NeighConst::REQ_* flags),
   and not in 29 Sep 2021 (which has gridcomm.h). A build may also pass
   -DFLUIDBED_LAMMPS_VERSION_NUMBER=YYYYMMDD to override the detection.

   Versions between the two (2022 feature releases) take the 2021 branch: its old request API
   (Neighbor::request + NeighRequest::history) is public up to 2022; the new branch needs 2023+.
------------------------------------------------------------------------- */

#ifndef LMP_FLUIDBED_LAMMPS_COMPAT_H
#define LMP_FLUIDBED_LAMMPS_COMPAT_H

#include "comm.h"
#include "fix.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "pair.h"

#ifndef FLUIDBED_LAMMPS_VERSION_NUMBER
#if __has_include("grid3d.h")
#define FLUIDBED_LAMMPS_VERSION_NUMBER 20250204
#else
#define FLUIDBED_LAMMPS_VERSION_NUMBER 20210929
#endif
#endif

// Per-grid output (Fix::pergrid_flag, get_grid_by_name ..., dump grid, fix ave/grid) came with Grid3d in
// LAMMPS 8 Feb 2023; fix fluidbed/cfd exposes its fields as per-grid data only then (fluidbed_grid_output.h).
#if FLUIDBED_LAMMPS_VERSION_NUMBER >= 20230208
#define FLUIDBED_HAVE_GRID3D 1
#else
#define FLUIDBED_HAVE_GRID3D 0
#endif

namespace LAMMPS_NS {
namespace fluidbed_compat {

/* a half neighbour list with contact history (FixNeighHistory) for a pair style, as pair
   gran/hertz/history requests it in either version; instance = the pair's (protected) instance_me */
inline void request_history_list(Neighbor *neighbor, Pair *pair, [[maybe_unused]] int instance)
{
#if FLUIDBED_LAMMPS_VERSION_NUMBER >= 20230208
  neighbor->add_request(pair, NeighConst::REQ_HISTORY);
#else
  int irequest = neighbor->request(pair, instance);
  neighbor->requests[irequest]->history = 1;
#endif
}

/* reverse communication of a fix's per-atom data (pack/unpack_reverse_comm): 2021 names it
   Comm::reverse_comm_fix(Fix *), 2022+ Comm::reverse_comm(Fix *) */
inline void reverse_comm_fix(Comm *comm, Fix *fix)
{
#if FLUIDBED_LAMMPS_VERSION_NUMBER >= 20230208
  comm->reverse_comm(fix);
#else
  comm->reverse_comm_fix(fix);
#endif
}

}    // namespace fluidbed_compat
}    // namespace LAMMPS_NS

#endif
