# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
"""Helpers shared by the verification scripts of sandShotFoam.

Each check clones a case of run/verification/ into validation/build/, edits
it with foamDictionary, runs its Allrun (blockMesh + sandShotFoam), reads the
outputs and compares quantities with analytic references. Every comparison
prints quantity, value, reference, relative error and tolerance; the script
exits non-zero if any comparison fails. Python standard library only.
"""

import math
import os
import re
import shutil
import subprocess
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))
CASES = os.path.join(ROOT, 'run', 'verification')
# A check run on the other engine ($SANDSHOT_COLLISION_MODEL) has its own
# folder, so that ctest may run both variants side by side
BUILD = os.path.join(ROOT, 'validation', 'build', 'verification' + (
    '-' + os.environ['SANDSHOT_COLLISION_MODEL']
    if os.environ.get('SANDSHOT_COLLISION_MODEL') else ''))

_results = []


def is_output(entry):
    """Whether a case folder entry is a run output (not set-up)."""
    if entry.startswith(('log.', 'processor')) or entry.endswith('.foam'):
        return True
    if entry in ('postProcessing', 'dynamicCode'):
        return True
    try:
        return float(entry) != 0
    except ValueError:
        return False


def clone(case, name=None, cases=CASES, build=BUILD):
    """Copy <cases>/<case> (run/verification/<case> unless told; set-up
    only) to <build>/<name> (the build folder unless told)."""
    dst = os.path.join(build, name or case)
    if os.path.exists(dst):
        shutil.rmtree(dst)
    src = os.path.join(cases, case)
    os.makedirs(dst)
    for entry in os.listdir(src):
        if is_output(entry):
            continue
        s = os.path.join(src, entry)
        if os.path.isdir(s):
            shutil.copytree(s, os.path.join(dst, entry),
                            ignore=shutil.ignore_patterns('polyMesh'))
        else:
            shutil.copy2(s, dst)
    select_collision_model(dst)
    return dst


def select_collision_model(case, model=None):
    """Select the collision engine MODEL (greenSandFast or pairCollision;
    by default the one named by $SANDSHOT_COLLISION_MODEL) in the case's
    cloud, so that one check runs on either engine; none named, or a case
    without collisions, is left as it is. A plain text edit: foamDictionary
    would write the file out expanded (its #include, $ and #eval entries
    frozen)."""
    model = model or os.environ.get('SANDSHOT_COLLISION_MODEL')
    cloud = os.path.join(case, 'constant', 'sandCloudProperties')
    if not (model and os.path.exists(cloud)):
        return
    text = open(cloud).read()
    new = re.sub(r'(\n\s*collisionModel\s+)(pairCollision|greenSandFast)'
                 r'(\s*;)', r'\g<1>%s\g<3>' % model, text)
    if new != text:
        open(cloud, 'w').write(new)


def mirrored(path, entry):
    """The entry, and its twin in greenSandFastCoeffs when it is one of
    pairCollisionCoeffs: foamDictionary writes greenSandFastCoeffs
    { $pairCollisionCoeffs; } out expanded, so the copy no longer follows
    an edit by itself."""
    entries = [entry]
    for sep in '.', '/':
        prefix = sep.join(['subModels', 'pairCollisionCoeffs', ''])
        if entry.startswith(prefix) and \
                'greenSandFastCoeffs' in open(path).read():
            entries.append(sep.join(['subModels', 'greenSandFastCoeffs', ''])
                           + entry[len(prefix):])
    return entries


def foam_dictionary(case, dict_file, entry, *action):
    """foamDictionary -entry ENTRY ACTION... on a case file (and on the
    entry's greenSandFastCoeffs twin)."""
    path = os.path.join(case, dict_file)
    for e in mirrored(path, entry):
        subprocess.run(['foamDictionary', '-entry', e] + [str(a) for a in
                                                          action] + [path],
                       check=True, stdout=subprocess.DEVNULL)


def set_entry(case, dict_file, entry, value):
    """foamDictionary -entry ENTRY -set VALUE on a case file."""
    foam_dictionary(case, dict_file, entry, '-set', value)


