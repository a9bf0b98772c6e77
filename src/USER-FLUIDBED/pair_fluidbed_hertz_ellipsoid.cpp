/* ----------------------------------------------------------------------
   USER-FLUIDBED package for LAMMPS: CFD-DEM of fluidized beds.
   pair fluidbed/hertz/ellipsoid: Hertz-Mindlin contact of ellipsoids, thesis Table 4-1.

   The contact history (tangential displacement and the last common normal, the warm start of the
   detection) is kept by LAMMPS' FixNeighHistory as in pair gran/hertz/history, so that it follows
   neighbour-list rebuilds, atom migration and restarts. The neighbour list is an ordinary half
   list with cutoff = sum of the per-type largest semi-axes (atom_style ellipsoid has no radius);
   beyond_contact makes FixNeighHistory look up every neighbour.
------------------------------------------------------------------------- */

#include "pair_fluidbed_hertz_ellipsoid.h"

#include "atom.h"
#include "atom_vec_ellipsoid.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_dummy.h"
#include "fix_fluidbed_neigh_history.h"
#include "math_const.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "update.h"

#include "fluidbed_ellipsoid_atoms.h"
#include "fluidbed_lammps_compat.h"

#include "contact/ellipsoid_contact_batch.h"
#include "contact/model_options.h"
#include "contact/model_record.h"
#include "contact/time_step.h"
#include "contact/sphere_pair.h"
#include "contact/sphere_pair_avx2.h"
#include "contact/sphere_pair_sse2.h"

#include <chrono>
#include <cmath>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;
namespace ct = fluidbed::contact;

static const char *const STYLE = "pair fluidbed/hertz/ellipsoid";

/* ---------------------------------------------------------------------- */

PairFluidbedHertzEllipsoid::PairFluidbedHertzEllipsoid(LAMMPS *lmp) :
    Pair(lmp), profile(false), advance(true), simd(true), legacy_restart(false), omega(nullptr), bounding(nullptr), prepared_index(nullptr), nmax_omega(0),
    x_reference(nullptr), q_reference(nullptr), motion(nullptr), reference_build(-1), reference_nall(-1),
    skip_valid(false), fix_history(nullptr), avec(nullptr), sphere_style(false), image_history(nullptr),
    history_stride(kHistorySize)
{
  single_enable = 0;
  no_virial_fdotr_compute = 1;
  centroidstressflag = CENTROID_NOTAVAIL;
  finitecutflag = 1;
  restartinfo = 1;
  beyond_contact = 1;
  nondefault_history_transfer = 0;    // history[j][i] = -history[i][j] holds for both parts

  nextra = NOUT;
  pvector = new double[NOUT];
  for (int k = 0; k < NOUT; k++) pvector[k] = counted[k] = 0.0;

  // placeholder that keeps the position of FixNeighHistory in the fix list (as gran/*/history)
  fix_dummy = dynamic_cast<FixDummy *>(
      modify->add_fix("NEIGH_HISTORY_FBHE_DUMMY" + std::to_string(instance_me) + " all DUMMY"));
}

/* ---------------------------------------------------------------------- */

PairFluidbedHertzEllipsoid::~PairFluidbedHertzEllipsoid()
{
  if (copymode) return;
  delete[] pvector;
  if (!fix_history)
    modify->delete_fix("NEIGH_HISTORY_FBHE_DUMMY" + std::to_string(instance_me));
  else
    modify->delete_fix("NEIGH_HISTORY_FBHE" + std::to_string(instance_me));
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
  }
  memory->destroy(omega);
  memory->destroy(bounding);
  memory->destroy(prepared_index);
  memory->destroy(x_reference);
  memory->destroy(q_reference);
  memory->destroy(motion);
}

/* ---------------------------------------------------------------------- */

void PairFluidbedHertzEllipsoid::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) setflag[i][j] = 0;
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  coefficients.assign((n + 1) * (n + 1), ct::InteractionCoefficients());
  constants.assign((n + 1) * (n + 1), ct::ModelConstants());
  max_bounding_radius.assign(n + 1, 0.0);
}

ct::InteractionCoefficients &PairFluidbedHertzEllipsoid::coeff_of(int i, int j)
{
  return coefficients[i * (atom->ntypes + 1) + j];
}

/* ----------------------------------------------------------------------
   pair_style fluidbed/hertz/ellipsoid [damping_prefactor 8|6] [tangential langston|mindlin]
                                       [lever contact|lammps] [profile yes|no]
                                       [advance yes|no] [simd yes|no]
------------------------------------------------------------------------- */

void PairFluidbedHertzEllipsoid::settings(int narg, char **arg)
{
  options = ct::ModelOptions();
  profile = false;
  advance = true;
  simd = true;
  for (int iarg = 0; iarg < narg; iarg += 2) {
    if (utils::is_double(arg[iarg]))
      error->all(FLERR, "Illegal {} command: the style takes no cutoff or other number ('{}'): the contact range "
                 "follows from the particle shapes; keywords are damping_prefactor, tangential, lever, profile, "
                 "advance, simd", STYLE, arg[iarg]);
    if (iarg + 1 >= narg)
      error->all(FLERR, "Illegal {} command: missing value for keyword '{}'", STYLE, arg[iarg]);
    if (strcmp(arg[iarg], "advance") == 0) {
      if (strcmp(arg[iarg + 1], "yes") == 0) advance = true;
      else if (strcmp(arg[iarg + 1], "no") == 0) advance = false;
      else error->all(FLERR, "Illegal {} command: advance must be yes or no, not '{}'", STYLE, arg[iarg + 1]);
      continue;
    }
    if (strcmp(arg[iarg], "simd") == 0) {
      if (strcmp(arg[iarg + 1], "yes") == 0) simd = true;
      else if (strcmp(arg[iarg + 1], "no") == 0) simd = false;
      else error->all(FLERR, "Illegal {} command: simd must be yes or no, not '{}'", STYLE, arg[iarg + 1]);
      continue;
    }
    if (strcmp(arg[iarg], "profile") == 0) {
      if (strcmp(arg[iarg + 1], "yes") == 0) profile = true;
      else if (strcmp(arg[iarg + 1], "no") == 0) profile = false;
      else error->all(FLERR, "Illegal {} command: profile must be yes or no, not '{}'", STYLE, arg[iarg + 1]);
      continue;
    }
    std::string message;
    if (!ct::parse_model_option(arg[iarg], arg[iarg + 1], options, message))
      error->all(FLERR, "Illegal {} command: unknown keyword '{}'", STYLE, arg[iarg]);
    if (!message.empty()) error->all(FLERR, "Illegal {} command: {}", STYLE, message);
  }
  model = ct::HertzMindlinModel(options);
}

