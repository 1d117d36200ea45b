"""Reference values the lab book's self-checks compare with, computed independently of symlab.

Exercise 1.5: 1/2 y'' + 2 alpha y' + 4 y = gamma, y(0) = 1, y'(0) = 1, alpha = 4/7,
gamma = -0.8. By hand: y'' + 4 alpha y' + 8 y = 2 gamma has the particular solution gamma/4 and
the characteristic roots -2 alpha +- i w with w = 2 sqrt(2 - alpha^2), so
y = gamma/4 + exp(-2 alpha t) (C1 cos(w t) + C2 sin(w t)) with C1 = 1 - gamma/4 from y(0) = 1
and C2 = (1 + 2 alpha C1)/w from y'(0) = 1. The value is evaluated here with mpmath at 40
digits.

Run: python3 tests/reference/lab_sheet_values.py > tests/reference/lab_sheet_values.txt
(mpmath 1.3.0).
"""

import mpmath

mpmath.mp.dps = 40

alpha = mpmath.mpf(4) / 7
gamma = mpmath.mpf(-4) / 5
w = 2 * mpmath.sqrt(2 - alpha**2)
c1 = 1 - gamma / 4
c2 = (1 + 2 * alpha * c1) / w


def y(t):
    return gamma / 4 + mpmath.exp(-2 * alpha * t) * (c1 * mpmath.cos(w * t) + c2 * mpmath.sin(w * t))


print("exercise 1.5 y(10) =", mpmath.nstr(y(10), 20))
