"""Loads inside the wing: shear and bending moment at the node stations.

References: the integrals of the load outboard of each station by
``scipy.integrate.quad`` (statics), the total force and moment of the whole wing from
its assembled mass matrix and rigid-body vectors (root), the direct second-order solve
(dynamics), python-control's exact first-order-hold simulation of ``modal_ss``, and the
all-modes answer of each estimate (convergence in the number of modes kept).
"""

import tracemalloc

import control as ct
import numpy as np
import pytest
from numpy.testing import assert_allclose
from scipy.integrate import quad

import wingss
from wingss import (
    WingssValueError,
    direct_frequency_response,
    frequency_response,
    modal_ss,
    modal_time_response,
    physical_ss,
    sine_response,
)
from wingss.dynamics.signals import output_map, section_names
from wingss.structure.elements import assemble_sparse
from wingss.structure.sections import section_loads

WING = wingss.Wing(1.0, 1.0, 1.0, engines=[wingss.Engine(0.3, 2.0),
                                           wingss.Engine(0.7, 1.0, rotary_inertia=0.01)])
MODELS = {"consistent": wingss.discretize(WING, 20),
          "lumped": wingss.discretize(WING, 20, mass="lumped"),
          "paper": wingss.paper_model()}
MODES = {name: wingss.modes(m) for name, m in MODELS.items()}
LIFT = wingss.elliptic_lift(0.5)


def _quad_loads(scale, x, L):
    """∫ q and ∫ q (s − x_i) over [x_i, L] for the ellipse q = scale·sqrt(L − s)·sqrt(L + s),
    by QUADPACK's algebraic weight (L − s)^(1/2) for its square-root end."""
    def outboard(f, xi):
        return quad(f, xi, L, weight="alg", wvar=(0.0, 0.5), epsabs=1e-16, epsrel=1e-14)[0]

    V = np.array([outboard(lambda s: scale * np.sqrt(L + s), xi) for xi in x])
    M = np.array([outboard(lambda s, xi=xi: scale * np.sqrt(L + s) * (s - xi), xi)
                  for xi in x])
    return V, M


def _stations(model, suffix=""):
    N = model.n_nodes
    return [f"V{i}{suffix}" for i in range(N + 1)] + [f"Mb{i}{suffix}" for i in range(N + 1)]


# -------------------------------------------------------------------------- statics

@pytest.mark.parametrize("name", ["consistent", "lumped", "paper"],
                         ids=["consistent", "lumped", "paper"])
def test_static_section_loads_are_the_integrals_of_the_load_outboard(name):
    model, md = MODELS[name], MODES[name]
    V, M = _quad_loads(0.5, model.x, model.length)
    ref = np.concatenate([V, M])
    # force summation is exact in statics with any number of modes
    for k in (1, md.n):
        fr = frequency_response(md, None, [0.0], LIFT, _stations(model), n_modes=k,
                                static_correction=False)
        assert_allclose(fr.frdata[:, 0, 0].real, ref, rtol=0, atol=1e-13 * np.abs(ref).max())
    sl = section_loads(model, LIFT)
    assert_allclose(np.concatenate([sl.V, sl.Mb]), ref, rtol=0, atol=1e-14 * np.abs(ref).max())
    assert sl.T is None
    # the mode-displacement estimate needs all modes (or the static correction)
    fr = frequency_response(md, None, [0.0], LIFT, _stations(model, "_md"))
    assert_allclose(fr.frdata[:, 0, 0].real, ref, rtol=0, atol=1e-9 * np.abs(ref).max())


def test_static_tip_force_and_tip_station():
    model = MODELS["consistent"]
    F = np.zeros(model.n_dof)
    F[model.v_index[-1]] = 2.0
    sl = section_loads(model, forces=F)
    assert_allclose(sl.V, 2.0, rtol=1e-15)
    assert_allclose(sl.Mb, 2.0 * (model.length - model.x), rtol=0, atol=1e-15)
    sys = modal_ss(MODES["consistent"], None, F, outputs=["V20", "Mb20", "V20_md", "Mb5_md"])
    assert_allclose(ct.dcgain(sys).reshape(-1), [2.0, 0.0, 2.0, 2.0 * (1.0 - model.x[5])],
                    rtol=1e-9,
                    atol=1e-12)