/* ----------------------------------------------------------------------
   pair_coeff I J E value nu value mu_s value c_n value c_t value mu_r value  (all six required)
------------------------------------------------------------------------- */

void PairFluidbedHertzEllipsoid::coeff(int narg, char **arg)
{
  if (!allocated) allocate();
  if (narg < 2) error->all(FLERR, "Incorrect args for pair coefficients ({})", STYLE);
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  ct::InteractionCoefficients c;
  bool given[ct::kNumCoefficients] = {false, false, false, false, false, false};
  for (int iarg = 2; iarg < narg; iarg += 2) {
    double *slot = ct::coefficient_by_name(c, arg[iarg]);
    if (!slot)
      error->all(FLERR, "Illegal pair_coeff for {}: unknown keyword '{}' (expected E nu mu_s c_n c_t mu_r)",
                 STYLE, arg[iarg]);
    if (iarg + 1 >= narg)
      error->all(FLERR, "Illegal pair_coeff for {}: missing value for '{}'", STYLE, arg[iarg]);
    *slot = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    for (int k = 0; k < ct::kNumCoefficients; k++)
      if (strcmp(arg[iarg], ct::kCoefficientNames[k]) == 0) given[k] = true;
  }
  for (int k = 0; k < ct::kNumCoefficients; k++)
    if (!given[k])
      error->all(FLERR, "Illegal pair_coeff for {}: missing coefficient '{}'", STYLE,
                 ct::kCoefficientNames[k]);
  if (const char *bad = ct::invalid_coefficient(c))
    error->all(FLERR,
               "Illegal pair_coeff for {}: invalid value of '{}' (E > 0, 0 <= nu < 0.5, others >= 0)",
               STYLE, bad);

  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      coeff_of(i, j) = c;
      coeff_of(j, i) = c;
      setflag[i][j] = 1;
      count++;
    }
  if (count == 0) error->all(FLERR, "Incorrect args for pair coefficients ({})", STYLE);
}

/* ---------------------------------------------------------------------- */

void PairFluidbedHertzEllipsoid::init_style()
{
  avec = fluidbed_atoms::ellipsoid_style(atom);
  sphere_style = avec == nullptr;
  if (sphere_style) {
    if (!fluidbed_atoms::sphere_style_usable(atom))
      error->all(FLERR, "{} requires atom_style ellipsoid (spheres are ellipsoids with equal shape values) "
                 "or atom_style sphere", STYLE);
  } else if (!atom->rmass_flag || !atom->angmom_flag || !atom->torque_flag) {
    error->all(FLERR, "{} requires per-atom rmass, angmom and torque (atom_style ellipsoid)", STYLE);
  }
  if (comm->ghost_velocity == 0)
    error->all(FLERR, "{} requires ghost atoms to store velocity: use comm_modify vel yes", STYLE);

  fluidbed_compat::request_history_list(neighbor, this, instance_me);

  // largest semi-axis per type: neighbour cutoff = bounding-sphere sum
  const int ntypes = atom->ntypes;
  std::vector<double> local(ntypes + 1, 0.0);
  int *ellipsoid = atom->ellipsoid;
  int *type = atom->type;
  int bad = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (sphere_style) {
      local[type[i]] = MAX(local[type[i]], atom->radius[i]);
      continue;
    }
    if (ellipsoid[i] < 0) {
      bad = 1;
      continue;
    }
    const double *s = avec->bonus[ellipsoid[i]].shape;
    local[type[i]] = MAX(local[type[i]], MAX(s[0], MAX(s[1], s[2])));
  }
  int anybad = 0;
  MPI_Allreduce(&bad, &anybad, 1, MPI_INT, MPI_MAX, world);
  if (anybad)
    error->all(FLERR, "{} requires every particle to have an ellipsoid shape (set shape ...)", STYLE);
  MPI_Allreduce(local.data(), max_bounding_radius.data(), ntypes + 1, MPI_DOUBLE, MPI_MAX, world);

  // a particle can touch another particle and its periodic image at once when a period is below
  // twice the contact range: then the contacts are told apart by their separation vectors
  const double range = contact_range();
  bool short_period = false;
  for (int d = 0; d < 3; d++) short_period |= domain->periodicity[d] && domain->prd[d] < 2.0 * range;
  const int model_history = sphere_style ? kSphereHistorySize : kHistorySize;
  if (fix_history == nullptr) {
    // spheres (atom_style sphere) need no warm-start normal: the tangential displacement only
    history_stride = model_history + (short_period ? 3 : 0);
    auto cmd = fmt::format("NEIGH_HISTORY_FBHE{} all {} {}", instance_me,
                           short_period ? "FLUIDBED_NEIGH_HISTORY" : "NEIGH_HISTORY", history_stride);
    fix_history = dynamic_cast<FixNeighHistory *>(modify->replace_fix(
        "NEIGH_HISTORY_FBHE_DUMMY" + std::to_string(instance_me), cmd, 1));
    fix_history->pair = this;
    image_history = dynamic_cast<FixFluidbedNeighHistory *>(fix_history);
    if (image_history && comm->me == 0)
      utils::logmesg(lmp, "{}: a periodic box length is below twice the contact range ({}): the contact "
                     "history is kept per periodic image of a partner\n", STYLE, 2.0 * range);
  } else {
    int ifix = modify->find_fix("NEIGH_HISTORY_FBHE" + std::to_string(instance_me));
    if (ifix < 0) error->all(FLERR, "{}: could not find its fix neigh history", STYLE);
    fix_history = dynamic_cast<FixNeighHistory *>(modify->fix[ifix]);
    image_history = dynamic_cast<FixFluidbedNeighHistory *>(fix_history);
    if (short_period && !image_history)
      error->all(FLERR, "{}: the periodic box became shorter than twice the contact range ({}) after the first "
                 "run, which set up the contact history without periodic images; define the box (or the "
                 "shapes) before the first run", STYLE, 2.0 * range);
  }
}

