"""Choosing a mesh: convergence by Richardson extrapolation.

Consistent-mass Hermite elements converge in frequency like h⁴ (lumped mass like h²),
from above for consistent mass; a wing that twists converges like h² for either (the
linear twist and the bending–torsion coupling, :mod:`wingss.structure.torsion`).
:func:`auto_mesh` picks the smallest mesh that meets a tolerance; :func:`discretize` is
the public entry point that answers both ``discretize(wing, n_elements)`` and
``discretize(wing, tol=...)``.
"""

from __future__ import annotations

import dataclasses
from typing import cast

import numpy as np

from .._limits import SPARSE_EIGEN_SECONDS, WingssLimitError, check_time, guard_memory
from .._validate import WingssTypeError, WingssValueError, _show, integer_at_least, one_of, positive
from ..structure.beam import MASS_SCHEMES, BeamModel
from ..structure.beam import discretize as discretize_mesh
from ..structure.roundoff import convergence_order, round_off_estimate
from ..structure.wing import Wing
from .modes import modes

__all__ = ["auto_mesh", "discretize", "MAX_ELEMENTS"]

MAX_ELEMENTS = 20000


@guard_memory
def discretize(
    wing: Wing,
    n_elements: int | str | None = None,
    mass: str = "consistent",
    *,
    tol: float | None = None,
    n_modes: int = 4,
    sparse: bool | None = None,
) -> BeamModel:
    """Finite-element model of a wing with cubic Hermite beam elements.

    Parameters
    ----------
    wing : Wing
        The wing, clamped at x = 0.
    n_elements : int, "auto" or None
        Number of elements (>= 1). Engines not on a node of the uniform mesh get one:
        see :func:`mesh_nodes` for how the elements are then placed. ``"auto"`` or
        None chooses the smallest mesh whose first ``n_modes`` frequencies have
        converged to ``tol`` (see :func:`auto_mesh`; what it chose and
        why is in the model's ``info``).
    mass : {"consistent", "lumped"}
        Consistent mass (∫ m N Nᵀ dx), or lumped translational masses with massless
        rotations. Engine masses and rotary inertias are added at their nodes.
    tol : float, optional
        Relative accuracy of the automatic mesh, in (0, 1); default 1e-8.
    n_modes : int
        Number of frequencies the automatic mesh must converge.
    sparse : bool, optional
        Store M and K as scipy.sparse CSR arrays; default: above
        :data:`~wingss.structure.beam.SPARSE_DOFS` = 400 DOFs (200 elements).

    Returns
    -------
    BeamModel
        M and K over the free DOFs ``[v1, θ1, …, vN, θN]``, and the factor G of K.

    Raises
    ------
    WingssTypeError
        If ``wing`` is not a :class:`Wing` or ``n_elements`` not an integer.
    WingssValueError
        If ``n_elements`` < 1, ``mass`` is not a known scheme or ``tol`` not in (0, 1).
    WingssLimitError
        If the mesh (or the automatic mesh's first solves) needs more memory or time
        than this machine's limit (:mod:`wingss._limits`).

    Warns
    -----
    WingssWarning
        When the mesh is so fine that round-off in the lowest frequency exceeds the
        discretisation error; the warning names the mesh that would be best.

    Examples
    --------
    >>> import wingss
    >>> fe = wingss.discretize(wingss.Wing(1.0, 1.0, 1.0), 10)
    >>> fe.M.shape
    (20, 20)
    """
    if n_elements is None or n_elements == "auto":
        if not isinstance(wing, Wing):
            raise WingssTypeError(f"Parameter wing is {_show(wing)} but should be a wingss.Wing")
        mass = one_of("mass", mass, MASS_SCHEMES)
        return auto_mesh(wing, tol=1e-8 if tol is None else tol, n_modes=n_modes, mass=mass)
    return discretize_mesh(wing, cast(int, n_elements), mass, sparse=sparse)