# --------------------------------------------------------------------------- the root

@pytest.mark.parametrize("name", ["consistent", "lumped", "paper"],
                         ids=["consistent", "lumped", "paper"])
def test_root_station_is_the_root_load_and_the_whole_wings_balance(name):
    model, md = MODELS[name], MODES[name]
    damp = wingss.rayleigh_damping(md, 0.03)
    w = np.geomspace(0.3 * md.omega[0], 1.5 * md.omega[min(3, md.n - 1)], 40)
    fr = frequency_response(md, damp, w, LIFT, ["V_root", "M_root", "V0", "Mb0"],
                            static_correction=False)
    assert_allclose(fr.frdata[:2], fr.frdata[2:], rtol=0, atol=0)
    # V_root, M_root: the total applied force and moment minus the inertia of the whole
    # wing, from the assembled mass matrix (root rows included) and rigid-body vectors
    n_full = model.n_dof + 2
    M_full = assemble_sparse(model.element_mass, n_full, model.node_mass).toarray()
    R = np.zeros((2, n_full))
    R[0, 0::2] = 1.0
    R[1, 0::2], R[1, 1::2] = model.x, 1.0
    S = wingss.nodal_loads(model, LIFT)
    total = R[:, 2:] @ S + wingss.root_loads(model, LIFT)
    dyn = direct_frequency_response(model, damp, w, LIFT, wingss.output_names(model)[:-2])
    U = np.zeros((model.n_dof, len(w)), dtype=complex)
    U[model.v_index] = dyn.frdata[: model.n_nodes, 0]
    U[model.theta_index] = dyn.frdata[model.n_nodes:, 0]
    ref = total[:, None] + w**2 * ((R @ M_full)[:, 2:] @ U)
    assert_allclose(fr.frdata[:2, 0], ref, rtol=0, atol=1e-9 * np.abs(ref).max())


# ----------------------------------------------------------------------- dynamics

DYN = [("consistent", "rayleigh"), ("consistent", "modal"), ("lumped", "rayleigh"),
       ("paper", "rayleigh")]


@pytest.mark.parametrize(("name", "kind"), DYN, ids=[f"{m}-{d}" for m, d in DYN])
def test_modal_physical_fast_and_direct_agree(name, kind):
    model, md = MODELS[name], MODES[name]
    damp = (wingss.rayleigh_damping(md, 0.02) if kind == "rayleigh"
            else wingss.modal_damping(md, 0.02))
    N = model.n_nodes
    names = ["V_root", "Mb1", f"V{N // 2}", f"Mb{N // 2}", f"V{N}", "V3_md", f"Mb{N // 2}_md",
             "M_root_md", "v2"]
    w = np.unique(np.concatenate([[0.0], md.omega[:3] * 1.01,
                                  np.geomspace(0.1 * md.omega[0], 0.5 * md.omega[-1], 60)]))
    ref = direct_frequency_response(model, damp, w, LIFT, names).frdata
    # V{N} carries the tip's point mass alone (none here: zero, and must stay so)
    scale = np.maximum(np.abs(ref).max(axis=-1, keepdims=True), 1e-300)
    fast = frequency_response(md, damp, w, LIFT, names).frdata
    assert_allclose(fast / scale, ref / scale, rtol=0, atol=1e-8)
    sys = modal_ss(md, damp, LIFT, outputs=names)
    assert sys.output_labels == names
    H = sys(1j * w)  # a plain evaluation of the modal realisation
    assert_allclose(H / scale, ref / scale, rtol=0, atol=1e-7)
    if name != "consistent":  # physical_ss of fine consistent meshes is ill-conditioned
        Hp = physical_ss(model, damp, LIFT, outputs=names)(1j * w)
        assert_allclose(Hp / scale, ref / scale, rtol=0, atol=1e-8)