def run(case, expect_failure=False):
    """Run the case's Allrun; return the solver log text."""
    proc = subprocess.run([os.path.join(case, 'Allrun')], cwd=case,
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True)
    log = ''
    logfile = os.path.join(case, 'log.sandShotFoam')
    if os.path.exists(logfile):
        with open(logfile) as f:
            log = f.read()
    failed = proc.returncode != 0 or 'FOAM FATAL' in log
    if failed and not expect_failure:
        sys.stdout.write(proc.stdout + log[-4000:])
        raise SystemExit('case %s failed' % case)
    return log


def run_solver(case, log_name='log.restart'):
    """Run sandShotFoam on a case directly (e.g. a restart); return log."""
    proc = subprocess.run(['sandShotFoam', '-case', case],
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True)
    with open(os.path.join(case, log_name), 'w') as f:
        f.write(proc.stdout)
    return proc.returncode, proc.stdout


def particle_history(case):
    """{(origProc, origId): [rows]} from the particleHistory file.

    A row is (t, d, x, y, z, Ux, Uy, Uz, wx, wy, wz).
    """
    base = os.path.join(case, 'postProcessing', 'lagrangian')
    paths = []
    for dirpath, _, files in os.walk(base):
        if 'particleHistory.dat' in files:
            paths.append(os.path.join(dirpath, 'particleHistory.dat'))
    if not paths:
        raise SystemExit('no particleHistory.dat in %s' % base)
    # One file per (re)start time folder: read them in time order
    paths.sort(key=lambda p: float(os.path.basename(os.path.dirname(p))))
    tracks = {}
    for path in paths:
        with open(path) as f:
            for line in f:
                if line.startswith('#') or not line.strip():
                    continue
                v = line.split()
                key = (int(v[1]), int(v[2]))
                row = [float(v[0])] + [float(x) for x in v[3:]]
                tracks.setdefault(key, []).append(row)
    return tracks


def check(quantity, value, reference, rel_tol=None, abs_tol=None):
    """Record and print one comparison; relative (or absolute) tolerance."""
    err = value - reference
    rel = abs(err)/abs(reference) if reference != 0 else float('inf')
    if rel_tol is not None:
        ok = rel <= rel_tol
        tol = '%.3g %%' % (100*rel_tol)
    else:
        ok = abs(err) <= abs_tol
        tol = 'abs %.3g' % abs_tol
    _results.append(ok)
    print('%-52s %14.6g %14.6g %9.3f %% %10s  %s'
          % (quantity, value, reference, 100*rel if math.isfinite(rel)
             else float('nan'), tol, 'PASS' if ok else 'FAIL'))
    return ok


def bound(quantity, value, lower=None, upper=None):
    """Record and print a one-sided (or two-sided) bound on a value."""
    ok = ((lower is None or value >= lower)
          and (upper is None or value <= upper))
    _results.append(ok)
    limit = ' and '.join(t for t in (
        '>= %.3g' % lower if lower is not None else '',
        '<= %.3g' % upper if upper is not None else '') if t)
    print('%-52s %14.6g %25s  %s' % (quantity, value, limit,
                                     'PASS' if ok else 'FAIL'))
    return ok


def require(quantity, condition, detail=''):
    """Record and print a yes/no check."""
    _results.append(bool(condition))
    print('%-52s %40s  %s' % (quantity, detail, 'PASS' if condition
                                 else 'FAIL'))


def header(title):
    print('\n== %s' % title)
    print('%-52s %14s %14s %11s %10s' % ('quantity', 'value', 'reference',
                                         'rel.error', 'tolerance'))


def finish():
    n_fail = _results.count(False)
    print('\n%d checks, %d failed' % (len(_results), n_fail))
    sys.exit(1 if n_fail or not _results else 0)


def crossing(t0, f0, t1, f1):
    """Time at which a linearly interpolated f crosses zero."""
    return t0 + (t1 - t0)*f0/(f0 - f1)


def contact_interval(times, gaps):
    """Start, end of the first contact (gap < 0) and minimum gap, with
    linear interpolation of the crossings and a parabola at the minimum."""
    start = end = None
    for k in range(1, len(gaps)):
        if start is None and gaps[k - 1] >= 0 > gaps[k]:
            start = crossing(times[k - 1], gaps[k - 1], times[k], gaps[k])
        elif start is not None and gaps[k - 1] < 0 <= gaps[k]:
            end = crossing(times[k - 1], gaps[k - 1], times[k], gaps[k])
            break
    k = min(range(len(gaps)), key=lambda i: gaps[i])
    gmin = gaps[k]
    if 0 < k < len(gaps) - 1:
        a, b, c = gaps[k - 1], gaps[k], gaps[k + 1]
        denom = a - 2*b + c
        if denom > 0:
            gmin = b - (a - c)**2/(8*denom)
    return start, end, gmin