/* ---------------------------------------------------------------------- */

double PairFluidbedHertzEllipsoid::contact_range() const
{
  double range = 0.0;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = 1; j <= atom->ntypes; j++) range = MAX(range, max_bounding_radius[i] + max_bounding_radius[j]);
  return range;
}

/* ----------------------------------------------------------------------
   checks of every run (after the box and the atoms are set up): the periodic box is long enough for
   the contact history, and the timestep resolves the contacts
------------------------------------------------------------------------- */

void PairFluidbedHertzEllipsoid::setup()
{
  // a period below the contact range: a particle could touch its own periodic image (the history
  // is kept per image of another particle, image_history, but not for a particle and itself)
  const double range = contact_range();
  for (int d = 0; d < 3; d++)
    if (domain->periodicity[d] && domain->prd[d] < range)
      error->all(FLERR, "{}: the periodic box length in {} ({}) is below the contact range ({}): a particle "
                 "could touch its own periodic image; make the box at least {} long",
                 STYLE, "xyz"[d], domain->prd[d], range, range);

  // shortest Rayleigh time over the particles (smallest semi-axis, the particle's density, its type's E, nu)
  double tmin = 1e300;
  const int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++) {
    double rmin, volume;
    if (sphere_style) {
      rmin = atom->radius[i];
      volume = 4.0 / 3.0 * MathConst::MY_PI * rmin * rmin * rmin;
    } else {
      if (atom->ellipsoid[i] < 0) continue;
      const double *sh = avec->bonus[atom->ellipsoid[i]].shape;
      rmin = MIN(sh[0], MIN(sh[1], sh[2]));
      volume = 4.0 / 3.0 * MathConst::MY_PI * sh[0] * sh[1] * sh[2];
    }
    if (!(rmin > 0.0) || !(volume > 0.0) || !atom->rmass) continue;
    const ct::InteractionCoefficients &c = coeff_of(type[i], type[i]);
    if (!(c.youngs_modulus > 0.0)) continue;
    tmin = MIN(tmin, ct::rayleigh_time(rmin, atom->rmass[i] / volume, c.youngs_modulus, c.poisson_ratio));
  }
  double tall = tmin;
  MPI_Allreduce(&tmin, &tall, 1, MPI_DOUBLE, MPI_MIN, world);
  if (tall < 1e300 && update->dt > tall && comm->me == 0)
    error->warning(FLERR, "{}: the timestep {:.3g} exceeds the shortest Rayleigh time {:.3g} of the particles (E, nu, "
                   "density, smallest semi-axis): the contacts are not resolved and particles will overlap or be "
                   "lost; use a timestep of 0.1-0.3 x {:.3g}", STYLE, update->dt, tall, tall);
}

// the neighbour cutoff comes from the particles present at the start of the run: a particle inserted
// later (fix pour, fix deposit, create_atoms between runs is fine) must not be larger (at re-neighboring)
void PairFluidbedHertzEllipsoid::check_bounding_radii()
{
  const int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++) {
    double r = 0.0;
    if (sphere_style) {
      r = atom->radius[i];
    } else if (atom->ellipsoid[i] >= 0) {
      const double *sh = avec->bonus[atom->ellipsoid[i]].shape;
      r = MAX(sh[0], MAX(sh[1], sh[2]));
    }
    if (r > max_bounding_radius[type[i]] * (1.0 + 1e-12))
      error->one(FLERR, "{}: atom {} of type {} has a bounding radius {} larger than the largest of its type at the "
                 "start of the run ({}), which sets the neighbour cutoff: insert particles no larger than those "
                 "present, or start a new run", STYLE, atom->tag[i], type[i], r, max_bounding_radius[type[i]]);
  }
}

/* ---------------------------------------------------------------------- */

double PairFluidbedHertzEllipsoid::init_one(int i, int j)
{
  if (setflag[i][j] == 0)
    error->all(FLERR, "{}: pair_coeff {} {} not set (no mixing rule: give every type pair)", STYLE,
               i, j);
  // the type pair's material constants (E*, G*, 4/3 E*, delta_t,max factor), once per run
  const int n = atom->ntypes + 1;
  constants[i * n + j] = constants[j * n + i] = ct::model_constants(coeff_of(i, j));
  return max_bounding_radius[i] + max_bounding_radius[j];
}

/* ---------------------------------------------------------------------- */

