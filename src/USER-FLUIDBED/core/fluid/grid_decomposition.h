// How the fluid grid follows the particles' domain decomposition (plain C++): the owned box of a rank from
// its subdomain, the halo width the particle mapping needs, and the whole-grid layout of the ranks'
// owned cells (VTK and restart files, a new decomposition).
#pragma once

#include "block.h"
#include "void_fraction_mapping.h"

#include <array>
#include <vector>

namespace fluidbed::fluid {

// The cells whose centres lie in [sublo, subhi). Neighbouring ranks compute their common boundary from the
// same subdomain coordinate, so the boxes of all ranks tile the grid. first[d] / last[d]: the rank is the
// first / last of a regular processor grid along d; its box then starts at 0 / ends at n (cells outside
// the subdomains' span, e.g. for a grid with 'bounds', still have an owner).
CellBox owned_box(const Grid &g, const double sublo[3], const double subhi[3], const bool first[3],
                  const bool last[3]);

// Ghost layers per direction for the mapping: 1 (the stencils) + the reach of a particle's mapping beyond
// its centre (divided: the largest semi-axis rmax; kernel: cutoff sigma) + the distance an owned atom strays
// from its subdomain before it migrates (skin), in cells.
std::array<int, 3> mapping_halo(const Grid &g, const MappingParams &m, double rmax, double skin);

// A direction in which no rank is cut (every box spans the grid) needs only the stencils' one ghost layer:
// periodic particle images map to owned cells, cells beyond walls are never mapped to.
std::array<int, 3> trim_uncut_halo(const Grid &g, const std::vector<CellBox> &boxes, std::array<int, 3> halo);

// The owned values of all ranks (concatenated in rank order; rank r's part holds nfields x boxes[r].count()
// values, field-major, owned-box order as Block::pack_owned writes them) in the whole-grid layout
// (nfields x ncells, field-major, Grid::index order).
std::vector<double> owned_to_global(const Grid &g, const std::vector<CellBox> &boxes, const double *concatenated,
                                    int nfields);

}  // namespace fluidbed::fluid
