"""Flutter: aeroelastic eigenvalues tracked over speed, and the speed where one goes unstable.

Two methods, one result (:class:`FlutterResult`):

* ``"ss"`` — the eigenvalues of the aeroelastic state matrix (:func:`~wingss.aero.statespace.
  state_matrix`, Theodorsen's C through its rational approximation) at each speed, tracked
  by continuation: each branch is matched to the eigenpair that minimises
  (1 − MAC of the modal part) + |λ − λ_predicted|/|λ_predicted| (linear prediction from the
  two previous speeds), with an assignment over all branches (Hungarian), and the speed step
  halved where the match is ambiguous. Never sorted by frequency.
* ``"pk"`` — the p-k method with the exact C(k) (:func:`~wingss.aero.theodorsen.theodorsen`):
  at each speed each branch iterates p from the quadratic eigenproblem with the
  aerodynamics frozen at k = |ω|·b/U (ω the fixed point Im p, or the secant on Im p(ω) − ω)
  until |Im p − ω| <= 1e-10·max(|p|, 1), the branches of a speed together. Exact at zero
  damping, so its flutter point is that of Theodorsen's theory itself; the state-space
  point differs by the error of the rational approximation (Jones: |ΔC| <= 0.015).

The tracking is :mod:`wingss.aero.branches` (eigenvalues only where they settle the
choice, ``eig`` where not). The flutter point is the lowest speed where a branch's real
part crosses zero from below, refined by :func:`scipy.optimize.brentq` to 1e-7 relative
in speed (p-k: that branch alone iterated inside the bracket).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import matplotlib.pyplot as plt
import numpy as np
from scipy.optimize import brentq

from .._validate import WingssValueError, _show, finite_array, integer_at_least, one_of
from ..dynamics.signals import modal_alpha, mode_count
from ..modal.damping import Damping
from ..modal.modes import Modes
from .branches import _PK, _SS
from .statespace import aero_modal
from .strip import StripAero

__all__ = ["FlutterResult", "flutter", "METHODS"]

#: flutter methods
METHODS = ("ss", "pk")
_RTOL = 1e-7


@dataclass(frozen=True, repr=False)
class FlutterResult:
    """Tracked aeroelastic eigenvalues over speed and the flutter point.

    Parameters
    ----------
    speed : float
        Flutter speed [m/s]; NaN when no branch goes unstable in the range.
    frequency : float
        Flutter frequency [rad/s] (NaN if none).
    mode : int
        The branch that flutters, by the number of the in-vacuo mode it starts from
        (1-based; 0 if none).
    speeds : (n,) ndarray
        Speeds of the tracking [m/s].
    eigenvalues : (n, k) complex ndarray
        Tracked eigenvalue of each branch at each speed [1/s] (the one with Im >= 0).
    method : str
        ``"ss"`` or ``"pk"``.
    shape : (k,) complex ndarray or None
        The flutter mode in modal coordinates (largest component real, 1).
    message : str
        ``"flutter at U = … m/s, ω = … rad/s (mode i)"`` or ``"no flutter below U = … m/s"``.
    modes : Modes or None
        The modes the branches were computed from (for :meth:`shape_dofs`).
    """

    speed: float
    frequency: float
    mode: int
    speeds: np.ndarray
    eigenvalues: np.ndarray
    method: str
    shape: np.ndarray | None
    message: str
    modes: Modes | None = field(default=None, compare=False)

    def __repr__(self) -> str:
        return f"FlutterResult({self.message})"

    @property
    def found(self) -> bool:
        """True when a flutter point was found in the range."""
        return bool(np.isfinite(self.speed))

    @property
    def damping(self) -> np.ndarray:
        """Damping ratio ζ = −Re λ/|λ| of each branch, (n, k) (> 0 stable)."""
        return -self.eigenvalues.real / np.maximum(np.abs(self.eigenvalues), 1e-300)

    @property
    def frequencies(self) -> np.ndarray:
        """Frequency Im λ of each branch [rad/s], (n, k)."""
        return self.eigenvalues.imag

    def shape_dofs(self) -> np.ndarray:
        """The flutter mode over the model's free DOFs (complex, (n_dof,)).

        Raises
        ------
        WingssValueError
            If no flutter was found.
        """
        if self.shape is None or self.modes is None:
            raise WingssValueError(f"Parameter result has no flutter mode ({self.message})")
        return self.modes.phi[:, :self.shape.size] @ self.shape

    def to_pandas(self) -> Any:
        """The V-g and V-f curves as a long DataFrame.

        Returns
        -------
        pandas.DataFrame
            Columns ``speed`` [m/s], ``branch``, ``frequency`` [rad/s], ``damping`` (ζ),
            ``real`` [1/s].
        """
        import pandas as pd

        n, k = self.eigenvalues.shape
        return pd.DataFrame({
            "speed": np.repeat(self.speeds, k), "branch": np.tile(np.arange(1, k + 1), n),
            "frequency": self.frequencies.ravel(), "damping": self.damping.ravel(),
            "real": self.eigenvalues.real.ravel()})

    def plot(self, ax: Sequence[Any] | None = None) -> list[Any]:
        """V-g and V-f diagrams.

        Parameters
        ----------
        ax : pair of matplotlib Axes, optional
            Where to draw damping and frequency (default a new figure with two panels).

        Returns
        -------
        list of Axes
            ``[ax_g, ax_f]``.
        """
        if ax is None:
            _, axes = plt.subplots(2, 1, sharex=True, figsize=(6.4, 6.4))
            ax = list(axes)
        ax_g, ax_f = ax[0], ax[1]
        for i in range(self.eigenvalues.shape[1]):
            ax_g.plot(self.speeds, self.damping[:, i], label=f"branch {i + 1}")
            ax_f.plot(self.speeds, self.frequencies[:, i])
        ax_g.axhline(0.0, color="k", lw=0.8)
        if self.found:
            ax_g.plot([self.speed], [0.0], "ko")
            ax_f.plot([self.speed], [self.frequency], "ko")
        ax_g.set_ylabel("damping ratio ζ")
        ax_f.set_ylabel("frequency ω (rad/s)")
        ax_f.set_xlabel("airspeed U (m/s)")
        ax_g.set_title(self.message)
        # beside the axes: inside, it hides the branches where they cross zero
        ax_g.legend(fontsize="small", loc="upper left", bbox_to_anchor=(1.01, 1.0),
                    borderaxespad=0.0)
        return [ax_g, ax_f]


def _speeds(speeds: Any, n_speeds: int) -> np.ndarray:
    arr = finite_array("speeds", speeds, ndim=1, min_value=0.0)
    if arr.size == 2:
        if not arr[1] > arr[0]:
            raise WingssValueError(
                f"Parameter speeds is {_show(speeds)} but should be (lo, hi) with "
                "0 <= lo < hi, or increasing speeds")
        return np.linspace(arr[0], arr[1], integer_at_least("n_speeds", n_speeds, 3))
    if arr.size < 2 or np.any(np.diff(arr) <= 0):
        raise WingssValueError(
            f"Parameter speeds is {_show(speeds)} but should be (lo, hi) with 0 <= lo < hi, "
            "or increasing speeds")
    return arr


def flutter(
    modes: Modes,
    damping: Damping | None,
    aero: StripAero,
    speeds: Sequence[float] | np.ndarray = (1.0, 300.0),
    *,
    method: str = "ss",
    n_modes: int | None = None,
    n_speeds: int = 100,
) -> FlutterResult:
    """Flutter speed, frequency and mode, with the V-g and V-f curves.

    Parameters
    ----------
    modes : Modes
        Mass-normalised modes of a bending–torsion model (consistent mass).
    damping : Damping or None
        Classical structural damping of the modes; None is undamped.
    aero : StripAero
        The aerodynamics.
    speeds : (lo, hi) or array_like
        Speed range [m/s] (``n_speeds`` equally spaced points) or increasing speeds >= 0.
    method : {"ss", "pk"}
        State-space eigenvalues with the rational C of ``aero`` ("ss"), or the p-k
        method with the exact C(k) ("pk").
    n_modes : int, optional
        Number of modes kept (default all of ``modes``).
    n_speeds : int
        Points of a ``(lo, hi)`` range.

    Returns
    -------
    FlutterResult
        With ``found`` False and ``message`` "no flutter below U = hi m/s" when no branch
        goes unstable in the range.

    Raises
    ------
    WingssValueError
        If the speeds are not a valid range, the method is unknown, or the model cannot
        carry strip aerodynamics (bending only, massless DOFs).
    WingssTypeError
        If an argument has the wrong type.
    """
    method = one_of("method", method, METHODS)
    U = _speeds(speeds, n_speeds)
    k = mode_count(modes, n_modes)
    am = aero_modal(modes, aero, k, modal_alpha(modes, damping, k), root=False)
    solver: _SS | _PK = _SS(am, float(U[-1])) if method == "ss" else _PK(am)
    # start: branch i is the in-vacuo mode i (modal part e_i, λ = iω_i)
    lams, vecs = solver.track([(float(U[0]), 1j * am.omega)], np.eye(k, dtype=complex), U,
                              start=True)
    return _crossing(solver, U, np.array(lams), vecs, method, modes)


def _crossing(solver: _SS | _PK, U: np.ndarray, L: np.ndarray, vecs: list[np.ndarray],
              method: str, modes: Modes) -> FlutterResult:
    re = L.real
    tol = 1e-9 * np.abs(L)
    if np.any(re[0] > tol[0]):
        i = int(np.argmax(re[0]))
        return FlutterResult(np.nan, np.nan, 0, U, L, method, None,
                             f"branch {i + 1} is unstable already at U = {U[0]:.6g} m/s: "
                             "lower the speed range", modes)
    best: tuple[float, int, int] | None = None
    for i in range(L.shape[1]):
        up = np.flatnonzero((re[:-1, i] <= 0) & (re[1:, i] > 0))
        if up.size and (best is None or U[up[0]] < U[best[1]]):
            best = (float(U[up[0]]), int(up[0]), i)
    if best is None:
        return FlutterResult(np.nan, np.nan, 0, U, L, method, None,
                             f"no flutter below U = {U[-1]:.6g} m/s", modes)
    _, j, i = best
    # p-k branches iterate independently: only branch i is followed inside the bracket
    sub: Any = [i] if solver.independent else slice(None)
    at = 0 if solver.independent else i
    hist0 = [(float(U[j - 1]), L[j - 1][sub])] if j > 0 else []
    hist0.append((float(U[j]), L[j][sub]))
    ref_vec = vecs[j][:, sub]
    # the bracket's ends are tracked speeds already
    memo = {float(U[m]): (complex(L[m, i]), vecs[m][:, i]) for m in (j, j + 1)}

    def branch_at(u: float) -> tuple[complex, np.ndarray]:
        if u not in memo:
            lam, V = solver.track(hist0, ref_vec, np.array([u]))
            memo[u] = complex(lam[0][at]), V[0][:, at]
        return memo[u]

    f: Callable[[float], float] = lambda u: branch_at(u)[0].real  # noqa: E731
    lo, hi = float(U[j]), float(U[j + 1])
    Uf = lo if re[j, i] == 0 else brentq(f, lo, hi, xtol=_RTOL * lo, rtol=_RTOL)
    lam_f, vec = branch_at(Uf)
    vec = vec / vec[np.argmax(np.abs(vec))]
    return FlutterResult(float(Uf), float(lam_f.imag), i + 1, U, L, method, vec,
                         f"flutter at U = {Uf:.6g} m/s, ω = {lam_f.imag:.6g} rad/s "
                         f"(branch {i + 1})", modes)
