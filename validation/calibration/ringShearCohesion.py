#!/usr/bin/env python3
# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
"""ringShearCohesion: the ring shear test's cohesion rises with W.

Runs run/calibration/ringShear's Schulze procedure (test size, at 5 MPa:
directions.RING_SHEAR_MODULUS; pre-shear at 1000 Pa, shear to failure at
250, 500 and 750 Pa) at three surface energies W = 0, 0.5 and 1 J/m^2,
two fills each (SEEDS; 6 runs, about 14 minutes on 2 cores), with the
first pre-shear 27 mm long (FIRST_PRESHEAR_TIME; the case's is 18 mm:
at W 1 a fill still dilated through 1.3 mm of its averaged half at 18
mm, and at most 0.6 mm at 27), and checks:
- the cohesion intercept rises with W: each step (W 0 to 0.5, 0.5 to 1)
  by more than the stage scatter, the standard deviation of a failure
  point between the two fills of the same sand, pooled over the 9 pairs
  (about 40 Pa; 2026-12-25: +91 and +71 Pa, 2.4 and 1.8 scatters; with
  W 0, 0.25 and 0.5 the second step was +6 Pa, inside the scatter:
  run/calibration/README.md);
- every pre-shear is steady flow: over its averaged half the lid sinks
  or rises by less than the case's steadyLidTravel (a sixth of a
  cluster; at most 0.60 mm of its 0.67 in the runs of 2026-12-25);
- the rise against Rumpf's tensile strength of a bed of bonded spheres
  (Rumpf, Chem. Ing. Tech. 30, 1958), sigma_t = 9/8 (1 - eps)/eps F/d^2
  with the pull-off force F = 3/2 pi R* W of the law's constant cohesion
  and the porosity eps of the sand's bulk density, turned into an
  intercept by the yield locus' slope, c = sigma_t tan(phi): within a
  factor RUMPF_FACTOR (Rumpf's estimate takes the coordination number as
  pi/eps, and the law's adhesive friction load adds to the strength: the
  rise was 0.9-2.0 times Rumpf's over three realisations of the runs
  with W 0.25 and 0.5, 1.22 and 1.08 at W 0.5 and 1).

The intercept is read at the runs' common friction angle (one slope
fitted to all 18 failure points, an intercept for each W: the mean of its
points less the slope times their mean stress). A line through one run's
three points alone tilts with their scatter (slopes of 21.3 to 33.0
deg), so that its intercept carries the scatter of an
extrapolation; it is printed beside.

The sample is filled, settled and loaded to the pre-shear stress without
cohesion, and W acts from the first write time after the load is on
(SWITCH_TIME, a restart): a loose cohesive fill consolidates slowly (at
W 1 its pre-shear stress was still rising through 90-160 Pa at the end
of a first pre-shear of 9 mm, against 400-430 Pa cohesionless), so that
fills of different W would be compared at different densities, not at
the same steady state.
"""
import concurrent.futures
import math
import os
import re
import subprocess

import directions as D
import verification as V

LOCUS = 'postProcessing/lagrangian/sandCloud/shear/%s/yieldLocus.dat'
PRESHEAR = 'postProcessing/lagrangian/sandCloud/shear/%s/preShear.dat'
# [J/m^2]: two cohesive sands, the case's W (0.05) ten and twenty times
# over, whose steps are each above the stage scatter
W_VALUES = (0, 0.5, 1)
# [s] the first pre-shear, 27 mm at preShearSpeed: the W 1 fills reach
# steady flow (the case's 6 s, 18 mm, serves W up to 0.5)
FIRST_PRESHEAR_TIME = 9
SEEDS = (0, 1)              # fills a value (the lattice jitter)
SWITCH_TIME = 0.5           # [s] the first write (writeInterval 0.5 s of
                            # procedures/schulze) after loadTime (0.4 s)
RUMPF_FACTOR = 3
COEFFS = 'constant/greenSandCoefficients'


