#!/usr/bin/env python3
# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
"""Bad input stops the run with an error naming the file and keyword.

On the normalImpact case:
- a negative, an out-of-range and a missing coefficient, and a malformed
  value (the contact law's and the coarse-grained drag's grainDiameter),
  each stop sandShotFoam with a FOAM FATAL (IO) ERROR whose text
  names the keyword and constant/sandCloudProperties; so do an unknown
  rollingSpin, frictionLoad or rollingModel, and the rolling spring asked
  to resist the twist (rollingSpin relative with rollingModel
  elasticPlastic);
- a particle density (constantProperties rho0) that is not positive stops
  naming rho0; an overlap warning ratio out of (0, 1) names overlapWarning;
- a particle wider than maxInteractionDistance stops naming the entry, on
  either engine; the fast engine (greenSandFast) with a skin out of
  (0, 1] too;
- an unsafe collision sub-step (above 0.2 Rayleigh times) stops the run
  with a message giving both numbers; restarted from a written time with
  that step, the run stops and the written time is intact and readable;
- a pileProfile whose flankRadius lies beyond its rings, or whose
  upperSlope radii are reversed, stops naming the entry;
- a wall given by formula (analyticWalls) with an unknown shape, a negative
  radius, a servo on a cylinder, a servo without its speed limit or a
  rotation that would move its surface stops the run naming the entry;
- an air step of fewer than one sand step (system/controlDict
  sandStepsPerAirStep 0) stops naming the entry and controlDict.
"""

import os
import re
import verification as V

CONST = 'constantProperties/'


def expect_error(label, edit, must_contain):
    case = V.clone('normalImpact', 'badInput-' + label.replace(' ', '-'))
    edit(case)
    log = V.run(case, expect_failure=True)
    fatal = 'FOAM FATAL' in log
    missing = [s for s in must_contain if s not in log]
    V.require('%s: stops with an error' % label, fatal)
    V.require('%s: error names %s' % (label, ', '.join(must_contain)),
              fatal and not missing, 'missing %s' % missing if missing
              else '')
    return case, log


def remove(entry):
    return lambda case: V.foam_dictionary(case, V.CLOUD, entry, '-remove')


def setter(entry, value, dict_file=V.CLOUD):
    return lambda case: V.set_entry(case, dict_file, entry, value)


