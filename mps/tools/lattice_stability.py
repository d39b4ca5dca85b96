#!/usr/bin/env python3
"""Mechanical stability of the simple cubic lattice under the MPS pressure gradient.

With a uniform pressure P the conservative gradient (5) of the paper,
    <grad p>_i = d/n0 sum_j (p_j + p_i) r_ij W(r_ij) / r_ij^2,
is a central pair repulsion of strength 2P d/n0 W(r)/r. The linearised force on a lattice
displacement u_j = e exp(i k.R_j) is -D(k) e with the dynamical matrix
    D(k) = sum_j H_j (1 - cos k.R_j),  H = phi'' RR^T + phi'/r (I - RR^T),  phi' = -c W(r)/r.
A negative eigenvalue of D means an exponentially growing mode, rate sqrt(-eig P/rho)/l0.
The PPE cannot resist the worst modes: at the zone boundary (k components 0 or pi) the
first-order change of every particle's number density and of div u vanishes (sin k.R = 0).

Second part: frozen hydrostatic pressure, layer 0 (floor layer) slid by delta in x; the
stiffness K = -dF_x/d delta (1/s^2) for the conservative, minimum, difference and corrected
gradients (negative: the layer accelerates away, as in the hydrostatic case).

Usage: lattice_stability.py [re/l0 ...]   (default 2.1)
"""
import sys
import numpy as np


def zw(re):
    return (lambda r: np.where(r < re, re / (0.85 * r + 0.15 * re) - 1.0, 0.0),
            lambda r: np.where(r < re, -0.85 * re / (0.85 * r + 0.15 * re) ** 2, 0.0))


def min_eigen(ren, nk=13):
    W, dW = zw(ren)
    m = int(np.ceil(ren)) + 1
    R = np.array([[a, b, c] for a in range(-m, m + 1) for b in range(-m, m + 1)
                  for c in range(-m, m + 1) if (a, b, c) != (0, 0, 0)], float)
    d = np.linalg.norm(R, axis=1)
    keep = d < ren
    R, d = R[keep], d[keep]
    n0 = W(d).sum()
    c = 2 * 3 / n0  # times P/rho, l0 = 1
    w, wp, Rh = W(d), dW(d), R / d[:, None]
    P = np.einsum('ki,kj->kij', Rh, Rh)
    H = -c * ((w / d**2)[:, None, None] * (np.eye(3)[None] - P) + (wp / d - w / d**2)[:, None, None] * P)
    best = (np.inf, None)
    for kx in np.linspace(0, np.pi, nk):
        for ky in np.linspace(0, np.pi, nk):
            for kz in np.linspace(0, np.pi, nk):
                k = np.array([kx, ky, kz])
                e = np.linalg.eigvalsh((H * (1 - np.cos(R @ k))[:, None, None]).sum(0))[0]
                if e < best[0]:
                    best = (e, k)
    return best


def layer_slide(ren, l0=0.05, rho=1000.0, g=9.8, depth=0.4, layer=0):
    W, _ = zw(ren * l0)
    re = ren * l0
    idx = np.arange(-7, 8)
    X, Y, Z = np.meshgrid(idx, idx, np.arange(-3, 8), indexing='ij')
    pos = np.stack([X.ravel(), Y.ravel(), Z.ravel()], 1) * l0 + [0, 0, 0.5 * l0]
    kz = Z.ravel()
    p = rho * g * (depth - pos[:, 2])  # walls and dummies too: exact hydrostatics
    rr = np.array([[a, b, c] for a in range(-4, 5) for b in range(-4, 5) for c in range(-4, 5)
                   if (a, b, c) != (0, 0, 0)]) * l0
    n0 = W(np.linalg.norm(rr, axis=1)).sum()
    i = np.where((X.ravel() == 0) & (Y.ravel() == 0) & (kz == layer))[0][0]

    def grad(x, mode):
        r = x - x[i]
        d = np.linalg.norm(r, axis=1)
        s = (d > 0) & (d < re)
        r, d, pj, w = r[s], d[s], p[s], W(d[s])
        q = {'conservative': pj + p[i], 'minimum': pj - min(p[i], pj.min()),
             'difference': pj - p[i], 'corrected': pj - p[i]}[mode]
        gv = 3 / n0 * ((q * w / d**2)[:, None] * r).sum(0)
        if mode == 'corrected':
            M = 3 / n0 * np.einsum('k,ki,kj->ij', w / d**2, r, r)
            gv = np.linalg.solve(M, gv)
        return gv

    out = {}
    delta = 1e-3 * l0
    for mode in ['conservative', 'minimum', 'difference', 'corrected']:
        xd = pos.copy()
        xd[kz == layer, 0] += delta
        out[mode] = (grad(xd, mode)[0] - grad(pos, mode)[0]) / rho / delta  # K = -dF/d delta
    return out


def wendland_min_eigen(h=1.0, nk=9):
    """Same dynamical matrix for the repulsion of numerics.repulsion_coefficient: pair potential
    phi = W_C2(r, h), support 2h (l0 = 1). Returns the smallest eigenvalue over k (0: stable)."""
    W = lambda r: np.clip(1 - r / (2 * h), 0, None) ** 4 * (2 * r / h + 1)
    d1 = lambda r, e=1e-6: (W(r + e) - W(r - e)) / (2 * e)
    d2 = lambda r, e=1e-4: (W(r + e) - 2 * W(r) + W(r - e)) / e**2
    m = int(np.ceil(2 * h)) + 1
    R = np.array([[a, b, c] for a in range(-m, m + 1) for b in range(-m, m + 1)
                  for c in range(-m, m + 1) if (a, b, c) != (0, 0, 0)], float)
    d = np.linalg.norm(R, axis=1)
    R, d = R[d < 2 * h], d[d < 2 * h]
    Rh = R / d[:, None]
    P = np.einsum('ki,kj->kij', Rh, Rh)
    H = d2(d)[:, None, None] * P + (d1(d) / d)[:, None, None] * (np.eye(3)[None] - P)
    ks = np.linspace(0, np.pi, nk)
    return min(np.linalg.eigvalsh((H * (1 - np.cos(R @ np.array([a, b, c])))[:, None, None]).sum(0))[0]
               for a in ks for b in ks for c in ks)


if __name__ == '__main__':
    for ren in [float(a) for a in sys.argv[1:]] or [2.1]:
        e, k = min_eigen(ren)
        print(f're = {ren} l0: min eigenvalue of D(k) = {e:.3f} P/(rho l0^2) at k/pi = {np.round(k / np.pi, 2)}'
              f'  -> growth rate {np.sqrt(max(-e, 0) * 3.7) / 0.05:.0f} 1/s at P = 3.7 kPa, l0 = 0.05 m')
        print('  floor layer slid in x, frozen hydrostatic p, K [1/s^2]:',
              ', '.join(f'{m} {v:+.0f}' for m, v in layer_slide(ren).items()))
    print(f'Wendland C2 repulsion, h = l0: min eigenvalue {wendland_min_eigen(1.0):+.2e} (>= 0: stable); '
          f'h = 1.2 l0: {wendland_min_eigen(1.2):+.3f}')
