// The restart layout of the fluid grid's state (plain C++), independent of the domain decomposition:
//
//   version nx ny nz turbulence have_old_flux last_solve_step u0 nfields | ndef definition[ndef] | state
//
// with the state nfields x ncells values in the whole grid's cell order (field-major). The definition
// (version 3) holds every quantity that defines the grid and the model the state belongs to
// (fluid_definition); a restart read with another definition is refused, naming what differs. Version 2 files
// (no definition) are still read.
#pragma once

#include "fluid_solver.h"
#include "turbulence_k_epsilon.h"
#include "void_fraction_mapping.h"

#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace fluidbed::fluid {

constexpr int kRestartVersion = 3;
constexpr int kRestartHeader = 9;  // values before the definition

struct RestartHeader {
  int version = kRestartVersion;
  std::array<int, 3> n{{0, 0, 0}};
  bool turbulence = false;
  bool have_old_flux = false;
  double last_solve_step = -1.0;
  double u0 = 0.0;
  int nfields = 0;
  std::vector<double> definition;  // version 3 only
};

// name and value of every quantity that defines the grid and the model of a stored fluid state
std::vector<std::pair<std::string, double>> fluid_definition(const Grid &g, const MappingParams &m,
                                                             const FluidParams &p, bool turbulence,
                                                             const KEpsilonParams &k);

// The header (with the definition) as written before the state.
std::vector<double> encode_restart_header(const RestartHeader &h);
// Read a header (versions 2 and 3; other versions return with only h.version set); returns the index of the
// first state value. Throws std::invalid_argument if a version 3 definition is longer than nmax values.
std::size_t decode_restart_header(const double *buf, RestartHeader &h, std::size_t nmax = 1u << 20);
// "" if the stored definition equals the current one (relative 1e-12); else "name A (restart) vs B (this fix)"
// for each difference, joined by "; ". A stored definition of another length gives "definition length ...".
std::string definition_differences(const std::vector<double> &stored,
                                   const std::vector<std::pair<std::string, double>> &now);

}  // namespace fluidbed::fluid
