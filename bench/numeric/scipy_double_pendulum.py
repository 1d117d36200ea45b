"""The double pendulum of crates/mechanics/benches/double_pendulum_ode.rs with scipy:
solve_ivp RK45 for 100 s at rtol 1e-8, atol 1e-10, with two right-hand sides:

- `sympy lambdify`: the accelerations q'' = M^-1 f by Cramer's rule derived in SymPy from M and
  f (the Lagrange equations of Exercise 1.8 (ii), friction on the relative joint rates) with
  the numbers of Table 1.2 substituted, turned into a NumPy function by `lambdify`;
- `hand NumPy`: the same formulas written by hand with NumPy, sharing common subexpressions.

Prints one JSON line per right-hand side: the best of three integrations in seconds, the
number of right-hand-side evaluations (`nfev`) and the final state; and the right-hand sides
at the sample state of the Rust bench, which the driver compares with the Rust values.
"""

import json
import time

import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp

L_1, L_S1, L_S2 = 0.323, 0.187, 0.194
M_G1, M_G2 = 0.881, 0.551
J_G1, J_G2 = 0.0134, 0.0208
K_G1, K_G2 = 0.0032, 0.0012
G = 9.81
INITIAL = [0.5, -0.3, 0.0, 0.0]
END_TIME = 100.0
SAMPLE = [0.3, -0.7, 1.1, -0.4]


def lambdified_rhs():
    phi_1, phi_2, rate_1, rate_2 = sp.symbols("phi_1 phi_2 rate_1 rate_2")
    coupling = M_G2 * L_1 * L_S2
    m11 = J_G1 + M_G1 * L_S1**2 + M_G2 * L_1**2
    m22 = J_G2 + M_G2 * L_S2**2
    mass = sp.Matrix([[m11, coupling * sp.cos(phi_2 - phi_1)],
                      [coupling * sp.cos(phi_2 - phi_1), m22]])
    forcing = sp.Matrix([
        coupling * rate_2**2 * sp.sin(phi_2 - phi_1) + G * (M_G2 * L_1 + M_G1 * L_S1) * sp.sin(phi_1)
        - K_G1 * rate_1 + K_G2 * (rate_2 - rate_1),
        -coupling * rate_1**2 * sp.sin(phi_2 - phi_1) + G * M_G2 * L_S2 * sp.sin(phi_2)
        - K_G2 * (rate_2 - rate_1),
    ])
    accelerations = mass.adjugate() * forcing / mass.det()
    outputs = [rate_1, rate_2, accelerations[0], accelerations[1]]
    function = sp.lambdify((phi_1, phi_2, rate_1, rate_2), outputs, "numpy")
    return lambda t, x: np.array(function(x[0], x[1], x[2], x[3]))


def hand_rhs(t, x):
    phi_1, phi_2, rate_1, rate_2 = x
    difference = phi_2 - phi_1
    sine, cosine = np.sin(difference), np.cos(difference)
    coupling = M_G2 * L_1 * L_S2
    m11 = J_G1 + M_G1 * L_S1 * L_S1 + M_G2 * L_1 * L_1
    m22 = J_G2 + M_G2 * L_S2 * L_S2
    m12 = coupling * cosine
    f1 = (coupling * rate_2 * rate_2 * sine + G * (M_G2 * L_1 + M_G1 * L_S1) * np.sin(phi_1)
          - K_G1 * rate_1 + K_G2 * (rate_2 - rate_1))
    f2 = -coupling * rate_1 * rate_1 * sine + G * M_G2 * L_S2 * np.sin(phi_2) - K_G2 * (rate_2 - rate_1)
    determinant = m11 * m22 - m12 * m12
    return np.array([rate_1, rate_2, (f1 * m22 - m12 * f2) / determinant,
                     (m11 * f2 - m12 * f1) / determinant])


def main():
    for name, rhs in (("scipy + sympy lambdify", lambdified_rhs()), ("scipy + hand NumPy", hand_rhs)):
        best = float("inf")
        for _ in range(3):
            start = time.perf_counter()
            solution = solve_ivp(rhs, (0.0, END_TIME), INITIAL, method="RK45",
                                 rtol=1e-8, atol=1e-10)
            best = min(best, time.perf_counter() - start)
        assert solution.success, solution.message
        print(json.dumps({"rhs": name, "seconds": best, "evaluations": int(solution.nfev),
                          "final_state": [float(v) for v in solution.y[:, -1]],
                          "sample_rhs": [float(v) for v in rhs(0.0, np.array(SAMPLE))]}), flush=True)


if __name__ == "__main__":
    main()
