#!/usr/bin/env python3
# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
"""Normal impacts against Hertz theory (run/verification/normalImpact).

A pair of equal spheres meets head-on at relative speed v = 1 m/s and one
sphere hits a wall at v = 1 m/s.
- No damping (restitution 1): contact duration
      t_c = 2.868 (m*^2/(R* E*^2 v))^(1/5)
  and maximum overlap
      delta_max = (15 m* v^2/(16 sqrt(R*) E*))^(2/5)
  (Hertz; Johnson, Contact Mechanics, 1985, sec. 11.1), within 2 %; the
  solver's overlap monitor (overlap.dat) gives the larger delta_max/R.
- Damped, restitution e in {0.3, 0.6, 0.9}: rebound speed e v, within 2 %,
  particle-particle and particle-wall.
- The same wall sphere against a wall given by formula (analyticWalls: a
  plane 0.15 mm before the mesh wall, which the sphere then cannot reach):
  at rest, restitution 1, the same Hertz duration and overlap; moving
  towards the sphere at u = 0.5 m/s, restitution 0.6, a rebound of e times
  the approach speed relative to the wall (Galilean invariance); and the
  impulse of the sand on the wall, from the wall's own load file, equal to
  the sphere's momentum change m (v0 - v1) (Newton's third law), within 2 %.
  A rough plane (roughness spheres of 1 mm on a 2.5 mm lattice, one of
  them in the sphere's lane, their apexes where the plane was): the same
  duration and overlap (the wall law at the contact point), so the lattice
  stands where it should.
- The rough plane turning about its normal, its angular speed a table
  whose integral is pi/4 by the impact and which is back to 0 then: the
  lattice, turned by the integral, has a sphere in the lane, so the same
  Hertz duration and overlap; unturned (the control) the lane meets no
  lattice sphere head-on and the overlap along it is off by more than 10 %.
"""

import math
import verification as V

TOL = 0.02
WALL_X = 0.03   # the wall the single sphere hits (system/blockMeshDict)
PLANE_X = 0.02985   # the analytic plane before it [m]


def with_plane(case, speed, restitution, motion=None, x=PLANE_X, y=0, z=0):
    """Add an analytic plane through (x, y, z) (normal -x) moving at speed
    in x (or with the given motion entries)."""
    props = case + '/constant/sandCloudProperties'
    with open(props) as f:
        text = f.read()
    if motion is None:
        motion = ('translation { velocity (%g 0 0); start 0; }' % speed
                  if speed else '')
    text = text.replace('cloudFunctions\n{', """cloudFunctions
{
    tester
    {
        type        analyticWalls;
        interval    1;
        walls
        {
            plane
            {
                shape   plane;
                origin  (%r %r %r);
                normal  (-1 0 0);
                %s
            }
        }
    }
""" % (x, y, z, motion), 1)
    with open(props, 'w') as f:
        f.write(text)
    V.set_entry(case, V.CLOUD, V.WALL + 'restitution', restitution)


