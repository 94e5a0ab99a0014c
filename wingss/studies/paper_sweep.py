"""Batched paper sweeps: many lumped-mass engine layouts, one stacked eigensolve.

For the many tiny problems of an engine-layout study, :func:`lumped_sweep` and
:func:`paper_sweep` skip the Python loop of :func:`wingss.sweep`: for a lumped-mass
model (massless rotations, so the condensation onto the translations is exact) with
added nodal masses over ``n_cfg`` configurations, they solve all the eigenproblems at
once with one ``numpy.linalg.eigvalsh`` call on an ``(n_cfg, N, N)`` stack, then
Rayleigh or modal damping and the response factor R_d and phase φ of every mode at
the forcing frequency, vectorised. :func:`nodal_engine_mass` turns engine positions
and masses into the added nodal masses.

The paper's wing without its engines is :func:`wingss.paper.model.lumped_paper_model`
of the paper's wing with its engines taken off: the one place the paper's lumping is
written.

pandas is needed for the tables (``pip install "wingss[sweep]"``).
"""

from __future__ import annotations

import functools
from typing import TYPE_CHECKING, Any

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp

from .._limits import LUMPED_SWEEP_BYTES, check_memory
from .._validate import (
    WingssTypeError,
    WingssValueError,
    _show,
    finite_array,
    mode_index,
    one_of,
)
from ..dynamics.sdof import response_factor_closed_form
from ..modal.damping import rayleigh_coefficient_arrays
from ..paper.model import lumped_paper_model, paper_wing
from ..structure.beam import BeamModel
from .sweep import _pandas

if TYPE_CHECKING:  # pragma: no cover
    import pandas as pd

__all__ = ["lumped_sweep", "paper_sweep", "nodal_engine_mass"]

#: bytes of matrices per stacked eigensolve
_CHUNK = 4_000_000


def _lumped_masses(model: BeamModel) -> np.ndarray:
    """The translational masses of a lumped model (diagonal M, massless rotations), (N,)."""
    if not isinstance(model, BeamModel):
        raise WingssTypeError(f"Parameter model is {_show(model)} but should be a wingss.BeamModel")
    M = np.asarray(model.M.toarray() if sp.issparse(model.M) else model.M)
    d = np.diag(M)
    if np.any(M - np.diag(d)) or np.any(d[model.theta_index]):
        raise WingssValueError(
            f"Parameter model has a {model.mass!r} mass matrix that is not diagonal with "
            "massless rotations but should be (a lumped-mass model without rotary inertia)"
        )
    return d[model.v_index].copy()


def _per_config(name: str, value: Any, n_cfg: int, n_modes: int | None = None) -> np.ndarray:
    """A scalar, (n_cfg,) or, with n_modes, (n_cfg, n_modes) array of values >= 0."""
    arr = finite_array(name, value, min_value=0.0)
    shapes = [(), (n_cfg,)] + ([(n_cfg, n_modes)] if n_modes else [])
    if arr.shape not in shapes:
        raise WingssValueError(
            f"Parameter {name} has shape {arr.shape} but should be one of "
            f"{', '.join(str(s) for s in shapes)} (a value, one per configuration"
            f"{', or one per configuration and mode' if n_modes else ''})"
        )
    return arr


