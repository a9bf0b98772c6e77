#!/usr/bin/python3
"""Pressure drop vs gas velocity of mono-component and binary beds (thesis Fig. 5-4) and their minimum
fluidization velocities: spheres, spheroids of each AR alone, and the 50/50 binary of the mixing study
(tools/pressure_drop_study.py: protocol, U_mf method, outputs in output/<mode>/dp/).

  examples/gas-shape-mixing/pressure_drop.py --estimate      # run list and cost
  examples/gas-shape-mixing/pressure_drop.py                 # quick mode: AR 0.25, 0.5, 2 (Fig. 5-4 a-d)
  examples/gas-shape-mixing/pressure_drop.py --analyse       # CSV + plot from what has run
"""
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
sys.path.insert(0, os.path.join(here, "..", "..", "tools"))
import pressure_drop_study as pd  # noqa: E402
from study import SPEC  # noqa: E402

# Fig. 5-4: mono beds of AR 1, 0.25, 0.5, 2 and the binaries AR(1,0.25), (1,0.5), (1,2); velocities around
# the Ergun / Wen-Yu estimate of U_mf for 7 mm, 772.5 kg/m3 spheres in air (~1.3 m/s), up to the study's 2.4,
# and down to 0.05 m/s for the flat-lying discs (their bed carries its weight already at 0.3 m/s)
DEFAULTS = dict(ars=[0.25, 0.5, 2.0], us=[0.05, 0.1, 0.2, 0.3, 0.6, 0.9, 1.1, 1.3, 1.5, 1.8, 2.4], tend=0.5, tavg=0.25)

if __name__ == "__main__":
    pd.main(SPEC, DEFAULTS)
