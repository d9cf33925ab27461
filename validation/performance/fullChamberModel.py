#!/usr/bin/env python3
# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
"""fullChamberModel: how long the machine-sized chamber's whole shot takes
on P ranks, estimated from the measured cost of its first part.

Reads three logs of run/disamatic at `-size full` (the same case, setting
1): the same first part of the shot on one rank (--serial) and on two
(--parallel), and a longer run on two ranks (--long). From the first two,
each one's CPU time in the air and in the sand (the `timeSplit:` line) a
fluid step: the air's step on 1 and 2 ranks (a1, a2) and the sand's
parallel efficiency on 2 ranks, e2 = sand1/(2 sand2). From the long one,
each fluid step's wall time (the `stepClock:` line, microseconds), the
particles N and the images lent between the ranks I (the halo, whose state
crosses at every collision sub-step), and its own mean air step aL (its
`timeSplit:`; the air's step grows as the sand comes in, g = aL/a2): the
sand's part of a step, wall - aL, fitted as b2 N over the steps with more
than 1e5 particles, and the halo's share h2 = I/N.

The model for P ranks, a fluid step:
- air: g (a1/P + (a2 - a1/2) log2(P)): the compute divides; the part that
  did not on 2 ranks (the pressure solver's reductions, the mesh's halo)
  grows with the depth of a reduction tree;
- sand: b1 N/(P e(P)), b1 = 2 b2 e2 the serial cost of a particle a step;
  e(P) = 1/(1 + c h(P)) with c from e2 and h2, and the halo's share h(P) =
  h2 (f(P)/f(2)) (P/2)^(1/3) for blocks of the chamber (a rank's surface
  over its volume), f(P) the mean faces a rank shares (1 for the 2 ranks'
  slab, 3.5 for 16 ranks as 4 x 2 x 2, 4.5 for 64 as 4 x 4 x 4);
- the particles in the chamber: from none to --particles, linearly over
  the shot (--shot), then held to the end (--end).
It is an estimate: the cost a particle has in the jet and the young bed
(fitted here) is not that of the packed chamber, the air's iterations
change as the sand packs, and a cluster's network is not this machine's
shared memory.

Usage: fullChamberModel.py --serial LOG --parallel LOG --long LOG
       [--particles 7.15e6] [--shot 0.75] [--end 1.0] [--ranks 1,2,16,64]
"""

import argparse
import math
import re

# The mean faces a rank shares with others, for blocks px x py x pz
FACES = {1: 0, 2: 1, 4: 2, 8: 3, 16: 3.5, 32: 4, 64: 4.5}


def steps(log):
    """(wall seconds, particles, images, sub-steps, time) a fluid step."""
    rows, n, images, sub, t, last = [], None, 0, 1, None, None
    for line in open(log):
        m = re.match(r'^Time = (\S+)', line)
        if m:
            t = float(m.group(1))
        m = re.search(r'greenSandFast: (\d+) sub-steps, (\d+) particles', line)
        if m:
            sub, n = int(m.group(1)), int(m.group(2))
            i = re.search(r'(\d+) images lent', line)
            images = int(i.group(1)) if i else 0
        m = re.match(r'^stepClock: wall (\S+) s', line)
        if m:
            wall = float(m.group(1))
            if last is not None and n is not None:
                rows.append((wall - last, n, images, sub, t))
            last = wall
    return rows[5:]       # the start-up's steps left out


def split(log):
    """CPU seconds in the sand and in the air a fluid step (timeSplit)."""
    text = open(log).read()
    sand, air = [float(x) for x in re.findall(
        r'^timeSplit: sand (\S+) s, air (\S+) s', text, re.M)[-1]]
    n = len(re.findall(r'^stepClock:', text, re.M))
    return sand/n, air/n


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--serial', required=True)
    ap.add_argument('--parallel', required=True)
    ap.add_argument('--long', required=True)
    ap.add_argument('--particles', type=float, default=7.15e6)
    ap.add_argument('--shot', type=float, default=0.75)
    ap.add_argument('--end', type=float, default=1.0)
    ap.add_argument('--ranks', default='1,2,16,64')
    args = ap.parse_args()

    sand1, a1 = split(args.serial)
    sand2, a2 = split(args.parallel)
    e2 = sand1/(2*sand2)
    # The air's step grows as the sand comes in (the pressure's iterations
    # with alpha_c's contrasts): the long run's own mean air step, from its
    # timeSplit, is the one to take from its steps' wall time, and it
    # scales the short runs' air steps for the rest of the shot
    aLong = split(args.long)[1]
    growth = aLong/a2
    rows = [r for r in steps(args.long) if r[1] > 1e5]
    b2 = sum((r[0] - aLong)*r[1] for r in rows)/sum(r[1]**2 for r in rows)
    h2 = sum(r[2]/r[1] for r in rows)/len(rows)
    c = (1/e2 - 1)/h2
    b1 = 2*b2*e2
    dt = (rows[-1][4] - rows[0][4])/(len(rows) - 1)
    print('air a fluid step: %.3f s on 1 rank, %.3f s on 2 (%.2fx); sand on '
          '2 ranks %.0f %% efficient (first part of the shot)'
          % (a1, a2, a1/a2, 100*e2))
    print('air a fluid step of the long run on 2 ranks: %.3f s (%.2f times '
          'the first part\'s)' % (aLong, growth))
    print('long run: %d steps with N > 1e5, to t = %.4f s and N = %d: sand '
          '%.3g s a particle a step on 2 ranks, %.3g on one; halo %.1f %% '
          'of the particles' % (len(rows), rows[-1][4], rows[-1][1], b2, b1,
                                100*h2))

    nSteps = int(round(args.end/dt))
    print('\nWhole shot (estimate): %.3g particles at %.2f s, %.2f s '
          'simulated, %d fluid steps of %.3g s\n' % (
              args.particles, args.shot, args.end, nSteps, dt))
    print('| ranks | air [h] | sand [h] | whole shot [h] | sand efficiency '
          '| a packed ms [s] |')
    print('|---|---|---|---|---|---|')
    for P in [int(x) for x in args.ranks.split(',')]:
        air = growth*(a1 if P == 1 else a1/P + (a2 - a1/2)*math.log2(P))
        h = h2*FACES.get(P, 4.5)/FACES[2]*(P/2)**(1/3) if P > 1 else 0
        e = 1/(1 + c*h)
        # the particles rise linearly over the shot, then stay
        meanN = args.particles*(
            min(args.shot, args.end)/2 + max(args.end - args.shot, 0)
        )/args.end
        sand = b1*meanN/(P*e)
        packed = air + b1*args.particles/(P*e)
        print('| %d | %.1f | %.1f | %.1f | %.2f | %.0f |'
              % (P, air*nSteps/3600, sand*nSteps/3600,
                 (air + sand)*nSteps/3600, e, packed/dt*1e-3))


if __name__ == '__main__':
    main()
