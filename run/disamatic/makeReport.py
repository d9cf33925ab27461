#!/usr/bin/env python3
# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
"""makeReport.py: the report of a set of chamber runs (./Allrun calls it).

    ./makeReport.py [-case DIR] [-title TEXT] [-noPictures] [run ...]
                                   (default: every folder in runs/)

DIR (default: this chamber's folder) holds runs/; the report goes to
DIR/report/ (run/patternShot's jobs use it so); -noPictures leaves out
the per-run plots and pictures (the tests' reports). Writes report/:
  cavityMasses.md     the final sand mass and fill fraction of each pocket
                      for each vent setting, CFD-DEM beside DEM-only, the
                      sand balance and the run times
  cavityMasses.csv    the same, machine-readable
  cavityMass-<run>.png  pocket masses against time (gnuplot), DEM-only
                      dashed for comparison
  shot.png            the hopper-driven shot of each run: the chamber's
                      pressure at the slot and the sand's mass flow
                      against time (gnuplot)
  <run>/              the run's sand and air plots (plotShot) and pictures
                      of the sand coloured by speed (pvbatch, renderSand.py,
                      which also saves runs/<run>/<run>.pvsm, the state)
and prints the table.
"""
import glob
import os
import re
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def table(path):
    """Rows of numbers and the column names of a postProcessing file,
    restarts joined (later start times replace the overlap)."""
    base = os.path.dirname(os.path.dirname(path))
    name = os.path.basename(path)
    def is_time(name):
        try:
            float(name)
            return True
        except ValueError:      # e.g. the joined files plotShot writes
            return False
    starts = sorted((s for s in os.listdir(base) if is_time(s)), key=float)
    rows, names = [], []
    for s in starts:
        f = os.path.join(base, s, name)
        if not os.path.isfile(f):
            continue
        t0 = float(s)
        rows = [r for r in rows if r[0] < t0]
        for line in open(f):
            if line.startswith('# t'):
                names = line[2:].split()
            elif line.strip() and not line.startswith('#'):
                rows.append([float(x) for x in line.split()])
    return rows, names


def one(run):
    d = os.path.join('runs', run)
    cav = glob.glob(f'{d}/postProcessing/lagrangian/*/cavities/*/cavityMass.dat')
    mass = glob.glob(f'{d}/postProcessing/sandShot/*/sandMass.dat')
    if not cav or not mass:
        sys.exit(f"makeReport: no cavityMass.dat or sandMass.dat in {d}: "
                 f"has the run finished? (see {d}/log.sandShotFoam)")
    crow, cnames = table(cav[0])
    mrow, mnames = table(mass[0])
    log = open(os.path.join(d, 'log.sandShotFoam')).read()
    # the run's wall time: each leg of a re-balanced run (-balance)
    # restarts the clock
    clock = [float(c[-1]) for c in
             (re.findall(r'ClockTime = ([0-9.e+]+) s', leg)
              for leg in log.split('Starting time loop')[1:]) if c]
    coupled = re.search(r'^\s*coupled\s+(\w+);',
                        open(f'{d}/constant/sandCloudProperties').read(), re.M)
    setting = open(f'{d}/constant/ventSettings').read()
    opened = re.search(r'^openGroups\s*\(([^)]*)\)', setting, re.M)
    last = dict(zip(mnames, mrow[-1]))
    balance = max(abs(r[5]) for r in mrow)     # the imbalance column
    shot = glob.glob(f'{d}/postProcessing/sandShot/*/shot.dat')
    srow = table(shot[0])[0] if shot else []
    air = glob.glob(f'{d}/postProcessing/sandShot/*/airBalance.dat')
    arow = table(air[0])[0] if air else []
    # the packed solid fraction the fill is measured against (cavityMass's
    # header: "... over box volume x 0.52 ...")
    packed = re.search(r'volume x ([0-9.eE+-]+)\)', open(cav[0]).readline())
    check = re.findall(r'^incompressible check: largest chamber gauge/absolute '
                       r'pressure = (\S+) .*largest vent Mach number = (\S+)',
                       log, re.M)
    return {
        'run': run, 'dir': d, 'coupled': coupled.group(1) == 'true',
        'open': opened.group(1).split() if opened else [],
        'cavity': crow, 'cavityNames': cnames,
        'final': dict(zip(cnames, crow[-1])),
        'injected': last.get('injected', mrow[-1][1]),
        'retained': mrow[-1][3], 'escaped': mrow[-1][4],
        'balance': balance, 'time': mrow[-1][0],
        'packed': float(packed.group(1)) if packed else float('nan'),
        'clock': sum(clock) if clock else float('nan'),
        'shot': srow,
        'airIn': sum(r[1] for r in arow)*(arow[1][0] - arow[0][0])
                 if len(arow) > 1 else float('nan'),
        'pRatio': float(check[-1][0]) if check else float('nan'),
        'mach': float(check[-1][1]) if check else float('nan'),
    }