def test_physical_ss_of_a_coarse_consistent_wing():
    model = wingss.discretize(WING, 6)
    md = wingss.modes(model)
    damp = wingss.rayleigh_damping(md, 0.02)
    names = ["V_root", "M_root", "V2", "Mb4", "V4_md", "Mb2_md"]
    w = np.geomspace(0.2 * md.omega[0], 0.5 * md.omega[-1], 50)
    ref = direct_frequency_response(model, damp, w, LIFT, names).frdata
    scale = np.abs(ref).max(axis=-1, keepdims=True)
    sys = physical_ss(model, damp, LIFT, outputs=names)
    # a plain LU solve of its A, B, C, D (python-control's Hessenberg evaluation errs by
    # eps·‖A‖ ≈ 1e-8 here, see physical_ss's Notes)
    n = sys.nstates
    Hp = np.stack([sys.C @ np.linalg.solve(1j * x * np.eye(n) - sys.A, sys.B) + sys.D
                   for x in w], axis=-1)
    assert_allclose(Hp / scale, ref / scale, rtol=0, atol=1e-9)


@pytest.mark.parametrize("damping", ["rayleigh", "modal"], ids=["rayleigh", "modal"])
def test_time_paths_equal_the_state_space_model(damping):
    md = MODES["consistent"]
    damp = (wingss.rayleigh_damping(md, 0.05) if damping == "rayleigh"
            else wingss.modal_damping(md, 0.05))
    names = ["V_root", "M_root", "V7", "Mb7", "V7_md", "v20"]
    t = np.linspace(0.0, 2.0, 2001)
    g = np.sin(9.0 * t) + 0.3 * t
    k = 6
    sys = modal_ss(md, damp, LIFT, outputs=names, n_modes=k)
    ref = ct.forced_response(sys, t, g).outputs
    out = modal_time_response(md, damp, t, g, LIFT, names, n_modes=k, static_correction=False)
    scale = np.abs(ref).max(axis=1, keepdims=True)
    assert_allclose(out.outputs / scale, ref / scale, rtol=0, atol=1e-10)
    # the exact sine response against the steady state long after the transient
    W = 1.3 * md.omega[0]
    late = np.linspace(400.0, 402.0, 41)
    sine = sine_response(md, damp, W, 1.0, late, LIFT, names, n_modes=k,
                         static_correction=False)
    H = frequency_response(md, damp, [W], LIFT, names, n_modes=k,
                           static_correction=False).frdata[:, 0, 0]
    steady = np.imag(H[:, None] * np.exp(1j * W * late))
    assert_allclose(sine.outputs, steady, rtol=0, atol=1e-9 * np.abs(H).max())


def test_sine_response_switched_off_matches_forced_response():
    md = MODES["lumped"]
    damp = wingss.modal_damping(md, 0.03)
    names = ["V_root", "Mb5", "V12"]
    t = np.linspace(0.0, 3.0, 30001)
    W = 7.0
    t_on = 3 * np.pi / W  # at a zero of the input: the sampled one is continuous
    exact = sine_response(md, damp, W, 1.0, t, LIFT, names, n_modes=5, t_on=t_on,
                          static_correction=False)
    g = np.where(t < t_on, np.sin(W * t), 0.0)
    sampled = modal_time_response(md, damp, t, g, LIFT, names, n_modes=5,
                                  static_correction=False)
    scale = np.abs(exact.outputs).max(axis=1, keepdims=True)
    assert_allclose(sampled.outputs / scale, exact.outputs / scale, rtol=0,
                    atol=0.25 * (W * (t[1] - t[0])) ** 2)


# -------------------------------------------------------------------- convergence

def test_force_summation_converges_faster_in_the_modes_kept():
    model = wingss.discretize(WING, 30)
    md = wingss.modes(model)
    damp = wingss.modal_damping(md, 0.02)
    W = 0.8 * md.omega[1]
    t = np.linspace(0.0, 20.0, 401)
    names = ["V_root", "M_root", "V10", "Mb10", "V21", "Mb21"]
    mdn = [n + "_md" for n in names]

    def run(outs, k=None):
        return sine_response(md, damp, W, 1.0, t, LIFT, outs, n_modes=k,
                             static_correction=False).outputs

    ref_fs, ref_md = run(names), run(mdn)
    errors = []
    for k in (2, 4, 8):
        e_fs = np.max(np.abs(run(names, k) - ref_fs), axis=1) / np.abs(ref_fs).max(axis=1)
        e_md = np.max(np.abs(run(mdn, k) - ref_md), axis=1) / np.abs(ref_md).max(axis=1)
        errors.append((e_fs, e_md))
        assert np.all(e_fs < 0.5 * e_md), (k, e_fs, e_md)
    # with 8 modes the force summation is within 0.1 % at every station, the
    # mode-displacement estimate is not (the static part of the load needs all modes)
    assert np.all(errors[-1][0] < 1e-3)
    assert np.max(errors[-1][1]) > 1e-2
    # and the direct solve is the limit of the force summation
    H = direct_frequency_response(model, damp, [W], LIFT, names).frdata[:, 0, 0]
    Hf = frequency_response(md, damp, [W], LIFT, names, static_correction=False).frdata[:, 0, 0]
    assert_allclose(Hf, H, rtol=0, atol=1e-9 * np.abs(H).max())