def lumped_sweep(
    model: BeamModel,
    engine_mass: Any,
    *,
    xi: Any = 0.02,
    omega: Any = 1.0,
    damping: str = "rayleigh",
    anchor_modes: tuple[int, int] = (1, 2),
) -> pd.DataFrame:
    """Modes, damping and R_d of a lumped-mass wing over many nodal-mass layouts at once.

    For each configuration c the translational masses are ``m_c = m_model + engine_mass[c]``
    and the condensed stiffness K̂ is the model's (exact: the rotations are massless).
    All eigenproblems are solved in one call of ``numpy.linalg.eigvalsh`` on the stack
    ``S_c K̂⁻¹ S_c`` with ``S_c = diag(√m_c)`` — the flexibility form of
    ``S⁻¹ K̂ S⁻¹``, whose eigenvalues are 1/ω² (the lowest frequencies best
    conditioned, as in :func:`wingss.modes`) and which stays exact when a node has no
    mass (that mode is absent: its columns are NaN, as :func:`wingss.modes` returns one
    mode per DOF with mass). The stack takes 8·n_cfg·N² bytes: meant for small N (the
    paper's N = 4: 10,000 layouts in about 4 MiB and a few tens of ms).

    Then α_i = α0 + α1 ω_i² (Rayleigh, α0, α1 from the anchor modes' ω with ratio ξ)
    or 2 ξ_i ω_i (modal), and with r = ω/ω_i

        R_d,i = 1 / sqrt((1 − r²)² + (α_i r/ω_i)²),   φ_i = atan2(α_i r/ω_i, 1 − r²).

    Parameters
    ----------
    model : BeamModel
        A lumped-mass model: M diagonal with massless rotations (``paper_model()``, or
        ``discretize(wing, n, mass="lumped")`` without rotary inertias); N free nodes.
    engine_mass : (n_cfg, N) or (N,) array_like
        Masses added at the free nodes 1..N (x[1..N]) per configuration, >= 0. See
        :func:`nodal_engine_mass` to build them from engine positions and masses.
    xi : float, (n_cfg,) or, for modal damping, (n_cfg, N) array_like
        Damping ratio (>= 0): of both anchor modes (Rayleigh) or of every mode (modal).
    omega : float or (n_cfg,) array_like
        Forcing frequency ω >= 0 (rad per unit time).
    damping : {"rayleigh", "modal"}
        Rayleigh damping anchored at ``anchor_modes``, or general orthogonal damping.
    anchor_modes : (int, int)
        Distinct 1-based modes fixing α0 and α1 (Rayleigh only).

    Returns
    -------
    pandas.DataFrame
        One row per configuration: ``engine_mass1..N``, ``xi`` (or ``xi1..N``),
        ``omega``, then ``omega1..N`` (natural frequencies, ascending), ``Rd1..N`` and
        ``phi_deg1..N`` (phase lag in [0, 180] degrees; 90 at undamped resonance,
        where R_d = inf).

    Raises
    ------
    WingssTypeError
        If ``model`` is not a BeamModel.
    WingssValueError
        If ``model`` is not lumped, an array has the wrong shape or a negative or
        non-finite value, ``damping`` is unknown, or (naming the first such
        configuration) a configuration has too few massive nodes for the anchor modes
        or equal anchor frequencies.
    ModuleNotFoundError
        If pandas is not installed.

    Examples
    --------
    >>> import wingss
    >>> t = wingss.lumped_sweep(wingss.paper_model(), [[0.0, 0.0, 0.0, 0.0]], xi=0.02)
    >>> round(float(t.omega1[0]), 3)
    3.415
    """
    return _sweep(_lumped_masses(model), _flexibility(model), engine_mass, xi, omega, damping,
                  anchor_modes)


