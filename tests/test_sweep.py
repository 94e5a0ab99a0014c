"""Design sweeps: grid expansion, tables, executors, failed rows, the batched fast path."""

from __future__ import annotations

import importlib
import io
import math
import sys
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor

import numpy as np
import pytest
from numpy.testing import assert_allclose

import wingss
from wingss import WingssTypeError, WingssValueError, WingssWarning

pd = pytest.importorskip("pandas")

from wingss.studies.paper_sweep import (  # noqa: E402
    lumped_sweep,
    nodal_engine_mass,
    paper_sweep,
)
from wingss.studies.sweep import parameter_grid, sweep  # noqa: E402

sweep_module = importlib.import_module("wingss.studies.sweep")

# the paper's printed M = diag(8, 0.5, 4, 0.25)/8 less its engines (1 at L/4, 1/2 at 3L/4)
PAPER_M = np.array([8.0, 0.5, 4.0, 0.25]) / 8.0
PAPER_ENGINES = np.array([1.0, 0.0, 0.5, 0.0])
PAPER_BARE = PAPER_M - PAPER_ENGINES


# ---- module-level functions: picklable for process pools and dask -----------------------

def sum_and_product(a, b):
    return {"sum": a + b, "product": a * b}


def tip_mass_frequency(k, m):
    """ω of a spring-mass oscillator, a closed form."""
    return math.sqrt(k / m)


def fails_on_negative(a, b):
    if a < 0:
        raise ValueError(f"a = {a} is negative")
    return {"sum": a + b}


# ---- grid expansion ---------------------------------------------------------------------

@pytest.mark.parametrize(
    "grid, expected",
    [
        ({"a": [1, 2], "b": [10, 20, 30]},
         [{"a": 1, "b": 10}, {"a": 1, "b": 20}, {"a": 1, "b": 30},
          {"a": 2, "b": 10}, {"a": 2, "b": 20}, {"a": 2, "b": 30}]),
        ({"a": np.array([0.5]), "b": (x for x in "xy")},
         [{"a": 0.5, "b": "x"}, {"a": 0.5, "b": "y"}]),
        ([{"a": 1, "b": 2}, {"a": 3}], [{"a": 1, "b": 2}, {"a": 3}]),
    ],
    ids=["product-first-key-slowest", "array-and-generator", "list-of-configurations"],
)
def test_parameter_grid(grid, expected):
    assert parameter_grid(grid) == expected


# ---- tables -----------------------------------------------------------------------------

def test_sweep_table_matches_direct_calls():
    grid = {"a": [1.0, 2.0, 3.0], "b": [-1.0, 0.5]}
    table = sweep(sum_and_product, grid)
    assert list(table.columns) == ["a", "b", "sum", "product", "error"]
    assert len(table) == 6
    a = np.repeat([1.0, 2.0, 3.0], 2)
    b = np.tile([-1.0, 0.5], 3)
    assert_allclose(table["a"], a, rtol=0, atol=0)
    assert_allclose(table["b"], b, rtol=0, atol=0)
    assert_allclose(table["sum"], a + b, rtol=0, atol=0)
    assert_allclose(table["product"], a * b, rtol=0, atol=0)
    assert table["error"].isna().all()
    assert table.attrs["n_failed"] == 0


def test_scalar_result_becomes_result_column():
    table = sweep(tip_mass_frequency, {"k": [3.0, 12.0], "m": [0.75]})
    assert list(table.columns) == ["k", "m", "result", "error"]
    assert_allclose(table["result"], [2.0, 4.0], rtol=1e-15, atol=0)


def test_ragged_results_are_nan_where_missing():
    def ragged(n):
        return {f"c{i}": float(i) for i in range(n)}

    table = sweep(ragged, {"n": [1, 3]})
    assert list(table.columns) == ["n", "c0", "c1", "c2", "error"]
    assert np.isnan(table.loc[0, "c2"]) and table.loc[1, "c2"] == 2.0


def test_sweep_of_wing_frequencies_matches_direct_modes():
    def first_two(x, mass):
        wing = wingss.Wing(1.0, 1.0, 1.0, engines=[wingss.Engine(x, mass)])
        w = wingss.modes(wingss.discretize(wing, 8), n=2).omega
        return {"omega1": w[0], "omega2": w[1]}

    grid = [{"x": 0.5, "mass": 1.0}, {"x": 1.0, "mass": 0.25}]
    table = sweep(first_two, grid)
    for i, params in enumerate(grid):
        direct = first_two(**params)
        assert_allclose(table.loc[i, ["omega1", "omega2"]].to_numpy(float),
                        [direct["omega1"], direct["omega2"]], rtol=0, atol=0)


