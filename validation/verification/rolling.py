#!/usr/bin/env python3
# License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
"""Rolling resistance (run/verification/rolling).

A sphere on a plane launched sliding at v0 with no spin. Slip phase:
friction mu_s m g slows it, friction and rolling torque spin it up,
    v = v0 - mu_s g t,   R w = 5/2 g (mu_s - mu_r) t,
until v = R w at t1 = v0/(g (7/2 mu_s - 5/2 mu_r)). Rolling phase: the
constant torque mu_r R m g about the contact point gives the deceleration
5/7 mu_r g (I = 2/5 m R^2), so the sphere stops after
    s = v0 t1 - mu_s g t1^2/2 + v1^2/(2 * 5/7 mu_r g),  v1 = v0 - mu_s g t1.
Checked within 3 %; also that it has come to rest (speed < 1e-4 v0).

The same with the rolling spring on the plane (rollingModel elasticPlastic):
past its elastic angle the spring rolls against the same torque, so the
same distance and onset within 3 %.

At rest on a slope (gravity tilted by theta, the sphere placed with no
speed): a sphere rolls down it when the gravity's moment about the contact
point, m g sin(theta) R, beats the rolling torque mu_r R m g cos(theta),
that is when tan(theta) > mu_r. Below (tan(theta) = mu_r/2) the spring holds
it: after 0.3 s it has moved less than 1e-3 R and its spin is nil (R |w| <
1e-12 m/s). The constant torque, which resists only while the contact
turns, lets it creep: it is required to turn on at R |w| > 1e-6 m/s, as a
record of the law's defect (doc/contactLaw.md). Above (tan(theta) = 2 mu_r) the spring
rolls it down at a = 5/7 g (sin(theta) - mu_r cos(theta)): its distance at
0.3 s within 3 % of a t^2/2 (the elastic start costs a few micro-seconds).
"""

import math
import verification as V

TOL = 0.03


def main():
    case = V.clone('rolling')
    V.run(case)
    mu = V.get_entry(case, V.CLOUD, V.WALL + 'staticFriction')
    mur = V.get_entry(case, V.CLOUD, V.WALL + 'rollingResistance')
    g = abs(float(V.get_entry(case, 'constant/g', 'value').strip('()')
                  .split()[1]))
    track = list(V.particle_history(case).values())[0]
    x0, v0 = track[0][2], track[0][5]

    t1 = v0/(g*(3.5*mu - 2.5*mur))
    v1 = v0 - mu*g*t1
    s = v0*t1 - 0.5*mu*g*t1**2 + v1**2/(2*5/7*mur*g)

    V.header('Sphere launched sliding on a plane, mu_s = %g, mu_r = %g'
             % (mu, mur))
    V.check('stopping distance [m]', track[-1][2] - x0, s, TOL)
    V.check('time to roll without slip [s]', rolling_onset(track), t1, TOL)
    speed = math.hypot(track[-1][5], track[-1][7])
    V.require('at rest at the end (|U_x, U_z| < 1e-4 v0)', speed < 1e-4*v0,
              '%.3g m/s' % speed)

    spring = V.clone('rolling', 'rolling-spring')
    V.set_entry(spring, V.CLOUD, V.WALL + 'rollingModel', 'elasticPlastic')
    V.run(spring)
    track = list(V.particle_history(spring).values())[0]
    V.header('The same with the rolling spring (rollingModel elasticPlastic)')
    V.check('stopping distance [m]', track[-1][2] - x0, s, TOL)
    V.check('time to roll without slip [s]', rolling_onset(track), t1, TOL)
    speed = math.hypot(track[-1][5], track[-1][7])
    V.require('at rest at the end (|U_x, U_z| < 1e-4 v0)', speed < 1e-4*v0,
              '%.3g m/s' % speed)

    R = 0.5*track[0][1]
    V.header('At rest on a slope of tan(theta) = mu_r/2 = %g' % (0.5*mur))
    state = {}
    for model in ('elasticPlastic', 'constantTorque'):
        state[model] = on_slope(model, 0.5*mur, g)
        print('  %s: moved %.3g m, spin %.3g rad/s at 0.3 s'
              % ((model,) + state[model]))
    V.bound('spring: distance moved / R', state['elasticPlastic'][0]/R,
            upper=1e-3)
    V.bound('spring: R |w| at 0.3 s [m/s]', R*state['elasticPlastic'][1],
            upper=1e-12)
    V.bound('constant torque: R |w| at 0.3 s [m/s] (it creeps)',
            R*state['constantTorque'][1], lower=1e-6)

    tan = 2*mur
    theta = math.atan(tan)
    a = 5/7*g*(math.sin(theta) - mur*math.cos(theta))
    V.header('Rolling down a slope of tan(theta) = 2 mu_r = %g' % tan)
    V.check('spring: distance in 0.3 s [m]',
            on_slope('elasticPlastic', tan, g)[0], 0.5*a*0.3**2, TOL)
    V.finish()


def on_slope(model, tan, g):
    """The distance the sphere, placed at rest, moves in 0.3 s on the
    plane with gravity tilted to a slope of tan(theta), and its spin at the
    end."""
    case = V.clone('rolling', 'rolling-slope-%s-%g' % (model, tan))
    V.set_entry(case, V.CLOUD, V.WALL + 'rollingModel', model)
    theta = math.atan(tan)
    V.set_entry(case, 'constant/g', 'value', '(%.12g %.12g 0)'
                % (g*math.sin(theta), -g*math.cos(theta)))
    V.set_entry(case, V.CLOUD,
                'subModels/injectionModels/sphere/U0', '(0 0 0)')
    V.run(case)
    track = list(V.particle_history(case).values())[0]
    return (math.hypot(track[-1][2] - track[0][2],
                       track[-1][3] - track[0][3]),
            math.sqrt(sum(w*w for w in track[-1][8:11])))


def rolling_onset(track):
    """First time the contact-point slip U_x + R w_z falls below 1 % of
    the initial speed."""
    v0 = track[0][5]
    for row in track:
        R = 0.5*row[1]
        if abs(row[5] + R*row[10]) < 0.01*v0:
            return row[0] - track[0][0]
    return float('nan')


if __name__ == '__main__':
    main()