def _sweep(base: np.ndarray, F: np.ndarray, engine_mass: Any, xi: Any, omega: Any,
           damping: str, anchor_modes: tuple[int, int]) -> pd.DataFrame:
    """:func:`lumped_sweep` given the base masses (N,) and the flexibility K̂⁻¹ (N, N)."""
    N = base.size
    added = finite_array("engine_mass", engine_mass, min_value=0.0)
    if added.ndim == 1:
        added = added[None, :]
    if added.ndim != 2 or added.shape[1] != N:
        raise WingssValueError(
            f"Parameter engine_mass has shape {added.shape} but should be (n_cfg, {N}) "
            f"(one added mass per free node)"
        )
    n_cfg = added.shape[0]
    c2, c1, c0 = LUMPED_SWEEP_BYTES
    check_memory("engine_mass", n_cfg, n_cfg * (c2 * N**2 + c1 * N + c0),
                 "sweep fewer configurations at a time (chunks of engine_mass)",
                 subject=f"Parameter engine_mass, of {n_cfg:,} configurations,")
    damping = one_of("damping", damping, ("rayleigh", "modal"))
    ratios = _per_config("xi", xi, n_cfg, N if damping == "modal" else None)
    forcing = _per_config("omega", omega, n_cfg)
    masses = base[None, :] + added
    w = _stacked_frequencies(F, masses)
    n_modes = np.sum(masses > 0.0, axis=1)

    if damping == "rayleigh":
        if len(anchor_modes) != 2:
            raise WingssValueError(
                f"Parameter anchor_modes is {anchor_modes!r} but should be two mode numbers")
        i, j = (mode_index("anchor_modes", a, N) for a in anchor_modes)
        few = np.flatnonzero(n_modes < max(i, j))
        if few.size:
            c = int(few[0])
            raise WingssValueError(
                f"Parameter engine_mass row {c} gives {int(n_modes[c])} node(s) with mass, "
                f"too few for anchor_modes {anchor_modes!r}")
        wi, wj = w[:, i - 1], w[:, j - 1]
        same = np.flatnonzero((i == j) | (np.abs(wi - wj) <= 1e-12 * np.abs(wj)))
        if same.size:
            raise WingssValueError(
                f"Parameter anchor_modes is {anchor_modes!r} but should name two distinct "
                f"modes with distinct frequencies (configuration {int(same[0])})")
        xi_c = np.broadcast_to(ratios, (n_cfg,))
        a0, a1 = rayleigh_coefficient_arrays(wi, wj, xi_c, xi_c)
        alpha = a0[:, None] + a1[:, None] * w**2
    else:
        xi_m = ratios[:, None] if ratios.ndim == 1 else ratios  # () and (n_cfg, N) broadcast
        alpha = 2.0 * xi_m * w
    r = np.broadcast_to(forcing, (n_cfg,))[:, None] / w
    # a massless node's "mode" (ω = inf) has no response factor: NaN in the table
    real = np.isfinite(w)
    if np.all(real):
        Rd, phi = response_factor_closed_form(r, alpha_over_omega=alpha / w)
    else:
        Rd, phi = np.full(w.shape, np.nan), np.full(w.shape, np.nan)
        Rd[real], phi[real] = response_factor_closed_form(r[real],
                                                          alpha_over_omega=(alpha / w)[real])

    pandas = _pandas()
    nodes = range(1, N + 1)
    xi_cols = ([f"xi{k}" for k in nodes], ratios) if ratios.ndim == 2 else (
        ["xi"], np.broadcast_to(ratios, (n_cfg,))[:, None])
    names = ([f"engine_mass{k}" for k in nodes] + xi_cols[0] + ["omega"]
             + [f"{q}{k}" for q in ("omega", "Rd", "phi_deg") for k in nodes])
    # one float block, column-major as pandas keeps it (taken without a copy)
    parts = [added, xi_cols[1], np.broadcast_to(forcing, (n_cfg,))[:, None], w, Rd, phi]
    table = np.empty((len(names), n_cfg)).T
    col = 0
    for part in parts:
        table[:, col:col + part.shape[1]] = part
        col += part.shape[1]
    return pandas.DataFrame(table, columns=names, copy=False)


def _flexibility(model: BeamModel) -> np.ndarray:
    """The condensed flexibility K̂⁻¹ of a model, symmetric, (N, N)."""
    if sp.issparse(model.K) or sp.issparse(model.M):
        model = model.dense()
    _, K_hat = model.condensed()
    F = sla.inv(K_hat)
    return 0.5 * (F + F.T)


