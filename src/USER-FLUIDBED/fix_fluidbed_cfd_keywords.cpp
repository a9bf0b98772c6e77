/* ----------------------------------------------------------------------
   USER-FLUIDBED: fix fluidbed/cfd (see doc/fix_fluidbed_cfd.rst), its arguments: the cell counts
   nx ny nz and the keywords (density, viscosity, inlet, every, mapping, porosity_floor, gravity,
   solver, vtk, bed_threshold, bounds, halo, turbulence), each checked as it is read; a bad value
   is an error naming the keyword and the value.
------------------------------------------------------------------------- */

#include "fix_fluidbed_cfd.h"

#include "domain.h"
#include "error.h"
#include "utils.h"

#include "fluid/pressure_pcg.h"

#include <climits>
#include <cmath>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;
namespace fl = fluidbed::fluid;

void FixFluidbedCFD::parse_keywords(int narg, char **arg, std::array<int, 3> &n, std::array<double, 3> &lo,
                                    std::array<double, 3> &hi)
{
  if (narg < 6) error->all(FLERR, "Illegal fix fluidbed/cfd command: need nx ny nz and density/viscosity");
  for (int d = 0; d < 3; d++) {
    const bigint nd = utils::bnumeric(FLERR, arg[3 + d], false, lmp);  // 64-bit: 3000000000 is not -1294967296
    if (nd < 1) error->all(FLERR, "Fix fluidbed/cfd: cell count {} = {} must be >= 1", "xyz"[d], arg[3 + d]);
    if (nd > INT_MAX) error->all(FLERR, "Fix fluidbed/cfd: cell count {} = {} is too large (at most {})", "xyz"[d], arg[3 + d], INT_MAX);
    n[d] = int(nd);
  }
  if (double(n[0]) * n[1] * n[2] > double(INT_MAX))
    error->all(FLERR, "Fix fluidbed/cfd: the grid {} x {} x {} has {:.4g} cells, more than the {} this fix can index",
               n[0], n[1], n[2], double(n[0]) * n[1] * n[2], INT_MAX);
  lo = {{domain->boxlo[0], domain->boxlo[1], domain->boxlo[2]}};
  hi = {{domain->boxhi[0], domain->boxhi[1], domain->boxhi[2]}};
  bool have_rho = false, have_mu = false;
  // default mapping: a Gaussian kernel as wide as the cells (see check_cell_size and the doc page for why not
  // centre); sigma is set from the grid below
  mapping.kind = fl::Mapping::Kernel;
  sigma_auto = true;

  int iarg = 6;
  auto need = [&](int k) {
    if (iarg + k >= narg) error->all(FLERR, "Fix fluidbed/cfd: keyword {} needs {} value(s)", arg[iarg], k);
  };
  while (iarg < narg) {
    const std::string kw = arg[iarg];
    if (kw == "density") {
      need(1);
      params.rho = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(params.rho > 0.0)) error->all(FLERR, "Fix fluidbed/cfd: density {} must be > 0", arg[iarg + 1]);
      have_rho = true;
      iarg += 2;
    } else if (kw == "viscosity") {
      need(1);
      params.mu = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(params.mu > 0.0)) error->all(FLERR, "Fix fluidbed/cfd: viscosity {} must be > 0", arg[iarg + 1]);
      have_mu = true;
      iarg += 2;
    } else if (kw == "inlet") {
      need(1);
      if (utils::strmatch(arg[iarg + 1], "^v_")) {
        u0_var = utils::strdup(arg[iarg + 1] + 2);
      } else {
        u0_const = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
        if (u0_const < 0.0) error->all(FLERR, "Fix fluidbed/cfd: inlet velocity {} must be >= 0", arg[iarg + 1]);
      }
      iarg += 2;
    } else if (kw == "every") {
      need(1);
      every = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (every < 1) error->all(FLERR, "Fix fluidbed/cfd: every {} must be >= 1", arg[iarg + 1]);
      iarg += 2;
    } else if (kw == "mapping") {
      need(1);
      const std::string m = arg[iarg + 1];
      if (m == "centre" || m == "center") {
        mapping.kind = fl::Mapping::Centre;
        iarg += 2;
      } else if (m == "divided") {
        mapping.kind = fl::Mapping::Divided;
        iarg += 2;
      } else if (m == "kernel") {
        need(2);
        mapping.kind = fl::Mapping::Kernel;
        sigma_auto = strcmp(arg[iarg + 2], "auto") == 0;
        if (!sigma_auto) {
          mapping.sigma = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
          if (!(mapping.sigma > 0.0))
            error->all(FLERR, "Fix fluidbed/cfd: mapping kernel width {} must be > 0 (or auto)", arg[iarg + 2]);
        }
        iarg += 3;
      } else {
        error->all(FLERR, "Fix fluidbed/cfd: unknown mapping {} (centre, divided, kernel auto or kernel SIGMA)", m);
      }
      if (mapping.kind != fl::Mapping::Kernel) sigma_auto = false;
    } else if (kw == "porosity_floor") {
      need(1);
      params.eps_min = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(params.eps_min > 0.0 && params.eps_min < 1.0))
        error->all(FLERR, "Fix fluidbed/cfd: porosity_floor {} must be in (0,1)", arg[iarg + 1]);
      iarg += 2;
    } else if (kw == "gravity") {
      need(1);
      params.gravity = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (params.gravity < 0.0) error->all(FLERR, "Fix fluidbed/cfd: gravity {} must be >= 0", arg[iarg + 1]);
      iarg += 2;
    } else if (kw == "solver") {
      need(4);
      if (strcmp(arg[iarg + 1], "tol") != 0 || strcmp(arg[iarg + 3], "maxiter") != 0)
        error->all(FLERR, "Fix fluidbed/cfd: solver syntax is 'solver tol T maxiter M'");
      params.tol = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      params.maxiter = utils::inumeric(FLERR, arg[iarg + 4], false, lmp);
      if (!(params.tol > 0.0 && params.tol < 1.0))
        error->all(FLERR, "Fix fluidbed/cfd: solver tol {} must be in (0,1)", arg[iarg + 2]);
      if (params.maxiter < 1) error->all(FLERR, "Fix fluidbed/cfd: solver maxiter {} must be >= 1", arg[iarg + 4]);
      iarg += 5;
      while (iarg < narg && (strcmp(arg[iarg], "precond") == 0 || strcmp(arg[iarg], "deflation") == 0)) {
        need(1);
        if (strcmp(arg[iarg], "precond") == 0) {
          const std::string pc = arg[iarg + 1];
          use_hypre = 0;
          hypre_opt = FluidbedHypreOptions();
          if (pc == "auto") params.precond = fl::Preconditioner::Auto;
          else if (pc == "cholesky") params.precond = fl::Preconditioner::Cholesky;
          else if (pc == "ic") params.precond = fl::Preconditioner::IncompleteCholesky;
          else if (pc == "jacobi") params.precond = fl::Preconditioner::Jacobi;
          else if (pc == "pfmg" || pc == "pfmg/jacobi" || pc == "smg") {  // (fluidbed_pressure_hypre.h)
            if (!fluidbed_hypre_available())
              error->all(FLERR, "Fix fluidbed/cfd: solver precond {} needs a build with hypre (Debian libhypre-dev)", pc);
            use_hypre = 1;
            hypre_opt.cycle = pc == "smg" ? FluidbedHypreCycle::SMG : FluidbedHypreCycle::PFMG;
            hypre_opt.relax = pc == "pfmg/jacobi" ? 1 : 0;
          } else
            error->all(FLERR,
                       "Fix fluidbed/cfd: solver precond {} is unknown (auto, cholesky, ic, jacobi, pfmg, pfmg/jacobi or smg)",
                       pc);
        } else {
          params.deflation = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
          if (params.deflation < 0)
            error->all(FLERR, "Fix fluidbed/cfd: solver deflation {} must be >= 0", arg[iarg + 1]);
          if (params.deflation > fl::kMaxCoarse)
            error->all(FLERR, "Fix fluidbed/cfd: solver deflation {} must be <= {} (coarse vectors per rank, at most {} "
                       "in all)", arg[iarg + 1], fl::kMaxCoarse, fl::kMaxCoarse);
        }
        iarg += 2;
      }
    } else if (kw == "vtk") {
      need(2);
      vtk_every = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (vtk_every < 1) error->all(FLERR, "Fix fluidbed/cfd: vtk interval {} must be >= 1", arg[iarg + 1]);
      vtk_prefix = arg[iarg + 2];
      iarg += 3;
    } else if (kw == "bed_threshold") {
      need(1);
      bed_threshold = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(bed_threshold > 0.0 && bed_threshold <= 1.0))
        error->all(FLERR, "Fix fluidbed/cfd: bed_threshold {} must be in (0,1]", arg[iarg + 1]);
      iarg += 2;
    } else if (kw == "bounds") {
      need(6);
      for (int d = 0; d < 3; d++) {
        lo[d] = utils::numeric(FLERR, arg[iarg + 1 + 2 * d], false, lmp);
        hi[d] = utils::numeric(FLERR, arg[iarg + 2 + 2 * d], false, lmp);
        const double tol = 1e-12 * (domain->boxhi[d] - domain->boxlo[d]);
        if (lo[d] < domain->boxlo[d] - tol || hi[d] > domain->boxhi[d] + tol || !(hi[d] > lo[d]))
          error->all(FLERR, "Fix fluidbed/cfd: bounds {} {} {} do not fit the simulation box", "xyz"[d],
                     arg[iarg + 1 + 2 * d], arg[iarg + 2 + 2 * d]);
        if (domain->periodicity[d] && (std::fabs(lo[d] - domain->boxlo[d]) > tol ||
                                       std::fabs(hi[d] - domain->boxhi[d]) > tol))
          error->all(FLERR, "Fix fluidbed/cfd: bounds in the periodic direction {} must equal the box", "xyz"[d]);
      }
      iarg += 7;
    } else if (kw == "halo") {
      need(1);
      if (strcmp(arg[iarg + 1], "auto") == 0) {
        halo_user = 0;
      } else {
        halo_user = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
        if (halo_user < 1) error->all(FLERR, "Fix fluidbed/cfd: halo {} must be auto or >= 1 cells", arg[iarg + 1]);
      }
      iarg += 2;
    } else if (kw == "turbulence") {
      need(1);
      const std::string model = arg[iarg + 1];
      if (model == "laminar") {
        turbulence = 0;
        iarg += 2;
      } else if (model == "k-epsilon") {
        // turbulence k-epsilon intensity I length L
        need(5);
        if (strcmp(arg[iarg + 2], "intensity") != 0 || strcmp(arg[iarg + 4], "length") != 0)
          error->all(FLERR, "Fix fluidbed/cfd: syntax is 'turbulence k-epsilon intensity I length L'");
        turbulence = 1;
        kparams.inlet_intensity = utils::numeric(FLERR, arg[iarg + 3], false, lmp);
        kparams.inlet_length = utils::numeric(FLERR, arg[iarg + 5], false, lmp);
        if (!(kparams.inlet_intensity > 0.0))
          error->all(FLERR, "Fix fluidbed/cfd: turbulence intensity {} must be > 0", arg[iarg + 3]);
        if (!(kparams.inlet_length > 0.0))
          error->all(FLERR, "Fix fluidbed/cfd: turbulence length {} must be > 0", arg[iarg + 5]);
        iarg += 6;
      } else {
        error->all(FLERR, "Fix fluidbed/cfd: turbulence model {} is not available (laminar or k-epsilon)", model);
      }
    } else {
      error->all(FLERR, "Illegal fix fluidbed/cfd command: unknown keyword {}", kw);
    }
  }
  if (!have_rho) error->all(FLERR, "Fix fluidbed/cfd: keyword density is required");
  if (!have_mu) error->all(FLERR, "Fix fluidbed/cfd: keyword viscosity is required");
}
