#!/usr/bin/env python3
# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
"""sandPileDirections: the sand pile responds to its coefficients in the
directions physics demands (issue 5, section 3).

Pours run/calibration/sandPile (test size) with one coefficient low and
high, the others at the case's values, and checks that the pile stands
steeper, i.e. higher with the same sand poured, with
- more particle-particle rolling resistance (mu_r,p-p 0.1 against 0.5);
- more cohesion (W 0 against 0.2 J/m^2).
The observable is the pile height of the pileProfile function object: a
pour of 1026 clusters gives a height that scatters by about 0.7 mm from
pour to pour (another injection jitter; measured 2026-12-15 over three
pours, twice), while the fitted angle of repose of so small a pile
scatters by about 3 degrees (the flank spans four or five rings), so the
angle is printed, not asserted. Each change must exceed 1.5 mm, about
1.6 standard deviations of the difference of two pours; measured: see
run/calibration/README.md. And cohesion holds the settled pile's
shoulder up: the flank height at flankRadius (pileProfile's column 5,
0.7 of the base radius) must rise by more than FLANK_GAIN from W 0 to
0.2 (the sweep, eight pours a value: +2.7 mm from W 0 to 0.1, a pour's
scatter 0.6 mm); mu_r,p-p's change of it is printed. And rolling
resistance steepens the upper cone: the upper slope (the chord of the
profile between upperSlope's radii, the column after the flank) must rise
by more than SLOPE_GAIN from mu_r,p-p 0.1 to 0.5 (the sweep, eight pours a
value: +15.0 deg, a pour's scatter 3.0 deg); W's change of it
is printed.
"""
import os

import directions as D
import verification as V

RESULT = 'postProcessing/lagrangian/sandCloud/pile/0/pileProfile.dat'

# (what, dictionary entry, low, high, smallest height gain [m])
DIRECTIONS = [
    ('rolling resistance mu_r,p-p', 'particleParticle/rollingResistance',
     0.1, 0.5, 1.5e-3),
    ('cohesion W [J/m^2]', 'particleParticle/cohesionEnergy', 0.0, 0.2,
     1.5e-3),
]
FLANK = 5                # pileProfile.dat's flank height column
FLANK_GAIN = 1.5e-3      # [m], as the height's
SLOPE = 6                # its upper slope column
SLOPE_GAIN = 5.0         # [deg], about a standard deviation of the
                         # difference of two pours (5.4 deg)
# The profile's gains: (header, observable, column, its unit in the file,
# the unit printed and its scale, the entry whose gain is bounded, bound)
PROFILE_GAINS = [
    ('The settled shoulder: flank height gain [m]', 'flank height', FLANK,
     'm', 'mm', 1000, 'cohesionEnergy', FLANK_GAIN),
    ('The upper cone: upper slope gain [deg]', 'upper slope', SLOPE,
     'deg', 'deg', 1, 'rollingResistance', SLOPE_GAIN),
]


def main():
    folders = []
    for what, entry, low, high, _ in DIRECTIONS:
        key = entry.split('/')[1]
        folders += [D.clone('sandPile', 'sandPileDirections',
                            '%s-%g' % (key, v), [(entry, v)])
                    for v in (low, high)]
    D.run_all(folders, 'sandPileDirections')
    shape = {f: D.data_lines(os.path.join(f, RESULT))[-1] for f in folders}

    V.header('Steeper pile: height gain [m] from the low to the high value')
    for k, (what, entry, low, high, gain) in enumerate(DIRECTIONS):
        lo, hi = shape[folders[2*k]], shape[folders[2*k + 1]]
        print('%s %g -> %g: height %.2f -> %.2f mm, base radius %.0f -> '
              '%.0f mm, angle of repose %.1f -> %.1f deg'
              % (what, low, high, 1000*lo[2], 1000*hi[2], 1000*lo[3],
                 1000*hi[3], lo[4], hi[4]))
        V.bound('%s: height gain [m]' % what, hi[2] - lo[2], lower=gain)

    for title, name, col, unit, shown, scale, bounded, bound in PROFILE_GAINS:
        V.header(title)
        for k, (what, entry, low, high, _) in enumerate(DIRECTIONS):
            lo, hi = shape[folders[2*k]], shape[folders[2*k + 1]]
            print('%s %g -> %g: %s %.2f -> %.2f %s'
                  % (what, low, high, name, scale*lo[col], scale*hi[col],
                     shown))
            if entry.endswith(bounded):
                V.bound('%s: %s gain [%s]' % (what, name, unit),
                        hi[col] - lo[col], lower=bound)
    V.finish()


if __name__ == '__main__':
    main()
