#!/usr/bin/env python3
# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
"""checkPatches.py: the meshed pattern case checked before any run.

    ./checkPatches.py JOB MESH

After makePattern.py, snappyHexMesh, topoSet and createPatch (Allrun):
  - each vent group's plugs found wall faces (its patch <group>Vent has
    faces), else the plugs lie off the walls;
  - a plate that carries a pattern kept none of the blocks' end faces
    (its patch swingPlate or pressurePlate is empty), else a recess
    reaches through the pattern's back;
  - each cavity holds air cells (topoSet's <cavity>Cells), else it lies
    in the pattern's solid or outside the chamber.
A failure names the job's patternParameters and the entry.
"""
import os
import re
import sys


def main():
    job, mesh = sys.argv[1], sys.argv[2]
    params = os.path.join(job, 'patternParameters')
    text = open(os.path.join(mesh, 'constant/polyMesh/boundary')).read()
    faces = {m.group(1): int(re.search(r'nFaces\s+(\d+)', m.group(2)).group(1))
             for m in re.finditer(r'\n    (\w+)\n    \{(.*?)\}', text, re.S)}
    log = open(os.path.join(mesh, 'log.topoSet')).read()
    # topoSet's "cellSet <name> now size <n>" (its last size of each set)
    size = {m.group(1): int(m.group(2)) for m in
            re.finditer(r'Set\s+(\w+)\s+now size\s+(\d+)', log)}
    groups = re.findall(r'^    (\w+)\n    \{\n        patches     \((\w+)\);',
                        open(os.path.join(mesh, 'constant/ventGroups')).read(),
                        re.M)
    errors = []
    for g, patch in groups:
        if faces.get(patch, 0) == 0:
            errors.append(f"vents/plugs: the plugs of group {g} lie on no "
                          f"wall face of the mesh")
    tris = os.listdir(os.path.join(mesh, 'constant/triSurface'))
    for plate, pattern in (('swingPlate', 'swingPattern'),
                           ('pressurePlate', 'pressurePattern')):
        if pattern + '.stl' in tris and faces.get(plate, 0) > 0:
            errors.append(f"patterns/{plate}: {faces[plate]} faces of the "
                          f"plate's back are air: a recess reaches the "
                          f"pattern's back, which must lie 1.5 cells behind "
                          f"its deepest recess")
    cavities = re.findall(r'^(\w+) \{ surface',
                          open(os.path.join(mesh, 'constant/patternCavities')).read(),
                          re.M)
    for name in cavities:
        n = size.get(name + 'Cells')
        if n is None:
            errors.append(f"cavities/{name}: topoSet did not report its cells"
                          f" (see {mesh}/log.topoSet)")
        elif n == 0:
            errors.append(f"cavities/{name}: the cavity holds no air cell of "
                          f"the mesh (inside the pattern's solid, outside the "
                          f"chamber, or smaller than a cell)")
    if errors:
        sys.exit('checkPatches: ' + '\n    '.join(errors)
                 + f'\n    file: {params}')
    print('checkPatches: ' + ', '.join(
        f"{g} {faces[p]} faces" for g, p in groups) + '; cavities '
        + ', '.join(f"{n} {size[n + 'Cells']} cells" for n in cavities))


if __name__ == '__main__':
    main()
