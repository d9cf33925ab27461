#!/usr/bin/env python3
# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
"""makeSTL.py: a part-like pattern pair, as CAD would export it.

Writes, in mm and in each pattern's frame (z = 0 the plate's face, z > 0
into the chamber):
  pressurePattern.stl  the pressure plate's half of a bracket-like part: a
                       deep narrow pocket (16 x 40 mm, 32 mm deep: twice
                       as deep as it is wide, 2 x 5 x 4 cells),
                       two bosses (16 x 16 mm, 10 mm high, off the 8 mm
                       cell grid so that snappyHexMesh must snap them), a
                       rib (8 x 40 mm, 16 mm high) and a shallow pocket
                       (24 x 24 mm, 8 mm deep)
  swingPattern.stl     the swing plate's half: one boss (24 x 16 mm, 8 mm)
  deepPocket.stl, shallowPocket.stl   the pockets' volumes (cavities)
Representative sizes, not a real part's.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                '..', '..'))
from patternSurfaces import relief, box, write_stl      # noqa: E402

deep = (24, 16, 40, 56)         # x0 y0 x1 y1 [mm]
shallow = (96, 48, 120, 72)
pressure = relief((-8, -8, 136, 104), -48, [
    deep + (-32,),
    shallow + (-8,),
    (58, 13, 74, 29, 10),       # boss, off the grid
    (94, 13, 110, 29, 10),      # boss, off the grid
    (80, 40, 88, 80, 16),       # rib between the pockets
])
write_stl('pressurePattern.stl', pressure, 'pressurePattern')
swing = relief((-8, -8, 136, 104), -24, [(52, 8, 76, 24, 8)])
write_stl('swingPattern.stl', swing, 'swingPattern')
write_stl('deepPocket.stl', box((deep[0], deep[1], -32), (deep[2], deep[3], 0)),
          'deepPocket')
write_stl('shallowPocket.stl',
          box((shallow[0], shallow[1], -8), (shallow[2], shallow[3], 0)),
          'shallowPocket')
print('makeSTL: pressurePattern.stl, swingPattern.stl, deepPocket.stl, '
      'shallowPocket.stl')
