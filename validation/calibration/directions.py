# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
"""Shared by the calibration direction checks (sandPileDirections,
ringShearDirections, slumpDirections): clone a case of run/calibration
with one coefficient set, run the clones two at a time (Allrun, test size),
and read their observables from the files their function objects write.
"""
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..', 'verification'))
import verification as V  # noqa: E402

CASES = os.path.join(V.ROOT, 'run', 'calibration')
COEFFS = 'constant/greenSandCoefficients'
# The suite's ring shear modulus: the case carries the chamber's 50 MPa,
# where the test converges in the modulus; the suite's checks of its
# directions and cohesion run at 5 MPa, where they were measured and where
# a run costs 4.6 times less (run/calibration/README.md, the softened
# modulus)
RING_SHEAR_MODULUS = ('sandParticle/youngsModulus', 5e6)


def clone(case, check, name, settings=()):
    """A copy of run/calibration/<case> in validation/build/calibration/
    <check>/<name>, with the (entry, value) settings of its coefficients."""
    build = os.path.join(V.ROOT, 'validation', 'build', 'calibration', check)
    folder = V.clone(case, name, CASES, build)
    for entry, value in settings:
        V.set_entry(folder, COEFFS, entry, value)
    return folder


def run_all(folders, check, jobs=2, options=None):
    """Allrun in each folder (with that folder's options, e.g. a seed),
    `jobs` at a time; stops on a failure."""
    running = []
    for k, folder in enumerate(folders):
        while len([p for _, p in running if p.poll() is None]) >= jobs:
            time.sleep(2)
        running.append((folder, subprocess.Popen(
            ['./Allrun'] + (list(options[k]) if options else []), cwd=folder, stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT, text=True, errors='replace')))
    for folder, proc in running:
        out, _ = proc.communicate()
        if proc.returncode:
            sys.stdout.write(out[-3000:])
            raise SystemExit('%s: %s failed' % (check, folder))


def data_lines(path):
    """The data lines of a postProcessing file, as lists of floats."""
    with open(path) as f:
        return [[float(x) for x in line.split()] for line in f
                if line.strip() and not line.startswith('#')]


def header_value(path, key):
    """The number after '# key' in a postProcessing file's header."""
    with open(path) as f:
        for line in f:
            words = line.split()
            if len(words) > 2 and words[0] == '#' and words[1] == key:
                return float(words[2])
    raise SystemExit('no "# %s" in %s' % (key, path))
