#!/usr/bin/env python3
# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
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
measured 2026-12-22, 0.2 % (linear) and 2.4 % (rotational).

The fast engine keeps its neighbour list, with the pairs' tangential
histories, from one fluid step to the next while the particles stay the
same; when one is injected (or leaves) it rebuilds the list and takes the
histories over from the old one by origProc and origId. Check: the same
greenSandFast bed once more with one sphere injected at 25 ms, 7 mm above
the falling column (it does not touch the bed within the 40 ms). The bed's
spheres must end as in the run without it, velocities and spins within
1e-6 of their largest value: the histories carried over are the ones kept.
Had they been lost (each contact's tangential spring starting anew at 25
ms, tried by hand) the velocities part by 7e-2 and the spins by 0.2 of
their largest value; kept, by 3e-12 and 7e-12 (2026-12-15).

The fast engine tracks a parcel from the kept transform of its tet
(stationaryTetTransforms) when the step's segment ends in that tet, and
leaves the others to OpenFOAM's trackToFace. Check: the 40 ms bed once
more with keepTetTransforms false (OpenFOAM's tracking alone); more than
half of the segments and fewer than all must have been tracked within
their tet, and the positions, velocities and spins written at 40 ms and
every sphere's history must be the same to the bit. The same bits with
skipFacesBehindFlatSites false, which works out every wall face in reach
as PairCollision does, where the engine passes over a face clear of its
boundary and wholly behind a flat site's plane (its nearest point would
be that site's duplicate); at least a tenth of those clear of their
boundary must have been passed over. And the segments'
starts that the cloud function objects' postMove gets (the first from the
position the engine gathered the parcel at): OpenFOAM's particleCollector
on a plane at 30 mm, counting downward crossings + and upward ones -, must
count the mass of the spheres that end below it less those that start
there, to 1e-9 (2026-12-24: 315 spheres, 3.2986722863e-3 kg both).

