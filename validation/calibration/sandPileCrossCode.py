#!/usr/bin/env python3
# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
"""sandPileCrossCode: the sand pile with cohesion off, sandShotFoam beside
LIGGGHTS (Debian package liggghts), the angle of repose of both.

The same pile: run/calibration/sandPile at its test size (1026 clusters of
4 mm through the 18 mm funnel outlet at 1 m/s, 0.1 m above a steel plate,
then settling), with the cohesion energy W set to 0 and the case's rough
plate taken out (both pour onto the flat steel floor), run by sandShotFoam
and, with the numbers read from the same case dictionaries, by LIGGGHTS
3.8. Both angles come from one rule (pileShape.py, the rule of the
pileProfile function object; the script checks that pileShape.py gives the
pileProfile's own angle on sandShotFoam's particles). The means over
three pours (another injection jitter, another LIGGGHTS insertion seed)
must agree within 2 degrees (issue 5's criterion).

Where the two laws differ (sandShotFoam: src/contactLaw; LIGGGHTS:
pair_style gran model hertz tangential history rolling_friction cdt):
- normal damping: both the non-linear Tsuji dashpot 2 sqrt(5/6) beta
  sqrt(S_n m*); sandShotFoam takes the beta that gives the stated
  restitution e for the damped Hertz impact, LIGGGHTS beta =
  -ln e/sqrt(pi^2 + ln^2 e), which gives a different e. LIGGGHTS is given
  the e whose closure yields sandShotFoam's beta, so the dashpots match;
- rolling: both a constant torque mu_r R* F_n against the relative spin.
  sandShotFoam's default (rollingSpin relative, Hovad et al. 2017, eq. 4)
  opposes the whole w_i - w_j, its twist about the contact normal too;
  cdt removes the twist part. This check runs sandShotFoam with
  rollingSpin tangential, cdt's choice (measured 2026-12-15 with the
  default instead: 28.5 deg against LIGGGHTS' 21.7, 3 pours each: resisting
  the twist steepens the pile by about 7 degrees). What still differs:
  cdt takes the elastic normal force k_n delta, sandShotFoam the whole
  |F_n| (elastic + damping), and sandShotFoam limits the torque so that it
  cannot reverse the spin within a step (cdt chatters instead);
- tangential: Mindlin spring 8 G* sqrt(R* delta) with history and the
  Coulomb cap in both; sandShotFoam rescales the history when capped,
  LIGGGHTS truncates it;
- pouring: sandShotFoam injects the layers of a regular lattice (jittered)
  over the outlet, LIGGGHTS inserts the same number of particles at the
  same rate and speed at random positions over the same square;
- walls: sandShotFoam contacts the mesh's wall faces, LIGGGHTS analytic
  planes at the same places.
"""
import math
import os
import re
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, '..', 'verification'))
import pileShape as P  # noqa: E402
import verification as V  # noqa: E402

CASES = os.path.join(V.ROOT, 'run', 'calibration')
BUILD = os.path.join(V.ROOT, 'validation', 'build', 'calibration')
OURS = os.path.join(BUILD, 'sandPileCrossCode-sandShotFoam')
THEIRS = os.path.join(BUILD, 'sandPileCrossCode-liggghts')
COEFFS = 'constant/greenSandCoefficients'


def value(case, dict_file, entry):
    env = dict(os.environ, FOAM_CASE=case)
    out = subprocess.run(['foamDictionary', '-entry', entry, '-value',
                          os.path.join(case, dict_file)], check=True,
                         env=env, stdout=subprocess.PIPE,
                         text=True).stdout.strip()
    if out.startswith('$') and ' ' not in out:   # a variable: its value
        return value(case, dict_file, out[1:])
    if out.startswith('('):
        return tuple(float(x) for x in out.strip('()').split())
    return float(out)


def liggghts_restitution(beta):
    """The e whose LIGGGHTS closure beta = -ln e/sqrt(pi^2 + ln^2 e) is
    beta."""
    return math.exp(-math.pi*beta/math.sqrt(1 - beta*beta))