void PairFluidbedHertzEllipsoid::update_per_atom_kinematics()
{
  const int nall = atom->nlocal + atom->nghost;
  if (nall > nmax_omega) {
    memory->destroy(omega);
    memory->destroy(bounding);
    memory->destroy(prepared_index);
    nmax_omega = atom->nmax;
    memory->create(omega, nmax_omega, 3, "pair:omega");
    memory->create(bounding, nmax_omega, "pair:bounding");
    memory->create(prepared_index, nmax_omega, "pair:prepared_index");
    // the references must survive a reallocation (grow copies them)
    memory->grow(x_reference, nmax_omega, 3, "pair:x_reference");
    memory->grow(q_reference, nmax_omega, 4, "pair:q_reference");
    memory->grow(motion, nmax_omega, "pair:motion");
  }
  // references: reset at every neighbour-list build (FixNeighHistory then drops the history of
  // all pairs apart, hence every stored margin); between builds the atoms (owned and ghost) keep
  // their indices. An atom count change without a build would make them inconsistent: then no
  // margins until the next build.
  const bool rebuilt = neighbor->ncalls != reference_build;
  if (rebuilt) {
    reference_build = neighbor->ncalls;
    reference_nall = nall;
    skip_valid = true;
  } else if (nall != reference_nall) {
    skip_valid = false;
  }
  double **x = atom->x;
  // spheres need only their radius (closed forms); the matrices of the others once per step
  prepared.clear();
  int *ellipsoid = atom->ellipsoid;
  for (int i = 0; i < nall; i++) {
    prepared_index[i] = -1;
    if (ellipsoid[i] < 0) {
      omega[i][0] = omega[i][1] = omega[i][2] = 0.0;
      bounding[i] = 0.0;
      motion[i] = 0.0;
      continue;
    }
    const AtomVecEllipsoid::Bonus &b = avec->bonus[ellipsoid[i]];
    const double *s = b.shape;
    bounding[i] = MAX(s[0], MAX(s[1], s[2]));
    const bool sphere = s[0] == s[1] && s[1] == s[2];
    // one rotation matrix per particle for omega and the detection's matrices
    double rot[9];
    if (sphere) {
      fluidbed_atoms::angular_velocity(b, atom->rmass[i], atom->angmom[i], omega[i]);
    } else {
      ct::rotation_matrix({b.quat[0], b.quat[1], b.quat[2], b.quat[3]}, rot);
      fluidbed_atoms::angular_velocity(b, atom->rmass[i], atom->angmom[i], rot, omega[i]);
    }
    if (rebuilt) {
      for (int k = 0; k < 3; k++) x_reference[i][k] = x[i][k];
      for (int k = 0; k < 4; k++) q_reference[i][k] = b.quat[k];
      motion[i] = 0.0;
    } else if (skip_valid) {
      // mu_i bounds the change of the atom's support function along any fixed direction since the
      // build (core/contact: motion_bound)
      const double *q = b.quat, *qr = q_reference[i];
      motion[i] = ct::motion_bound({x[i][0] - x_reference[i][0], x[i][1] - x_reference[i][1],
                                    x[i][2] - x_reference[i][2]},
                                   {q[0], q[1], q[2], q[3]}, {qr[0], qr[1], qr[2], qr[3]},
                                   bounding[i], sphere);
    }
    if (sphere) continue;
    prepared_index[i] = static_cast<int>(prepared.size());
    prepared.push_back(ct::prepare(fluidbed_atoms::pose(b, atom->x[i]), rot));
  }
}

/* ---------------------------------------------------------------------- */

void PairFluidbedHertzEllipsoid::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (neighbor->ago == 0) check_bounding_radii();
  if (sphere_style) {  // radius and omega of the atoms are used as they are
    if (profile)
      compute_sphere_pairs<true, 2>();
    else if (simd && ct::sphere_pairs_avx2_supported())
      compute_sphere_pairs<false, 4>();
    else
      compute_sphere_pairs<false, 2>();
  } else {
    update_per_atom_kinematics();
    if (profile)
      compute_pairs<true>();
    else
      compute_pairs<false>();
  }
  if (vflag_fdotr) virial_fdotr_compute();
}

/* ----------------------------------------------------------------------
   the pair loop of atom_style sphere (all particles spheres): the fused sphere kernel on every
   pair within reach, the radii and omega of the atoms as they are; PROFILE times the kernel as
   force model (the closed-form geometry is part of it)
------------------------------------------------------------------------- */

