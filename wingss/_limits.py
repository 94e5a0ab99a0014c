"""The memory and time a size needs, and this machine's limits.

Every size a user can ask for (elements, modes, frequencies, time samples, sweep points)
is checked against an estimate of the memory and time it needs before anything is
allocated; past the limit the answer is a :class:`WingssLimitError` naming the parameter,
its value, the estimate, the limit and how to go on.

Limits
------
memory
    :data:`MEMORY_FRACTION` (one half) of the memory available when first asked
    (``MemAvailable`` of ``/proc/meminfo``, else the physical memory from
    ``os.sysconf``); the environment variable ``WINGSS_MEMORY_LIMIT`` overrides it, in
    bytes or with a suffix ``k``, ``M``, ``G``, ``T`` (powers of 1024), e.g. ``"2G"``.
time
    :data:`DEFAULT_TIME_LIMIT` seconds (300) of estimated computation for one call;
    ``WINGSS_TIME_LIMIT`` overrides it in seconds (``"inf"`` removes it).

The per-item costs below were measured with ``tracemalloc`` (peak of the numpy
allocations) and ``time.perf_counter`` on a 2-core machine with one BLAS thread
(``OPENBLAS_NUM_THREADS=1``); the estimates take them with a margin, and a faster
machine only makes them conservative.
"""

from __future__ import annotations

import functools
import os
from collections.abc import Callable
from typing import Any, TypeVar

from ._errors import WingssLimitError, WingssValueError

__all__ = [
    "WingssLimitError",
    "memory_limit",
    "time_limit",
    "check_memory",
    "check_time",
    "check_size",
    "guard_memory",
    "show_bytes",
    "MEMORY_FRACTION",
    "DEFAULT_TIME_LIMIT",
    "BYTES_PER_ELEMENT",
    "DENSE_EIGEN_BYTES",
    "DENSE_EIGEN_SECONDS",
    "SPARSE_EIGEN_BYTES",
    "SPARSE_EIGEN_SECONDS",
    "FREQUENCY_BYTES",
    "FREQUENCY_SECONDS",
    "TIME_BYTES",
    "TIME_SECONDS",
    "SIMULATE_BYTES",
    "SIMULATE_SECONDS",
    "SWEEP_BYTES",
    "LUMPED_SWEEP_BYTES",
    "check_frequency_count",
    "check_sample_count",
]


#: the share of the available memory one wingss call may plan to use
MEMORY_FRACTION = 0.5
#: seconds of estimated computation allowed by default (``WINGSS_TIME_LIMIT`` overrides)
DEFAULT_TIME_LIMIT = 300.0

#: peak bytes per element of :func:`wingss.discretize` (measured 1,760 at 5e4 and 2e5
#: elements of a uniform wing; the 8-point quadrature of callables adds ~400)
BYTES_PER_ELEMENT = 2400.0
#: peak bytes per DOF² of a dense all-modes solve (measured 96 at 400..1,600 DOFs)
DENSE_EIGEN_BYTES = 100.0
#: seconds per DOF³ of a dense all-modes solve (measured 1.4e-9 to 2.6e-9, 400..1,600 DOFs)
DENSE_EIGEN_SECONDS = 1.5e-9
#: peak bytes of the sparse solver for k modes: per DOF (measured 590) and per DOF·mode
#: (measured 42..44, the Lanczos basis of 2k + 1 vectors and the modes)
SPARSE_EIGEN_BYTES = (600.0, 45.0)
#: seconds per DOF·mode² of the sparse solver (measured 4.7e-9 to 8.5e-9, 4,000..16,000
#: DOFs, 100..400 modes; the re-orthogonalisation of the Lanczos basis dominates)
SPARSE_EIGEN_SECONDS = 6e-9

#: peak bytes per response entry (output × input × frequency) of the modal frequency
#: response, the array and the FrequencyResponseData's copy (measured 33; 60 per
#: input × frequency with one output)
FREQUENCY_BYTES = 64.0
#: seconds per frequency × (modes × min(inputs, outputs) + outputs × inputs) (measured
#: 1.0e-7 to 1.7e-7, 200 elements, 20,000 frequencies)
FREQUENCY_SECONDS = 1.5e-7
#: peak bytes per output (or input) × time sample of the modal time responses (measured
#: 18, 20,001 samples)
TIME_BYTES = 24.0
#: seconds per mode × time sample of the modal time responses (measured 4e-9 sine,
#: 1.5e-8 first-order hold, 400 modes and 200 outputs: twice the slower)
TIME_SECONDS = 3e-8
#: peak bytes per signal (state, output, input) × sample of :func:`wingss.simulate_lift`
#: (measured 16, 32 and 200 states)
SIMULATE_BYTES = 24.0
#: seconds per sample of :func:`wingss.simulate_lift` (control.forced_response steps in
#: Python: measured 1.1e-4 to 1.2e-4 at 32 and 200 states), and per state² and sample
SIMULATE_SECONDS = (1.2e-4, 3e-9)