def _stacked_frequencies(F: np.ndarray, masses: np.ndarray) -> np.ndarray:
    """Natural frequencies (n_cfg, N) of K̂ = F⁻¹ with diagonal masses (n_cfg, N); NaN if
    absent."""
    s = np.sqrt(masses)
    mu = np.empty(masses.shape)
    step = max(1, _CHUNK // (8 * masses.shape[1] ** 2))
    for lo in range(0, len(s), step):  # stacks of ~4 MB: in cache, no fresh pages
        c = s[lo:lo + step]
        mu[lo:lo + step] = np.linalg.eigvalsh(c[:, :, None] * F[None, :, :] * c[:, None, :])
    mu = mu[:, ::-1]
    if np.all(masses > 0.0):
        return 1.0 / np.sqrt(mu)
    n_modes = np.sum(masses > 0.0, axis=1)
    present = np.arange(masses.shape[1])[None, :] < n_modes[:, None]
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(present, 1.0 / np.sqrt(np.where(present, mu, 1.0)), np.nan)


def _paper_bare_model() -> BeamModel:
    """The paper's model without its engines: the wing's own lumps at L/2 and L."""
    return lumped_paper_model(paper_wing().with_engines(()))


@functools.lru_cache(maxsize=1)
def _paper_bare() -> tuple[np.ndarray, np.ndarray]:
    """Base masses (4,) and flexibility K̂⁻¹ (4, 4) of :func:`_paper_bare_model`, built
    once (read-only): the model and its condensation were ~1 ms of every sweep."""
    model = _paper_bare_model()
    base, F = _lumped_masses(model), _flexibility(model)
    base.setflags(write=False)
    F.setflags(write=False)
    return base, F


def paper_sweep(
    engine_mass: Any,
    *,
    xi: Any = 0.02,
    omega: Any = 1.0,
    damping: str = "rayleigh",
    anchor_modes: tuple[int, int] = (1, 2),
) -> pd.DataFrame:
    """:func:`lumped_sweep` on the paper's 4-element wing with the engines as given.

    The engines of the paper sit on nodes, so a layout is a distribution of engine
    mass over the four free nodes x = L/4, L/2, 3L/4, L, added on top of the wing's
    own lumps m/16 at L/2 and m/32 at L (L = EI = m = 1). The paper's layout is
    ``[1.0, 0.0, 0.5, 0.0]`` (its M = diag(8, 0.5, 4, 0.25)/8).

    Parameters
    ----------
    engine_mass : (n_cfg, 4) or (4,) array_like
        Engine mass at nodes 1..4 per configuration, >= 0.
    xi, omega, damping, anchor_modes
        As in :func:`lumped_sweep`.

    Returns
    -------
    pandas.DataFrame
        As :func:`lumped_sweep`: ``engine_mass1..4``, ``xi``, ``omega``,
        ``omega1..4``, ``Rd1..4``, ``phi_deg1..4``.

    Raises
    ------
    WingssValueError
        As :func:`lumped_sweep` (a layout without mass at the inner nodes has fewer
        modes: ``omega4`` etc. are then NaN).

    Examples
    --------
    >>> import wingss
    >>> t = wingss.paper_sweep([[1.0, 0.0, 0.5, 0.0], [0.0, 0.0, 1.5, 0.0]], omega=3.0)
    >>> [round(float(v), 3) for v in t.loc[0, ["omega1", "omega2", "omega3", "omega4"]]]
    [3.415, 20.554, 51.837, 131.673]
    """
    return _sweep(*_paper_bare(), engine_mass, xi, omega, damping, anchor_modes)


def nodal_engine_mass(model: BeamModel, engine_x: Any, engine_mass: Any) -> np.ndarray:
    """Engine layouts (positions and masses) as added masses at the model's free nodes.

    Parameters
    ----------
    model : BeamModel
        The mesh; every engine must sit on one of its free nodes (within 1e-9·L).
    engine_x : (n_cfg, n_engines) array_like
        Engine positions per configuration.
    engine_mass : (n_engines,) or (n_cfg, n_engines) array_like
        Engine masses, >= 0.

    Returns
    -------
    (n_cfg, N) ndarray
        The mass added at nodes 1..N; engines on the same node add up. For
        :func:`lumped_sweep` / :func:`paper_sweep`.

    Raises
    ------
    WingssValueError
        If a position is not a free node, a mass is negative, or the shapes differ.
    """
    if not isinstance(model, BeamModel):
        raise WingssTypeError(f"Parameter model is {_show(model)} but should be a wingss.BeamModel")
    x = finite_array("engine_x", engine_x, ndim=2)
    m = finite_array("engine_mass", engine_mass, min_value=0.0)
    try:
        m = np.broadcast_to(m, x.shape)
    except ValueError:
        raise WingssValueError(
            f"Parameter engine_mass has shape {m.shape} but should be ({x.shape[1]},) or "
            f"{x.shape}, like engine_x") from None
    nodes = model.x[1:]
    idx = np.argmin(np.abs(x[..., None] - nodes), axis=-1)
    off = np.abs(nodes[idx] - x) > 1e-9 * model.length
    if np.any(off):
        c, e = (int(v[0]) for v in np.nonzero(off))
        raise WingssValueError(
            f"Parameter engine_x[{c}, {e}] is {float(x[c, e])!r} but should be the position "
            f"of a free node of the mesh ({', '.join(f'{v:g}' for v in nodes)})")
    out = np.zeros((x.shape[0], nodes.size))
    np.add.at(out, (np.arange(x.shape[0])[:, None], idx), m)
    return out
