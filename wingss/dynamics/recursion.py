"""The exact first-order-hold recursion of damped modes, run in blocks of samples by BLAS.

Each mode η̈ + α η̇ + ω² η = f(t), with f linear between samples spaced h, is advanced
exactly in the scaled state x = [ω η, η̇]:

    x_{k+1} = Φ x_k + G0 f_k + G1 f_{k+1},   Φ = e^{Xh},  X = [[0, ω], [−ω, −α]],

G0 = h(φ1 − φ2)(Xh) e2, G1 = h φ2(Xh) e2 (φ1(z) = (e^z − 1)/z, φ2(z) = (e^z − 1 − z)/z²),
from a Taylor series of the scaled 2×2 matrix and doubling, with Φ − I carried rather
than Φ so that slow modes keep their relative accuracy. This holds for underdamped,
critically damped and overdamped modes alike, where closed forms of the hold terms
cancel (relative error ~ eps/(ωh)²), and in real arithmetic, where the second-order
transfer-function form of the same recursion loses ~ eps/(ωh)² (measured 3e-10 at
ωh = 1e-3).

The samples are cut into blocks of L. Inside a block the response is the free response
from the block's first state plus a lower-triangular Toeplitz matrix of the mode's
impulse response times the block's forces: one batched matrix product per mode and
block size (BLAS), with no loop over samples. Only the L-step recursion of the block
states x_{jL} runs as a loop over blocks (all modes at once). The error is that of the
recursion, ~ eps per step relative to the state, and does not grow with L.
"""

from __future__ import annotations

from collections.abc import Sequence
from math import factorial, log2, sqrt

import numpy as np
from numpy.lib.stride_tricks import sliding_window_view
from scipy.linalg.blas import dgemm

__all__ = ["phi_functions", "block_length", "padded_length", "modal_recursion", "gemm_add",
           "TAYLOR", "CHUNK"]

#: Taylor terms of φ2 for a scaled matrix of norm <= 1/2 (remainder < 1e-17)
TAYLOR = 14
#: the loop over blocks costs about as much per block as this many mode × L² products
_LOOP_BALANCE = 4e5
#: the largest block (Toeplitz products grow with L per sample)
_MAX_BLOCK = 256
#: bytes of modal signals per chunk of work (kept in cache)
CHUNK = 4_000_000


