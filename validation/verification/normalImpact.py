#!/usr/bin/env python3
"""Normal impacts against Hertz theory (run/verification/normalImpact).

A pair of equal spheres meets head-on at relative speed v = 1 m/s and one
sphere hits a wall at v = 1 m/s.
- No damping (restitution 1): contact duration
      t_c = 2.868 (m*^2/(R* E*^2 v))^(1/5)
  and maximum overlap
      delta_max = (15 m* v^2/(16 sqrt(R*) E*))^(2/5)
  (Hertz; Johnson, Contact Mechanics, 1985, sec. 11.1), within 2 %.
- Damped, restitution e in {0.3, 0.6, 0.9}: rebound speed e v, within 2 %,
  particle-particle and particle-wall.
"""

import math
import verification as V

TOL = 0.02
WALL_X = 0.03   # the wall the single sphere hits (system/blockMeshDict)


def lanes(case):
    """Relative gap/velocity histories of the pair and of the wall sphere."""
    tracks = V.particle_history(case)
    a, b, w = (tracks[k] for k in sorted(tracks))
    R = 0.5*a[0][1]
    pair = [(ra[0], (rb[2] - ra[2]) - 2*R, ra[5] - rb[5])
            for ra, rb in zip(a, b)]
    wall = [(r[0], (WALL_X - r[2]) - R, r[5]) for r in w]
    return R, pair, wall


def main():
    base = V.clone('normalImpact', 'normalImpact-e1')
    V.run(base)
    m = V.materials(base)
    R, pair, wall = lanes(base)
    mass = m['rho']*4/3*math.pi*R**3

    Epp, _ = V.effective_moduli(m['E'], m['nu'], m['E'], m['nu'])
    Epw, _ = V.effective_moduli(m['E'], m['nu'], m['Ew'], m['nuw'])

    V.header('Elastic normal impact (restitution 1) against Hertz')
    for label, hist, Es, ms, Rs in (
            ('particle-particle', pair, Epp, mass/2, R/2),
            ('particle-wall', wall, Epw, mass, R)):
        v = abs(hist[0][2])
        t0, t1, gmin = V.contact_interval([h[0] for h in hist],
                                          [h[1] for h in hist])
        tc = 2.868*(ms**2/(Rs*Es**2*v))**0.2
        dmax = (15*ms*v**2/(16*math.sqrt(Rs)*Es))**0.4
        V.check(label + ' contact duration [s]', t1 - t0, tc, TOL)
        V.check(label + ' maximum overlap [m]', -gmin, dmax, TOL)

    V.header('Damped normal impact: rebound speed e v')
    for e in (0.3, 0.6, 0.9):
        case = V.clone('normalImpact', 'normalImpact-e%g' % e)
        V.set_entry(case, V.CLOUD, V.PAIR + 'restitution', e)
        V.set_entry(case, V.CLOUD, V.WALL + 'restitution', e)
        V.run(case)
        _, pair, wall = lanes(case)
        for label, hist in (('particle-particle', pair),
                            ('particle-wall', wall)):
            v0, v1 = hist[0][2], hist[-1][2]
            V.check('%s e=%g rebound/impact speed' % (label, e),
                    -v1/v0, e, TOL)

    V.finish()


if __name__ == '__main__':
    main()
