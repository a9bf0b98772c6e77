/* -*- c++ -*- ----------------------------------------------------------
   USER-FLUIDBED: the pressure system of fix fluidbed/cfd solved by hypre's structured-grid solvers
   (Falgout & Yang 2002, "hypre: a library of high performance preconditioners"; Ashby & Falgout 1996,
   PFMG; Schaffer 1998 / Brown, Falgout & Jones 2000, SMG): conjugate gradients (HYPRE_StructPCG)
   preconditioned by one V-cycle of PFMG or SMG multigrid per iteration.

   The grid of the fluid solver is uniform, the pressure matrix a 7-point stencil: hypre's Struct
   interface takes it as it is, one box per rank (the rank's owned cells, global cell indices), periodic
   directions declared to the grid. The couplings the fluid solver hands over are mapped to stencil
   entries by the offset between the row's cell and the neighbour (a periodic ghost has unwrapped
   coordinates, so the offset is +-1 along one direction also across a periodic boundary). Compiled only
   with hypre (FLUIDBED_HAVE_HYPRE: cmake finds Debian's libhypre-dev); without it, fluidbed_hypre_make
   throws and the fix refuses the keyword.
------------------------------------------------------------------------- */

#ifndef LMP_FLUIDBED_PRESSURE_HYPRE_H
#define LMP_FLUIDBED_PRESSURE_HYPRE_H

#include "fluid/pressure_system.h"

#include <mpi.h>

#include <memory>
#include <string>

namespace LAMMPS_NS {

enum class FluidbedHypreCycle { PFMG, SMG };

struct FluidbedHypreOptions {
  FluidbedHypreCycle cycle = FluidbedHypreCycle::PFMG;
  // PFMG relaxation: 1 weighted Jacobi, 2 symmetric red/black Gauss-Seidel (both keep the V-cycle
  // symmetric, as CG needs; hypre's numbering, HYPRE_StructPFMGSetRelaxType), 0 auto: 2 on grids without
  // a periodic direction, else 1 (red/black breaks on the coarse levels of a periodic direction)
  int relax = 0;
  int pre = 1, post = 1;  // relaxation sweeps before and after the coarse-grid correction
};

// true when the package was built with hypre
bool fluidbed_hypre_available();
// the hypre version the package was built with ("" without hypre)
std::string fluidbed_hypre_version();

// A backend for block b on communicator comm (collective over comm; every rank of comm calls it, also
// a rank that owns no cell). Throws std::runtime_error without hypre or on a hypre error.
std::shared_ptr<fluidbed::fluid::PressureSystemSolver> fluidbed_hypre_make(const fluidbed::fluid::Block &b,
                                                                           MPI_Comm comm,
                                                                           const FluidbedHypreOptions &opt);

}    // namespace LAMMPS_NS

#endif
