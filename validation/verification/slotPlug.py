#!/usr/bin/env python3
# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
"""The shot slot's plug on run/verification/slotPlug (shotSlotInjection,
plugImpact): a cluster at rest in the slot's mouth, 0.7 d below the slot
plane, the slot shooting 2 mm clusters at 3 m/s on 50 us steps.

- The plug strikes the free cluster (the default): after the first step it
  moves at the layer speed plus a step of gravity, -(3 + g dt) m/s (1e-6
  m/s); the log counts one cluster struck, and no layer waits (held back
  0 kg).
- Without the plug (plugImpact false) the layers wait until the cluster
  has fallen out of the mouth, 1.5 d plus a step's advance below the
  plane: from rest under gravity, t = sqrt(2 (0.8 d + 3 m/s dt)/g); the
  sand held back is the drive's layers in that time, 3 t/spacing layers
  (within one layer: the gate works in whole layers).
- The cluster resting on another one below it (in contact) is not struck:
  the pair's mean velocity changes step by step by gravity's g dt alone,
  within 1e-6 m/s, until the cluster leaves the mouth (the contact's
  forces are internal; a strike would add 1.5 m/s), and the layers wait
  as without the plug
  (held back within one layer of the same reference).
"""
import math
import re
import verification as V

D = 0.002                   # cluster diameter [m]
SPACING = 0.0025            # lattice spacing [m]
SPEED = 3.0                 # layer speed [m/s]
G = 9.81
LAYER = 9*2500*math.pi/6*D**3   # the slot's 9 sites a layer, 2500 kg/m^3
INJ = 'subModels/injectionModels/'


def held_back(log):
    return float(re.findall(r'Sand held back at the slot\s+= (\S+)', log)[-1])


def struck(log):
    return int(re.findall(r'Particles struck by the plug\s+= (\d+)', log)[-1])


def rattler(case, k=0):
    """Manual particle k's rows (t, d, x, y, z, Ux, Uy, ...)."""
    return V.particle_history(case)[(0, k)]


def main():
    V.header('The shot slot\'s plug: a cluster at rest in the mouth')
    dt = None
    runs = {}
    for name, entries in (
            ('plug', ()),
            ('noPlug', ((INJ + 'shot/plugImpact', 'false'),)),
            ('stack', ((INJ + 'rattler/positionsFile', '"stackPositions"'),))):
        case = V.clone('slotPlug', 'slotPlug-' + name)
        for entry, value in entries:
            V.set_entry(case, V.CLOUD, entry, value)
        runs[name] = (case, V.run(case))
        dt = V.get_entry(case, 'system/controlDict', 'deltaT')

    # Falls from rest until it is 1.5 d + a step's advance below the plane
    clear = math.sqrt(2*(1.5*D + SPEED*dt - 0.7*D)/G)
    layers = SPEED*clear/SPACING

    case, log = runs['plug']
    first = rattler(case)[0]
    V.check('plug: the struck cluster\'s speed after the first step [m/s]',
            first[6], -(SPEED + G*dt), abs_tol=1e-6)
    V.check('plug: clusters struck', struck(log), 1, abs_tol=0)
    V.check('plug: sand held back at the slot [layers]',
            held_back(log)/LAYER, 0, abs_tol=1e-9)

    case, log = runs['noPlug']
    V.check('no plug: clusters struck', struck(log), 0, abs_tol=0)
    V.check('no plug: sand held back [layers] against the fall from the '
            'mouth (%.4f s)' % clear, held_back(log)/LAYER, layers,
            abs_tol=1)

    case, log = runs['stack']
    pair = [(a[0], 0.5*(a[6] + b[6]))
            for a, b in zip(rattler(case, 0), rattler(case, 1))
            if a[0] < clear - dt]
    V.check('resting on a cluster: the pair\'s largest change of mean '
            'velocity a step, less gravity\'s, while in the mouth [m/s]',
            max(abs(u1 - u0 + G*(t1 - t0))
                for (t0, u0), (t1, u1) in zip(pair, pair[1:])),
            0, abs_tol=1e-6)
    V.check('resting on a cluster: sand held back [layers]',
            held_back(log)/LAYER, layers, abs_tol=1)
    V.finish()


if __name__ == '__main__':
    main()