def test_result_name_equal_to_a_parameter_is_renamed_with_a_warning():
    def echo(a):
        return {"a": 2 * a, "error": "none"}

    with pytest.warns(WingssWarning, match=r"result name\(s\) \['a', 'error'\]"):
        table = sweep(echo, {"a": [1, 2]})
    assert list(table.columns) == ["a", "result_a", "result_error", "error"]
    assert list(table["result_a"]) == [2, 4]


# ---- executors --------------------------------------------------------------------------

@pytest.mark.parametrize("chunksize", [1, 4], ids=["chunk-1", "chunk-4"])
def test_thread_pool_gives_the_serial_table(chunksize):
    grid = {"a": list(range(5)), "b": [0.5, 1.5]}
    serial = sweep(sum_and_product, grid)
    with ThreadPoolExecutor(max_workers=3) as pool:
        threaded = sweep(sum_and_product, grid, executor=pool, chunksize=chunksize)
    pd.testing.assert_frame_equal(threaded, serial)


def test_rows_stay_in_grid_order_when_calls_finish_out_of_order():
    import time

    def slow_first(i):
        time.sleep(0.02 * (3 - i))
        return {"i2": i * i}

    with ThreadPoolExecutor(max_workers=3) as pool:
        table = sweep(slow_first, {"i": [0, 1, 2]}, executor=pool)
    assert list(table["i"]) == [0, 1, 2] and list(table["i2"]) == [0, 1, 4]


def test_unpicklable_func_on_a_process_pool_fails_rows_not_the_sweep():
    with ProcessPoolExecutor(max_workers=1) as pool:
        with pytest.warns(WingssWarning, match=r"2 of 2 configurations raised"):
            table = sweep(lambda a: a, {"a": [1, 2]}, executor=pool, chunksize=2)
    assert table["error"].str.contains("ickl").all()
    assert list(table["a"]) == [1, 2]


def test_dask_distributed_cluster():
    distributed = pytest.importorskip("dask.distributed")
    grid = {"k": [3.0, 12.0, 27.0], "m": [0.75, 3.0]}
    with distributed.Client(processes=False, n_workers=1, threads_per_worker=2,
                            dashboard_address=None) as client:
        table = sweep(tip_mass_frequency, grid, executor=client.get_executor())
    k = np.repeat(grid["k"], 2)
    m = np.tile(grid["m"], 3)
    assert_allclose(table["result"], np.sqrt(k / m), rtol=1e-15, atol=0)
    assert table["error"].isna().all()


# ---- failed configurations --------------------------------------------------------------

@pytest.mark.parametrize("executor", [None, "threads"], ids=["serial", "thread-pool"])
def test_failed_rows_keep_their_parameters_and_message(executor):
    grid = {"a": [-2.0, 1.0, -1.0], "b": [10.0]}
    pool = ThreadPoolExecutor(max_workers=2) if executor else None
    try:
        with pytest.warns(WingssWarning, match=r"2 of 3 configurations raised.*"
                                               r"\{'a': -2.0, 'b': 10.0\}.*negative"):
            table = sweep(fails_on_negative, grid, executor=pool)
    finally:
        if pool:
            pool.shutdown()
    assert list(table.columns) == ["a", "b", "sum", "error"]
    assert table.attrs["n_failed"] == 2
    assert table.loc[0, "error"] == "ValueError: a = -2.0 is negative"
    assert table.loc[2, "error"] == "ValueError: a = -1.0 is negative"
    assert np.isnan(table.loc[0, "sum"]) and np.isnan(table.loc[2, "sum"])
    assert table.loc[1, "sum"] == 11.0 and pd.isna(table.loc[1, "error"])


# ---- bad inputs -------------------------------------------------------------------------