def shot_plot(results, out):
    """The chamber's pressure at the slot and the sand's mass flow of the
    hopper-driven runs against time."""
    runs = [r for r in results if r['shot']]
    if not runs or not shutil.which('gnuplot'):
        return False
    lines_p, lines_w = [], []
    for i, r in enumerate(runs):
        data = f"{out}/{r['run']}-shot.dat"
        with open(data, 'w') as f:
            for row in r['shot']:
                f.write(' '.join('%.9g' % x for x in row) + '\n')
        lines_p.append(f"'{data}' using 1:($3/1000) with lines lw 2 lc {i + 1} "
                       f"title '{r['run']}'")
        lines_w.append(f"'{data}' using 1:5 with lines lw 2 lc {i + 1} "
                       f"title '{r['run']}'")
    script = f"""
set terminal pngcairo size 900,800 noenhanced
set output '{out}/shot.png'
set multiplot layout 2,1
set title 'The hopper-driven shot: chamber pressure at the slot'
set xlabel 'time [s]'; set ylabel 'gauge pressure [kPa]'; set grid
set key left top
plot {', '.join(lines_p)}
set title 'Sand mass flow through the slot'
set ylabel 'sand [kg/s]'
plot {', '.join(lines_w)}
unset multiplot
"""
    subprocess.run(['gnuplot'], input=script, text=True, check=True)
    return True


def plot(res, dem, out):
    if not shutil.which('gnuplot'):
        print('makeReport: gnuplot not found, no plots')
        return
    pockets = [n[:-5] for n in res['cavityNames'] if n.endswith('_mass')]
    data = f"{out}/{res['run']}-cavityMass.dat"
    with open(data, 'w') as f:
        for r in res['cavity']:
            f.write(' '.join('%.9g' % x for x in r) + '\n')
    lines = []
    for i, p in enumerate(pockets):
        lines.append(f"'{data}' using 1:(1000*${2 + 2*i}) with lines lw 2 "
                     f"lc {i + 1} title '{p}, CFD-DEM'")
    if dem:
        ddata = f"{out}/{dem['run']}-cavityMass.dat"
        with open(ddata, 'w') as f:
            for r in dem['cavity']:
                f.write(' '.join('%.9g' % x for x in r) + '\n')
        for i, p in enumerate(pockets):
            lines.append(f"'{ddata}' using 1:(1000*${2 + 2*i}) with lines "
                         f"lw 2 dt 2 lc {i + 1} title '{p}, DEM only'")
    script = f"""
set terminal pngcairo size 900,600 noenhanced
set output '{out}/cavityMass-{res['run']}.png'
set title 'Sand in the pockets, vent setting {res['run']} (open: {' '.join(res['open'])})'
set xlabel 'time [s]'; set ylabel 'sand in the pocket [g]'
set key left top; set grid
plot {', '.join(lines)}
"""
    subprocess.run(['gnuplot'], input=script, text=True, check=True)


