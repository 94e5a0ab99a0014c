"""The exact FOH recursion of the modes against a reference in extended precision.

Reference: η̈ + α η̇ + ω² η = g(t) with g linear on each step, from rest, advanced step
by step in ``numpy.longdouble`` (eps ~1e-19 on x86-64, 2000 times finer than double):
the state z = [η, η̇, g, ġ] obeys ż = M z with M = [[A, B, 0], [0, 0, 1], [0, 0, 0]]
on a step, so z_{k+1} = e^{Mh} z_k with ġ = (g_{k+1} − g_k)/h; e^{Mh} by its Taylor
series (40 terms of Mh/2^j, norm <= 1/2, then j squarings), all in long double. The
code under test runs in double, in blocks of samples, from φ-functions of the 2×2
modal matrix; each step rounds the transition, the hold terms and the state, so its
error is a few eps per step, and undamped errors do not decay: allowed 4·n·eps.
"""

from __future__ import annotations

import numpy as np
import pytest

from wingss.dynamics.recursion import block_length, modal_recursion, padded_length

LD = np.longdouble
pytestmark = pytest.mark.skipif(np.finfo(LD).eps > 1e-18,
                                reason="needs an extended-precision long double")
EPS = np.finfo(float).eps


def _expm(M: np.ndarray) -> np.ndarray:
    """e^M of a small long-double matrix: Taylor series after scaling, then squaring."""
    norm = np.max(np.sum(np.abs(M), axis=1))
    j = max(0, int(np.ceil(np.log2(float(norm) / 0.5)))) if norm > 0 else 0
    Y = M / LD(2) ** j
    E = np.eye(len(M), dtype=LD)
    term = np.eye(len(M), dtype=LD)
    for n in range(1, 41):
        term = term @ Y / LD(n)
        E = E + term
    for _ in range(j):
        E = E @ E
    return E


def exact(w: float, alpha: float, h: float, g: np.ndarray) -> np.ndarray:
    """[η, η̇, η̈] (3, n) at the samples, in long double."""
    w_, a_, h_ = LD(w), LD(alpha), LD(h)
    M = np.zeros((4, 4), dtype=LD)
    M[0, 1], M[1, 0], M[1, 1], M[1, 2], M[2, 3] = 1, -w_ * w_, -a_, 1, 1
    E = _expm(M * h_)
    gl = g.astype(LD)
    x = np.zeros(2, dtype=LD)
    out = np.zeros((3, len(g)), dtype=LD)
    for k in range(len(g) - 1):
        out[:2, k] = x
        z = np.array([x[0], x[1], gl[k], (gl[k + 1] - gl[k]) / h_], dtype=LD)
        x = (E @ z)[:2]
    out[:2, -1] = x
    out[2] = gl - w_ * w_ * out[0] - a_ * out[1]
    return out


def run(w: float, alpha: float, h: float, g: np.ndarray, L: int | None = None
        ) -> np.ndarray:
    """[η, η̇, η̈] (3, n) from modal_recursion for one mode under b = 1."""
    n = len(g)
    L0, n_p = padded_length(1, n)
    L = L0 if L is None else L
    n_p = -(-n_p // L) * L
    u = np.zeros((1, n_p))
    u[0, :n] = g
    ys = [np.zeros((1, n_p), order="F") for _ in range(3)]
    C = np.ones((1, 1))
    modal_recursion(np.array([w]), np.array([alpha]), h, np.ones((1, 1)), u, L,
                    [(ys[0], C, "displacement"), (ys[1], C, "velocity"),
                     (ys[2], C, "acceleration")])
    return np.vstack([y[0, :n] for y in ys])


XI = [0.0, 0.02, 0.7, 0.99, 1.0, 1.0 + 1e-9, 4.0, 100.0]
WH = [1e-4, 1e-2, 0.5, 3.0]


@pytest.mark.parametrize("xi", XI)
@pytest.mark.parametrize("wh", WH)
def test_recursion_matches_extended_precision_closed_form(xi, wh):
    n = 1500
    w = 3.0
    t = np.arange(n) * (wh / w)
    # smooth on the scale of the mode (a rough input makes the reference's particular
    # solution, ~ slope·α/ω⁴ per step, cancel), with a kink
    g = np.sin(1.3 * w * t + 0.2) + 0.3 * np.cos(0.37 * w * t) + np.abs(t - t[n // 3])
    ref = exact(w, 2 * xi * w, wh / w, g)
    got = run(w, 2 * xi * w, wh / w, g)
    scale = np.max(np.abs(ref), axis=1)
    err = np.max(np.abs(got - ref), axis=1) / scale
    assert np.all(err.astype(float) < 4 * n * EPS), err


@pytest.mark.parametrize("L", [1, 2, 8, 64, 256])
def test_block_length_does_not_change_the_answer(L):
    rng = np.random.default_rng(3)
    g = rng.standard_normal(1000)
    w, alpha, h = 2.0, 0.1, 0.01
    ref = exact(w, alpha, h, g)
    got = run(w, alpha, h, g, L=L)
    err = np.max(np.abs(got - ref), axis=1) / np.max(np.abs(ref), axis=1)
    assert np.all(err.astype(float) < 4 * len(g) * EPS), err


def test_rest_at_the_first_sample_whatever_the_input():
    """The state at t0 is rest even if g(t0) != 0 (a jump is not integrated before t0)."""
    got = run(1.0, 0.1, 0.1, np.ones(50))
    assert got[0, 0] == 0.0 and got[1, 0] == 0.0
    assert got[2, 0] == 1.0


def test_block_length_is_a_bounded_power_of_two():
    for k in (1, 6, 400, 10_000):
        for n in (2, 3, 1000, 10**6):
            L = block_length(k, n)
            assert L & (L - 1) == 0 and 1 <= L <= 256
            assert L < 2 * n
    assert block_length(400, 10**6) == 32
