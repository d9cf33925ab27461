#!/usr/bin/env python3
# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
"""makeSTL.py: the two-pocket pattern of run/disamatic as CAD would export it.

Writes, in mm and in the pattern's frame (z = 0 the plate's face, z > 0
into the chamber):
  pressurePattern.stl  the pressure plate with its two pockets (24 mm deep)
                       and the rib (16 mm high) above the lower one
  upperPocket.stl, lowerPocket.stl   each pocket's volume, closed over its
                       mouth (the cavities to weigh)
The numbers are run/disamatic's system/chamberParameters (representative,
not the study's).
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                '..', '..'))
from patternSurfaces import relief, box, write_stl      # noqa: E402

upper = (8, 24, 40, 48)        # x0 y0 x1 y1 [mm]
lower = (88, 8, 120, 32)
depth = 24
rib = (80, 32, 120, 40, 16)    # x0 y0 x1 y1 protrusion
# the plate: a cell wider than the 128 x 96 mm chamber on each side, its
# back 40 mm behind the face (two cells behind the pockets' bottoms)
plate = relief((-8, -8, 136, 104), -40,
               [upper + (-depth,), lower + (-depth,), rib])
write_stl('pressurePattern.stl', plate, 'pressurePattern')
for name, p in (('upperPocket', upper), ('lowerPocket', lower)):
    write_stl(f'{name}.stl', box((p[0], p[1], -depth), (p[2], p[3], 0)), name)
print('makeSTL: pressurePattern.stl, upperPocket.stl, lowerPocket.stl')