#: peak bytes per configuration of :func:`wingss.sweep` and its grid, besides what the
#: function returns (measured 200 for the grid and 840 for the table, two parameters)
SWEEP_BYTES = 1100.0
#: peak bytes per configuration of :func:`wingss.lumped_sweep` for N free nodes:
#: ``c2·N² + c1·N + c0`` (measured 480 at N = 4, 10⁵ configurations)
LUMPED_SWEEP_BYTES = (40.0, 60.0, 100.0)

_SUFFIX = {"": 1, "b": 1, "k": 2**10, "m": 2**20, "g": 2**30, "t": 2**40}


def _available_memory() -> float:
    try:
        with open("/proc/meminfo") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return float(line.split()[1]) * 1024.0
    except OSError:
        pass
    try:
        return float(os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE"))
    except (ValueError, OSError, AttributeError):
        return 4.0 * 2**30  # unknown: assume a small machine


def _parse_bytes(text: str) -> float:
    t = text.strip().lower().removesuffix("ib").removesuffix("b")
    unit = t[-1:] if t[-1:] in _SUFFIX else ""
    try:
        value = float(t[: len(t) - len(unit)]) * _SUFFIX[unit]
    except ValueError:
        value = float("nan")
    if not value > 0:
        raise WingssValueError(
            f"Environment variable WINGSS_MEMORY_LIMIT is {text[:40]!r} but should be a "
            "positive number of bytes, optionally with k, M, G or T (e.g. '2G')")
    return value


@functools.lru_cache(maxsize=1)
def _machine_memory_limit() -> float:
    return MEMORY_FRACTION * _available_memory()


def memory_limit() -> tuple[float, str]:
    """The memory one call may plan to use, in bytes, and where that number comes from.

    Returns
    -------
    (limit, origin) : (float, str)
        ``WINGSS_MEMORY_LIMIT`` if set, else :data:`MEMORY_FRACTION` of the memory
        available when first asked.

    Raises
    ------
    WingssValueError
        If ``WINGSS_MEMORY_LIMIT`` is not a positive size.
    """
    env = os.environ.get("WINGSS_MEMORY_LIMIT")
    if env:
        return _parse_bytes(env), "set by WINGSS_MEMORY_LIMIT"
    return (_machine_memory_limit(),
            f"{MEMORY_FRACTION:.0%} of the available memory; WINGSS_MEMORY_LIMIT overrides it")


def time_limit() -> tuple[float, str]:
    """The estimated computing time one call may take, in seconds, and its origin.

    Raises
    ------
    WingssValueError
        If ``WINGSS_TIME_LIMIT`` is not a positive number of seconds.
    """
    env = os.environ.get("WINGSS_TIME_LIMIT")
    if env:
        try:
            value = float(env)
        except ValueError:
            value = float("nan")
        if not value > 0:
            raise WingssValueError(
                f"Environment variable WINGSS_TIME_LIMIT is {env[:40]!r} but should be a "
                "positive number of seconds (or 'inf')")
        return value, "set by WINGSS_TIME_LIMIT"
    return DEFAULT_TIME_LIMIT, "the default; WINGSS_TIME_LIMIT overrides it"


def show_bytes(n: float) -> str:
    """A byte count as a short text: ``"40 GB"`` (powers of 1000)."""
    for unit, size in (("TB", 1e12), ("GB", 1e9), ("MB", 1e6), ("kB", 1e3)):
        if n >= size:
            return f"{n / size:.3g} {unit}"
    return f"{n:.0f} B"


def _show_count(value: float) -> str:
    return f"{value:,.0f}" if value < 1e15 else f"{value:.3g}"


def check_memory(name: str, value: float, need: float, advice: str,
                 subject: str | None = None) -> None:
    """Refuse a size whose estimated memory ``need`` (bytes) is past :func:`memory_limit`.

    Parameters
    ----------
    name : str
        The parameter that sets the size.
    value : float
        Its value (a count: elements, frequencies, samples, ...).
    need : float
        Estimated peak memory in bytes.
    advice : str
        How to go on (a coarser mesh, fewer outputs, chunks, ...).
    subject : str, optional
        What the message says needs the memory; default ``"Parameter name = value"``.

    Raises
    ------
    WingssLimitError
        If ``need`` exceeds the limit.
    """
    limit, origin = memory_limit()
    if need > limit:
        raise WingssLimitError(
            f"{subject or f'Parameter {name} = {_show_count(value)}'} needs ≈ "
            f"{show_bytes(need)} of memory; "
            f"the limit on this machine is {show_bytes(limit)} ({origin}): {advice}")


def check_time(name: str, value: float, seconds: float, advice: str,
               subject: str | None = None) -> None:
    """Refuse a size whose estimated computing time is past :func:`time_limit`.

    Raises
    ------
    WingssLimitError
        If ``seconds`` exceeds the limit.
    """
    limit, origin = time_limit()
    if seconds > limit:
        raise WingssLimitError(
            f"{subject or f'Parameter {name} = {_show_count(value)}'} needs ≈ {seconds:.3g} s "
            "of computation; "
            f"the limit is {limit:.3g} s ({origin}): {advice}")


def check_size(name: str, value: float, bytes_each: float, advice: str,
               seconds_each: float = 0.0) -> None:
    """:func:`check_memory` and :func:`check_time` for ``value`` items of a given cost.

    Raises
    ------
    WingssLimitError
        If ``value·bytes_each`` or ``value·seconds_each`` is past its limit.
    """
    check_memory(name, value, float(value) * bytes_each, advice)
    if seconds_each:
        check_time(name, value, float(value) * seconds_each, advice)


def check_frequency_count(n_omega: int, n_out: int, n_in: int, n_modes: int) -> None:
    """Refuse a frequency response of ``n_omega`` frequencies past the limits.

    Raises
    ------
    WingssLimitError
        If its estimated memory or time is past the limit.
    """
    entries = float(n_omega) * n_out * n_in
    advice = ("use fewer frequencies (wingss.frequency_grid clusters them at the peaks), "
              "fewer outputs (outputs=[...]) or a load (one input), or call it on chunks "
              "of omega")
    check_memory("len(omega)", n_omega, FREQUENCY_BYTES * entries + 64.0 * n_omega, advice)
    check_time("len(omega)", n_omega, FREQUENCY_SECONDS * float(n_omega)
               * (n_modes * min(n_in, n_out) + n_out * n_in), advice)


def check_sample_count(name: str, n_t: float, n_signals: int, n_modes: int = 0,
                       seconds_each: float = 0.0, subject: str | None = None) -> None:
    """Refuse a time response of ``n_t`` samples of ``n_signals`` signals past the limits.

    Parameters
    ----------
    name : str
        The parameter that sets the count (``"len(t)"``, ``"dt"``, ``"t_on"``, ...).
    n_t : float
        Number of samples (a float: it may be past any integer, e.g. t_end/1e-300).
    n_signals : int
        Outputs, inputs and states kept per sample.
    n_modes : int
        Modes superposed per sample (the modal paths).
    seconds_each : float
        Seconds per sample besides the modes' (the step loop of a simulation).
    subject : str, optional
        As in :func:`check_memory`.

    Raises
    ------
    WingssLimitError
        If its estimated memory or time is past the limit.
    """
    advice = ("use fewer samples (a larger step or a shorter span), fewer outputs "
              "(outputs=[...]), or compute it in chunks of time")
    per = SIMULATE_BYTES if seconds_each else TIME_BYTES
    check_memory(name, n_t, per * n_t * (n_signals + 2), advice, subject)
    check_time(name, n_t, n_t * (TIME_SECONDS * n_modes + seconds_each), advice, subject)


F = TypeVar("F", bound=Callable[..., Any])


def guard_memory(func: F) -> F:
    """Re-raise a MemoryError that escapes ``func`` as a :class:`WingssLimitError`.

    The estimates keep the known sizes below the limit; this catches what they miss (a
    machine whose memory is taken by others), naming the function and the limit.
    """
    @functools.wraps(func)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        try:
            return func(*args, **kwargs)
        except WingssLimitError:
            raise
        except MemoryError as exc:
            limit, origin = memory_limit()
            raise WingssLimitError(
                f"{func.__name__} ran out of memory ({type(exc).__name__}: "
                f"{str(exc)[:80] or 'no detail'}); the planned limit is {show_bytes(limit)} "
                f"({origin}): ask for a smaller size (fewer elements, modes, frequencies or "
                "samples), or free memory") from exc
    return wrapper  # type: ignore[return-value]
