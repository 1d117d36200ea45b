"""The pseudo-random parameter values and state that every tool of bench/compare_nlink.sh
evaluates its results at (the same generator as crates/mechanics/benches/nlink.rs).

The Lehmer generator s <- 48271·s mod (2^31 - 1) from the seed 20261212, u = s / (2^31 - 1),
drawn in this order: for each link k = 1..n l_k, l_Sk, m_Gk, J_Gkxx, k_Gk (each 0.5 + u), then
m_W (0.5 + u), F_y (2u - 1), then y, phi_1..phi_n, then their rates "dot:y", "dot:phi_1", ...
(each 2u - 1); g = 9.81.

Run as a script, `python state.py N maxima` prints the values as Maxima assignments.
"""

import sys

MODULUS = 2_147_483_647


def shared_values(n):
    """Name -> value, in the order drawn."""
    seed = 20261212

    def draw():
        nonlocal seed
        seed = seed * 48271 % MODULUS
        return seed / MODULUS

    values = {"g": 9.81}
    for k in range(1, n + 1):
        for name in (f"l_{k}", f"l_S{k}", f"m_G{k}", f"J_G{k}xx", f"k_G{k}"):
            values[name] = 0.5 + draw()
    values["m_W"] = 0.5 + draw()
    values["F_y"] = 2 * draw() - 1
    coordinates = ["y"] + [f"phi_{k}" for k in range(1, n + 1)]
    for name in coordinates:
        values[name] = 2 * draw() - 1
    for name in coordinates:
        values["dot:" + name] = 2 * draw() - 1
    return values


if __name__ == "__main__":
    values = shared_values(int(sys.argv[1]))
    if sys.argv[2:] == ["maxima"]:
        # Coordinates are q[0] = y, q[k] = phi_k, rates qd[i]; parameters keep their names.
        names = ["y"] + [f"phi_{k}" for k in range(1, int(sys.argv[1]) + 1)]
        pairs = []
        for name, value in values.items():
            if name.startswith("dot:"):
                pairs.append(f"qd[{names.index(name[4:])}] = {value!r}")
            elif name in names:
                pairs.append(f"q[{names.index(name)}] = {value!r}")
            else:
                pairs.append(f"{name} = {value!r}")
        print("state_values : [" + ", ".join(pairs) + "]$")
    else:
        for name, value in values.items():
            print(name, repr(value))
