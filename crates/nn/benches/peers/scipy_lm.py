#!/usr/bin/env python3
"""Peer timing for the LM iteration benchmark: scipy's MINPACK
Levenberg-Marquardt (`least_squares(method="lm")`, i.e. lmder with an analytic Jacobian) on
the same problem size as `cargo bench -p mrdamp-nn --bench lm`: a 12-18-18-1 tanh MLP
(595 weights) fitted series-parallel to N samples.

The data are smooth synthetic signals (the timing does not depend on their content). The
Jacobian is computed in vectorised numpy (not the bottleneck); MINPACK then does a dense QR
of the N x 595 Jacobian per iteration, which is what the ratio measures.

Not part of CI. Usage:  python3 scipy_lm.py [N] [iterations]
(needs numpy + scipy:  pip install numpy scipy)
"""
import sys
import time

import numpy as np
from scipy.optimize import least_squares

N = int(sys.argv[1]) if len(sys.argv) > 1 else 50_000
ITERS = int(sys.argv[2]) if len(sys.argv) > 2 else 3
R, H = 12, 18
rng = np.random.default_rng(1)
t = np.arange(N) * 1e-3
P = np.stack([np.sin(2 * np.pi * (0.3 + 0.2 * i) * t + i) for i in range(R)], axis=1)
y = np.tanh(P @ rng.normal(size=R) * 0.3) + 0.1 * np.sin(7 * t)

sizes = [(H, R), (H, H), (1, H)]
nw = sum(o * (i + 1) for o, i in sizes)
assert nw == 595


def unpack(w):
    out, k = [], 0
    for o, i in sizes:
        W = w[k:k + o * i].reshape(o, i)
        k += o * i
        b = w[k:k + o]
        k += o
        out.append((W, b))
    return out


def forward(w):
    (W1, b1), (W2, b2), (W3, b3) = unpack(w)
    a1 = np.tanh(P @ W1.T + b1)
    a2 = np.tanh(a1 @ W2.T + b2)
    return a1, a2, (a2 @ W3.T + b3)[:, 0]


def resid(w):
    return forward(w)[2] - y


def jac(w):
    (W1, b1), (W2, b2), (W3, b3) = unpack(w)
    a1, a2, _ = forward(w)
    d3 = np.ones(N)
    d2 = (d3[:, None] * W3[0][None, :]) * (1 - a2 ** 2)
    d1 = (d2 @ W2) * (1 - a1 ** 2)
    cols = [
        (d1[:, :, None] * P[:, None, :]).reshape(N, -1), d1,
        (d2[:, :, None] * a1[:, None, :]).reshape(N, -1), d2,
        (d3[:, None] * a2), d3[:, None],
    ]
    return np.concatenate(cols, axis=1)


w0 = rng.uniform(-0.5, 0.5, nw)
t0 = time.perf_counter()
r = least_squares(resid, w0, jac=jac, method="lm", max_nfev=ITERS + 1)
dt = time.perf_counter() - t0
print(f"N={N} weights={nw} njev={r.njev} nfev={r.nfev} total={dt:.2f} s "
      f"per_iteration={dt / max(r.njev, 1):.2f} s")
