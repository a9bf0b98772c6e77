#!/usr/bin/env python3
"""Error paths of the package's styles: bad input must stop LAMMPS with a clear ERROR line that
names the bad keyword or value, never a crash, a hang or a silent run.

Each case is (name, deck body, expected substring of the ERROR line). Three sets: the hand-written
CASES, the COMBINATIONS of commands that used to run silently wrong or fail with a misleading message
(issue "Reliability": species not covering the group, two grids on one particle, a redefined grid,
box changes, respa, restarts of another grid or model, absurd shapes, periodic self-contact, ...),
and the table of bad_inputs.py generated from every style's arguments (missing, wrong type, out of
range, unknown). The output ends with the number of cases per style. New styles add their cases here.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "lib"))
from fluidbed_testlib import Checks, check_error_cases, deck_args  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bad_inputs  # noqa: E402

ELLIPSOIDS = bad_inputs.ELLIPSOIDS
SPHERES = bad_inputs.SPHERES
ATOMIC = """units si
atom_style atomic
region box block 0 1 0 1 0 1
create_box 1 box
create_atoms 1 single 0.5 0.5 0.5
mass 1 1.0
"""

CASES = [
    ("shape_unknown_keyword", ELLIPSOIDS + "compute s all fluidbed/shape bogus 1\nrun 0\n",
     "unknown keyword 'bogus'"),
    ("shape_axis_missing", ELLIPSOIDS + "compute s all fluidbed/shape axis\nrun 0\n",
     "missing value for 'axis'"),
    ("shape_axis_bad_letter", ELLIPSOIDS + "compute s all fluidbed/shape axis w\nrun 0\n",
     "axis value 'w'"),
    ("shape_axis_zero", ELLIPSOIDS + "compute s all fluidbed/shape axis 0 0 0\nrun 0\n",
     "axis: vector must be non-zero"),
    ("shape_axis_not_number", ELLIPSOIDS + "compute s all fluidbed/shape axis 1 abc 0\nrun 0\n",
     "Expected floating point parameter"),
    ("shape_wrong_atom_style", ATOMIC + "compute s all fluidbed/shape\nrun 0\n",
     "Compute fluidbed/shape requires atom style sphere or ellipsoid"),
    # fix fluidbed/cfd and fix fluidbed/drag
    ("cfd_zero_cells", SPHERES + "fix c all fluidbed/cfd 0 1 4 density 1000 viscosity 1e-3\nrun 0\n",
     "cell count x = 0 must be >= 1"),
    ("cfd_negative_viscosity", SPHERES + "fix c all fluidbed/cfd 2 2 4 density 1000 viscosity -1\nrun 0\n",
     "viscosity -1 must be > 0"),
    ("cfd_zero_density", SPHERES + "fix c all fluidbed/cfd 2 2 4 density 0 viscosity 1e-3\nrun 0\n",
     "density 0 must be > 0"),
    ("cfd_missing_density", SPHERES + "fix c all fluidbed/cfd 2 2 4 viscosity 1e-3\nrun 0\n",
     "keyword density is required"),
    ("cfd_unknown_keyword", SPHERES + "fix c all fluidbed/cfd 2 2 4 density 1000 viscosity 1e-3 bogus 1\nrun 0\n",
     "unknown keyword bogus"),
    ("cfd_bounds_outside_box", SPHERES + "fix c all fluidbed/cfd 2 2 4 density 1000 viscosity 1e-3 "
     "bounds 0 1 0 1 0 2\nrun 0\n", "bounds z 0 2 do not fit the simulation box"),
    ("cfd_bad_mapping", SPHERES + "fix c all fluidbed/cfd 2 2 4 density 1000 viscosity 1e-3 mapping blob\n",
     "unknown mapping blob"),
    ("cfd_kernel_width", SPHERES + "fix c all fluidbed/cfd 2 2 4 density 1000 viscosity 1e-3 mapping kernel 0\n",
     "mapping kernel width 0 must be > 0"),
    ("cfd_every_zero", SPHERES + "fix c all fluidbed/cfd 2 2 4 density 1000 viscosity 1e-3 every 0\n",
     "every 0 must be >= 1"),
    ("cfd_turbulence", SPHERES + "fix c all fluidbed/cfd 2 2 4 density 1000 viscosity 1e-3 turbulence spalart\n",
     "turbulence model spalart is not available"),
    ("cfd_kepsilon_syntax", SPHERES + "fix c all fluidbed/cfd 2 2 4 density 1000 viscosity 1e-3 turbulence k-epsilon "
     "length 0.1 intensity 0.05\n", "syntax is 'turbulence k-epsilon intensity I length L'"),
    ("cfd_kepsilon_length", SPHERES + "fix c all fluidbed/cfd 2 2 4 density 1000 viscosity 1e-3 turbulence k-epsilon "
     "intensity 0.05 length 0\n", "turbulence length 0 must be > 0"),
    ("cfd_periodic_z", SPHERES.replace("boundary f f f", "boundary f f p") +
     "fix c all fluidbed/cfd 2 2 4 density 1000 viscosity 1e-3\n", "z is the flow direction and must not be periodic"),
    ("cfd_without_drag", SPHERES + "fix c all fluidbed/cfd 2 2 4 density 1000 viscosity 1e-3\nrun 0\n",
     "has no fix fluidbed/drag using it"),
    ("cfd_inlet_not_equal_style", SPHERES + "variable u atom x\nfix c all fluidbed/cfd 2 2 4 density 1000 "
     "viscosity 1e-3 inlet v_u\nfix d all fluidbed/drag c difelice\nrun 0\n", "inlet variable u is not equal-style"),
    ("cfd_inlet_variable_missing", SPHERES + "fix c all fluidbed/cfd 2 2 4 density 1000 viscosity 1e-3 inlet v_nope\n"
     "fix d all fluidbed/drag c difelice\nrun 0\n", "inlet variable nope does not exist"),
    ("cfd_particle_outside_grid", SPHERES + "fix c all fluidbed/cfd 2 2 4 density 1000 viscosity 1e-3 "
     "bounds 0.6 1 0 1 0 1\nfix d all fluidbed/drag c difelice\nrun 0\n", "is outside the fluid grid"),
    # a DEM blow-up (or a far too long coupling interval): a particle crossing more than a cell per fluid step
    ("cfd_particle_too_fast", SPHERES + "velocity all set 0 0 1000\ntimestep 1e-3\nfix c all fluidbed/cfd 2 2 4 "
     "density 1000 viscosity 1e-3 every 1\nfix d all fluidbed/drag c difelice\nrun 0\n",
     "has speed 1000, so it crosses more than the smallest fluid cell edge 0.25 in one coupling interval"),
    ("cfd_halo_zero", SPHERES + "fix c all fluidbed/cfd 2 2 4 density 1000 viscosity 1e-3 halo 0\n",
     "halo 0 must be auto or >= 1 cells"),
    ("drag_unknown_law", SPHERES + "fix c all fluidbed/cfd 2 2 4 density 1000 viscosity 1e-3\n"
     "fix d all fluidbed/drag c nosuchlaw\n", "unknown drag law 'nosuchlaw'"),
    ("drag_cello_not_shipped", SPHERES + "fix c all fluidbed/cfd 2 2 4 density 1000 viscosity 1e-3\n"
     "fix d all fluidbed/drag c cello\n", "drag law 'cello' is not shipped"),
    ("drag_bad_option", SPHERES + "fix c all fluidbed/cfd 2 2 4 density 1000 viscosity 1e-3\n"
     "fix d all fluidbed/drag c rong2014 option prefactor huge\n", "option 'prefactor' has invalid value 'huge'"),
    ("drag_missing_cfd", SPHERES + "fix d all fluidbed/drag nosuch difelice\n",
     "fix fluidbed/cfd nosuch does not exist"),
    ("drag_cfd_wrong_style", SPHERES + "fix g all gravity 9.81 vector 0 0 -1\nfix d all fluidbed/drag g difelice\n",
     "fix g is not a fix fluidbed/cfd"),
    ("drag_species_without_particles", SPHERES.replace("create_box 1 box", "create_box 2 box") +
     "fix c all fluidbed/cfd 2 2 4 density 1000 viscosity 1e-3\nfix d all fluidbed/drag c difelice\nrun 0\n",
     "species 2 (atom type 2) has no particles"),
    ("drag_species_type_range", SPHERES + "fix c all fluidbed/cfd 2 2 4 density 1000 viscosity 1e-3\n"
     "fix d all fluidbed/drag c difelice species types 3\n", "species type 3 is not an atom type"),
    ("drag_atomic_style", ATOMIC.replace("region box", "boundary p p f\nregion box") +
     "fix c all fluidbed/cfd 2 2 4 density 1000 viscosity 1e-3\nfix d all fluidbed/drag c difelice\nrun 0\n",
     "requires atom style sphere or ellipsoid"),
    ("drag_update_bad", SPHERES + "fix c all fluidbed/cfd 2 2 4 density 1000 viscosity 1e-3\n"
     "fix d all fluidbed/drag c difelice update sometimes\n", "update sometimes must be 'coupling' or 'every'"),
]

CFD = "fix c all fluidbed/cfd 2 2 4 density 1000 viscosity 1e-3\n"
DRAG = "fix d all fluidbed/drag c difelice\n"
TWO_TYPES = SPHERES.replace("create_box 1 box", "create_box 2 box") + "create_atoms 2 single 0.3 0.3 0.3\n" \
    "set type 2 diameter 0.01 density 2500\n"
WALL = "fix w all fluidbed/wall/ellipsoid E 1e7 nu 0.3 mu_s 0.3 c_n 0.1 c_t 0.1 mu_r 0 "
PAIR = "pair_style fluidbed/hertz/ellipsoid\npair_coeff * * E 1e7 nu 0.3 mu_s 0.3 c_n 0.1 c_t 0.1 mu_r 0\n"

# inputs that ran silently wrong or failed with a misleading message (issue "Reliability"), one case each
COMBINATIONS = [
    ("drag_species_miss_type", TWO_TYPES + CFD + "fix d all fluidbed/drag c difelice species types 1\nrun 0\n",
     "1 particles of group all (e.g. atom 2) are in no species"),
    ("drag_species_groups_miss", TWO_TYPES + "group g1 type 1\n" + CFD +
     "fix d all fluidbed/drag c difelice species groups g1\nrun 0\n", "are in no species"),
    ("drag_species_groups_overlap", TWO_TYPES + "group g1 type 1\n" + CFD +
     "fix d all fluidbed/drag c difelice species groups g1 all\nrun 0\n", "are in two species groups"),
    ("drag_two_grids_same_atoms", SPHERES + CFD + DRAG + "fix c2 all fluidbed/cfd 2 2 4 density 1000 viscosity 1e-3\n"
     "fix d2 all fluidbed/drag c2 difelice\nrun 0\n", "are also coupled by fix fluidbed/drag"),
    ("cfd_redefined", SPHERES + CFD + DRAG + CFD + "run 0\n", "was defined again after fix fluidbed/drag d"),
    ("cfd_fix_deform", SPHERES + CFD + DRAG + "fix df all deform 1 x final 0 2\nrun 0\n",
     "fix df (style deform) changes the simulation box"),
    ("cfd_change_box", SPHERES + CFD + DRAG + "change_box all x final 0 2\nrun 0\n", "the box in x changed"),
    ("cfd_respa", SPHERES + CFD + DRAG + "run_style respa 2 2\nrun 0\n", "does not support run_style respa"),
    ("cfd_cells_smaller_than_particles", SPHERES.replace("diameter 0.01", "diameter 0.3")
     + CFD.replace("2 2 4", "8 8 8").replace("viscosity 1e-3", "viscosity 1e-3 mapping centre")
     + DRAG + "run 0\n", "are smaller than the largest particle"),
    ("cfd_restart_other_bounds", SPHERES + CFD + DRAG + "run 0\nwrite_restart errors.restart\nclear\n"
     "read_restart errors.restart\nfix c all fluidbed/cfd 2 2 4 density 1000 viscosity 1e-3 bounds 0 1 0 1 0 0.8\n",
     "belongs to another grid or model: bounds z hi 1 (restart) vs 0.8 (this fix)"),
    ("cfd_restart_other_mapping", SPHERES + CFD + DRAG + "run 0\nwrite_restart errors.restart2\nclear\n"
     "read_restart errors.restart2\nfix c all fluidbed/cfd 2 2 4 density 1000 viscosity 1e-3 mapping centre\n",
     "mapping (0 centre, 1 divided, 2 kernel) 2 (restart) vs 0 (this fix)"),
    # the default kernel width (auto: the smallest cell edge, 0.25 here) is stored resolved
    ("cfd_restart_other_kernel_width", SPHERES + CFD + DRAG + "run 0\nwrite_restart errors.restart2w\nclear\n"
     "read_restart errors.restart2w\nfix c all fluidbed/cfd 2 2 4 density 1000 viscosity 1e-3 mapping kernel 0.1\n",
     "mapping kernel width 0.25 (restart) vs 0.1 (this fix)"),
    ("cfd_restart_other_fluid", SPHERES + CFD + DRAG + "run 0\nwrite_restart errors.restart3\nclear\n"
     "read_restart errors.restart3\nfix c all fluidbed/cfd 2 2 4 density 1.2 viscosity 1e-3\n",
     "density 1000 (restart) vs 1.2 (this fix)"),
    ("wall_respa", SPHERES + WALL + "zplane 0 NULL\nrun_style respa 2 2\nrun 0\n", "does not support run_style respa"),
    ("wall_lo_above_hi", SPHERES + WALL + "zplane 12e-3 0\n", "zplane lo 12e-3 must be below hi 0"),
    ("shape_huge", ELLIPSOIDS.replace("shape 0.1 0.1 0.3", "shape 1e200 1e200 1e200") +
     "compute s all fluidbed/shape\ndump dd all custom 1 shape.dump id c_s[1] c_s[7]\nrun 0\n",
     "descriptors are not finite in double precision"),
    ("shape_tiny", ELLIPSOIDS.replace("shape 0.1 0.1 0.3", "shape 1e-200 1e-200 1e-200") +
     "compute s all fluidbed/shape\ndump dd all custom 1 shape.dump id c_s[1] c_s[7]\nrun 0\n",
     "descriptors are not finite in double precision"),
    ("pair_periodic_self_contact", SPHERES.replace("boundary f f f", "boundary p p f")
     .replace("block 0 1 0 1 0 1", "block 0 0.008 0 0.1 0 0.1").replace("single 0.5 0.5 0.5", "single 0.004 0.05 0.05")
     + PAIR + "run 0\n", "periodic box length in x (0.008) is below the contact range (0.01): a particle could touch "
     "its own periodic image"),
    ("wall_periodic_direction", SPHERES.replace("boundary f f f", "boundary p p f") + WALL + "xplane 0 NULL\nrun 0\n",
     "xplane wall in the periodic direction x"),
]

args = deck_args(__doc__)
checks = Checks("errors")
cases = [("(hand-written)", n, b, e) for n, b, e in CASES] + \
    [("(combinations)", n, b, e) for n, b, e in COMBINATIONS] + bad_inputs.all_cases()
per_style = {}
# two lmp at a time (each case is a short serial run); input files in.<style>.<case>
named = [((style.split()[-1].replace("/", "_") + "." + name).strip("()"), body, expect)
         for style, name, body, expect in cases]
for (style, *_), ok in zip(cases, check_error_cases(args, checks, named, workers=2)):
    n, good = per_style.get(style, (0, 0))
    per_style[style] = (n + 1, good + (1 if ok else 0))
for style, (n, good) in sorted(per_style.items()):
    print("bad inputs of %-32s %3d cases, %3d named the problem" % (style, n, good))
print("bad inputs in all: %d cases" % sum(n for n, _ in per_style.values()))
sys.exit(checks.report())