def pictures(res, out, times):
    if not (shutil.which('pvbatch') and shutil.which('xvfb-run')):
        print('makeReport: pvbatch or xvfb-run not found, no pictures')
        return
    foam = glob.glob(f"{res['dir']}/*.foam")
    cmd = ['xvfb-run', '-a', 'pvbatch', os.path.join(HERE, 'renderSand.py'),
           foam[0], os.path.join(out, res['run'])] + [str(t) for t in times]
    r = subprocess.run(cmd, capture_output=True, text=True)
    shots = [l for l in r.stdout.splitlines() if l.startswith('renderSand:')]
    if r.returncode or not shots:
        print(f"makeReport: pvbatch failed for {res['run']}:\n{r.stderr[-2000:]}")


def main():
    args = sys.argv[1:]
    case, title = HERE, 'DISAMATIC chamber: sand in the pockets'
    pics = '-noPictures' not in args
    args = [a for a in args if a != '-noPictures']
    while args and args[0] in ('-case', '-title'):
        if len(args) < 2:
            sys.exit(f'makeReport: {args[0]} needs a value')
        if args[0] == '-case':
            case = args[1]
        else:
            title = args[1]
        args = args[2:]
    os.chdir(case)
    runs = args or sorted(os.path.basename(p) for p in
                                  glob.glob('runs/*') if os.path.isdir(p))
    results = [one(r) for r in runs]
    out = 'report'
    os.makedirs(out, exist_ok=True)
    coupled = [r for r in results if r['coupled']]
    dems = [r for r in results if not r['coupled']]
    dem = dems[0] if dems else None

    def dem_of(r):
        """The DEM-only run of r's vent setting, else the one there is."""
        same = [d for d in dems if d['open'] == r['open']]
        return same[0] if same else dem
    pockets = [n[:-5] for n in results[0]['cavityNames'] if n.endswith('_mass')]

    # Table
    head = ['vent setting', 'open vent groups']
    for p in pockets:
        head += [f'{p} CFD-DEM [g]', f'{p} fill']
        head += [f'{p} DEM-only [g]'] if dem else []
    rows = []
    for r in coupled or results:
        row = [r['run'], ' '.join(r['open'])]
        d = dem_of(r)
        for p in pockets:
            # the part of the pocket's air cells filled below the
            # threshold (cavityMass's unfilledThreshold), when any
            empty = r['final'].get(p + '_unfilled', 0)
            row += ['%.2f' % (1000*r['final'][p + '_mass']),
                    '%.3f' % r['final'][p + '_fill']
                    + (' (unfilled: %.0f %%)' % (100*empty) if empty else '')]
            row += ['%.2f' % (1000*d['final'][p + '_mass'])] if d else []
        rows.append(row)
    md = [f'# {title}', '',
          f'Final sand mass and fill fraction (solid volume over pocket '
          f'volume x {results[0]["packed"]:.3g}, the packed sand\'s solid '
          f'fraction) of each pocket at t = {results[0]["time"]:g} s. '
          f'"Unfilled": that part of the pocket\'s volume (its air cells) '
          f'holds less than unfilledThreshold (0.5 unless set) of the '
          f'packed fill.',
          '']
    if dem:
        md += [f"DEM-only: {', '.join(d['run'] for d in dems)}. Without the "
               'air the vent setting does not enter the model (vents hold '
               'back sand whether open or closed), so one DEM-only run stands '
               'beside every setting that has none of its own.', '']
    md += ['| ' + ' | '.join(head) + ' |',
           '|' + '---|'*len(head)]
    md += ['| ' + ' | '.join(r) + ' |' for r in rows]
    md += ['', '## Sand balance and run time', '',
           '| run | injected [g] | retained at vents [g] | escaped [g] | '
           'max. balance error [kg] | wall time [s] |', '|---|---|---|---|---|---|']
    for r in results:
        md.append(f"| {r['run']} | {1000*r['injected']:.2f} | "
                  f"{1000*r['retained']:.2f} | {1000*r['escaped']:.3f} | "
                  f"{r['balance']:.2g} | {r['clock']:.0f} |")
    shots = [r for r in results if r['shot']]
    if shots:
        md += ['', '## The shot', '',
               'The hopper drives the air and the sand through the sand '
               'column (constant/shotColumn) against the chamber\'s pressure '
               'at the slot, so the vents set the inflow. Means over the '
               'shot (hopper pressure above half its peak); the largest '
               'chamber gauge over absolute pressure and vent Mach number '
               'over the run check the incompressible air (ranges 0.05 and '
               '0.3).', '',
               '| run | sand injected [g] | air in [L] | sand speed in the '
               'slot [m/s] | chamber at slot [kPa] (max) | p gauge/p abs max '
               '| vent Mach max |', '|---|---|---|---|---|---|---|']
        for r in shots:
            peak = max(row[1] for row in r['shot'])
            on = [row for row in r['shot'] if row[1] > 0.5*peak]
            speed = sum(row[5] for row in on)/len(on)
            pc = sum(row[2] for row in on)/len(on)
            pcmax = max(row[2] for row in r['shot'])
            air = ('%.3f' % (1000*r['airIn'])) if r['coupled'] else '-'
            ratio = ('%.3f' % r['pRatio']) if r['coupled'] else '-'
            mach = ('%.3f' % r['mach']) if r['coupled'] else '-'
            md.append(f"| {r['run']} | {1000*r['injected']:.2f} | {air} | "
                      f"{speed:.3f} | {pc/1000:.2f} ({pcmax/1000:.2f}) | "
                      f"{ratio} | {mach} |")
        if shot_plot(results, out):
            md += ['', '![the shot](shot.png)']
    md += ['', '## Plots and pictures', '']
    end = results[0]['time']
    times = [t for t in (0.05, 0.1, 0.15, 0.2) if t < end - 1e-6] + [end]
    for r in results:
        if r['coupled']:
            plot(r, dem_of(r), out)
            md.append(f"- ![cavity mass, {r['run']}](cavityMass-{r['run']}.png)")
        if not pics:
            continue
        plots = subprocess.run(
            [os.path.join(HERE, '..', 'chamberSlice', 'plotShot'),
             os.path.abspath(r['dir'])], capture_output=True, text=True)
        if plots.returncode or 'png' not in plots.stdout:
            print(f"makeReport: plotShot for {r['run']}: {plots.stdout}"
                  f"{plots.stderr}")
        os.makedirs(os.path.join(out, r['run']), exist_ok=True)
        for png in glob.glob(f"{r['dir']}/{r['run']}-*.png"):
            shutil.copy(png, os.path.join(out, r['run']))
        pictures(r, out, times)
        pics = sorted(glob.glob(os.path.join(out, r['run'], '*.png')))
        md.append(f"- {r['run']}: " + ', '.join(
            f"[{os.path.basename(p)}]({r['run']}/{os.path.basename(p)})"
            for p in pics) + f" (ParaView: `paraview {r['dir']}/{r['run']}.foam`)")
    with open(os.path.join(out, 'cavityMasses.md'), 'w') as f:
        f.write('\n'.join(md) + '\n')
    with open(os.path.join(out, 'cavityMasses.csv'), 'w') as f:
        f.write('run,coupled,openGroups,' + ','.join(
            f'{p}_mass,{p}_fill' for p in pockets) + ',injected,retained,escaped,balanceError,wallTime\n')
        for r in results:
            f.write(f"{r['run']},{int(r['coupled'])},{' '.join(r['open'])},"
                    + ','.join(f"{r['final'][p + '_mass']:.9g},{r['final'][p + '_fill']:.6g}"
                               for p in pockets)
                    + f",{r['injected']:.9g},{r['retained']:.9g},{r['escaped']:.9g},"
                    f"{r['balance']:.3g},{r['clock']:.0f}\n")
    print('\n'.join(md[:len(md)]))
    print(f'makeReport: {out}/cavityMasses.md')


if __name__ == '__main__':
    main()
