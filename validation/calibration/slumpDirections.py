#!/usr/bin/env python3
# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
"""slumpDirections: the slump test responds to its coefficients in the
directions physics demands (issue 5, section 3).

Slumps run/calibration/slump (test size: 1120 clusters of 4 mm in a 50 mm
mould lifted at 0.2 m/s) with one coefficient low and high, the others at
the case's values, and checks that the sand slumps less (the top falls
less) with more cohesion (W 0 against 1 J/m^2; at 0.2 a 4 mm cluster's
cohesion is 2.3 times its weight and the slump did not change, 24.7
against 24.9 mm). The observable is the slump of the pileProfile function
object (initial height as the mould lifts minus the final height); the
fall must exceed SLUMP_FALL, half the change measured on 2026-12-15
(24.7 to 18.7 mm); the README of run/calibration gives the scatter from
run to run. The spread
diameter is printed.

The run-out (pileProfile's runOut: the radius within which 95 % of the
sand lies at the end) with less rolling resistance on the plate (mu_r,p-w
0.05 against 0.4): the clusters that roll out of the heap over the steel
are stopped by that resistance alone, so the run-out must shrink by more
than RUNOUT_FALL, 6 mm (four fills a value, 2026-12-22: 64.4 +- 0.8 and
48.4 +- 0.4 mm, a fill's standard deviation 1.5 mm; run/calibration/
README.md). In each run the function object's run-out must equal the
radius of the particle at that fraction, read from the final time's
positions file, within one of its histogram's bins (binWidth/20, 0.2 mm).

(Friction is not checked here: with more friction the
fill settles looser and higher, so its top falls further, 20.3 against
23.4 mm for mu_s,p-p 0.1 against 0.9, while it spreads less, 90.3 against
88.5 mm; the ring shear test checks friction.)
"""
import math
import os
import re

import directions as D
import verification as V

RESULT = 'postProcessing/lagrangian/sandCloud/slump/0/pileProfile.dat'
SLUMP_FALL = 3e-3       # [m]
RUNOUT_FALL = 6e-3      # [m]
RUNOUT = 0.95           # the case's runOut
RUNOUT_BIN = 0.004/20   # [m] the function object's bins: binWidth/20

DIRECTIONS = [
    ('cohesion W [J/m^2]', 'particleParticle/cohesionEnergy', 0.0, 1.0),
]
RUNOUT_DIRECTION = ('rolling resistance on the plate mu_r,p-w',
                    'particleWall/rollingResistance', 0.05, 0.4)


def run_out_from_positions(folder):
    """The radius from the axis (the origin, y up) of the particle at the
    fraction RUNOUT of the sand at the last time written (all clusters
    alike, so a count is the mass)."""
    times = [d for d in os.listdir(folder)
             if re.match(r'^[0-9.]+$', d) and float(d) > 0]
    last = max(times, key=float)
    path = os.path.join(folder, last, 'lagrangian', 'sandCloud', 'positions')
    r = []
    with open(path) as f:
        for line in f:
            m = re.match(r'^\(([^ ]+) ([^ ]+) ([^ )]+)\)', line)
            if m:
                x, _, z = (float(v) for v in m.groups())
                r.append(math.hypot(x, z))
    r.sort()
    return r[int(math.ceil(RUNOUT*len(r))) - 1]


def main():
    folders = []
    for what, entry, low, high in DIRECTIONS:
        key = entry.split('/')[1]
        folders += [D.clone('slump', 'slumpDirections', '%s-%g' % (key, v),
                            [(entry, v)])
                    for v in (low, high)]
    entry = RUNOUT_DIRECTION[1]
    rolling = [D.clone('slump', 'slumpDirections',
                       'wall-%s-%g' % (entry.split('/')[1], v), [(entry, v)])
               for v in RUNOUT_DIRECTION[2:]]
    folders += rolling
    D.run_all(folders, 'slumpDirections')
    last = {f: D.data_lines(os.path.join(f, RESULT))[-1] for f in folders}

    V.header('Less slump: fall of the slump [m] from the low to the high '
             'value')
    for k, (what, entry, low, high) in enumerate(DIRECTIONS):
        lo, hi = last[folders[2*k]], last[folders[2*k + 1]]
        print('%s %g -> %g: slump %.1f -> %.1f mm, spread %.1f -> %.1f mm'
              % (what, low, high, 1000*lo[5], 1000*hi[5], 1000*lo[6],
                 1000*hi[6]))
        V.bound('%s: fall of the slump [m]' % what, lo[5] - hi[5],
                lower=SLUMP_FALL)

    V.header('Shorter run-out [m] with more rolling resistance on the plate')
    what, _, low, high = RUNOUT_DIRECTION
    lo, hi = last[rolling[0]], last[rolling[1]]
    print('%s %g -> %g: run-out %.1f -> %.1f mm, spread %.1f -> %.1f mm'
          % (what, low, high, 1000*lo[7], 1000*hi[7], 1000*lo[6],
             1000*hi[6]))
    V.bound('%s: fall of the run-out [m]' % what, lo[7] - hi[7],
            lower=RUNOUT_FALL)

    V.header('The run-out against the particles\' positions [m]')
    for f in folders:
        V.check('%s: run-out' % os.path.basename(f), last[f][7],
                run_out_from_positions(f), abs_tol=RUNOUT_BIN)
    V.finish()


if __name__ == '__main__':
    main()
