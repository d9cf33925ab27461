# renderSand.py: pictures of the sand in the chamber, coloured by speed,
# and the ParaView state file that opens the run the same way.
# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
# Run headless with ParaView's pvbatch from a run folder:
#     pvbatch --force-offscreen-rendering ../../renderSand.py <case.foam> <outDir> t1 t2 ...
# For each time: the chamber's walls as a translucent shell, the vents in
# colour, and every sand cluster as a sphere of its diameter coloured by
# |U|; seen from the swing plate's side, the pockets behind the sand. The
# walls and the vents are the case's own: every wall patch of
# constant/polyMesh/boundary, the vents those that constant/ventSettings
# groups (names or regular expressions), so a pattern's patches show too.
# The pipeline is saved as <case>.pvsm beside the .foam file: File > Load
# State in ParaView opens the run with the walls, the vents and the sand.
import os
import re
import subprocess
import sys
from paraview.simple import (OpenFOAMReader, MergeBlocks, Calculator,
                             GetActiveViewOrCreate, Show, ColorBy,
                             GetColorTransferFunction, SaveScreenshot,
                             GetScalarBar, Text, SaveState, Threshold)

foam, outDir = sys.argv[1], sys.argv[2]
times = [float(t) for t in sys.argv[3:]]
os.makedirs(outDir, exist_ok=True)
case = os.path.dirname(os.path.abspath(foam))


def wall_patches():
    """The case's wall patches, in the boundary file's order."""
    text = open(os.path.join(case, 'constant', 'polyMesh', 'boundary')).read()
    return [name for name, body in re.findall(r'\n\s*(\w+)\s*\{([^}]*)\}',
                                              text)
            if re.search(r'\btype\s+wall\s*;', body)]


def vent_patterns():
    """The patch names and patterns of every vent group (ventSettings)."""
    settings = os.path.join(case, 'constant', 'ventSettings')
    if not os.path.exists(settings):
        return []

    def ask(*args):
        return subprocess.run(['foamDictionary', settings] + list(args),
                              capture_output=True, text=True).stdout
    patterns = []
    for group in ask('-entry', 'groups', '-keywords').split():
        value = ask('-entry', 'groups/%s/patches' % group, '-value')
        patterns += re.findall(r'"([^"]+)"|(\w+)', value.strip('() \n'))
    return [a or b for a, b in patterns]


walls = wall_patches()
patterns = vent_patterns()
vents = [w for w in walls if any(re.fullmatch(p, w) for p in patterns)]
shell = [w for w in walls if w not in vents]

reader = OpenFOAMReader(FileName=foam)
reader.UpdatePipelineInformation()
available = list(reader.TimestepValues) if reader.TimestepValues else [0.0]

view = GetActiveViewOrCreate('RenderView')
view.ViewSize = [1200, 900]
view.Background = [1, 1, 1]
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
view.OrientationAxesVisibility = 1

def part(regions, arrays=(), cells=()):
    """A reader of some of the case's regions, merged to one data set."""
    r = OpenFOAMReader(FileName=foam)
    r.MeshRegions = regions
    if arrays:
        r.LagrangianArrays = list(arrays)
    r.CellArrays = list(cells)
    return MergeBlocks(Input=r)

wallsDisplay = Show(part(['patch/' + p for p in shell]), view)
wallsDisplay.ColorArrayName = [None, '']
wallsDisplay.DiffuseColor = [0.6, 0.6, 0.65]
wallsDisplay.Opacity = 0.15

# The vents: where a group is round plugs, only the faces they cover
# (ventCoverage > 0, written at the write times); every vent face else
ventFaces = part(['patch/' + p for p in vents], cells=['ventCoverage'])
ventFaces.UpdatePipeline(available[-1])
if ventFaces.CellData.GetArray('ventCoverage') is not None:
    ventFaces = Threshold(Input=ventFaces,
                          Scalars=['CELLS', 'ventCoverage'],
                          LowerThreshold=1e-6, UpperThreshold=1.0)
ventsDisplay = Show(ventFaces, view)
ventsDisplay.ColorArrayName = [None, '']
ventsDisplay.DiffuseColor = [0.1, 0.6, 0.2]
ventsDisplay.Opacity = 0.6

sandPoints = part(['lagrangian/sandCloud'], ('U', 'd'))
speed = Calculator(Input=sandPoints, AttributeType='Point Data',
                   ResultArrayName='speed', Function='mag(U)')
radius = Calculator(Input=speed, AttributeType='Point Data',
                    ResultArrayName='radius', Function='d/2')
sandDisplay = Show(radius, view)
sandDisplay.SetRepresentationType('Point Gaussian')
sandDisplay.ShaderPreset = 'Sphere'
# all clusters of one diameter: the sphere radius from the first one
sandDisplay.GaussianRadius = 0.5*float(
    radius.PointData['d'].GetRange()[1] or 0.004)
ColorBy(sandDisplay, ('POINTS', 'speed'))
lut = GetColorTransferFunction('speed')
lut.ApplyPreset('Viridis (matplotlib)', True)
lut.RescaleTransferFunction(0.0, 4.0)
bar = GetScalarBar(lut, view)
bar.Title = 'sand speed [m/s]'
bar.ComponentTitle = ''
bar.TitleColor = bar.LabelColor = [0, 0, 0]
sandDisplay.SetScalarBarVisibility(view, True)

label = Text()
labelDisplay = Show(label, view)
labelDisplay.Color = [0, 0, 0]
labelDisplay.FontSize = 14
labelDisplay.WindowLocation = 'Upper Left Corner'

view.ResetCamera()
camera = view.GetActiveCamera()
camera.Azimuth(200)
camera.Elevation(15)
view.ResetCamera()
camera.Dolly(1.3)

title = os.path.basename(case)
for t in times:
    tt = min(available, key=lambda a: abs(a - t))
    view.ViewTime = tt
    label.Text = '%s   t = %.3f s' % (title, tt)
    name = os.path.join(outDir, 'sand-t%05.3f.png' % tt)
    SaveScreenshot(name, view, ImageResolution=[1200, 900])
    print('renderSand:', name)

# The pipeline as it stands at the last picture
state = os.path.join(case, title + '.pvsm')
SaveState(state)
print('renderSand: state', state)
