#!/usr/bin/env python3
"""The two collision engines side by side (run/verification/settlingBed).

The first 40 ms of the settling bed (2025 spheres falling; from 10 ms on the
lower layers land and pile up, so pair and wall contacts with cohesion,
friction and rolling resistance are resolved) run once on pairCollision
(greenSandPair, greenSandWall: OpenFOAM's PairCollision, tracking each
sub-step) and once on greenSandFast (the same kernel and coefficients on
arrays, one tracking a fluid step). Same law, same sub-step: the runs must
agree on the step and particle counts exactly, on the mass of every step to
1e-12, and on the kinetic energy of every step to within 1 % (linear) and
5 % (rotational) of its peak. The engines sum the contact forces in another
order and keep the air's force over a fluid step (greenSandFast) instead of
per sub-step, so the trajectories part by round-off once the grains touch:
measured 2026-12-15, 0.07 % (linear) and 1.8 % (rotational).
"""

import verification as V
from settlingBed import log_series


def engine_case(model):
    case = V.clone('settlingBed', 'engines-' + model)
    V.select_collision_model(case, model)
    V.set_entry(case, 'system/controlDict', 'endTime', 0.04)
    V.set_entry(case, 'system/controlDict', 'writeInterval', 500)
    return case


def main():
    pair = log_series(V.run(engine_case('pairCollision')))
    fast = log_series(V.run(engine_case('greenSandFast')))

    V.header('Settling bed, 40 ms: greenSandFast against pairCollision')
    V.check('steps', len(fast), len(pair), 0)
    V.check('particles at the end', fast[-1]['n'], pair[-1]['n'], 0)
    worst_m = max(abs(a['mass'] - b['mass'])/b['mass']
                  for a, b in zip(fast, pair))
    V.check('largest relative difference of the mass', worst_m, 0,
            abs_tol=1e-12)
    for key, name, tol in (('ke', 'linear', 0.01), ('rke', 'rotational',
                                                    0.05)):
        peak = max(b[key] for b in pair)
        worst = max(abs(a[key] - b[key]) for a, b in zip(fast, pair))/peak
        V.check('largest difference of the %s kinetic energy / its peak'
                % name, worst, 0, abs_tol=tol)
    V.finish()


if __name__ == '__main__':
    main()