def read_dump(path):
    """(x, y, z, d) of the last snapshot of a LIGGGHTS custom dump with
    columns id x y z radius."""
    snap = []
    with open(path) as f:
        lines = f.read().splitlines()
    i = 0
    while i < len(lines):
        if lines[i].startswith('ITEM: NUMBER OF ATOMS'):
            n = int(lines[i + 1])
            cols = lines[i + 6].split()[2:]
            rows = [dict(zip(cols, map(float, lines[i + 7 + k].split())))
                    for k in range(n)]
            snap = [(r['x'], r['y'], r['z'], 2*r['radius']) for r in rows]
            i += 7 + n
        else:
            i += 1
    return snap


def foam_list(path):
    """The entries of an OpenFOAM ascii list file (N{v} or N ( ... ))."""
    text = open(path).read()
    body = text[text.index('}', text.index('FoamFile')) + 1:]
    body = re.sub(r'//.*', '', body)
    m = re.match(r'\s*(\d+)\s*\{([^}]*)\}', body)
    if m:
        return [m.group(2).strip()]*int(m.group(1))
    m = re.search(r'(\d+)\s*\(', body)
    n = int(m.group(1))
    inner = body[m.end():body.rindex(')')]
    if '(' in inner:
        items = re.findall(r'\(([^()]*)\)', inner)
    else:
        items = inner.split()
    assert len(items) == n, path
    return items


def read_foam_particles(case):
    """(x, y, z, d) of the cloud at the last written time."""
    def is_time(e):
        try:
            return float(e) >= 0
        except ValueError:
            return False
    times = [e for e in os.listdir(case) if is_time(e)
             and os.path.isdir(os.path.join(case, e, 'lagrangian'))]
    last = max(times, key=float)
    cloud = os.path.join(case, last, 'lagrangian', 'sandCloud')
    pos = [tuple(map(float, p.split())) for p in
           foam_list(os.path.join(cloud, 'positions'))]
    d = [float(x) for x in foam_list(os.path.join(cloud, 'd'))]
    return [p + (di,) for p, di in zip(pos, d)]


def liggghts_input(p):
    walls = ''.join(
        'fix w%d all wall/gran model hertz tangential history '
        'rolling_friction cdt primitive type 2 %s %r\n' % (i, kind, pos)
        for i, (kind, pos) in enumerate([
            ('zplane', 0.0), ('xplane', 0.0), ('xplane', p['W']),
            ('yplane', 0.0), ('yplane', p['W']), ('zplane', p['H'])]))
    return '''# The sand pile of run/calibration/sandPile, cohesion off (written by
# validation/calibration/sandPileCrossCode.py). z is up here, y there.
atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
hard_particles yes
region box block 0 %(W)r 0 %(W)r 0 %(H)r units box
create_box 2 box
neighbor %(skin)r bin
neigh_modify delay 0
# type 1 the sand, type 2 the steel of plate and walls
fix m1 all property/global youngsModulus peratomtype %(E)r %(Ew)r
fix m2 all property/global poissonsRatio peratomtype %(nu)r %(nuw)r
fix m3 all property/global coefficientRestitution peratomtypepair 2 %(e)r %(ew)r %(ew)r %(ew)r
fix m4 all property/global coefficientFriction peratomtypepair 2 %(mu)r %(muw)r %(muw)r %(muw)r
fix m5 all property/global coefficientRollingFriction peratomtypepair 2 %(mur)r %(murw)r %(murw)r %(murw)r
pair_style gran model hertz tangential history rolling_friction cdt
pair_coeff * *
timestep %(dt)r
%(walls)sfix gravi all gravity 9.81 vector 0.0 0.0 -1.0
fix pts all particletemplate/sphere 15485863 atom_type 1 density constant %(rho)r radius constant %(R)r
fix pdd all particledistribution/discrete 32452843 1 pts 1.0
region outlet block %(x0)r %(x1)r %(x0)r %(x1)r %(z0)r %(z1)r units box
fix ins all insert/rate/region seed %(seed)d distributiontemplate pdd nparticles %(n)d particlerate %(rate)r insert_every %(every)d overlapcheck yes vel constant 0 0 %(v)r region outlet ntry_mc 10000
fix integr all nve/sphere
compute rke all erotate/sphere
thermo_style custom step atoms ke c_rke cpu
thermo %(thermo)d
dump final all custom %(steps)d pile.dump id x y z radius
run %(steps)d
''' % dict(p, walls=walls)


