#!/usr/bin/env python3
"""Restart from a written time (run/verification/obliqueImpact).

The oblique impacts are run once uninterrupted to 0.6 ms and once stopped at
0.2 ms, in the middle of the contacts (they last 0.1-0.33 ms), and restarted
from that written time. The tangential overlap lives in the parcels'
collision records, which are written and read back, so the restarted run
must end where the uninterrupted one ends: final velocities and spins
within 1e-6 relative (the written fields have 10 significant digits).
"""

import verification as V


def final_state(case):
    tracks = V.particle_history(case)
    return {k: v[-1] for k, v in tracks.items()}


def main():
    full = V.clone('obliqueImpact', 'restart-full')
    V.run(full)

    part = V.clone('obliqueImpact', 'restart-split')
    V.set_entry(part, 'system/controlDict', 'writeInterval', 200)
    V.set_entry(part, 'system/controlDict', 'endTime', 0.0002)
    V.run(part)
    V.set_entry(part, 'system/controlDict', 'startFrom', 'latestTime')
    V.set_entry(part, 'system/controlDict', 'endTime', 0.0006)
    rc, log = V.run_solver(part)
    V.require('restarted run ends normally', rc == 0 and 'End' in log)

    a, b = final_state(full), final_state(part)
    V.header('Restart at 0.2 ms (mid-contact) against the uninterrupted run')
    V.require('same particles at the end', sorted(a) == sorted(b),
              '%d particles' % len(a))
    worst_u = max(abs(b[k][5] - a[k][5])/abs(a[k][5]) for k in a)
    worst_w = max(abs(b[k][10] - a[k][10])/abs(a[k][10]) for k in a)
    V.check('largest relative difference of U_x', worst_u, 0, abs_tol=1e-6)
    V.check('largest relative difference of spin', worst_w, 0, abs_tol=1e-6)
    V.finish()


if __name__ == '__main__':
    main()
