#!/usr/bin/env python3
"""Coefficients of the polynomial in src/evaluation/smoothness_atan2.hpp.

P(z) interpolates (atan(sqrt z) - sqrt z) / z^1.5 at the 11 Chebyshev nodes of [0, tan^2(pi/8)],
solved at 60 significant digits; the script then evaluates u + u z P(z) in doubles with Estrin's
scheme, as the header does, on a fixed grid of u in (0, tan(pi/8)] and prints the largest relative
error against mpmath's atan. Needs python3-mpmath (Debian).
Usage: /usr/bin/python3 tools/fit_smoothness_atan2.py
"""
import mpmath as mp

mp.mp.dps = 60
DEGREE = 10
z_max = mp.tan(mp.pi / 8) ** 2


def reduced(z):
    if z == 0:
        return mp.mpf(-1) / 3
    s = mp.sqrt(z)
    return (mp.atan(s) - s) / (z * s)


nodes = [(z_max / 2) * (1 + mp.cos(mp.pi * (2 * k + 1) / (2 * (DEGREE + 1)))) for k in range(DEGREE + 1)]
system = mp.matrix([[x ** j for j in range(DEGREE + 1)] for x in nodes])
solution = mp.lu_solve(system, mp.matrix([reduced(x) for x in nodes]))
coefficients = [float(solution[j]) for j in range(DEGREE + 1)]

worst = mp.mpf(0)
u_max = float(mp.tan(mp.pi / 8))
steps = 200000
for i in range(1, steps + 1):
    u = u_max * i / steps
    z = u * u
    c = coefficients
    z2 = z * z
    z4 = z2 * z2
    z8 = z4 * z4
    q = [c[2 * k] + c[2 * k + 1] * z for k in range(5)] + [c[10]]
    p = (q[0] + q[1] * z2) + (q[2] + q[3] * z2) * z4 + (q[4] + q[5] * z2) * z8
    r = u + u * z * p
    exact = mp.atan(mp.mpf(u))
    worst = max(worst, abs(mp.mpf(r) - exact) / exact)

print("coefficients, z^0 first:")
for c in coefficients:
    print(repr(c))
print("largest relative error of atan(u), u in (0, tan(pi/8)]:", mp.nstr(worst, 4))