def get_entry(case, dict_file, entry):
    """foamDictionary -entry ENTRY -value, as float when it is a number; a
    value that is a variable ($name) is that top-level entry's value."""
    out = subprocess.run(['foamDictionary', '-entry', entry, '-value',
                          os.path.join(case, dict_file)], check=True,
                         stdout=subprocess.PIPE, text=True).stdout.strip()
    if out.startswith('$') and ' ' not in out:
        return get_entry(case, dict_file, out[1:])
    try:
        return float(out)
    except ValueError:
        return out


CLOUD = 'constant/sandCloudProperties'
PAIR = 'subModels/pairCollisionCoeffs/greenSandPairCoeffs/'
WALL = 'subModels/pairCollisionCoeffs/greenSandWallCoeffs/'


def materials(case):
    """Particle and wall elastic constants and density of a case."""
    g = lambda e: get_entry(case, CLOUD, e)
    return dict(E=g('constantProperties/youngsModulus'),
                nu=g('constantProperties/poissonsRatio'),
                rho=g('constantProperties/rho0'),
                Ew=g(WALL + 'youngsModulus'),
                nuw=g(WALL + 'poissonsRatio'))


def effective_moduli(E1, nu1, E2, nu2):
    """E*, G* of doc/physics.md, section 2 (closures)."""
    Es = 1/((1 - nu1**2)/E1 + (1 - nu2**2)/E2)
    Gs = 1/(2*(2 - nu1)*(1 + nu1)/E1 + 2*(2 - nu2)*(1 + nu2)/E2)
    return Es, Gs


def time_series(case, name, folder='sandShot'):
    """Rows of postProcessing/<folder>/<start>/<name>, all (re)starts in
    time order, each row a list of floats; and the header's last line."""
    import glob
    paths = glob.glob(os.path.join(case, 'postProcessing', folder, '*', name))
    paths.sort(key=lambda p: float(os.path.basename(os.path.dirname(p))))
    rows, columns = [], ''
    for path in paths:
        with open(path) as f:
            for line in f:
                if line.startswith('#'):
                    columns = line[1:].strip()
                elif line.strip():
                    rows.append([float(x) for x in
                                 line.replace('(', ' ').replace(')', ' ').split()])
    return rows, columns


def internal_field(case, time, name):
    """Cell values of a written field: floats (scalar) or float tuples;
    a binary-written field's scalars (format binary, e.g. run/disamatic)."""
    import re
    import struct
    with open(os.path.join(case, time, name), 'rb') as f:
        data = f.read()
    start = data.index(b'internalField')
    if re.search(rb'format\s+binary;', data[:start]):
        if b'List<scalar>' not in data[start:start + 64]:
            raise ValueError('%s/%s: only binary scalar fields are read'
                             % (time, name))
        m = re.compile(rb'\n(\d+)\s*\n\(').search(data, start)
        return list(struct.unpack_from('<%dd' % int(m.group(1)), data,
                                       m.end()))
    text = data.decode()
    body = text[text.index('internalField'):]
    uniform = re.match(r'internalField\s+uniform\s+(\(?[^;]*\)?);', body)
    if uniform:
        raise ValueError('%s/%s is uniform' % (time, name))
    m = re.search(r'\n(\d+)\s*\n\(', body)
    n = int(m.group(1))
    lines = body[m.end():].split('\n')
    values = []
    for line in lines:
        line = line.strip()
        if not line:
            continue
        if line.startswith(')') and len(values) == n:
            break
        if line.startswith('('):
            values.append(tuple(float(x) for x in line.strip('()').split()))
        else:
            values.append(float(line))
        if len(values) == n:
            break
    return values


