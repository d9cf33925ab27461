#!/usr/bin/env python3
# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
"""makeSTL.py: two like pockets, one shadowed from the jet by a rib.

Writes, in mm and in the pattern's frame (z = 0 the plate's face, z > 0
into the chamber):
  pressurePattern.stl  the pressure plate: two pockets 32 x 24 mm, 24 mm
                       deep, at mid-height left and right of the jet, mirror images
                       about the slot's plane, and over the right one a rib
                       (40 x 8 mm, 16 mm high) over it, reaching
                       under the jet's edge
  pressurePatternNoRib.stl   the same plate without the rib (the control,
                       ./Allrun -job ribShadow -size noRib)
  freePocket.stl, shadowedPocket.stl   each pocket's volume
Without the rib the two pockets are alike (the chamber, the slot and the
vents are symmetric), so the difference of their sand is the rib's shadow.
Representative sizes, on the 8 mm cells.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                '..', '..'))
from patternSurfaces import relief, box, write_stl      # noqa: E402

free = (8, 32, 40, 56)          # x0 y0 x1 y1 [mm]
shadowed = (88, 32, 120, 56)    # the mirror image about x = 64
depth = 24
rib = (80, 56, 120, 64, 16)    # x0 y0 x1 y1 protrusion: over the right pocket
plate = relief((-8, -8, 136, 104), -40,
               [free + (-depth,), shadowed + (-depth,), rib])
write_stl('pressurePattern.stl', plate, 'pressurePattern')
# the control (sizes/noRib): the same plate without the rib
write_stl('pressurePatternNoRib.stl',
          relief((-8, -8, 136, 104), -40,
                 [free + (-depth,), shadowed + (-depth,)]), 'pressurePattern')
for name, p in (('freePocket', free), ('shadowedPocket', shadowed)):
    write_stl(f'{name}.stl', box((p[0], p[1], -depth), (p[2], p[3], 0)), name)
print('makeSTL: pressurePattern.stl, pressurePatternNoRib.stl, freePocket.stl,'
      ' shadowedPocket.stl')