@pytest.mark.parametrize(
    "kwargs, error, match",
    [
        ({"grid": {}}, WingssValueError, r"Parameter grid is \{\}"),
        ({"grid": []}, WingssValueError, r"Parameter grid is empty"),
        ({"grid": {"a": []}}, WingssValueError, r"Parameter grid\['a'\] is empty"),
        ({"grid": [{}]}, WingssValueError, r"Parameter grid\[0\] is empty"),
        ({"grid": {"a": [1.0, np.nan]}}, WingssValueError, r"grid\['a'\]\[1\] is nan.*finite"),
        ({"grid": [{"a": np.inf}]}, WingssValueError, r"grid\[0\]\['a'\] is inf.*finite"),
        ({"grid": {"a": [np.array([1.0, np.nan])]}}, WingssValueError, r"grid\['a'\]\[0\]"),
        ({"grid": {"a": 1.0}}, WingssTypeError, r"grid\['a'\] is 1.0.*sequence"),
        ({"grid": {"a": "xyz"}}, WingssTypeError, r"grid\['a'\] is 'xyz'.*sequence"),
        ({"grid": {1: [1]}}, WingssTypeError, r"grid has the key 1.*strings"),
        ({"grid": "a"}, WingssTypeError, r"Parameter grid is 'a'.*dict"),
        ({"grid": [1, 2]}, WingssTypeError, r"Parameter grid\[0\] is 1.*dict"),
        ({"func": 3}, WingssTypeError, r"Parameter func is 3 of type int.*callable"),
        ({"executor": 4}, WingssTypeError, r"Parameter executor is 4 of type int.*Executor"),
        ({"executor": map}, WingssTypeError, r"Parameter executor .*concurrent.futures"),
        ({"progress": "yes"}, WingssTypeError, r"Parameter progress is 'yes'"),
        ({"chunksize": 0}, WingssValueError, r"Parameter chunksize is 0"),
        ({"chunksize": 2.0}, WingssTypeError, r"Parameter chunksize is 2.0"),
    ],
    ids=["empty-dict", "empty-list", "empty-values", "empty-config", "nan", "inf",
         "nan-in-array", "scalar-values", "string-values", "non-string-name", "string-grid",
         "list-of-non-dicts", "func-not-callable", "executor-int", "executor-builtin-map",
         "progress-string", "chunksize-0", "chunksize-float"],
)
def test_bad_inputs(kwargs, error, match):
    args = {"func": sum_and_product, "grid": {"a": [1], "b": [2]}} | kwargs
    func, grid = args.pop("func"), args.pop("grid")
    with pytest.raises(error, match=match):
        sweep(func, grid, **args)


def test_missing_pandas_names_the_extra(monkeypatch):
    monkeypatch.setitem(sys.modules, "pandas", None)
    with pytest.raises(ModuleNotFoundError, match=r"wingss\[sweep\]"):
        sweep(sum_and_product, {"a": [1], "b": [2]})


# ---- progress ---------------------------------------------------------------------------

class _Terminal(io.StringIO):
    def isatty(self):
        return True


@pytest.mark.parametrize(
    "stream, progress, shown",
    [(io.StringIO, None, False), (_Terminal, None, True), (io.StringIO, True, True),
     (_Terminal, False, False)],
    ids=["auto-not-a-tty", "auto-tty", "forced-on", "forced-off"],
)
def test_progress_decision(monkeypatch, stream, progress, shown):
    monkeypatch.setattr(sys, "stderr", stream())
    assert sweep_module._show_progress(progress) is shown


def test_no_bar_when_stderr_is_not_a_terminal(monkeypatch):
    monkeypatch.setattr(sys, "stderr", io.StringIO())
    sweep(sum_and_product, {"a": [1, 2], "b": [3]})
    assert sys.stderr.getvalue() == ""


def test_forced_bar_is_drawn_on_stderr(monkeypatch):
    pytest.importorskip("tqdm")
    monkeypatch.setattr(sys, "stderr", io.StringIO())
    sweep(sum_and_product, {"a": [1, 2], "b": [3]}, progress=True)
    assert "wingss.sweep" in sys.stderr.getvalue() and "2/2" in sys.stderr.getvalue()


def test_forced_bar_without_tqdm_warns(monkeypatch):
    monkeypatch.setitem(sys.modules, "tqdm", None)
    with pytest.warns(WingssWarning, match="tqdm is not installed"):
        table = sweep(sum_and_product, {"a": [1], "b": [2]}, progress=True)
    assert table.loc[0, "sum"] == 3


# ---- batched fast path ------------------------------------------------------------------

def _rd(omega_i, alpha_i, omega):
    r = omega / omega_i
    return 1.0 / np.sqrt((1 - r**2) ** 2 + (alpha_i * r / omega_i) ** 2)


def _loop(engine_mass, xi, omega, damping):
    """The same configurations one by one through the public API."""
    model = wingss.paper_model()
    rows = []
    for c, added in enumerate(engine_mass):
        M = np.zeros((8, 8))
        M[[0, 2, 4, 6], [0, 2, 4, 6]] = PAPER_BARE + added
        md = wingss.modes(model.with_matrices(M=M))
        if damping == "rayleigh":
            d = wingss.rayleigh_damping(md, xi[c])
        else:
            d = wingss.modal_damping(md, xi[c])
        rows.append((md.omega, _rd(md.omega, d.alpha, omega)))
    return rows