def auto_mesh(wing: Wing, tol: float = 1e-8, n_modes: int = 4, mass: str = "consistent"
              ) -> BeamModel:
    """The smallest uniform-ish mesh whose first ``n_modes`` frequencies meet ``tol``.

    Starting from 4 elements per mode, the mesh is doubled until the Richardson
    estimate of the error of the finer mesh, ``|ω_h − ω_2h| / (2^p − 1)`` with p = 4
    (consistent) or 2 (lumped; either, for a wing that twists), is below ``tol`` for
    every one of the modes; the mesh size is then reduced to the smallest N predicted
    by the h^p law (with a margin of 1.25) and checked once more. The result's ``info`` records the
    meshes tried, the estimated errors and the round-off estimate.

    Parameters
    ----------
    wing : Wing
        The wing.
    tol : float
        Relative accuracy wanted on each of the first ``n_modes`` frequencies, in (0, 1).
    n_modes : int
        Number of modes that must converge, >= 1.
    mass : {"consistent", "lumped"}
        Mass scheme.

    Returns
    -------
    BeamModel
        With ``info = {"n_elements", "tol", "estimated_error", "round_off", "tried"}``.

    Raises
    ------
    WingssValueError
        If ``tol`` is not in (0, 1), or it cannot be met before round-off or the
        largest mesh (20,000 elements) is reached.
    WingssLimitError
        If ``n_modes`` needs meshes past 20,000 elements (8 elements per mode) or its
        first solves more time than the limit (:mod:`wingss._limits`).
    """
    tol = positive("tol", tol)
    if tol >= 1:
        raise WingssValueError(f"Parameter tol is {_show(tol)} but should be in (0, 1)")
    k = integer_at_least("n_modes", n_modes, 1)
    p = convergence_order(wing, mass)
    n = max(4 * k, 2 * (len(wing.engines) + 1))
    if 2 * n > MAX_ELEMENTS:
        raise WingssLimitError(
            f"Parameter n_modes = {k} needs meshes of {n} and {2 * n} elements (4 and 8 per "
            f"mode) to estimate their convergence, past the automatic mesh's largest, "
            f"{MAX_ELEMENTS}: ask for fewer modes, or give n_elements")
    # the first two solves: k modes of 2n and 4n DOFs by the sparse solver
    check_time("n_modes", k, SPARSE_EIGEN_SECONDS * 6 * n * k**2,
               "ask for fewer modes, or give n_elements (and modes(model, n))")

    def omega(n: int) -> np.ndarray:
        return modes(discretize_mesh(wing, n, mass), n=k).omega

    tried: list[tuple[int, float]] = []
    w_coarse = omega(n)
    while True:
        if 2 * n > MAX_ELEMENTS:
            raise WingssValueError(
                f"Parameter tol is {_show(tol)} but could not be met below {MAX_ELEMENTS} "
                "elements; "
                f"the best estimated accuracy was {min(e for _, e in tried):.1e}")
        w_fine = omega(2 * n)
        err = np.abs(w_coarse - w_fine) / w_fine / (2**p - 1)
        tried.append((2 * n, float(np.max(err))))
        if np.max(err) <= tol:
            break
        if round_off_estimate(2 * n) > tol:
            raise WingssValueError(
                f"Parameter tol is {_show(tol)} but round-off (~{round_off_estimate(2 * n):.0e}) "
                f"prevents reaching it; the best estimated accuracy was {np.max(err):.1e}")
        n, w_coarse = 2 * n, w_fine
    # error of the mesh 2n is err; the h^p law gives the mesh that just meets tol
    n_best = int(np.ceil(2 * n * (np.max(err) / tol) ** (1 / p) * 1.25))
    n_best = min(max(n_best, 1), 2 * n)
    est = float(np.max(err) * (2 * n / n_best) ** p)
    model = discretize_mesh(wing, n_best, mass)
    info = {
        "n_elements": n_best, "tol": tol, "n_modes": k, "estimated_error": est,
        "round_off": round_off_estimate(n_best), "tried": tried,
        "why": (f"smallest mesh whose first {k} frequencies have a Richardson-estimated "
                f"relative error <= {tol:g} (h^{p:g} convergence, margin 1.25)"),
    }
    return dataclasses.replace(model, info=info)