template <bool PROFILE, int W> void PairFluidbedHertzEllipsoid::compute_sphere_pairs()
{
  const bool update_history = update->setupflag == 0;
  const double dt = update->dt;
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double **om = atom->omega;
  double **torque = atom->torque;
  double *radius = atom->radius;
  double *rmass = atom->rmass;
  int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const int ntypes1 = atom->ntypes + 1;
  const ct::ModelOptions &opts = model.options();

  const int inum = list->inum;
  int *ilist = list->ilist;
  int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  int **firsttouch = fix_history->firstflag;
  double **firsthistory = fix_history->firstvalue;
  const int stride = history_stride;
  const bool track = image_history != nullptr;

  double contacts = 0.0, model_time = 0.0;
  using Clock = std::chrono::steady_clock;

  // one contact with the scalar kernel (the pair is within reach; history zeroed if new)
  auto one_pair = [&](int i, int j, int jj, int *touch, double *history, double delx, double dely,
                      double delz, double rsq) {
    Clock::time_point t0;
    if (PROFILE) t0 = Clock::now();
    const double m_i = rmass[i], m_j = rmass[j];
    ct::SpherePairForces sf;
    const bool touching = ct::evaluate_sphere_pair(
        {-delx, -dely, -delz}, rsq, radius[i], radius[j], v[i], v[j], om[i], om[j],
        m_i * m_j / (m_i + m_j), constants[type[i] * ntypes1 + type[j]], opts, dt, history,
        update_history, sf);
    if (PROFILE) model_time += std::chrono::duration<double>(Clock::now() - t0).count();
    if (!touching) {  // only at |d| = r_i + r_j in floating point
      touch[jj] = 0;
      return;
    }
    touch[jj] = 1;
    contacts += (newton_pair || j < nlocal) ? 1.0 : 0.5;
    apply_contact(f, torque, i, j, sf.force_i, sf.torque_i, sf.torque_j, delx, dely, delz);
  };

#ifdef FLUIDBED_SPHERE_PAIR_SSE2
  // the thesis' default model (langston, contact-point levers) in batches of W contacts, SSE2 (W =
  // 2) or AVX2 (W = 4; core/contact/sphere_pair_simd_body.h: the same bits as the scalar kernel),
  // queued across atoms i and applied in loop order; a batch that it does not cover (a pair
  // without friction or exactly touching) runs through the scalar kernel
  const bool batched = !PROFILE && (simd || W == 2) && update_history &&
                       opts.tangential == ct::TangentialModel::Langston &&
                       opts.lever == ct::LeverConvention::ContactPoint;
  ct::SpherePairLanes<W> batch;
  int queued = 0, queued_i[W], queued_j[W], queued_jj[W];
  int *queued_touch[W];
  auto flush_batch = [&]() {
    if (queued == W && ct::lanes_usable(batch)) {
      ct::SpherePairForces out[W];
      if constexpr (W == 4)
        ct::evaluate_sphere_pairs_avx2(batch, opts, dt, out);
      else
        ct::evaluate_sphere_pairs_sse2(batch, opts, dt, out);
      for (int l = 0; l < W; l++) {
        const int j = queued_j[l];
        queued_touch[l][queued_jj[l]] = 1;
        contacts += (newton_pair || j < nlocal) ? 1.0 : 0.5;
        apply_contact(f, torque, queued_i[l], j, out[l].force_i, out[l].torque_i, out[l].torque_j,
                      -batch.dx[l], -batch.dy[l], -batch.dz[l]);
      }
    } else {
      for (int l = 0; l < queued; l++)
        one_pair(queued_i[l], queued_j[l], queued_jj[l], queued_touch[l], batch.h[l], -batch.dx[l],
                 -batch.dy[l], -batch.dz[l], batch.rsq[l]);
    }
    queued = 0;
  };
#endif

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const double r_i = radius[i];
#ifdef FLUIDBED_SPHERE_PAIR_SSE2
    const ct::ModelConstants *constants_i = &constants[type[i] * ntypes1];
    const double m_i = rmass[i];
#endif
    const double xi0 = x[i][0], xi1 = x[i][1], xi2 = x[i][2];
    int *touch = firsttouch[i];
    double *allhistory = firsthistory[i];
    int *jlist = firstneigh[i];
    const int jnum = numneigh[i];

    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      double *history = &allhistory[stride * jj];
      const double delx = xi0 - x[j][0], dely = xi1 - x[j][1], delz = xi2 - x[j][2];
      const double rsq = delx * delx + dely * dely + delz * delz;
      const double reach = r_i + radius[j];
      if (rsq >= reach * reach) {
        if (touch[jj]) {
          touch[jj] = 0;
          history[0] = history[1] = history[2] = 0.0;
        }
        continue;
      }
      if (touch[jj] == 0) history[0] = history[1] = history[2] = 0.0;  // a new contact
      if (track) {  // the separation x_j - x_i that tells periodic images of j apart
        history[kSphereHistorySize] = -delx;
        history[kSphereHistorySize + 1] = -dely;
        history[kSphereHistorySize + 2] = -delz;
      }
#ifdef FLUIDBED_SPHERE_PAIR_SSE2
      if (batched) {  // queue the pair; W queued pairs run as one batch
        const int l = queued++;
        batch.dx[l] = -delx;
        batch.dy[l] = -dely;
        batch.dz[l] = -delz;
        batch.rsq[l] = rsq;
        batch.ri[l] = r_i;
        batch.rj[l] = radius[j];
        batch.vix[l] = v[i][0], batch.viy[l] = v[i][1], batch.viz[l] = v[i][2];
        batch.vjx[l] = v[j][0], batch.vjy[l] = v[j][1], batch.vjz[l] = v[j][2];
        batch.wix[l] = om[i][0], batch.wiy[l] = om[i][1], batch.wiz[l] = om[i][2];
        batch.wjx[l] = om[j][0], batch.wjy[l] = om[j][1], batch.wjz[l] = om[j][2];
        batch.meff[l] = m_i * rmass[j] / (m_i + rmass[j]);
        batch.h[l] = history;
        batch.mc[l] = &constants_i[type[j]];
        queued_i[l] = i;
        queued_j[l] = j;
        queued_jj[l] = jj;
        queued_touch[l] = touch;
        if (queued == W) flush_batch();
        continue;
      }
#endif
      one_pair(i, j, jj, touch, history, delx, dely, delz, rsq);
    }
  }
#ifdef FLUIDBED_SPHERE_PAIR_SSE2
  if (queued) flush_batch();
#endif
  counted[OUT_MODEL_TIME] += model_time;
  publish_outputs(contacts);
}

/* ----------------------------------------------------------------------
   the pair loop of atom_style ellipsoid; PROFILE adds the timers around detection and force model
------------------------------------------------------------------------- */