@pytest.mark.parametrize("damping", ["rayleigh", "modal"], ids=["rayleigh", "modal"])
def test_batched_equals_the_public_api_loop(damping):
    rng = np.random.default_rng(7)
    n = 60
    engine_mass = rng.uniform(0.0, 1.5, (n, 4))
    engine_mass[:4, 0] = 0.0          # no mass at L/4: three modes
    engine_mass[4:6, [0, 2]] = 0.0    # no mass at L/4 and 3L/4: two modes
    xi = rng.uniform(0.0, 0.2, n)
    table = paper_sweep(engine_mass, xi=xi, omega=9.0, damping=damping)
    assert_allclose(table[[f"engine_mass{i}" for i in range(1, 5)]], engine_mass,
                    rtol=0, atol=0)
    for c, (omega, rd) in enumerate(_loop(engine_mass, xi, 9.0, damping)):
        k = omega.size
        assert k == {0: 3, 1: 3, 2: 3, 3: 3, 4: 2, 5: 2}.get(c, 4)
        assert_allclose(table.loc[c, [f"omega{i}" for i in range(1, k + 1)]].to_numpy(float),
                        omega, rtol=1e-10, atol=0)
        assert_allclose(table.loc[c, [f"Rd{i}" for i in range(1, k + 1)]].to_numpy(float),
                        rd, rtol=1e-10, atol=0)
        assert table.loc[c, [f"omega{i}" for i in range(k + 1, 5)]].isna().all()


def test_stacks_solved_in_chunks_give_every_row():
    """More configurations than one stacked eigensolve holds: rows from each chunk (and
    the first and last) equal the public API loop."""
    module = importlib.import_module("wingss.studies.paper_sweep")

    per_chunk = module._CHUNK // (8 * 4**2)
    n = 2 * per_chunk + 17
    rng = np.random.default_rng(11)
    engine_mass = rng.uniform(0.0, 1.5, (n, 4))
    xi = rng.uniform(0.0, 0.2, n)
    table = paper_sweep(engine_mass, xi=xi, omega=9.0)
    rows = [0, per_chunk - 1, per_chunk, 2 * per_chunk, n - 1]
    for c, (omega, rd) in zip(rows, _loop(engine_mass[rows], xi[rows], 9.0, "rayleigh"),
                              strict=True):
        assert_allclose(table.loc[c, [f"omega{i}" for i in range(1, 5)]].to_numpy(float),
                        omega, rtol=1e-10, atol=0)
        assert_allclose(table.loc[c, [f"Rd{i}" for i in range(1, 5)]].to_numpy(float),
                        rd, rtol=1e-10, atol=0)


def test_paper_layout_gives_the_printed_frequencies():
    table = paper_sweep(PAPER_ENGINES, xi=0.02, omega=1.0)
    assert_allclose(table.loc[0, ["omega1", "omega2", "omega3", "omega4"]].to_numpy(float),
                    [3.41, 20.55, 51.84, 131.67], rtol=2e-3, atol=0)


def test_one_element_cantilever_closed_form():
    """A tip mass m on a massless 1-element cantilever: ω = sqrt(3EI/(m L³)), exact."""
    wing = wingss.Wing(length=2.0, EI=5.0, mass_per_length=0.1)
    model = wingss.discretize(wing, 1, mass="lumped")   # own mass: 0.1 at the tip
    added = np.array([[0.9], [2.4], [0.0]])
    xi = np.array([0.0, 0.05, 0.3])
    table = lumped_sweep(model, added, xi=xi, omega=1.5, damping="modal")
    m = 0.1 + added[:, 0]
    w = np.sqrt(3 * 5.0 / (m * 2.0**3))
    r = 1.5 / w
    assert_allclose(table["omega1"], w, rtol=1e-13, atol=0)
    assert_allclose(table["Rd1"], 1 / np.sqrt((1 - r**2) ** 2 + (2 * xi * r) ** 2),
                    rtol=1e-12, atol=0)
    assert_allclose(table["phi_deg1"], np.degrees(np.arctan2(2 * xi * r, 1 - r**2)),
                    rtol=1e-12, atol=1e-12)