def main():
    V.header('Bad input')
    where = 'sandCloudProperties'
    expect_error('negative restitution', setter(V.PAIR + 'restitution', -0.3),
                 ['restitution', where, 'greenSandPairCoeffs'])
    expect_error('restitution above 1', setter(V.WALL + 'restitution', 1.2),
                 ['restitution', where, 'greenSandWallCoeffs'])
    expect_error('Poisson ratio 0.5', setter(CONST + 'poissonsRatio', 0.5),
                 ['poissonsRatio', where, 'constantProperties'])
    expect_error('overlap warning above 1',
                 setter(V.PAIR + 'overlapWarning', 1.5),
                 ['overlapWarning', where, 'greenSandPairCoeffs'])
    expect_error('negative particle density', setter(CONST + 'rho0', -2500),
                 ['rho0', where, 'constantProperties', 'positive'])
    expect_error('negative friction', setter(V.WALL + 'staticFriction', -1),
                 ['staticFriction', where])
    expect_error('missing rolling resistance',
                 remove(V.PAIR + 'rollingResistance'),
                 ['rollingResistance', where, 'Missing'])
    expect_error('malformed cohesion', setter(V.PAIR + 'cohesionEnergy',
                                              'abc'),
                 ['cohesionEnergy', where])
    drag = 'subModels/particleForces'
    expect_error('negative grain diameter',
                 setter(drag, '{ coarseGrainDrag { alphac alphac; '
                        'grainDiameter -1e-4; } }'),
                 ['grainDiameter', where, 'coarseGrainDrag', 'positive'])
    expect_error('missing grain diameter',
                 setter(drag, '{ coarseGrainDrag { alphac alphac; } }'),
                 ['grainDiameter', where, 'coarseGrainDrag', 'Missing'])
    expect_error('grains larger than the parcel',
                 setter(drag, '{ coarseGrainDrag { alphac alphac; '
                        'grainDiameter 1; } }'),
                 ['grainDiameter', where, 'larger than a parcel'])
    expect_error('unknown rolling spin',
                 lambda case: V.foam_dictionary(case, V.CLOUD,
                                                V.WALL + 'rollingSpin',
                                                '-add', 'twisting'),
                 ['rollingSpin', 'twisting', where, 'greenSandWallCoeffs'])
    expect_error('unknown friction load',
                 lambda case: V.foam_dictionary(case, V.CLOUD,
                                                V.PAIR + 'frictionLoad',
                                                '-add', 'total'),
                 ['frictionLoad', 'total', where, 'greenSandPairCoeffs'])
    expect_error('pile flank beyond its rings',
                 setter('cloudFunctions/pile',
                        '{ type pileProfile; axis (0 0 0); radius 0.02; '
                        'binWidth 0.004; flankRadius 0.05; }'),
                 ['flankRadius', where, 'ring centre'])
    expect_error('pile upper slope reversed',
                 setter('cloudFunctions/pile',
                        '{ type pileProfile; axis (0 0 0); radius 0.02; '
                        'binWidth 0.004; upperSlope (0.014 0.006); }'),
                 ['upperSlope', where, 'r1 < r2'])
    expect_error('unknown rolling model',
                 lambda case: V.foam_dictionary(case, V.CLOUD,
                                                V.PAIR + 'rollingModel',
                                                '-add', 'epsd'),
                 ['rollingModel', 'epsd', where, 'greenSandPairCoeffs'])

    def spring_with_twist(case):
        V.foam_dictionary(case, V.CLOUD, V.WALL + 'rollingModel', '-add',
                          'elasticPlastic')
        V.foam_dictionary(case, V.CLOUD, V.WALL + 'rollingSpin', '-add',
                          'relative')
    expect_error('rolling spring against the twist', spring_with_twist,
                 ['rollingSpin relative', 'elasticPlastic', where,
                  'greenSandWallCoeffs'])

    # PairCollision's reach: the 2 mm spheres against 1 mm
    def paired(case, entry, value):
        V.select_collision_model(case, 'pairCollision')
        V.set_entry(case, V.CLOUD, 'subModels/pairCollisionCoeffs/' + entry,
                    value)
    expect_error('particle wider than maxInteractionDistance',
                 lambda c: paired(c, 'maxInteractionDistance', 0.001),
                 ['maxInteractionDistance', 'larger', where,
                  'pairCollisionCoeffs'])

    # The fast engine's own entries
    def fast(case, entry, value):
        V.set_entry(case, V.CLOUD, 'subModels/collisionModel',
                    'greenSandFast')
        V.set_entry(case, V.CLOUD, 'subModels/greenSandFastCoeffs/' + entry,
                    value)
    expect_error('fast engine with skin 0', lambda c: fast(c, 'skin', 0),
                 ['skin', where, 'greenSandFastCoeffs'])
    expect_error('fast engine, particle wider than maxInteractionDistance',
                 lambda c: fast(c, 'maxInteractionDistance', 0.001),
                 ['maxInteractionDistance', 'larger', where])

    # Walls given by formula (analyticWalls): their errors name the entry
    import normalImpact
    for label, motion, words in (
            ('wall with an unknown shape', 'shape sphere;',
             ['shape', 'sphere', 'plane cylinder', where]),
            ('cylinder with a negative radius',
             'shape cylinder; axis (1 0 0); radius -0.01; length 0.01; '
             'sand inside;', ['radius', 'positive', where]),
            ('servo on a cylinder',
             'shape cylinder; axis (1 0 0); radius 0.01; length 0.01; '
             'sand inside; servo { load constant 1; maxSpeed 0.1; }',
             ['servo', 'cylinder', where]),
            ('servo without maxSpeed', 'servo { load constant 1; }',
             ['maxSpeed', where]),
            ('rotation off the axis',
             'rotation { origin (0 0 0); axis (0 1 0); omega 1; }',
             ['rotation', 'normal', where])):
        expect_error(label, lambda c, m=motion:
                     normalImpact.with_plane(c, 0, 1.0, motion=m), words)

    # The air's step as a number of the sand's steps
    expect_error('sandStepsPerAirStep 0',
                 setter('sandStepsPerAirStep', 0, 'system/controlDict'),
                 ['sandStepsPerAirStep', 'controlDict'])

    # Unsafe sub-step: 1e-4 s with one sub-step; t_R = 1.22e-4 s
    _, log = expect_error(
        'unsafe sub-step', lambda c: (
            V.set_entry(c, 'system/controlDict', 'deltaT', 1e-4),
            V.set_entry(c, V.CLOUD, V.PAIR + 'nSubCycles', 1)),
        ['Unsafe collision sub-step', 'nSubCycles', where])
    nums = re.search(r'= (\S+) s exceeds rayleighTimeFraction\*t_R = \S+ = '
                     r'(\S+) s', log)
    V.require('unsafe sub-step: message gives sub-step and limit',
              nums is not None, '%s s > %s s' % nums.groups() if nums
              else '')

    # Restart from a written time with an unsafe step: written data kept
    case = V.clone('normalImpact', 'badInput-restart')
    V.set_entry(case, 'system/controlDict', 'endTime', 0.0005)
    V.run(case)
    written = os.path.join(case, '0.0005', 'lagrangian', 'sandCloud',
                           'positions')
    before = open(written).read()
    V.set_entry(case, 'system/controlDict', 'startFrom', 'latestTime')
    V.set_entry(case, 'system/controlDict', 'endTime', 0.001)
    V.set_entry(case, 'system/controlDict', 'deltaT', 1e-4)
    _, log = V.run_solver(case)
    V.require('restart with unsafe step: stops with the sub-step error',
              'Unsafe collision sub-step' in log)
    V.require('restart with unsafe step: written time 0.0005 unchanged',
              os.path.exists(written) and open(written).read() == before)
    V.finish()


if __name__ == '__main__':
    main()
