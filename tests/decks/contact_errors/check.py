#!/usr/bin/env python3
"""Error paths of pair fluidbed/hertz/ellipsoid and fix fluidbed/wall/ellipsoid: bad input stops
LAMMPS with an ERROR line naming the bad keyword or value (never a crash, a hang or a silent run).
Each case is (name, deck body, expected substring of the ERROR line)."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "lib"))
from fluidbed_testlib import Checks, check_error_cases, deck_args  # noqa: E402

ELLIPSOIDS = """units si
atom_style ellipsoid
comm_modify vel yes
region box block 0 1e-2 0 1e-2 0 1e-2
create_box 2 box
create_atoms 1 single 5e-3 5e-3 5e-3
create_atoms 2 single 5e-3 5e-3 7e-3
set group all shape 1e-3 1e-3 2e-3
set group all density 1000
fix nve all nve/asphere
"""
# point particles: neither an ellipsoid shape nor a radius (atom_style sphere is accepted: beds of spheres)
ATOMIC = """units si
atom_style atomic
comm_modify vel yes
region box block 0 1e-2 0 1e-2 0 1e-2
create_box 1 box
create_atoms 1 single 5e-3 5e-3 5e-3
mass 1 1e-6
"""
GOOD = "E 1e7 nu 0.3 mu_s 0.3 c_n 0.1 c_t 0.1 mu_r 0"
PAIR = "pair_style fluidbed/hertz/ellipsoid\n"
WALL = "fix w all fluidbed/wall/ellipsoid "

CASES = [
    ("pair_missing_coefficient", ELLIPSOIDS + PAIR + "pair_coeff * * E 1e7 nu 0.3 mu_s 0.3 c_n 0.1 c_t 0.1\nrun 0\n",
     "missing coefficient 'mu_r'"),
    ("pair_negative_modulus", ELLIPSOIDS + PAIR + "pair_coeff * * " + GOOD.replace("E 1e7", "E -1e7") + "\nrun 0\n",
     "invalid value of 'E'"),
    ("pair_negative_damping", ELLIPSOIDS + PAIR + "pair_coeff * * " + GOOD.replace("c_n 0.1", "c_n -0.1") + "\nrun 0\n",
     "invalid value of 'c_n'"),
    ("pair_bad_poisson", ELLIPSOIDS + PAIR + "pair_coeff * * " + GOOD.replace("nu 0.3", "nu 0.6") + "\nrun 0\n",
     "invalid value of 'nu'"),
    ("pair_unknown_coefficient", ELLIPSOIDS + PAIR + "pair_coeff * * " + GOOD + " G 3\nrun 0\n",
     "unknown keyword 'G'"),
    ("pair_missing_value", ELLIPSOIDS + PAIR + "pair_coeff * * " + GOOD + " mu_r\nrun 0\n",
     "missing value for 'mu_r'"),
    ("pair_type_pair_unset", ELLIPSOIDS + PAIR + "pair_coeff 1 1 " + GOOD + "\npair_coeff 2 2 " + GOOD + "\nrun 0\n",
     "pair_coeff 1 2 not set"),
    ("pair_bad_option", ELLIPSOIDS + "pair_style fluidbed/hertz/ellipsoid damping_prefactor 7\n",
     "damping_prefactor must be 8"),
    ("pair_bad_advance", ELLIPSOIDS + "pair_style fluidbed/hertz/ellipsoid advance maybe\n",
     "advance must be yes or no, not 'maybe'"),
    ("pair_bad_simd", ELLIPSOIDS + "pair_style fluidbed/hertz/ellipsoid simd avx\n",
     "simd must be yes or no, not 'avx'"),
    ("pair_bad_profile", ELLIPSOIDS + "pair_style fluidbed/hertz/ellipsoid profile 1\n",
     "profile must be yes or no, not '1'"),
    ("pair_unknown_option", ELLIPSOIDS + "pair_style fluidbed/hertz/ellipsoid bogus 1\n",
     "unknown keyword 'bogus'"),
    ("pair_wrong_atom_style", ATOMIC + PAIR + "pair_coeff * * " + GOOD + "\nrun 0\n",
     "requires atom_style ellipsoid"),
    ("pair_no_ghost_velocity", ELLIPSOIDS.replace("comm_modify vel yes\n", "") + PAIR + "pair_coeff * * " + GOOD + "\nrun 0\n",
     "comm_modify vel yes"),
    ("wall_missing_coefficient", ELLIPSOIDS + WALL + "E 1e7 nu 0.3 mu_s 0.3 c_n 0.1 mu_r 0 zplane 0 NULL\n",
     "missing coefficient 'c_t'"),
    ("wall_negative_modulus", ELLIPSOIDS + WALL + GOOD.replace("E 1e7", "E -5") + " zplane 0 NULL\n",
     "invalid value of 'E'"),
    ("wall_no_wall", ELLIPSOIDS + WALL + GOOD + "\n", "no wall given"),
    ("wall_plane_values", ELLIPSOIDS + WALL + GOOD + " zplane 0\n", "zplane needs two values"),
    ("wall_unknown_keyword", ELLIPSOIDS + WALL + GOOD + " zplane 0 NULL wiggle 1\n", "unknown keyword 'wiggle'"),
    ("wall_bad_tangential", ELLIPSOIDS + WALL + GOOD + " zplane 0 NULL tangential hooke\n",
     "tangential must be langston or mindlin"),
    ("wall_wrong_atom_style", ATOMIC + WALL + GOOD + " zplane 0 NULL\nrun 0\n", "requires atom_style ellipsoid or sphere"),
]

args = deck_args(__doc__)
checks = Checks("contact_errors")
check_error_cases(args, checks, CASES)
sys.exit(checks.report())
