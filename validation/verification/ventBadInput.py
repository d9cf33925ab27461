#!/usr/bin/env python3
# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
"""Bad input of the coupled solver stops the run with an error naming the
file and the entry (run/verification/ventedBox, each edit on a fresh clone):
vent settings (an unknown group in openGroups, a negative or out-of-range
resistance, a group matching no patch, a vent patch in no group, a vent
patch that is not a wall, a vent plug off every wall or of zero size), the shot's tables (not increasing in time, a
negative value, a mass flow the lattice cannot carry), a maxLayerAdvance
that is not positive, the pressure-driven
shot's patch, the hopper-driven shot's column (constant/shotColumn: a
pressure table not increasing in time, a negative pressure, a column of
zero length, no vent open), the air's alphacMin, and the air's Courant
number beyond system/controlDict's maxCourant (a diverging air stops with
that error, not a floating-point exception; a maxCourant that is not
positive stops at the start).
"""

import os
import verification as V

VENTS = 'constant/ventSettings'
INJ = 'subModels/injectionModels/shot/'


HOPPER = [('0/U', 'boundaryField/shotSlot',
           '{ type shotInletVelocity; value uniform (0 0 0); }'),
          (V.CLOUD, INJ + 'mode', 'hopperPressure')]
COLUMN = 'constant/shotColumn'


def expect_error(label, edits, must_contain, removals=(), text_edits=()):
    case = V.clone('ventedBox', 'ventBadInput-' + label.replace(' ', '-'))
    for dict_file, entry, value in edits:
        V.set_entry(case, dict_file, entry, value)
    for dict_file, old, new in text_edits:
        path = os.path.join(case, dict_file)
        text = open(path).read()
        assert old in text, (old, path)
        open(path, 'w').write(text.replace(old, new))
    for path in removals:
        os.remove(os.path.join(case, path))
    log = V.run(case, expect_failure=True)
    fatal = 'FOAM FATAL' in log
    missing = [s for s in must_contain if s not in log]
    V.require('%s: stops with an error' % label, fatal)
    V.require('%s: error names %s' % (label, ', '.join(must_contain)),
              fatal and not missing, 'missing %s' % missing if missing
              else '')


def main():
    V.header('Bad input of the coupled solver')
    expect_error('unknown vent group', [(VENTS, 'openGroups', '(roof wall)')],
                 ['openGroups', 'wall', 'ventSettings'])
    expect_error('negative resistance',
                 [(VENTS, 'groups/roof/resistance',
                   '{ type coefficients; linear -5; quadratic 1; }')],
                 ['linear', 'negative', 'ventSettings'])
    expect_error('open area above 1',
                 [(VENTS, 'groups/floor/resistance/openAreaFraction', 1.5)],
                 ['openAreaFraction', 'ventSettings'])
    expect_error('unknown resistance type',
                 [(VENTS, 'groups/floor/resistance/type', 'screen')],
                 ['resistance type screen', 'ventSettings'])
    expect_error('group without patches',
                 [(VENTS, 'groups/floor/patches', '(floorVents)')],
                 ['floorVents', 'ventSettings'])
    expect_error('vent patch in no group',
                 [(VENTS, 'groups/floor/patches', '(roofVents)'),
                  (VENTS, 'groups/roof/patches', '(walls)')],
                 ['floorVent', 'no vent group', 'ventSettings'])
    expect_error('vent patch not a wall', [],
                 ['floorVent', 'type wall', 'ventSettings'],
                 text_edits=[('system/blockMeshDict', 'floorVent { type wall;',
                              'floorVent { type patch;')])
    expect_error('vent plug off every wall',
                 [(VENTS, 'groups/floor/plugs',
                   '{ stray { centre (1 1 1); diameter 0.004; } }')],
                 ['stray', 'lies off every face', 'floorVent',
                  'ventSettings'])
    expect_error('vent plug of zero diameter',
                 [(VENTS, 'groups/floor/plugs',
                   '{ flat { centre (0 0 0); diameter 0; } }')],
                 ['flat', 'diameter', 'positive', 'ventSettings'])
    expect_error('hopper pressure not increasing in time',
                 HOPPER + [(COLUMN, 'hopperPressure',
                            'table ((0 0) (0.02 0.3) (0.01 0.3))')],
                 ['hopperPressure', 'not increasing', 'shotColumn'])
    expect_error('negative hopper pressure',
                 HOPPER + [(COLUMN, 'hopperPressure',
                            'table ((0 0) (0.01 -0.3) (1 0))')],
                 ['hopperPressure', 'negative', 'shotColumn'])
    expect_error('sand column of zero length',
                 HOPPER + [(COLUMN, 'column/length', 0)],
                 ['length', 'positive', 'shotColumn'])
    expect_error('hopper shot with no vent open',
                 HOPPER + [(VENTS, 'openGroups', '()')],
                 ['No vent group is open', 'ventSettings', 'shotColumn'])
    expect_error('table not increasing',
                 [(V.CLOUD, INJ + 'speed', 'table ((0 3) (0.05 3) (0.04 3))')],
                 ['speed', 'not increasing', 'sandCloudProperties'])
    expect_error('negative mass flow',
                 [(V.CLOUD, INJ + 'massFlowRate',
                   'table ((0 0.1) (0.05 -0.1))')],
                 ['massFlowRate', 'negative', 'sandCloudProperties'])
    expect_error('maxLayerAdvance not positive',
                 [(V.CLOUD, INJ + 'maxLayerAdvance', '0')],
                 ['maxLayerAdvance', 'positive', 'sandCloudProperties'])
    expect_error('mass flow above the lattice',
                 [(V.CLOUD, INJ + 'massFlowRate', 'table ((0 1) (0.05 1))')],
                 ['massFlowRate', 'exceeds', 'sandCloudProperties'])
    expect_error('pressure-driven unknown patch',
                 [(V.CLOUD, INJ + 'mode', 'pressureDriven'),
                  (V.CLOUD, INJ + 'patch', 'slot'),
                  (V.CLOUD, INJ + 'sandVolumeFraction', 0.3)],
                 ['patch slot', 'sandCloudProperties'])
    expect_error('reflectPatches names no patch',
                 [(V.CLOUD, 'subModels/ventInteractionCoeffs/reflectPatches',
                   '(shotSlott)')],
                 ['reflectPatches', 'shotSlott', 'sandCloudProperties'])
    expect_error('alphacMin above 1',
                 [('constant/transportProperties', 'alphacMin', 1.2)],
                 ['alphacMin', 'transportProperties'])
    expect_error('missing ventSettings', [], ['ventSettings'],
                 removals=[VENTS])
    expect_error('air Courant number above maxCourant',
                 [('system/controlDict', 'maxCourant', 1e-4)],
                 ['Courant number', 'maxCourant', 'controlDict'])
    expect_error('maxCourant not positive',
                 [('system/controlDict', 'maxCourant', -1)],
                 ['maxCourant', 'positive', 'controlDict'])
    V.finish()


if __name__ == '__main__':
    main()