def plane_lane(case, speed):
    """Gap to the plane and velocity of the wall sphere; the wall's load."""
    tracks = V.particle_history(case)
    w = tracks[sorted(tracks)[2]]
    R = 0.5*w[0][1]
    lane = [(r[0], (PLANE_X + speed*r[0] - r[2]) - R, r[5]) for r in w]
    loads = []
    path = (case + '/postProcessing/lagrangian/sandCloud/tester/0/'
            'plane.dat')
    with open(path) as f:
        for line in f:
            if not line.startswith('#'):
                c = line.split()
                loads.append((float(c[0]), float(c[2])))
    return R, lane, loads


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
    dmaxes = []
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
        dmaxes.append(dmax)

    # The solver's own overlap monitor (contactOverlap, overlap.dat): the
    # largest contact's delta/R_min over the run is Hertz's largest overlap
    monitored = max(r[1] for r in V.time_series(base, 'overlap.dat')[0])
    V.check('monitored largest overlap/radius', monitored, max(dmaxes)/R, TOL)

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

    V.header('Wall given by formula (analyticWalls plane)')
    for speed, e in ((0, 1.0), (-0.5, 0.6)):
        case = V.clone('normalImpact', 'normalImpact-plane%g' % speed)
        with_plane(case, speed, e)
        V.run(case)
        R, lane, loads = plane_lane(case, speed)
        label = 'plane at rest' if speed == 0 else 'plane moving at %g m/s' % speed
        if speed == 0:
            t0, t1, gmin = V.contact_interval([h[0] for h in lane],
                                              [h[1] for h in lane])
            v = abs(lane[0][2])
            tc = 2.868*(mass**2/(R*Epw**2*v))**0.2
            dmax = (15*mass*v**2/(16*math.sqrt(R)*Epw))**0.4
            V.check(label + ' contact duration [s]', t1 - t0, tc, TOL)
            V.check(label + ' maximum overlap [m]', -gmin, dmax, TOL)
        v0, v1 = lane[0][2], lane[-1][2]
        V.check('%s e=%g rebound/approach, wall frame'
                % (label, e), -(v1 - speed)/(v0 - speed), e, TOL)
        dt = loads[1][0] - loads[0][0]
        impulse = sum(f for _, f in loads)*dt
        V.check('%s impulse on the wall [N s]' % label, impulse,
                mass*(v0 - v1), TOL)

    case = V.clone('normalImpact', 'normalImpact-rough')
    Rs = 0.0005
    with_plane(case, 0, 1.0, x=PLANE_X + Rs,
               motion='roughness { diameter %g; spacing 0.0025; }' % (2*Rs))
    V.run(case)
    R, lane, loads = plane_lane(case, 0)
    t0, t1, gmin = V.contact_interval([h[0] for h in lane],
                                      [h[1] for h in lane])
    v = abs(lane[0][2])
    V.check('rough plane contact duration [s]', t1 - t0,
            2.868*(mass**2/(R*Epw**2*v))**0.2, TOL)
    V.check('rough plane maximum overlap [m]', -gmin,
            (15*mass*v**2/(16*math.sqrt(R)*Epw))**0.4, TOL)

    # A rough plane turning about its normal by a table of omega: the
    # lattice is the angle's, the integral of omega. Its axis goes through
    # a lattice point 2.5 sqrt(2) mm from the sphere's lane, so at rest no
    # sphere of the lattice is in the lane (the nearest 1.04 mm off it) and
    # turned by pi/4 one is: omega rises and falls back to 0 over the 40 us
    # before the impact (50 us), its integral pi/4
    V.header('Rough plane turned by a table of omega (its integral)')
    yl, zl = 0.0075, 0.005                  # the wall sphere's lane
    axis = (yl, zl - 0.0025*math.sqrt(2))
    peak = (math.pi/4)/(0.5*4e-5)
    results = {}
    for label, turn in (('turned by pi/4', True), ('at rest', False)):
        case = V.clone('normalImpact', 'normalImpact-turning-%s'
                       % ('pi4' if turn else 'rest'))
        rotation = ('rotation { origin (%r %r %r); axis (-1 0 0); start 0; '
                    'omega table ((0 0) (2e-5 %r) (4e-5 0)); }'
                    % (PLANE_X + Rs, axis[0], axis[1], peak)) if turn else ''
        with_plane(case, 0, 1.0, x=PLANE_X + Rs, y=axis[0], z=axis[1],
                   motion='roughness { diameter %g; spacing 0.0025; } %s'
                   % (2*Rs, rotation))
        V.run(case)
        R, lane, loads = plane_lane(case, 0)
        results[label] = V.contact_interval([h[0] for h in lane],
                                            [h[1] for h in lane])
    t0, t1, gmin = results['turned by pi/4']
    V.check('turned rough plane contact duration [s]', t1 - t0,
            2.868*(mass**2/(R*Epw**2*v))**0.2, TOL)
    V.check('turned rough plane maximum overlap [m]', -gmin,
            (15*mass*v**2/(16*math.sqrt(R)*Epw))**0.4, TOL)
    # The control: unturned, the sphere meets a lattice sphere off its lane
    # (or none), and its overlap along the lane differs by far more
    t0, t1, gmin = results['at rest']
    V.bound('unturned rough plane: overlap along the lane / Hertz',
            abs(-gmin/(15*mass*v**2/(16*math.sqrt(R)*Epw))**0.4 - 1),
            lower=0.1)

    V.finish()


if __name__ == '__main__':
    main()