template <bool PROFILE> void PairFluidbedHertzEllipsoid::compute_pairs()
{
  const bool update_history = update->setupflag == 0;
  const double dt = update->dt;
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double **torque = atom->torque;
  double *rmass = atom->rmass;
  int *type = atom->type;
  int *ellipsoid = atom->ellipsoid;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const int ntypes1 = atom->ntypes + 1;
  const ct::ModelOptions &opts = model.options();

  const int inum = list->inum;
  int *ilist = list->ilist;
  int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  int **firsttouch = fix_history->firstflag;
  double **firsthistory = fix_history->firstvalue;
  const int stride = history_stride;
  const bool track = image_history != nullptr;

  double contacts = 0.0;
  double weighted[NOUT] = {};
  using Clock = std::chrono::steady_clock;
  auto seconds = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  };
  Clock::time_point t0;
  // per-pair scratch, constructed once: detect_into sets every field read
  ct::ContactGeometry g;
  ct::PreparedEllipsoid sphere_prepared;  // a sphere meeting an ellipsoid

  // the detection of one pair by the scalar detector, its multi-start counters weighted by share
  auto detect_scalar = [&](const ct::PreparedEllipsoid &pi, const ct::PreparedEllipsoid &pj,
                           const ct::Vec3 *warm, double share, ct::ContactGeometry &out) {
    const long long ms = detector.counters().multistarts, fb = detector.counters().fallbacks,
                    fl = detector.counters().failures;
    detector.detect_into(pi, pj, warm, out);
    const ct::DetectionCounters &after = detector.counters();
    if (after.multistarts != ms || after.fallbacks != fb || after.failures != fl) {
      weighted[OUT_MULTISTARTS] += share * (after.multistarts - ms);
      weighted[OUT_FALLBACKS] += share * (after.fallbacks - fb);
      weighted[OUT_FAILURES] += share * (after.failures - fl);
    }
  };

  // after the detection: the history of a pair apart (margin, separating direction), or the
  // force model and the forces of a contact
  auto finish_pair = [&](int i, int j, int jj, int *touch, double *history, double share, double delx,
                         double dely, double delz, const ct::ContactGeometry &geo) {
    if (!geo.touching) {
      // no contact: no tangential history; keep the separating direction (FixNeighHistory drops
      // it at the next neighbour-list build, as only touching pairs are carried over)
      // and the margin for skipping the next tests (conservative advancement, above)
      double margin = 0.0;
      if (advance && skip_valid && geo.separation > 0.0)
        margin = MAX(0.0, geo.separation - motion[i] - motion[j] - 1e-12 * (bounding[i] + bounding[j]));
      touch[jj] = 0;
      history[0] = margin;
      history[1] = history[2] = 0.0;
      for (int k = 0; k < 3; k++) history[3 + k] = geo.normal[k];
      return;
    }
    contacts += share;
    if (touch[jj] == 0) history[0] = history[1] = history[2] = 0.0;  // a new contact
    touch[jj] = 1;

    ct::ContactKinematics kin;
    for (int k = 0; k < 3; k++) {
      kin.x_i[k] = x[i][k];
      kin.x_j[k] = x[j][k];
      kin.v_i[k] = v[i][k];
      kin.v_j[k] = v[j][k];
      kin.omega_i[k] = omega[i][k];
      kin.omega_j[k] = omega[j][k];
    }
    kin.meff = rmass[i] * rmass[j] / (rmass[i] + rmass[j]);
    Clock::time_point t1;
    if (PROFILE) t1 = Clock::now();
    const ct::ContactForces out = ct::evaluate_contact(geo, kin, constants[type[i] * ntypes1 + type[j]], opts,
                                                       dt, history, update_history);
    if (PROFILE) weighted[OUT_MODEL_TIME] += seconds(t1, Clock::now());
    for (int k = 0; k < 3; k++) history[3 + k] = geo.normal[k];

    apply_contact(f, torque, i, j, out.force_i, out.torque_i, out.torque_j, delx, dely, delz);
  };

  // ellipsoid pairs queued for the four-lane warm-started detection (core/contact/
  // ellipsoid_contact_batch.h: the bits of the scalar detector), then finished in loop order; the
  // lanes it leaves, and every pair with profile yes, run through the scalar detector
  struct Pending {
    int i, j, jj;
    int *touch;
    double *history;
    double share, delx, dely, delz;
  };
  const bool batched = !PROFILE && simd && ct::warm_batch_supported();
  Pending pending[4];
  ct::WarmDetectionBatch batch;
  ct::ContactGeometry batch_out[4];
  int npending = 0;
  auto detect_pending = [&]() {
    if (npending == 0) return;
    const unsigned done = ct::detect_warm_batch(batch, npending, detector.settings(), detector.counters(),
                                                batch_out);
    for (int l = 0; l < npending; l++) {
      const Pending &pd = pending[l];
      if (!(done & (1u << l))) {
        const ct::Vec3 &w = batch.warm[l];
        const bool have_warm = w[0] * w[0] + w[1] * w[1] + w[2] * w[2] > 0.25;
        detect_scalar(*batch.a[l], *batch.b[l], have_warm ? &w : nullptr, pd.share, batch_out[l]);
      }
      finish_pair(pd.i, pd.j, pd.jj, pd.touch, pd.history, pd.share, pd.delx, pd.dely, pd.delz, batch_out[l]);
    }
    npending = 0;
  };

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    if (ellipsoid[i] < 0)
      error->one(FLERR, "{}: atom {} has no ellipsoid shape", STYLE, atom->tag[i]);
    const ct::ModelConstants *constants_i = &constants[itype * ntypes1];
    const bool sphere_i = prepared_index[i] < 0;
    const double bound_i = bounding[i];
    const ct::Vec3 x_i{x[i][0], x[i][1], x[i][2]};
    int *touch = firsttouch[i];
    double *allhistory = firsthistory[i];
    int *jlist = firstneigh[i];
    const int jnum = numneigh[i];

    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
#if defined(__GNUC__)
      if (jj + 2 < jnum) {
        // the next neighbours' data come from scattered atoms: prefetch them (latency-bound
        // loop), all of them only for a pair that the margin test below will not skip
        const int jn = jlist[jj + 2] & NEIGHMASK;
        __builtin_prefetch(&motion[jn]);
        if (touch[jj + 2] || !(allhistory[stride * (jj + 2)] > 0.0)) {
          __builtin_prefetch(x[jn]);
          __builtin_prefetch(v[jn]);
          __builtin_prefetch(omega[jn]);
          const int pn = prepared_index[jn];
          if (pn >= 0) {
            __builtin_prefetch(&prepared[pn]);
            __builtin_prefetch(reinterpret_cast<const char *>(&prepared[pn]) + 64);
          }
        }
      }
