// Particle-to-grid mapping kernels of USER-FLUIDBED (plain C++).
//
// A mapping turns one particle into a list of (cell, weight) pairs with weights summing to 1. The same list is
// used to deposit the particle's volume and momentum-exchange coefficient onto the grid and to interpolate the
// fluid fields back to the particle (a weighted average of the cell values). Because deposition and
// interpolation share the weights, the force the fluid receives equals minus the force on the particles to
// round-off, and sum_cells V_c (1 - eps_c) equals the total particle volume exactly.
//
//   centre   all of the particle in the cell that holds its centre (the classic "particle centroid method")
//   divided  the volume is split among the cells it overlaps by satellite points: a fixed lattice of equal-volume
//            points inside the unit sphere, mapped affinely onto the ellipsoid (so it works for any shape and
//            orientation; CFDEMcoupling's "divided" model uses the same idea for spheres)
//   kernel   a Gaussian kernel of standard deviation sigma centred on the particle, integrated exactly over each
//            cell (products of erf differences) and mirrored at walls so no volume leaves the domain. It lets
//            cells be smaller than the particles (binary beds of size ratio ~4).
#pragma once

#include "grid.h"

#include <array>

#include <cstddef>
#include <vector>

namespace fluidbed::fluid {

struct CellWeight {
  std::size_t cell;
  double w;
};

enum class Mapping { Centre, Divided, Kernel };

struct MappingParams {
  Mapping kind = Mapping::Centre;
  int satellites_per_axis = 6;  // divided: lattice points per axis (6 -> 136 points inside the sphere; even,
                                // so no point lies on the particle's mid-planes)
  double sigma = 0.0;           // kernel: standard deviation [length]
  double cutoff = 3.0;          // kernel: truncation in units of sigma
};

// Map one particle. x = centre, semi = semi-axes (sphere: all equal), rot = body-to-lab rotation matrix,
// row-major (identity for spheres). Cells beyond a wall are clamped to the boundary cell (divided) or mirrored
// (kernel); periodic directions wrap. out is cleared first.
void map_particle(const Grid &g, const MappingParams &p, const double x[3], const double semi[3], const double rot[9],
                  std::vector<CellWeight> &out);

// The 1-D factors of the kernel mapping along d: (cell coordinate, weight) pairs summing to 1, walls mirrored,
// periodic directions wrapped. map_particle's kernel weights are the products of the three (z outermost, x
// innermost loop), in that order.
void kernel_weights_1d(const Grid &g, int d, double x, double sigma, double cutoff,
                       std::vector<std::pair<int, double>> &w);

// The kernel width of 'mapping kernel auto' (the default mapping of fix fluidbed/cfd): the smallest cell edge
// among the directions with more than one cell (the smallest edge if every direction has one cell). Our choice,
// measured, not from the thesis: a Gaussian of sigma = h changes a cell's share of a particle smoothly over a
// cell width, so the porosity time derivative (the source of the pressure equation) has no jumps when particles
// cross cell faces (measured in a fluidized bed on 1.5 d cells: sd(dp/W) 0.06 at sigma = h, 0.12 at 0.5 h, 46
// with 'divided' and 140 with 'centre'; doc/fix_fluidbed_cfd.rst, "Void-fraction mapping").
double auto_kernel_sigma(const Grid &g);

// The satellite lattice used by 'divided' (unit-sphere points, equal weights), exposed for tests.
const std::vector<std::array<double, 3>> &satellite_points(int per_axis);

}  // namespace fluidbed::fluid
