#!/usr/bin/env python3
"""A student's own Newton-Euler recursion for the PUMA 560 (standard DH, the notes' eqs 11-23),
dumping what it computes in the format `nelab verify` reads:

    python3 student_newton_euler.py > mine.csv
    nelab verify puma560 mine.csv

One CSV row per state: q1..q6, qd1..qd6, qdd1..qdd6, then w, wd, vd, vcd, F, N, f, n of every
link, named as in the notes (w2_x: ^2w_2's x; f0_x: ^0f_0's x, link 1's force at joint 1), and
tau1..tau6. Print every
number with repr() (17 significant digits): nelab compares to 1e-6 relative.
Plain Python, no numpy. Change a line of `recursion` and see which quantity nelab flags.
"""
from math import cos, sin, pi

# PUMA 560 (Armstrong/Corke), standard DH: (d, a, alpha, mass, com ^iP_ci, diag of ^ciI_i)
LINKS = [
    (0.67183, 0.0, pi / 2, 0.0, (0.0, 0.0, 0.0), (0.0, 0.35, 0.0)),
    (0.0, 0.4318, 0.0, 17.4, (-0.3638, 0.006, 0.2275), (0.13, 0.524, 0.539)),
    (0.15005, 0.0203, -pi / 2, 4.8, (-0.0203, -0.0141, 0.070), (0.066, 0.086, 0.0125)),
    (0.4318, 0.0, pi / 2, 0.82, (0.0, 0.019, 0.0), (0.0018, 0.0013, 0.0018)),
    (0.0, 0.0, -pi / 2, 0.34, (0.0, 0.0, 0.0), (0.0003, 0.0004, 0.0003)),
    (0.0, 0.0, 0.0, 0.09, (0.0, 0.0, 0.032), (0.00015, 0.00015, 0.00004)),
]
GRAVITY = (0.0, 0.0, -9.81)  # in frame {0}


def add(a, b):
    return tuple(x + y for x, y in zip(a, b))


def scale(s, a):
    return tuple(s * x for x in a)


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def times(m, v):
    return tuple(sum(m[r][c] * v[c] for c in range(3)) for r in range(3))


def transpose(m):
    return tuple(tuple(m[c][r] for c in range(3)) for r in range(3))


def rotation(theta, alpha):
    """^{i-1}R_i = Rz(theta) Rx(alpha)."""
    ct, st, ca, sa = cos(theta), sin(theta), cos(alpha), sin(alpha)
    return ((ct, -st * ca, st * sa), (st, ct * ca, -ct * sa), (0.0, sa, ca))


def recursion(q, qd, qdd):
    n = len(LINKS)
    z = (0.0, 0.0, 1.0)
    w, wd, vd = (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), scale(-1.0, GRAVITY)  # ^0w_0, ^0wd_0, ^0vd_0 = -g
    out = {}
    frames = []
    for i, (d, a, alpha, m, pc, inertia) in enumerate(LINKS):
        r = rotation(q[i], alpha)              # ^{i-1}R_i
        rt = transpose(r)                      # ^iR_{i-1}
        p = times(rt, (a * cos(q[i]), a * sin(q[i]), d))  # ^iR_{i-1} ^{i-1}P_i
        w_i = times(rt, add(w, scale(qd[i], z)))                                       # (11)
        wd_i = times(rt, add(add(wd, scale(qdd[i], z)), cross(w, scale(qd[i], z))))    # (12)
        vd_i = add(add(times(rt, vd), cross(wd_i, p)), cross(w_i, cross(w_i, p)))      # (13)
        vcd_i = add(add(vd_i, cross(wd_i, pc)), cross(w_i, cross(w_i, pc)))            # (17)
        frames.append((r, p, m, pc, inertia, w_i, wd_i, vcd_i))
        out.update({("w", i + 1): w_i, ("wd", i + 1): wd_i, ("vd", i + 1): vd_i, ("vcd", i + 1): vcd_i})
        w, wd, vd = w_i, wd_i, vd_i
    f, nn = (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)  # ^nf_n, ^nn_n: no load at the tip
    tau = [0.0] * n
    for i in reversed(range(n)):
        r, p, m, pc, inertia, w_i, wd_i, vcd_i = frames[i]
        big_f = scale(m, vcd_i)                                                         # (18)
        iw = tuple(inertia[k] * w_i[k] for k in range(3))
        big_n = add(tuple(inertia[k] * wd_i[k] for k in range(3)), cross(w_i, iw))     # (19)
        f_prev_in_i = add(big_f, f)                        # ^iR_{i-1} ^{i-1}f_{i-1}
        lever = add(pc, p)                                 # ^iP_ci - ^iP_{i-1}, ^iP_{i-1} = -p
        n_prev_in_i = add(add(add(big_n, nn), cross(lever, f_prev_in_i)), scale(-1.0, cross(pc, f)))
        f, nn = times(r, f_prev_in_i), times(r, n_prev_in_i)                           # (20), (21)
        tau[i] = nn[2]                                                                  # (22)
        out.update({("F", i + 1): big_f, ("N", i + 1): big_n, ("f", i): f, ("n", i): nn})  # ^{i-1}f_{i-1}
    return out, tau


def main():
    n = len(LINKS)
    # Named as in the notes, by frame: w2 = ^2w_2, and link i's force at joint i is ^{i-1}f_{i-1}.
    fields = [(k, i) for i in range(1, n + 1) for k in ("w", "wd", "vd", "vcd", "F", "N")]
    fields += [(k, i) for i in range(n) for k in ("f", "n")]
    header = [f"{s}{i}" for s in ("q", "qd", "qdd") for i in range(1, n + 1)]
    header += [f"{k}{i}_{c}" for k, i in fields for c in "xyz"]
    header += [f"tau{i}" for i in range(1, n + 1)]
    print(",".join(header))
    states = [
        ([0.0] * 6, [0.0] * 6, [0.0] * 6),
        ([pi / 6, pi / 4, -pi / 3, pi / 5, pi / 4, pi / 7], [0.3, -0.4, 0.5, 0.8, -0.6, 1.0], [0.2, 0.3, -0.2, 0.5, 0.4, -0.7]),
        ([0.1, -0.7, 0.9, 0.4, -1.1, 0.6], [1.2, -0.8, 0.5, 1.5, -1.3, 0.7], [0.4, 1.1, -0.9, 0.6, 0.8, -1.4]),
    ]
    for q, qd, qdd in states:
        out, tau = recursion(q, qd, qdd)
        row = list(q) + list(qd) + list(qdd)
        row += [x for key in fields for x in out[key]]
        row += tau
        print(",".join(repr(float(x)) for x in row))


if __name__ == "__main__":
    main()
