/* ----------------------------------------------------------------------
   USER-FLUIDBED package for LAMMPS: CFD-DEM of fluidized beds.
   pair fluidbed/hertz/ellipsoid: Hertz-Mindlin contact of ellipsoids, thesis Table 4-1.

   The contact history (tangential displacement and the last common normal, the warm start of the
   detection) is kept by LAMMPS' FixNeighHistory as in pair gran/hertz/history, so that it follows
   neighbour-list rebuilds, atom migration and restarts. The neighbour list is an ordinary half
   list with cutoff = sum of the per-type largest semi-axes (atom_style ellipsoid has no radius);
   beyond_contact makes FixNeighHistory look up every neighbour.

   This file: settings, coefficients, initialisation, restart and outputs; the force computation is
   in pair_fluidbed_hertz_ellipsoid_compute.cpp.
------------------------------------------------------------------------- */

#include "pair_fluidbed_hertz_ellipsoid.h"

#include "atom.h"
#include "atom_vec_ellipsoid.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_dummy.h"
#include "fix_fluidbed_neigh_history.h"
#include "force.h"
#include "math_const.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"

#include "fluidbed_particle_geometry.h"
#include "fluidbed_lammps_compat.h"

#include "contact/model_options.h"
#include "contact/model_record.h"
#include "contact/time_step.h"

#include <cstring>
#include <string>

using namespace LAMMPS_NS;
namespace ct = fluidbed::contact;

static const char *const STYLE = "pair fluidbed/hertz/ellipsoid";

/* ---------------------------------------------------------------------- */

PairFluidbedHertzEllipsoid::PairFluidbedHertzEllipsoid(LAMMPS *lmp) :
    Pair(lmp), profile(false), advance(true), simd(true), legacy_restart(false), omega(nullptr), bounding(nullptr), prepared_index(nullptr), nmax_omega(0),
    x_reference(nullptr), q_reference(nullptr), motion(nullptr), reference_build(-1), reference_nall(-1),
    skip_valid(false), fix_history(nullptr), avec(nullptr), shapes(lmp, STYLE), sphere_style(false), image_history(nullptr),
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
  shapes.refresh();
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
  int *type = atom->type;
  int bad = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!sphere_style && atom->ellipsoid[i] < 0) {
      bad = 1;
      continue;
    }
    local[type[i]] = MAX(local[type[i]], shapes.bounding_radius(i));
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
    if (!sphere_style && atom->ellipsoid[i] < 0) continue;
    const double rmin = shapes.smallest_semi_axis(i), volume = shapes.volume(i);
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
    const double r = shapes.bounding_radius(i);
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