# ---------------------------------------------------------------- names and cost

def test_section_names_and_contributions():
    model = MODELS["paper"]
    names = section_names(model)
    assert names[:5] == ["V0", "V1", "V2", "V3", "V4"]
    assert "M_root_md" in names and "Mb4_md" in names and "T0" not in names
    assert wingss.output_names(model, sections=True) == wingss.output_names(model) + names
    md = MODES["consistent"]
    parts = wingss.mode_contributions(md, None, "Mb5", LIFT)
    assert parts[-1].name == "nonmodal"
    w = np.geomspace(1.0, 1e3, 20)
    total = sum(p(1j * w) for p in parts)
    whole = modal_ss(md, None, LIFT, outputs="Mb5")(1j * w)
    assert_allclose(total, whole, rtol=1e-9, atol=1e-12 * np.abs(whole).max())


def test_only_the_rows_asked_for_are_built():
    model = wingss.discretize(wingss.Wing(1.0, 1.0, 1.0), 1000)
    tracemalloc.start()
    try:
        out = output_map(model, ["Mb500", "V1000_md"])
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 4 * 2**20, peak  # no dense (n_dof, n_dof) work: that alone is 32 MiB
    assert out.a.shape == (1, model.n_dof) and out.W.shape == (1, model.n_dof)
    assert np.count_nonzero(out.W) <= 4  # the end force of one element: local


@pytest.mark.parametrize("name", ["T3", "T_root", "T3_md"], ids=["torque", "T_root", "md"])
def test_torque_of_a_bending_only_model_is_refused(name):
    md = MODES["consistent"]
    with pytest.raises(WingssValueError, match=rf"asks for '{name}' but the model is "
                                               "bending-only"):
        frequency_response(md, None, [1.0], LIFT, ["V1", name])


@pytest.mark.parametrize("name", ["V21", "Mb-1", "V01", "M1", "Mb3_MD"],
                         ids=["past-tip", "negative", "zero-pad", "M", "MD"])
def test_unknown_section_names(name):
    md = MODES["consistent"]
    with pytest.raises(WingssValueError, match=r"section loads 'V0'..'V20', 'Mb0'..'Mb20'"):
        frequency_response(md, None, [1.0], LIFT, ["V1", name])


def test_mode_displacement_stations_need_a_beam_stiffness():
    model = MODELS["consistent"]
    K = model.K.copy()
    K[0, -1] = K[-1, 0] = 1e-3
    bad = model.with_matrices(K=K)
    with pytest.raises(WingssValueError, match="couples nodes that are not neighbours"):
        output_map(bad, ["V3_md"])
    output_map(bad, ["V3", "V_root_md"])  # force summation and the root do not need it


def test_model_without_element_masses_sums_rows_of_M():
    # a replaced M (here the same lumped M) is summed node by node: exact for lumps
    model = MODELS["lumped"]
    same = model.with_matrices(M=model.M)
    assert same.element_mass is None
    md, md2 = wingss.modes(model), wingss.modes(same)
    w = np.geomspace(1.0, 100.0, 10)
    a = frequency_response(md, None, w, LIFT, ["V_root", "Mb7", "V7"]).frdata
    b = frequency_response(md2, None, w, LIFT, ["V_root", "Mb7", "V7"]).frdata
    # the lump of element i − 1 at node i now counts as outboard of station i: no moment
    # about x_i, but its inertia enters the shear
    assert_allclose(a[:2], b[:2], rtol=1e-9)
    assert not np.allclose(a[2], b[2], rtol=1e-6)