def test_undamped_resonance_is_infinite_with_a_90_degree_phase():
    model = wingss.discretize(wingss.Wing(length=1.0, EI=3.0, mass_per_length=2.0), 1,
                              mass="lumped")
    w = lumped_sweep(model, [[0.0]], xi=0.0, damping="modal").loc[0, "omega1"]
    table = lumped_sweep(model, [[0.0]], xi=0.0, omega=w, damping="modal")   # r = 1 exactly
    assert np.isinf(table.loc[0, "Rd1"]) and table.loc[0, "phi_deg1"] == 90.0


def test_modal_xi_per_mode_columns():
    xi = np.array([[0.01, 0.02, 0.03, 0.04]])
    table = paper_sweep(PAPER_ENGINES, xi=xi, omega=20.0, damping="modal")
    assert_allclose(table[["xi1", "xi2", "xi3", "xi4"]].to_numpy(), xi, rtol=0, atol=0)
    w = table.loc[0, ["omega1", "omega2", "omega3", "omega4"]].to_numpy(float)
    assert_allclose(table.loc[0, ["Rd1", "Rd2", "Rd3", "Rd4"]].to_numpy(float),
                    _rd(w, 2 * xi[0] * w, 20.0), rtol=1e-14, atol=0)


def test_nodal_engine_mass_adds_engines_on_nodes():
    model = wingss.paper_model()
    x = [[0.25, 0.75], [1.0, 1.0]]
    out = nodal_engine_mass(model, x, [1.0, 0.5])
    assert_allclose(out, [[1.0, 0.0, 0.5, 0.0], [0.0, 0.0, 0.0, 1.5]], rtol=0, atol=0)


@pytest.mark.parametrize(
    "call, match",
    [
        (lambda: lumped_sweep(wingss.discretize(wingss.Wing(1, 1, 1), 2), [[0, 0]]),
         r"Parameter model .* not diagonal with massless rotations"),
        (lambda: lumped_sweep("wing", [[0.0]]), r"Parameter model is 'wing'"),
        (lambda: paper_sweep([[1.0, 0.0, 0.5]]), r"engine_mass has shape \(1, 3\).*\(n_cfg, 4\)"),
        (lambda: paper_sweep([[-1.0, 0.0, 0.5, 0.0]]), r"engine_mass .*>= 0"),
        (lambda: paper_sweep([[1.0, 0.0, np.nan, 0.0]]), r"engine_mass .*finite"),
        (lambda: paper_sweep(PAPER_ENGINES, xi=[0.1, 0.2]), r"Parameter xi has shape \(2,\)"),
        (lambda: paper_sweep(PAPER_ENGINES, omega=-1.0), r"Parameter omega .*>= 0"),
        (lambda: paper_sweep(PAPER_ENGINES, damping="viscous"), r"Parameter damping"),
        (lambda: paper_sweep(PAPER_ENGINES, anchor_modes=(1, 5)), r"anchor_modes is 5"),
        (lambda: paper_sweep(PAPER_ENGINES, anchor_modes=(2, 2)), r"two distinct modes"),
        (lambda: paper_sweep([[1.0, 0.0, 0.5, 0.0], [0.0, 0.0, 0.0, 0.0]], anchor_modes=(1, 3)),
         r"engine_mass row 1 gives 2 node\(s\) with mass"),
        (lambda: nodal_engine_mass(wingss.paper_model(), [[0.3]], [1.0]),
         r"engine_x\[0, 0\] is 0.3 .*free node"),
        (lambda: nodal_engine_mass(wingss.paper_model(), [[0.25, 0.5]], [1.0, 2.0, 3.0]),
         r"engine_mass has shape \(3,\)"),
    ],
    ids=["consistent-mass", "not-a-model", "wrong-columns", "negative-mass", "nan-mass",
         "xi-shape", "negative-omega", "unknown-damping", "anchor-out-of-range",
         "equal-anchors", "too-few-massive-nodes", "engine-off-node", "engine-mass-shape"],
)
def test_batched_bad_inputs(call, match):
    with pytest.raises((WingssValueError, WingssTypeError), match=match):
        call()


def test_auto_bar_on_a_terminal_waits_for_the_delay(monkeypatch):
    pytest.importorskip("tqdm")
    monkeypatch.setattr(sys, "stderr", _Terminal())
    sweep(sum_and_product, {"a": [1, 2], "b": [3]})                  # well under a second
    assert sys.stderr.getvalue() == ""
    monkeypatch.setattr(sweep_module, "PROGRESS_DELAY", 0.0)
    sweep(sum_and_product, {"a": [1, 2], "b": [3]})
    assert "2/2" in sys.stderr.getvalue()