def run(folder, cohesion, seed):
    """The Schulze procedure in folder; cohesion from SWITCH_TIME on."""
    args = ['./Allrun', '-procedure', 'schulze', '-seed', str(seed)]
    if cohesion == 0:
        subprocess.run(args, cwd=folder, check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
        return '0'
    control = os.path.join(folder, 'system', 'controlDict')
    with open(control) as f:
        text = f.read()
    with open(control, 'w') as f:
        f.write(text.replace('$endTime;', '%g;' % SWITCH_TIME, 1))
    subprocess.run(args, cwd=folder, check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
    if not os.path.isdir(os.path.join(folder, '%g' % SWITCH_TIME)):
        raise SystemExit('%s: no time %g written' % (folder, SWITCH_TIME))
    with open(control, 'w') as f:
        f.write(text)
    # The restart (startFrom latestTime) with the sand's W, which the
    # tester's bars follow (constant/sandCloudProperties: barWall)
    V.set_entry(folder, COEFFS, 'particleParticle/cohesionEnergy', cohesion)
    with open(os.path.join(folder, 'log.sandShotFoam.cohesive'), 'w') as log:
        subprocess.run(['sandShotFoam'], cwd=folder, check=True, stdout=log,
                       stderr=subprocess.STDOUT)
    return '%g' % SWITCH_TIME


def set_first_preshear(folder):
    """procedures/schulze's firstPreShearTime to FIRST_PRESHEAR_TIME (a
    text edit: foamDictionary does not keep the file's #eval entries)."""
    path = os.path.join(folder, 'procedures', 'schulze')
    with open(path) as f:
        text = f.read()
    text, n = re.subn(r'^firstPreShearTime\s+[^;]+;',
                      'firstPreShearTime %g;' % FIRST_PRESHEAR_TIME, text,
                      count=1, flags=re.M)
    if n != 1:
        raise SystemExit('%s: no firstPreShearTime entry' % path)
    with open(path, 'w') as f:
        f.write(text)


def value(folder, dict_file, entry):
    """A case's number (foamDictionary -value, the case's includes
    expanded)."""
    out = subprocess.run(['foamDictionary', '-entry', entry, '-value',
                          dict_file], cwd=folder, check=True, text=True,
                         stdout=subprocess.PIPE,
                         env=dict(os.environ, FOAM_CASE=folder, PWD=folder))
    return float(out.stdout.split()[0])


def fit(points):
    """Least-squares line tau = c + sigma tan(phi): (c, phi [deg])."""
    n = len(points)
    ms = sum(s for s, _ in points)/n
    mt = sum(t for _, t in points)/n
    slope = (sum((s - ms)*(t - mt) for s, t in points)
             / sum((s - ms)**2 for s, _ in points))
    return mt - slope*ms, math.degrees(math.atan(slope))


def analyse(loci, folder, travel):
    """The checks on the failure points loci[w][f] = [(sigma, tau), ...]
    of each W and fill and on the lid's travel over each pre-shear
    (travel: [m], all runs); folder: a run, for the case's sizes."""
    # The stage scatter: a failure point's standard deviation between two
    # fills of the same sand, pooled over the loads and the W
    diffs = [a[1] - b[1] for fills in loci for a, b in zip(*fills)]
    scatter = math.sqrt(sum(x*x for x in diffs)/len(diffs)/2)

    # One slope through all the points, an intercept for each W: the mean
    # of its points less the slope times their mean stress
    points = [[pt for fill in fills for pt in fill] for fills in loci]
    ms = [sum(s for s, _ in p)/len(p) for p in points]
    mt = [sum(t for _, t in p)/len(p) for p in points]
    slope = (sum((s - ms[k])*(t - mt[k]) for k, p in enumerate(points)
                 for s, t in p)
             / sum((s - ms[k])**2 for k, p in enumerate(points)
                   for s, _ in p))
    common = [mt[k] - slope*ms[k] for k in range(len(points))]
    phi = math.degrees(math.atan(slope))

    V.header('Schulze ring shear, W %s J/m^2 (test size, fills %s)'
             % (' / '.join('%g' % w for w in W_VALUES),
                ', '.join(str(f) for f in SEEDS)))
    for w, fills, c in zip(W_VALUES, loci, common):
        for seed, p in zip(SEEDS, fills):
            own_c, own_phi = fit(p)
            print('W %g, fill %d: failure tau %s Pa at sigma %s Pa; its own '
                  'line: %.0f Pa, %.1f deg'
                  % (w, seed, ' / '.join('%.0f' % t for _, t in p),
                     ' / '.join('%.0f' % s for s, _ in p), own_c, own_phi))
        print('W %g: intercept %.0f Pa at the common %.1f deg' % (w, c, phi))
    print('stage scatter (a failure point, fill to fill, %d pairs): %.1f Pa'
          % (len(diffs), scatter))
    for k in range(1, len(W_VALUES)):
        V.bound('cohesion intercept rise, W 0 -> %g, over the stage '
                'scatter' % W_VALUES[k], (common[k] - common[0])/scatter,
                lower=1)
    for k in range(2, len(W_VALUES)):
        V.bound('cohesion intercept step, W %g -> %g, over the stage '
                'scatter' % (W_VALUES[k - 1], W_VALUES[k]),
                (common[k] - common[k - 1])/scatter, lower=1)

    # Steady pre-shears: the case's steadyLidTravel is clusterDiameter/6
    d = value(folder, 'system/shearParameters', 'clusterDiameter')
    print('lid travel over the pre-shears\' averaged halves: %s mm'
          % ' '.join('%.2f' % (1e3*t) for t in travel))
    V.bound('largest lid travel over a pre-shear, over steadyLidTravel',
            max(abs(t) for t in travel)/(d/6), upper=1)

    # Rumpf: the clusters' pull-off force and the bed's porosity
    eps = 1 - (value(folder, COEFFS, 'bulkDensity')
               / value(folder, COEFFS, 'clusterDensity'))
    for k in range(1, len(W_VALUES)):
        pull_off = 1.5*math.pi*(d/4)*W_VALUES[k]
        sigma_t = 9/8*(1 - eps)/eps*pull_off/d**2
        rumpf = sigma_t*slope
        rise = common[k] - common[0]
        print('W %g: rise %.0f Pa, Rumpf %.0f Pa (sigma_t %.0f Pa, eps %.3f)'
              % (W_VALUES[k], rise, rumpf, sigma_t, eps))
        V.bound('rise of the intercept over Rumpf, W %g' % W_VALUES[k],
                rise/rumpf, lower=1/RUMPF_FACTOR, upper=RUMPF_FACTOR)
    V.finish()


def main():
    folders = [[D.clone('ringShear', 'ringShearCohesion',
                        'W%g-seed%d' % (w, seed),
                        [('particleParticle/cohesionEnergy', 0),
                         D.RING_SHEAR_MODULUS])
                for seed in SEEDS] for w in W_VALUES]
    for fills in folders:
        for folder in fills:
            set_first_preshear(folder)
    jobs = [(f, w, seed) for w, fills in zip(W_VALUES, folders)
            for f, seed in zip(fills, SEEDS)]
    with concurrent.futures.ThreadPoolExecutor(2) as pool:
        starts = list(pool.map(lambda job: run(*job), jobs))
    loci, travel, k = [], [], 0
    for fills in folders:
        loci.append([])
        for folder in fills:
            rows = D.data_lines(os.path.join(folder, LOCUS % starts[k]))
            travel += [r[5] for r in
                       D.data_lines(os.path.join(folder, PRESHEAR % starts[k]))]
            k += 1
            loci[-1].append([(r[3], r[4]) for r in rows])
            if len(loci[-1][-1]) != 3:
                raise SystemExit('%s: %d failure points, not 3'
                                 % (folder, len(loci[-1][-1])))
    analyse(loci, folders[0][0], travel)


if __name__ == '__main__':
    main()