#endif
      double *history = &allhistory[stride * jj];
      // conservative advancement of a pair apart: history[0] holds the margin M = g - mu_i - mu_j
      // (g = -f(n) the gap along its separating direction n when last tested, mu the motion
      // bounds then). Since f along a fixed n changes by at most the change of the two support
      // functions, f(n) < 0 still holds while mu_i + mu_j (now) < M: n still separates, which
      // is exactly what the search from the warm start n would find (its first evaluation).
      // Tested first, before any other data of j are read. (A sphere pair not touching has
      // history[0] = 0: never skipped.)
      if (skip_valid && touch[jj] == 0 && history[0] > motion[i] + motion[j]) continue;
      const double delx = x_i[0] - x[j][0], dely = x_i[1] - x[j][1], delz = x_i[2] - x[j][2];
      const double rsq = delx * delx + dely * dely + delz * delz;
      const double reach = bound_i + bounding[j];
      if (rsq >= reach * reach) {  // bounding spheres apart (the exact test for two spheres)
        // no history (zero already for most such pairs: only read then, not rewritten; a pair
        // apart has history[1], history[2] = 0)
        if (touch[jj] || history[0] != 0.0 || history[3] != 0.0 || history[4] != 0.0 ||
            history[5] != 0.0) {
          touch[jj] = 0;
          for (int k = 0; k < stride; k++) history[k] = 0.0;
        }
        continue;
      }
      if (ellipsoid[j] < 0)
        error->one(FLERR, "{}: atom {} has no ellipsoid shape", STYLE, atom->tag[j]);
      if (track) {  // the separation x_j - x_i that tells periodic images of j apart
        history[kHistorySize] = -delx;
        history[kHistorySize + 1] = -dely;
        history[kHistorySize + 2] = -delz;
      }
      // pairs across ranks are computed twice with newton off: count each half
      const double share = (newton_pair || j < nlocal) ? 1.0 : 0.5;
      const ct::Vec3 x_j{x[j][0], x[j][1], x[j][2]};
      if (PROFILE) t0 = Clock::now();
      if (sphere_i && prepared_index[j] < 0) {
        // two spheres: closed-form geometry and force model in one kernel (core/contact/
        // sphere_pair.h); the warm-start normal (history[3..5]) is not used and stays zero
        if (batched) detect_pending();  // the queued pairs first: forces are added in loop order
        ct::SpherePairForces sf;
        if (touch[jj] == 0) history[0] = history[1] = history[2] = 0.0;  // a new contact
        const double mass_i = rmass[i], mass_j = rmass[j];
        const bool touching = ct::evaluate_sphere_pair(
            {-delx, -dely, -delz}, rsq, bound_i, bounding[j], v[i], v[j], omega[i], omega[j],
            mass_i * mass_j / (mass_i + mass_j), constants_i[type[j]], opts, dt, history,
            update_history, sf);
        if (PROFILE) weighted[OUT_MODEL_TIME] += seconds(t0, Clock::now());
        if (!touching) {  // only at |d| = r_i + r_j in floating point
          touch[jj] = 0;
          history[0] = history[1] = history[2] = 0.0;  // (a margin of zero: never skipped)
          continue;
        }
        touch[jj] = 1;
        contacts += share;
        apply_contact(f, torque, i, j, sf.force_i, sf.torque_i, sf.torque_j, delx, dely, delz);
        continue;
      }
      // warm start: the last common normal, or the last separating direction of a pair apart
      const ct::Vec3 warm{history[3], history[4], history[5]};
      const bool have_warm = warm[0] * warm[0] + warm[1] * warm[1] + warm[2] * warm[2] > 0.25;
      if (batched && !sphere_i && prepared_index[j] >= 0) {
        // two ellipsoids: queued; four queued pairs run as one batch (detect_pending)
        Pending &pd = pending[npending];
        pd.i = i, pd.j = j, pd.jj = jj, pd.touch = touch, pd.history = history;
        pd.share = share, pd.delx = delx, pd.dely = dely, pd.delz = delz;
        batch.a[npending] = &prepared[prepared_index[i]];
        batch.b[npending] = &prepared[prepared_index[j]];
        batch.warm[npending] = have_warm ? warm : ct::Vec3{0.0, 0.0, 0.0};
        if (++npending == 4) detect_pending();
        continue;
      }
      if (batched) detect_pending();  // the queued pairs first: forces are added in loop order
      // a sphere meeting an ellipsoid: its (orientation-free) matrices on the fly
      const ct::PreparedEllipsoid *pi = nullptr, *pj = nullptr;
      if (sphere_i) {
        sphere_prepared = ct::prepare(ct::EllipsoidPose{x_i, {bound_i, bound_i, bound_i}, {1, 0, 0, 0}});
        pi = &sphere_prepared;
      } else {
        pi = &prepared[prepared_index[i]];
      }
      if (prepared_index[j] < 0) {
        const double r = bounding[j];
        sphere_prepared = ct::prepare(ct::EllipsoidPose{x_j, {r, r, r}, {1, 0, 0, 0}});
        pj = &sphere_prepared;
      } else {
        pj = &prepared[prepared_index[j]];
      }
      detect_scalar(*pi, *pj, have_warm ? &warm : nullptr, share, g);
      if (PROFILE) weighted[OUT_DETECT_TIME] += seconds(t0, Clock::now());
      finish_pair(i, j, jj, touch, history, share, delx, dely, delz, g);
    }
  }
  if (batched) detect_pending();

  counted[OUT_MULTISTARTS] += weighted[OUT_MULTISTARTS];
  counted[OUT_FALLBACKS] += weighted[OUT_FALLBACKS];
  counted[OUT_FAILURES] += weighted[OUT_FAILURES];
  counted[OUT_DETECT_TIME] += weighted[OUT_DETECT_TIME];
  counted[OUT_MODEL_TIME] += weighted[OUT_MODEL_TIME];
  publish_outputs(contacts);
}

/* ----------------------------------------------------------------------
   the forces and torques of one contact on i and (owned, or newton on) j, and the virial
------------------------------------------------------------------------- */

inline void PairFluidbedHertzEllipsoid::apply_contact(double **f, double **torque, int i, int j,
                                                      const ct::Vec3 &force_i,
                                                      const ct::Vec3 &torque_i,
                                                      const ct::Vec3 &torque_j, double delx,
                                                      double dely, double delz)
{
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  for (int k = 0; k < 3; k++) {
    f[i][k] += force_i[k];
    torque[i][k] += torque_i[k];
  }
  if (newton_pair || j < nlocal) {
    for (int k = 0; k < 3; k++) {
      f[j][k] -= force_i[k];
      torque[j][k] += torque_j[k];
    }
  }
  if (evflag)
    ev_tally_xyz(i, j, nlocal, newton_pair, 0.0, 0.0, force_i[0], force_i[1], force_i[2], delx,
                 dely, delz);
}

// pvector: the contacts of this step and the cumulative counters
void PairFluidbedHertzEllipsoid::publish_outputs(double contacts)
{
  pvector[OUT_CONTACTS] = contacts;
  pvector[OUT_DETECT_TIME] = counted[OUT_DETECT_TIME];
  pvector[OUT_MODEL_TIME] = counted[OUT_MODEL_TIME];
  pvector[OUT_MULTISTARTS] = counted[OUT_MULTISTARTS];
  pvector[OUT_FALLBACKS] = counted[OUT_FALLBACKS];
  pvector[OUT_FAILURES] = counted[OUT_FAILURES];
  pvector[OUT_IMAGES_REMATCHED] = image_history ? static_cast<double>(image_history->rematched()) : 0.0;
  pvector[OUT_IMAGES_RESET] = image_history ? static_cast<double>(image_history->unmatched()) : 0.0;
}

