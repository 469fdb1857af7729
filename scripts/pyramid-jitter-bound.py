#!/usr/bin/env python3
"""How much box jitter the centred pyramids of hybrid_box stand (generators/box.hpp,
max_hybrid_jitter). A unit hex (any hex cell of a jittered box maps onto it by a scaling that
keeps every orientation and centroid) has its 8 corners moved by J * X, X in {-1, 1}^24; its
bottom face is the base of a pyramid whose apex is the hex's centroid, as in split_hexes. The
margin is the smallest signed distance of the pyramid's centroid in front of a triangle of its
base, over both diagonals (the mesh's node ids pick one). A hill climb by sign flips from 300
seeded random corners (seed 1) finds the worst corner for each J; printed: J and the margin
(0.1 at J = 0; negative: the centroid sees the base from behind, the cell is not star-shaped).
Output at the time of writing: 0.04 0.0472, 0.05 0.0308, 0.06 0.0128, 0.065 0.0033,
0.07 -0.0067, 0.1 -0.0754."""
import numpy as np

U = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]], float)


def margin(J, X):
    P = U + J * X.reshape(8, 3)
    apex = P.mean(0)
    pyr = np.array([P[0], P[3], P[2], P[1], apex])  # base seen from outside (downwards)
    g = pyr.mean(0)
    m = 1e9
    for tri in ([0, 1, 2], [0, 2, 3], [1, 2, 3], [1, 3, 0]):
        a, b, c = pyr[tri]
        n = np.cross(b - a, c - a)
        m = min(m, -np.dot(n, g - a) / np.linalg.norm(n))
    return m


def worst(J, rng):
    w = 1e9
    for _ in range(300):
        X = rng.choice([-1.0, 1.0], 24)
        cur, improved = margin(J, X), True
        while improved:
            improved = False
            for i in range(24):
                X[i] *= -1
                v = margin(J, X)
                if v < cur:
                    cur, improved = v, True
                else:
                    X[i] *= -1
        w = min(w, cur)
    return w


if __name__ == "__main__":
    rng = np.random.default_rng(1)
    for J in (0.04, 0.05, 0.06, 0.065, 0.07, 0.1):
        print(J, round(worst(J, rng), 4))