def write_cell_weights(case, points, box, cells):
    """0/cellWeight for decomposePar's weightField: the points (particle
    centres) in each cell of a blockMesh box from (0 0 0) to box [m] with
    cells (nx ny nz) (blockMesh's order, x fastest), an empty cell 1 %; so
    that the ranks share the particles, not the cells."""
    count = [0.01]*(cells[0]*cells[1]*cells[2])
    for p in points:
        ijk = [min(int(p[a]/box[a]*cells[a]), cells[a] - 1) for a in range(3)]
        count[ijk[0] + cells[0]*(ijk[1] + cells[1]*ijk[2])] += 1
    with open(os.path.join(case, '0', 'cellWeight'), 'w') as f:
        f.write('FoamFile\n{\n    version 2.0;\n    format ascii;\n'
                '    class volScalarField;\n    object cellWeight;\n}\n'
                'dimensions [0 0 0 0 0 0 0];\ninternalField nonuniform '
                'List<scalar> %d\n(\n%s\n);\nboundaryField\n{\n'
                '    ".*" { type calculated; value uniform 0; }\n}\n'
                % (len(count), '\n'.join('%g' % c for c in count)))


def run_commands(case, commands):
    """Run each command (a list) in the case, MPI allowed as root; stop
    with the output's end if one fails. Returns the last one's output."""
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT='1',
               OMPI_ALLOW_RUN_AS_ROOT_CONFIRM='1')
    proc = None
    for cmd in commands:
        proc = subprocess.run(cmd, cwd=case, env=env, text=True,
                              stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT)
        if proc.returncode != 0:
            print(proc.stdout[-3000:])
            raise SystemExit('%s failed' % ' '.join(cmd))
    return proc.stdout


def run_parallel(case, setup=(['blockMesh'],), np=2):
    """Set the case up (commands), decomposePar and mpirun -np NP
    sandShotFoam -parallel; return the solver log text."""
    return run_commands(case, list(setup) + [
        ['decomposePar'],
        ['mpirun', '--oversubscribe', '-np', str(np), 'sandShotFoam',
         '-parallel']])


def plot(png, title, xlabel, ylabel, curves):
    """A PNG line plot with gnuplot when it is installed (Debian
    gnuplot-nox); curves: [(label, [(x, y), ...], style)], style 'points'
    or 'lines'. Returns the PNG path, or None without gnuplot."""
    if not shutil.which('gnuplot'):
        return None
    folder = os.path.dirname(png)
    plots = []
    for i, (label, points, style) in enumerate(curves):
        data = os.path.join(folder, '%s.curve%d.dat'
                            % (os.path.basename(png), i))
        with open(data, 'w') as f:
            f.writelines('%.10g %.10g\n' % xy for xy in points)
        plots.append("'%s' using 1:2 with %s lw 2 title '%s'"
                     % (data, style, label))
    script = ("set terminal pngcairo size 900,600 noenhanced\n"
              "set output '%s'\nset title '%s'\nset xlabel '%s'\n"
              "set ylabel '%s'\nset grid\nset key left top\nplot %s\n"
              % (png, title, xlabel, ylabel, ', '.join(plots)))
    subprocess.run(['gnuplot'], input=script, text=True, check=True)
    print('plot: %s' % png)
    return png


def hertz_restitution(beta, h=1e-3):
    """Rebound speed of the scaled damped Hertz impact (dashpot cannot
    pull): x'' = -max(0, x^1.5 + sqrt(5) beta x^0.25 x')."""
    g = math.sqrt(5)*beta
    x, v = 0.0, 1.0

    def acc(x, v):
        if x <= 0:
            return 0.0
        f = x**1.5 + g*x**0.25*v
        return -f if f > 0 else 0.0
    while True:
        k1x, k1v = v, acc(x, v)
        k2x, k2v = v + 0.5*h*k1v, acc(x + 0.5*h*k1x, v + 0.5*h*k1v)
        k3x, k3v = v + 0.5*h*k2v, acc(x + 0.5*h*k2x, v + 0.5*h*k2v)
        k4x, k4v = v + h*k3v, acc(x + h*k3x, v + h*k3v)
        x += h/6*(k1x + 2*k2x + 2*k3x + k4x)
        v += h/6*(k1v + 2*k2v + 2*k3v + k4v)
        if x <= 0 or (v < 0 and acc(x, v) == 0):
            return -v


def hertz_damping_ratio(e):
    """The damping ratio beta whose damped Hertz impact rebounds at e
    (src/contactLaw/restitutionDamping.H), by bisection."""
    lo, hi = 0.0, 2.0
    for _ in range(50):
        mid = 0.5*(lo + hi)
        if hertz_restitution(mid) > e:
            lo = mid
        else:
            hi = mid
    return 0.5*(lo + hi)