/* ----------------------------------------------------------------------
   restart: named text records (core/contact/model_record.h), after a marker that files of the old
   binary layout cannot start with

     double kRecordMarker (-1), int kRecordVersion (1), record: settings   (write_restart_settings)
     per type pair i <= j: int setflag, and if set, record: coefficients  (write_restart)

   a record is an int length and that many characters ("damping_prefactor=8 tangential=langston
   lever=contact advance=yes", "E=5000000 nu=0.3 mu_s=0.3 c_n=0.2 c_t=0.2 mu_r=0"). The old layout
   (checkpoints of earlier builds), still read: double damping prefactor (6 or 8), int tangential
   (1 mindlin), int lever (1 lammps), per type pair int setflag and six doubles E nu mu_s c_n c_t mu_r.
------------------------------------------------------------------------- */

void PairFluidbedHertzEllipsoid::write_record(FILE *fp, const std::string &text)
{
  const int n = static_cast<int>(text.size());
  fwrite(&n, sizeof(int), 1, fp);
  fwrite(text.data(), sizeof(char), n, fp);
}

std::string PairFluidbedHertzEllipsoid::read_record(FILE *fp, const char *what)
{
  int n = 0;
  if (comm->me == 0) utils::sfread(FLERR, &n, sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(&n, 1, MPI_INT, 0, world);
  if (n < 0 || n > (1 << 20))
    error->all(FLERR, "{}: restart file has a damaged {} record (length {})", STYLE, what, n);
  std::string text(n, ' ');
  if (comm->me == 0 && n > 0) utils::sfread(FLERR, &text[0], sizeof(char), n, fp, nullptr, error);
  if (n > 0) MPI_Bcast(&text[0], n, MPI_CHAR, 0, world);
  return text;
}

void PairFluidbedHertzEllipsoid::write_restart_settings(FILE *fp)
{
  const double marker = ct::kRecordMarker;
  const int version = ct::kRecordVersion;
  fwrite(&marker, sizeof(double), 1, fp);
  fwrite(&version, sizeof(int), 1, fp);
  ct::ContactSettings s;
  s.options = options;
  s.advance = advance;
  write_record(fp, ct::encode_settings(s));
}

void PairFluidbedHertzEllipsoid::read_restart_settings(FILE *fp)
{
  double first = 0.0;
  if (comm->me == 0) utils::sfread(FLERR, &first, sizeof(double), 1, fp, nullptr, error);
  MPI_Bcast(&first, 1, MPI_DOUBLE, 0, world);
  legacy_restart = !(first < 0.0);
  if (!legacy_restart) {
    int version = 0;
    if (comm->me == 0) utils::sfread(FLERR, &version, sizeof(int), 1, fp, nullptr, error);
    MPI_Bcast(&version, 1, MPI_INT, 0, world);
    if (first != ct::kRecordMarker || version != ct::kRecordVersion)
      error->all(FLERR, "{}: restart file has record marker {} version {}; this build reads marker {} version {} "
                 "(and the layout of older builds)", STYLE, first, version, ct::kRecordMarker, ct::kRecordVersion);
    const std::string text = read_record(fp, "settings");
    ct::ContactSettings s;
    std::string message;
    if (!ct::decode_settings(text, s, message))
      error->all(FLERR, "{}: restart file has invalid settings '{}': {}", STYLE, text, message);
    options = s.options;
    advance = s.advance;
  } else {
    // the old layout: the damping prefactor was this first double
    int tangential = 0, lever = 0;
    if (comm->me == 0) {
      utils::sfread(FLERR, &tangential, sizeof(int), 1, fp, nullptr, error);
      utils::sfread(FLERR, &lever, sizeof(int), 1, fp, nullptr, error);
    }
    MPI_Bcast(&tangential, 1, MPI_INT, 0, world);
    MPI_Bcast(&lever, 1, MPI_INT, 0, world);
    if ((first != 6.0 && first != 8.0) || (tangential != 0 && tangential != 1) || (lever != 0 && lever != 1))
      error->all(FLERR, "{}: restart file has neither this build's record marker nor valid settings of the old "
                 "layout (damping prefactor {}, tangential {}, lever {})", STYLE, first, tangential, lever);
    options.normal_damping_prefactor = first;
    options.tangential = tangential ? ct::TangentialModel::Mindlin : ct::TangentialModel::Langston;
    options.lever = lever ? ct::LeverConvention::LammpsGranular : ct::LeverConvention::ContactPoint;
  }
  model = ct::HertzMindlinModel(options);
  if (comm->me == 0)
    utils::logmesg(lmp, "{}: restart settings {} advance {}{}\n", STYLE, ct::describe(options),
                   advance ? "yes" : "no", legacy_restart ? " (old restart layout)" : "");
}

void PairFluidbedHertzEllipsoid::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) write_record(fp, ct::encode_coefficients(coeff_of(i, j)));
    }
}

void PairFluidbedHertzEllipsoid::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (!setflag[i][j]) continue;
      ct::InteractionCoefficients c;
      if (legacy_restart) {
        // six doubles in the order of kCoefficientNames (the struct's fields when it was written)
        double value[ct::kNumCoefficients];
        if (me == 0) utils::sfread(FLERR, value, sizeof(double), ct::kNumCoefficients, fp, nullptr, error);
        MPI_Bcast(value, ct::kNumCoefficients, MPI_DOUBLE, 0, world);
        for (int k = 0; k < ct::kNumCoefficients; k++) *ct::coefficient_by_name(c, ct::kCoefficientNames[k]) = value[k];
      } else {
        const std::string text = read_record(fp, "coefficients");
        std::string message;
        if (!ct::decode_coefficients(text, c, message))
          error->all(FLERR, "{}: restart file has invalid coefficients of types {} {} '{}': {}", STYLE, i, j, text,
                     message);
      }
      coeff_of(i, j) = c;
      coeff_of(j, i) = c;
    }
}

/* ---------------------------------------------------------------------- */

double PairFluidbedHertzEllipsoid::memory_usage()
{
  return (double) nmax_omega * (12 * sizeof(double) + sizeof(int)) +
         (double) prepared.capacity() * sizeof(ct::PreparedEllipsoid);
}