def phi_functions(w: np.ndarray, alpha: np.ndarray, h: float
                  ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Exact FOH discretisation of the modes in scaled coordinates [ω η, η̇].

    Parameters
    ----------
    w, alpha : (k,) ndarray
        Natural frequencies ω_i > 0 (rad/time) and damping coefficients α_i = 2 ξ_i ω_i.
    h : float
        Time step (> 0).

    Returns
    -------
    F : (k, 2, 2) ndarray
        e^{Xh} − I.
    g0, g1 : (k, 2) ndarray
        The weights of f_k and f_{k+1} in x_{k+1}: h (φ1 − φ2)(Xh) e2 and h φ2(Xh) e2.

    Notes
    -----
    Taylor series of Xh/2^s (norm <= 1/2) and s doublings e^{2Y} − I = F(2I + F),
    φ1(2Y) = φ1 + Fφ1/2, φ2(2Y) = (2φ2 + Fφ2 + φ1)/4.
    """
    k = len(w)
    X = np.zeros((k, 2, 2))
    X[:, 0, 1], X[:, 1, 0], X[:, 1, 1] = w * h, -w * h, -alpha * h
    norm = (w + np.abs(alpha)) * h
    s = np.ceil(np.log2(np.maximum(norm, 1e-300) / 0.5))
    s = np.maximum(s, 0).astype(int)
    Y = X / np.ldexp(1.0, s)[:, None, None]
    eye = np.eye(2)
    P2 = np.broadcast_to(eye / factorial(TAYLOR + 2), (k, 2, 2))
    for j in range(TAYLOR - 1, -1, -1):
        P2 = eye / factorial(j + 2) + Y @ P2
    P1 = eye + Y @ P2
    F = Y @ P1
    p1, p2 = P1[:, :, 1].copy(), P2[:, :, 1].copy()
    for it in range(int(s.max(initial=0))):
        m = s > it
        Fm, p1m, p2m = F[m], p1[m], p2[m]
        p2[m] = 0.25 * (2.0 * p2m + np.einsum("kij,kj->ki", Fm, p2m) + p1m)
        p1[m] = p1m + 0.5 * np.einsum("kij,kj->ki", Fm, p1m)
        F[m] = 2.0 * Fm + Fm @ Fm
    return F, h * (p1 - p2), h * p2


def block_length(n_modes: int, n_t: int) -> int:
    """Samples per block L (a power of two): about sqrt(4e5 / n_modes), 1 … 256, and
    no longer than the signal needs.

    The loop over blocks costs ~10 µs a block whatever the number of modes; the
    Toeplitz products ~ n_modes · L² flops: L balances the two.
    """
    best = 2 ** round(log2(sqrt(_LOOP_BALANCE / max(n_modes, 1))))
    return int(max(1, min(best, _MAX_BLOCK, 2 ** int(np.ceil(log2(max(n_t, 1)))))))


def _weights(F: np.ndarray, g0: np.ndarray, g1: np.ndarray, L: int
             ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Φ^m (k, L, 2, 2) for m < L, Φ^L − I (k, 2, 2), and the impulse responses
    Φ^m g0, Φ^m g1 (k, L, 2), m < L."""
    k = len(F)
    D = np.empty((k, L + 1, 2, 2))  # Φ^m − I
    D[:, 0] = 0.0
    for m in range(L):
        D[:, m + 1] = D[:, m] + F + F @ D[:, m]
    powers = D[:, :L] + np.eye(2)
    return (powers, D[:, L], np.einsum("kmij,kj->kmi", powers, g0),
            np.einsum("kmij,kj->kmi", powers, g1))


def _block_matrices(w: np.ndarray, alpha: np.ndarray, powers: np.ndarray, P: np.ndarray,
                    R: np.ndarray, kinds: Sequence[str]) -> list[np.ndarray]:
    """(k, L + 2, L) each: rows 0..L−1 map a block's forces, rows L, L+1 its first
    state, to the modal displacements η (``"displacement"``), velocities η̇
    (``"velocity"``) or accelerations η̈ = f − ω² η − α η̇ (``"acceleration"``) inside
    it (transposed lower-triangular Toeplitz matrices of the impulse responses)."""
    k, L = P.shape[:2]
    rows = []
    for row in (0, 1):  # x_{jL+m}[row]; f_{jL+l} enters it through g0 after m−1−l steps
        v = np.zeros((k, 2 * L - 1))  # and through g1 after m−l steps (l >= 1)
        v[:, L - 1:] = R[:, :, row]
        v[:, L:] += P[:, :-1, row]
        M = np.empty((k, L + 2, L))
        # M[l, m] = v[L − 1 + m − l], zero for m < l: a Toeplitz window of v
        M[:, :L] = sliding_window_view(v, L, axis=1)[:, ::-1]
        M[:, 0, 1:] = P[:, :-1, row]  # f_{jL} enters through g1 in the block before
        M[:, 0, 0] = 0.0
        M[:, L:, :] = powers[:, :, row, :].transpose(0, 2, 1)
        rows.append(M)
    out = []
    for kind in kinds:
        if kind == "displacement":  # η = x0/ω
            with np.errstate(divide="ignore"):
                out.append(rows[0] / w[:, None, None])
        elif kind == "velocity":
            out.append(rows[1])
        else:  # η̈ = f − ω x0 − α x1
            M = -w[:, None, None] * rows[0] - alpha[:, None, None] * rows[1]
            M[:, np.arange(L), np.arange(L)] += 1.0
            out.append(M)
    return out


def _chunks(k: int, nb: int, L: int) -> tuple[int, int]:
    """Blocks per chunk of work and number of chunks: ~4 MB of (modes × samples) each."""
    most = max(1, CHUNK // (8 * max(k, 1) * (L + 2)))
    n = -(-nb // most)
    return -(-nb // n), n


def padded_length(n_modes: int, n_t: int) -> tuple[int, int]:
    """Block length L and padded sample count (whole chunks of whole blocks) >= n_t."""
    L = block_length(n_modes, n_t)
    nb = -(-n_t // L)
    per, n = _chunks(n_modes, nb, L)
    return L, per * n * L


def modal_recursion(w: np.ndarray, alpha: np.ndarray, h: float, b: np.ndarray,
                    u: np.ndarray, L: int,
                    targets: Sequence[tuple[np.ndarray, np.ndarray, str]]) -> None:
    """Accumulate outputs of the modes from rest under the FOH modal forces f = b u.

    The modal signals are never held for all samples: the block states come first
    (one loop over blocks, all modes at once), then the signals chunk by chunk of
    ~4 MB go straight into the outputs.

    Parameters
    ----------
    w, alpha : (k,) ndarray
        Natural frequencies (> 0) and damping coefficients of the modes.
    h : float
        Time step (> 0).
    b : (k, n_in) ndarray
        Modal forces per unit input.
    u : (n_in, n_p) ndarray
        Input samples, zero-padded to ``n_p`` of :func:`padded_length` (zero input past
        the end changes nothing before it).
    L : int
        Block length of :func:`padded_length`.
    targets : sequence of (y, C, kind)
        y (n_out, n_p) Fortran-ordered float array, incremented in place by C @ s with
        C (n_out, k) and s (k, n_p) the modal ``"displacement"``, ``"velocity"`` or
        ``"acceleration"`` signals.
    """
    k, n_in = b.shape
    targets = [tg for tg in targets if tg[1].size]
    if not (targets and k):
        return
    nb = u.shape[1] // L
    per, n_chunks = _chunks(k, nb, L)
    F, g0, g1 = phi_functions(w, alpha, h)
    powers, FL, P, R = _weights(F, g0, g1, L)
    blocks = u.reshape(n_in, nb, L)
    buf = np.empty((k, per, L + 2))  # [forces of each block | its first state]
    f = buf[:, :, :L]

    def forces(c: int) -> None:
        sl = blocks[:, c * per:(c + 1) * per]
        if n_in == 1:
            np.multiply(b[:, :, None], sl, out=f)
        else:
            f[...] = np.tensordot(b, sl, axes=(1, 0))

    # e_j: what block j's forces add to the state at the next block's start
    last = P[:, ::-1].copy()  # f_{jL+l} through g0 after L−1−l steps
    last[:, 1:] += R[:, :0:-1]  # and through g1 after L−l steps (l >= 1)
    if n_in == 1:  # e_i = b_i (U @ last_i), one product for all modes
        e = (blocks[0] @ last.transpose(1, 0, 2).reshape(L, 2 * k)).reshape(nb, k, 2)
        e *= b[:, 0, None]
        e = e.transpose(1, 0, 2)
        e[:, :-1] += blocks[0, 1:, :1] * (b * g1)[:, None, :]  # f_{(j+1)L} through g1
    else:
        e = np.empty((k, nb, 2))
        for c in range(n_chunks):
            forces(c)
            np.matmul(f, last, out=e[:, c * per:(c + 1) * per])
            if c:  # the last block of the chunk before
                e[:, c * per - 1] += f[:, 0, :1] * g1
            e[:, c * per:(c + 1) * per - 1] += f[:, 1:, :1] * g1[:, None, :]
    states = _block_states(FL, e)
    mats = _block_matrices(w, alpha, powers, P, R, [kind for _, _, kind in targets])
    Cs = [np.ascontiguousarray(C) for _, C, _ in targets]
    sig = np.empty((k, per, L))
    for c in range(n_chunks):
        forces(c)
        buf[:, :, L:] = states[:, c * per:(c + 1) * per]
        cols = slice(c * per * L, (c + 1) * per * L)
        for (y, _, _), C, M in zip(targets, Cs, mats, strict=True):
            np.matmul(buf, M, out=sig)
            gemm_add(y[:, cols], C, sig.reshape(k, per * L))


def gemm_add(y: np.ndarray, a: np.ndarray, b: np.ndarray) -> None:
    """y += a @ b in place (y (m, n) float, a (m, k), b (k, n)).

    By BLAS dgemm without a temporary when y is Fortran-contiguous (a C-contiguous a or b
    passed transposed, not copied), else by numpy.
    """
    if not (y.size and a.size):
        return
    if not y.flags.f_contiguous:
        y += a @ b
        return
    ta = bool(a.flags.c_contiguous and not a.flags.f_contiguous)
    tb = bool(b.flags.c_contiguous and not b.flags.f_contiguous)
    r = dgemm(1.0, a.T if ta else a, b.T if tb else b, beta=1.0, c=y, overwrite_c=True,
              trans_a=ta, trans_b=tb)
    if not np.may_share_memory(r, y):  # BLAS made a copy after all
        y[...] = r


def _block_states(FL: np.ndarray, e: np.ndarray) -> np.ndarray:
    """States (k, nb, 2) at the block starts from rest: x_{j+1} = x_j + (Φ^L − I) x_j + e_j."""
    k, nb = e.shape[:2]
    S = np.zeros((2, nb, k))
    e0, e1 = np.ascontiguousarray(e[:, :, 0].T), np.ascontiguousarray(e[:, :, 1].T)
    a00, a01, a10, a11 = FL[:, 0, 0], FL[:, 0, 1], FL[:, 1, 0], FL[:, 1, 1]
    s0, s1 = S[0, 0], S[1, 0]
    for j in range(nb - 1):
        s0, s1 = (s0 + (a00 * s0 + a01 * s1 + e0[j]),
                  s1 + (a10 * s0 + a11 * s1 + e1[j]))
        S[0, j + 1], S[1, j + 1] = s0, s1
    return S.transpose(2, 1, 0)