# LIGGGHTS insertion seeds (it wants primes above 10000), one a pour
PRIMES = (49979687, 49979693, 49979737, 49979767, 49979777)
SEEDS = (0, 1, 2)


def mean_sd(values):
    m = sum(values)/len(values)
    sd = math.sqrt(sum((v - m)**2 for v in values)/(len(values) - 1))
    return m, sd


def flat_plate(folder):
    """The case's rough plate (the `plate` analyticWalls of its
    sandCloudProperties) taken out: LIGGGHTS pours onto the flat box
    floor, and so does this clone."""
    path = os.path.join(folder, 'constant', 'sandCloudProperties')
    with open(path) as f:
        text = f.read()
    start = text.find('\n    plate\n    {\n')
    end = text.find('\n    }\n', start)
    if start < 0 or end < 0:
        raise SystemExit('sandPileCrossCode: no plate { } in the cloud '
                         'functions of %s' % path)
    with open(path, 'w') as f:
        f.write(text[:start] + text[end + len('\n    }'):])


def main():
    if not shutil.which('liggghts'):
        raise SystemExit('sandPileCrossCode: LIGGGHTS not found; it comes '
                         'with etc/openfoamDevEnv (Debian package liggghts)')
    # sandShotFoam: one clone a pour (another injection jitter each), with
    # the cohesion off (LIGGGHTS has no constant JKR), two at a time
    ours = {}
    for k in SEEDS:
        folder = '%s-seed%d' % (OURS, k)
        V.clone('sandPile', os.path.basename(folder), CASES, BUILD)
        flat_plate(folder)
        for contact in ('particleParticle', 'particleWall'):
            V.set_entry(folder, COEFFS, contact + '/cohesionEnergy', 0)
            # The rolling torque against the tangential spin only, as cdt
            subprocess.run(['foamDictionary', '-entry',
                            contact + '/rollingSpin', '-add', 'tangential',
                            os.path.join(folder, COEFFS)], check=True,
                           stdout=subprocess.DEVNULL)
        ours[k] = folder
    procs = []
    for k in SEEDS:
        while len([p for p in procs if p.poll() is None]) >= 2:
            time.sleep(2)
        procs.append(subprocess.Popen(
            ['./Allrun', '-seed', str(k)], cwd=ours[k],
            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
            errors='replace'))

    case = ours[SEEDS[0]]
    g = lambda f, e: value(case, f, e)
    par, coef = 'system/pileParameters', 'constant/greenSandCoefficients'
    d = g(par, 'clusterDiameter')
    spacing, speed = g(par, 'latticeSpacing'), g(par, 'pourSpeed')
    n_lattice = int(g(par, 'nLattice'))
    duration, end = g(par, 'pourDuration'), g(par, 'endTime')
    E, nu, rho = (g(coef, 'sandParticle/' + k) for k in
                  ('youngsModulus', 'poissonsRatio', 'rho0'))
    G = E/(2*(1 + nu))
    rayleigh = math.pi*0.5*d*math.sqrt(rho/G)/(0.1631*nu + 0.8766)
    dt = 0.2*rayleigh
    layers = int(round(duration*speed/spacing))
    n = layers*n_lattice**2
    W, x_out = g(par, 'plateWidth'), g(par, 'outletOrigin')[0]
    pp = lambda k: g(coef, 'particleParticle/' + k)
    pw = lambda k: g(coef, 'particleWall/' + k)
    p = dict(W=W, H=g(par, 'boxHeight'), skin=0.1*d, E=E, nu=nu,
             Ew=pw('youngsModulus'), nuw=pw('poissonsRatio'),
             e=liggghts_restitution(
                 V.hertz_damping_ratio(pp('restitution'))),
             ew=liggghts_restitution(
                 V.hertz_damping_ratio(pw('restitution'))),
             mu=pp('staticFriction'), muw=pw('staticFriction'),
             mur=pp('rollingResistance'), murw=pw('rollingResistance'),
             dt=dt, rho=rho, R=0.5*d, x0=x_out,
             x1=x_out + n_lattice*spacing, z0=g(par, 'outletHeight'),
             z1=g(par, 'outletHeight') + 2*spacing, n=n, rate=n/duration,
             every=int(round(2*spacing/speed/dt)), v=-speed,
             steps=int(round(end/dt)), thermo=int(round(0.05/dt)))
    radius, bin_width = 0.5*W, d
    theirs = {}
    for k in SEEDS:
        folder = '%s-seed%d' % (THEIRS, k)
        os.makedirs(folder, exist_ok=True)
        with open(os.path.join(folder, 'in.pile'), 'w') as f:
            f.write(liggghts_input(dict(p, seed=PRIMES[k])))
        run = subprocess.run(['liggghts', '-in', 'in.pile', '-log',
                              'log.liggghts'], cwd=folder,
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                             text=True, errors='replace')
        if run.returncode:
            sys.stdout.write(run.stdout[-3000:])
            raise SystemExit('sandPileCrossCode: LIGGGHTS failed')
        lig = read_dump(os.path.join(folder, 'pile.dump'))
        rings, dmax, count = P.profile(lig, (0.5*W, 0.5*W, 0.0), (0, 0, 1),
                                       radius, bin_width)
        theirs[k] = (count,) + P.shape(rings, bin_width, dmax)
    for proc in procs:
        out, _ = proc.communicate()
        if proc.returncode:
            sys.stdout.write(out[-3000:])
            raise SystemExit('sandPileCrossCode: sandShotFoam failed')

    mine, python_angle = {}, {}
    for k in SEEDS:
        last = [line.split() for line in open(os.path.join(
            ours[k], 'postProcessing', 'lagrangian', 'sandCloud', 'pile',
            '0', 'pileProfile.dat')) if not line.startswith('#')][-1]
        mine[k] = (int(last[1]), float(last[2]), float(last[3]),
                   float(last[4]))
        rings, dmax, _ = P.profile(read_foam_particles(ours[k]),
                                   (0.5*W, 0.0, 0.5*W), (0, 1, 0), radius,
                                   bin_width)
        python_angle[k] = P.shape(rings, bin_width, dmax)[2]

    print('\nPile at t = %g s, cohesion off; one line a pour' % end)
    print('%-6s %28s %28s' % ('', 'sandShotFoam', 'LIGGGHTS'))
    print('%-6s %6s %7s %7s %6s %6s %7s %7s %6s' % (
        'pour', 'n', 'H [mm]', 'R [mm]', 'angle', 'n', 'H [mm]', 'R [mm]',
        'angle'))
    for k in SEEDS:
        a, b = mine[k], theirs[k]
        print('%-6d %6d %7.2f %7.1f %6.2f %6d %7.2f %7.1f %6.2f' % (
            k, a[0], 1000*a[1], 1000*a[2], a[3], b[0], 1000*b[1],
            1000*b[2], b[3]))
    om, osd = mean_sd([mine[k][3] for k in SEEDS])
    lm, lsd = mean_sd([theirs[k][3] for k in SEEDS])
    print('angle of repose: sandShotFoam %.2f deg (sd %.2f), LIGGGHTS %.2f '
          'deg (sd %.2f), %d pours each' % (om, osd, lm, lsd, len(SEEDS)))
    print('LIGGGHTS restitution given: %.4f (sand), %.4f (wall), for the '
          'stated %.2f, %.2f' % (p['e'], p['ew'], pp('restitution'),
                                 pw('restitution')))

    V.header('The same rule: pileShape.py on sandShotFoam\'s particles')
    for k in SEEDS:
        V.check('pour %d: angle of repose [deg]' % k, python_angle[k],
                mine[k][3], abs_tol=1e-6)
    V.header('Cross-code: mean angle of repose, cohesion off')
    V.check('sandShotFoam against LIGGGHTS [deg]', om, lm, abs_tol=2.0)
    V.finish()


if __name__ == '__main__':
    main()