The fast engine evaluates the walls given by formula (analyticWalls: a
tester's planes and cylinders) only for the particles that may reach one
before its list is next rebuilt (within twice the skin; again once a wall
has shifted by the skin). Check, on the ring shear (run/calibration/
ringShear, test size, 5 MPa, to 1 s of its steady procedure: the fill, the
lid's load and 0.6 s of shear) against the same run with
skipWallsOutOfReach false (every particle against each wall at every
sub-step): a fifth to 95 % of the particle-sub-steps in reach (2026-12-25:
55 % to 2.5 s of the Schulze procedure), and the positions, velocities and
spins at 1 s and the four walls' load series the same to the bit.

The fast engine renews only the rows of the particles that have moved a
fifth of the skin on request (partialRebuild true, serial runs). Checks,
on the bed run to 100 ms (from 70 ms on fewer than a quarter of the
spheres move, and only their rows are renewed): with checkNeighbourList
on, which stops the run should a touching pair ever be missing from the
list (a search of all pairs at every sub-step), the run ends, having
rebuilt part of the list at least 20 times; with partialRebuild off (the
whole list each time) it agrees with the same run to round-off (the pair
sums' order differs): the mass to 1e-12, the kinetic energies within 1e-9
of their peaks (measured 2026-12-22: 9e-12 linear, 3e-11 rotational).
"""

import math
import os
import re
import sys

import verification as V
from settlingBed import log_series

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                '..', 'calibration'))
import directions as D  # noqa: E402


def engine_case(model, name=None):
    case = V.clone('settlingBed', 'engines-' + (name or model))
    V.select_collision_model(case, model)
    V.set_entry(case, 'system/controlDict', 'endTime', 0.04)
    V.set_entry(case, 'system/controlDict', 'writeInterval', 500)
    # Every sphere's history (the case's own keeps 10), a text edit as
    # select_collision_model's
    cloud = os.path.join(case, 'constant', 'sandCloudProperties')
    text = open(cloud).read()
    new = re.sub(r'(maxParticles\s+)10;', r'\g<1>3000;', text)
    V.require('all histories written', new != text)
    open(cloud, 'w').write(new)
    return case


def set_fast_entry(case, entry):
    """Add an entry to greenSandFastCoeffs (before its skin), a text edit
    as select_collision_model's."""
    cloud = os.path.join(case, 'constant', 'sandCloudProperties')
    text = open(cloud).read()
    new = re.sub(r'(\n(\s*)skin\s+0\.25;)', r'\n\g<2>%s;\g<1>' % entry, text,
                 count=1)
    V.require('%s set in greenSandFastCoeffs' % entry, new != text)
    open(cloud, 'w').write(new)


def partial_rebuilds(log):
    return sum(int(k) for k in re.findall(r'\((\d+) of the moved rows\)', log))


def with_late_sphere(case):
    """One more sphere, injected at 25 ms at the top of the box (x, z
    centred, 7 mm above the column's top then)."""
    with open(os.path.join(case, 'constant', 'latePositions'), 'w') as f:
        f.write('FoamFile\n{\n    version 2.0;\n    format ascii;\n'
                '    class vectorField;\n    object latePositions;\n}\n\n'
                '1\n(\n(0.012 0.063 0.012)\n)\n')
    cloud = os.path.join(case, 'constant', 'sandCloudProperties')
    text = open(cloud).read()
    late = """        late
        {
            type            manualInjection;
            massTotal       0;
            parcelBasisType fixed;
            nParticle       1;
            SOI             0.025;
            positionsFile   "latePositions";
            U0              (0 0 0);
            sizeDistribution
            {
                type        fixedValue;
                fixedValueDistribution { value 0.002; }
            }
        }
    }

    dispersionModel"""
    new = re.sub(r'\}\s*\n\s*dispersionModel', late, text, count=1)
    V.require('late injector added', new != text)
    open(cloud, 'w').write(new)


# A count in the log (followed by a comma where another count follows)
NUMBER = r'[-+.\deE]+'


def last_count(log, phrase):
    """The last write time's count "<phrase> N of M" in the greenSandFast
    line: (N, M)."""
    counts = re.findall(r'%s (%s) of (%s)' % (phrase, NUMBER, NUMBER), log)
    V.require('%s counted' % phrase, bool(counts))
    return float(counts[-1][0]), float(counts[-1][1])


def same_bytes(caseA, caseB, path):
    with open(os.path.join(caseA, path), 'rb') as a, \
            open(os.path.join(caseB, path), 'rb') as b:
        return a.read() == b.read()


def fast_variant(name, entry):
    """The 40 ms bed on greenSandFast, written binary, with one more entry
    in greenSandFastCoeffs: (case, log)."""
    case = engine_case('greenSandFast', name)
    V.set_entry(case, 'system/controlDict', 'writeFormat', 'binary')
    set_fast_entry(case, entry)
    return case, V.run(case)


def require_same_bits(caseA, caseB):
    """The positions, velocities and spins written at 40 ms and every
    sphere's history the same to the bit in both cases."""
    for path in ('0.04/lagrangian/sandCloud/positions',
                 '0.04/lagrangian/sandCloud/U',
                 '0.04/lagrangian/sandCloud/angularMomentum'):
        V.require('%s the same to the bit' % path,
                  same_bytes(caseA, caseB, path))
    V.require('the particle histories the same to the bit',
              V.particle_history(caseA) == V.particle_history(caseB))


def ring_shear_variant(name, entry=None):
    """run/calibration/ringShear (test size, at 5 MPa as the suite's ring
    shear checks) to 1 s of its steady procedure (filled, settled, the lid
    loaded at 0.4 s, then sheared), written binary, with one more entry in
    greenSandFastCoeffs if given: (case, log)."""
    case = D.clone('ringShear', 'engines', name, [D.RING_SHEAR_MODULUS])
    control = os.path.join(case, 'system', 'controlDict')
    text = open(control).read()
    new, n1 = re.subn(r'(endTime\s+)\$endTime;', r'\g<1>1;', text, count=1)
    new, n2 = re.subn(r'(writeFormat\s+)ascii;', r'\g<1>binary;', new,
                      count=1)
    V.require('ring shear to 1 s, written binary', n1 == 1 and n2 == 1)
    open(control, 'w').write(new)
    if entry:
        set_fast_entry(case, entry)
    return case, V.run(case)


def with_collector(case, height):
    """OpenFOAM's particleCollector on a horizontal square across the box
    at `height` [m], counting downward crossings positive and upward ones
    negative (its postMove takes each segment's start from the engine's
    tracking: PositionTrackingCloud::segmentStart)."""
    cloud = os.path.join(case, 'constant', 'sandCloudProperties')
    text = open(cloud).read()
    collector = """cloudFunctions
{
    collector
    {
        type            particleCollector;
        mode            polygon;
        polygons        (((0 %(y)g 0) (0.024 %(y)g 0) (0.024 %(y)g 0.024)
                          (0 %(y)g 0.024)));
        normal          (0 -1 0);
        negateParcelsOppositeNormal yes;
        removeCollected no;
        resetOnWrite    no;
        surfaceFormat   none;
        log             yes;
    }
""" % {'y': height}
    new = re.sub(r'cloudFunctions\s*\{', collector, text, count=1)
    V.require('particleCollector added', new != text)
    open(cloud, 'w').write(new)


def heights(path):
    """The y of each position in an ASCII vectorField or positions file."""
    return [float(m.group(1)) for m in
            re.finditer(r'^\(\S+ (\S+) \S+\)', open(path).read(), re.M)]


def main():
    pair = log_series(V.run(engine_case('pairCollision')))
    fastCase = engine_case('greenSandFast')
    V.set_entry(fastCase, 'system/controlDict', 'writeFormat', 'binary')
    fastLog = V.run(fastCase)
    fast = log_series(fastLog)

    # The tracking from the kept tet transforms against OpenFOAM's alone:
    # the same operations on the same numbers, so the same bits. Had one
    # rounding differed (a fused multiply-add, tried by hand 2026-12-24),
    # the runs would part, and every later step with them
    plainCase, plainLog = fast_variant('openfoamTracking',
                                       'keepTetTransforms false')
    V.header('The kept tet transforms (keepTetTransforms) against '
             'OpenFOAM\'s tracking alone')
    within, segments = last_count(fastLog, 'segments within their tet')
    V.bound('segments tracked within their tet, of all', within/segments,
            lower=0.5, upper=0.9999)
    V.require('OpenFOAM\'s tracking alone counts no segment',
              'segments within their tet' not in plainLog)
    require_same_bits(fastCase, plainCase)

    # The wall faces passed over behind a flat site against every face in
    # reach worked out (PairCollision's way): such a face's nearest point
    # is a duplicate of the flat site (GreenSandFast.H, behindFlatSite),
    # so the sites, and the bits, are the same
    allFacesCase, allFacesLog = fast_variant(
        'allWallFaces', 'skipFacesBehindFlatSites false')
    V.header('Wall faces behind a flat site passed over '
             '(skipFacesBehindFlatSites) against every face worked out')
    passed, clear = last_count(fastLog, 'wall faces behind a flat site')
    V.bound('faces passed over behind a flat site, of those clear of '
            'their boundary', passed/clear, lower=0.1, upper=1)
    V.require('every face worked out passes none over',
              'wall faces behind a flat site' not in allFacesLog)
    require_same_bits(fastCase, allFacesCase)

    # The walls by formula (the ring shear's trough, rings and lid): a
    # particle out of reach of all of them until the list's next rebuild
    # skips them, against every particle evaluated against each
    reachCase, reachLog = ring_shear_variant('inReach')
    everyCase, everyLog = ring_shear_variant('everyParticle',
                                             'skipWallsOutOfReach false')
    V.header('Particles out of reach of the walls by formula skipped '
             '(skipWallsOutOfReach) against all evaluated: the ring shear')
    inReach, every = last_count(
        reachLog, 'particle-sub-steps in reach of the walls by formula')
    V.bound('particle-sub-steps in reach of the walls by formula, of all',
            inReach/every, lower=0.2, upper=0.95)
    V.require('evaluating every particle skips none',
              'in reach of the walls by formula' not in everyLog)
    for path in ['1/lagrangian/sandCloud/' + f
                 for f in ('positions', 'U', 'angularMomentum')] + \
            ['postProcessing/lagrangian/sandCloud/tester/0/%s.dat' % w
             for w in ('floor', 'inner', 'outer', 'lid')]:
        V.require('%s the same to the bit' % path,
                  same_bytes(reachCase, everyCase, path))

    # The segments' starts the cloud function objects see: a plane at
    # 30 mm, through which the falling lattice's middle layers pass. Each
    # crossing counts its sphere's mass, downwards + and upwards -, so the
    # sum is fixed by where the spheres start and end, whatever their paths
    collectorCase = engine_case('greenSandFast', 'collector')
    plane = 0.03
    with_collector(collectorCase, plane)
    collectorLog = V.run(collectorCase)
    collected = [float(x) for x in
                 re.findall(r'sum\(total mass\) = (\S+)', collectorLog)]
    V.require('particleCollector output written', bool(collected))
    start = heights(os.path.join(collectorCase, 'constant', 'bedPositions'))
    end = heights(os.path.join(collectorCase, '0.04', 'lagrangian',
                               'sandCloud', 'positions'))
    sphereMass = 2500*math.pi*0.002**3/6
    crossed = (sum(y < plane for y in end) - sum(y < plane for y in start))
    V.header('OpenFOAM\'s particleCollector on the engine\'s tracking')
    V.bound('spheres that end below the plane, less those that start '
            'there', crossed, lower=50)
    V.check('mass the collector counted / the spheres\' that crossed',
            collected[-1]/(crossed*sphereMass), 1, rel_tol=1e-9)

    def agree(a_series, b_series, tolerances=(0.01, 0.05)):
        V.check('steps', len(a_series), len(b_series), 0)
        V.check('particles at the end', a_series[-1]['n'], b_series[-1]['n'],
                0)
        worst_m = max(abs(a['mass'] - b['mass'])/b['mass']
                      for a, b in zip(a_series, b_series))
        V.check('largest relative difference of the mass', worst_m, 0,
                abs_tol=1e-12)
        for key, name, tol in zip(('ke', 'rke'), ('linear', 'rotational'),
                                  tolerances):
            peak = max(b[key] for b in b_series)
            worst = max(abs(a[key] - b[key])
                        for a, b in zip(a_series, b_series))/peak
            V.check('largest difference of the %s kinetic energy / its peak'
                    % name, worst, 0, abs_tol=tol)

    V.header('Settling bed, 40 ms: greenSandFast against pairCollision')
    agree(fast, pair)

    # To 100 ms: from 70 ms on the lower layers rest while the upper ones
    # still land, and fewer than a quarter of the spheres move
    checkedCase = engine_case('greenSandFast', 'checkedList')
    set_fast_entry(checkedCase, 'checkNeighbourList true')
    set_fast_entry(checkedCase, 'partialRebuild true')
    wholeCase = engine_case('greenSandFast', 'wholeList')
    set_fast_entry(wholeCase, 'partialRebuild false')
    for case in checkedCase, wholeCase:
        V.set_entry(case, 'system/controlDict', 'endTime', 0.1)
    checkedLog = V.run(checkedCase)
    wholeLog = V.run(wholeCase)
    V.header('The moved particles\' rows rebuilt (partialRebuild)')
    V.require('every touching pair listed at every sub-step '
              '(checkNeighbourList): the run ends',
              'FOAM FATAL' not in checkedLog and '\nEnd' in checkedLog)
    V.bound('partial rebuilds in the checked run', partial_rebuilds(checkedLog),
            lower=20)
    V.check('partial rebuilds with partialRebuild false',
            partial_rebuilds(wholeLog), 0, abs_tol=0)
    V.header('Settling bed, 100 ms: partial rebuilds against whole-list '
             'ones')
    agree(log_series(checkedLog), log_series(wholeLog), (1e-9, 1e-9))

    lateCase = engine_case('greenSandFast', 'lateSphere')
    with_late_sphere(lateCase)
    lateLog = V.run(lateCase)
    V.header('The list kept across fluid steps: one sphere injected at 25 ms')
    V.require('the list rebuilt with the late sphere',
              'list rebuilds' in lateLog and 'late' in lateLog)
    a = V.particle_history(fastCase)
    b = V.particle_history(lateCase)
    V.check('spheres at the end', log_series(lateLog)[-1]['n'],
            fast[-1]['n'] + 1, 0)
    common = [k for k in a if k in b]
    end = {k: (a[k][-1], b[k][-1]) for k in common}
    for name, cols in (('velocity', slice(5, 8)), ('spin', slice(8, 11))):
        peak = max(max(abs(x) for x in ra[cols]) for ra, _ in end.values())
        worst = max(max(abs(x - y) for x, y in zip(ra[cols], rb[cols]))
                    for ra, rb in end.values())
        V.check('largest difference of a bed sphere\'s %s / its peak' % name,
                worst/peak, 0, abs_tol=1e-6)
    V.finish()


if __name__ == '__main__':
    main()
