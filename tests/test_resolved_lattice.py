"""The ``resolved`` panel layout of the 2-D lattice: its forms agree, it refines, and its loads
against exact theory (Theodorsen's flap theory, NACA Report 496, and the independent
quadrature solution of thin-airfoil theory of ``tests/thin_airfoil_quadrature.py`` for the
gust's hinge moment), beside the default equal panels that it must beat.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
import thin_airfoil_quadrature as ta

from aerorom import VortexLattice
from aerorom.aero.lattice_geometry import VortexLatticeGeometry, panel_edges
from aerorom.aeroelastic import theodorsen_flutter
from aerorom.aeroelastic.frequency_loop import FrequencyLoop
from aerorom.cases.refinement import refined
from aerorom.cases.responses import frequency_response
from aerorom.cli.main import main
from aerorom.structures import FlappedSection
from aerorom.theory.responses import thin_airfoil_response

E, C = -0.1, 0.6
K = np.array([0.05, 0.2, 0.5])


def _errors(lattice: VortexLattice, name: str, output: str) -> np.ndarray:
    if name == "gust" and output == "hinge_moment":
        ref = np.array([ta.gust_load("hinge_moment", float(k), E, C) for k in K])
    else:
        ref = thin_airfoil_response(name, output, K, E, C)
    full = frequency_response(lattice, name, output, K, discretisation=False)["full"]
    return np.abs(full - ref) / np.abs(ref)


def test_default_layout_is_the_notes_equal_panels():
    g = VortexLattice().geometry
    assert g.layout == "uniform" and g.uniform
    assert np.allclose(g.x_bound, -1 + (np.arange(20) + 0.25) * 0.1, atol=1e-15)
    assert np.array_equal(panel_edges(20), g.panel_edges)


def test_resolved_panels_put_the_hinge_on_an_edge_and_the_wake_at_the_flap_spacing():
    e = panel_edges(20, "resolved", C)
    assert e[0] == -1.0 and e[-1] == 1.0 and C in e
    assert int((e > C).sum()) == 6 and np.all(np.diff(e) > 0)
    assert np.allclose(np.diff(e)[14:], (1 - C) / 6)  # equal flap panels
    g = VortexLattice(hinge=C, layout="resolved").geometry
    assert np.isclose(g.dt, (1 - C) / 6) and np.isclose(g.x_wake[0] - 1, g.dt / 4)
    assert g.wake == 300 and np.isclose(g.wake_length, 20.0)  # 10 chords at that spacing
    with pytest.raises(ValueError, match="layout must be one of uniform, resolved"):
        VortexLatticeGeometry(8, 16, layout="cosine")
    with pytest.raises(ValueError, match="needs a flap hinge"):
        VortexLatticeGeometry(8, 16, layout="resolved")
    with pytest.raises(ValueError, match="rate_correction is for equal panels"):
        VortexLatticeGeometry(8, 16, hinge=C, layout="resolved", rate_correction=True)
    lattice = VortexLattice(hinge=C, layout="resolved")
    assert lattice.n_states == 340 and lattice.state_names[320] == "gamma_p0"


def test_dense_operator_and_synthesis_agree_on_resolved_panels():
    inputs = ["alpha", "hdot", "alphadot", "delta", "deltadot", "gust"]
    lattice = VortexLattice(bound=6, wake=40, hinge=C, layout="resolved", inputs=inputs)
    ss, op = lattice.statespace(), lattice.operator()
    x = np.random.default_rng(0).normal(size=ss.n_states)
    assert np.allclose(op.matvec(x), ss.A @ x, atol=1e-13)
    assert np.allclose(op.rmatvec(x), ss.A.T @ x, atol=1e-13)
    assert np.allclose(op.C, ss.C, atol=1e-13) and np.allclose(op.D, ss.D, atol=1e-13)
    z = np.exp(1j * np.array([0.1, 0.5, 1.3]))
    dense = [ss.C @ np.linalg.solve(zz * np.eye(ss.n_states) - ss.A, ss.B) + ss.D for zz in z]
    assert np.allclose(op.transfer(z), np.array(dense), atol=1e-12)
    base = VortexLattice(bound=6, wake=20, hinge=C, layout="resolved").operator()
    c = np.random.default_rng(1).normal(size=(5, base.n_inputs, 2))
    X, ref = base.B.copy(), np.zeros((base.N, 2))
    for j in range(5):
        ref += X @ c[j]
        X = base.matvec(X)
    assert np.allclose(base.primal_combination(np.eye(base.n_inputs), c, 4096), ref)


def test_resolved_lattice_refines_into_the_same_layout():
    m = refined(VortexLattice(bound=10, hinge=C, layout="resolved"), 2)
    assert m.geometry.layout == "resolved" and m.geometry.bound == 20
    assert np.array_equal(m.geometry.panel_edges, panel_edges(20, "resolved", C))
    assert np.isclose(m.geometry.wake_length, 20.0)  # the wake keeps its length


#: Bounds on the largest relative hinge-moment errors of the resolved lattice at the defaults
#: (M = 20, 10-chord wake) for k = 0.05, 0.2, 0.5 (docs/flap_gust.md lists every k; the
#: target is 5 %, measured 1.1 to 1.3 %), and the equal panels' that it must beat.
HINGE = {
    "flap": (0.015, 0.15),
    "pitch": (0.015, 0.24),
    "plunge": (0.015, 0.4),
    "gust": (0.015, 0.7),
}


@pytest.mark.parametrize("name", ["flap", "pitch", "plunge", "gust"])
def test_hinge_moment_and_lift_at_the_defaults_against_exact_theory(name):
    resolved = VortexLattice(elastic_axis=E, hinge=C, layout="resolved")
    assert resolved.geometry.bound == 20
    err = _errors(resolved, name, "hinge_moment").max()
    uniform = _errors(VortexLattice(elastic_axis=E, hinge=C), name, "hinge_moment").max()
    bound, equal = HINGE[name]
    assert err < bound and uniform > equal and uniform > 10 * err, (err, uniform)
    lift = _errors(resolved, name, "lift").max()
    # the flap's lift at k = 0.05 is the 10-chord wake's error (its panels' part is 0.56 %)
    assert lift < (0.0125 if name == "flap" else 0.01), lift


def test_resolved_lattice_converges_at_second_order():
    # with the newest wake vortex's share of the plate loaded; a wake spacing other than the
    # trailing-edge panel's would make it stop converging
    lattices = [
        VortexLattice(bound=m, elastic_axis=E, hinge=C, layout="resolved") for m in (10, 20, 40)
    ]
    errs = [_errors(lattice, "pitch", "hinge_moment")[-1] for lattice in lattices]
    assert 3.2 < errs[0] / errs[1] < 5 and 3.2 < errs[1] / errs[2] < 5, errs


def test_flutter_at_a_high_reduced_frequency_within_two_percent():
    # mu = 2, w_h/w_a = 1: the exact 3-DOF flutter (Theodorsen p-k) is at k_F = 1.34, where
    # the equal panels' first-order rate term puts the lattice 15 % off
    section = FlappedSection(mass_ratio=2, frequency_ratio=1.0)
    exact = theodorsen_flutter(section)
    assert exact.reduced_frequency > 1.3
    lattice = VortexLattice(elastic_axis=section.elastic_axis, hinge=section.hinge,
                            layout="resolved")  # fmt: skip
    speed, frequency = FrequencyLoop(lattice, section).flutter_near(exact.speed, exact.frequency)
    assert abs(speed / exact.speed - 1) < 0.02 and abs(frequency / exact.frequency - 1) < 0.005


def test_cli_layout_option(capsys):
    argv = ["freqresp", "--flap-hinge", "0.6", "--layout", "resolved", "--input", "flap"]
    assert main([*argv, "--output", "hinge_moment", "--no-estimate-error", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["model"]["parameters"]["layout"] == "resolved"
    with pytest.raises(SystemExit) as exc:
        main(["freqresp", "--layout", "cosine"])
    assert exc.value.code == 2
    assert "--layout" in capsys.readouterr().err


def test_grid_block_by_columns_equals_its_dense_form(monkeypatch):
    from aerorom.aero.kernel import GridBlock

    targets = np.array([-0.3, 0.2, 0.9])
    dense = GridBlock(targets, 1.01, 0.03, 50)
    monkeypatch.setattr(GridBlock, "MAX_DENSE_ENTRIES", 10)
    monkeypatch.setattr(GridBlock, "CHUNK", 7)
    chunked = GridBlock(targets, 1.01, 0.03, 50)
    assert chunked._dense is None
    x, y = np.random.default_rng(3).normal(size=(50, 2)), np.arange(3.0)
    assert np.allclose(chunked.matvec(x), dense.dense() @ x, rtol=1e-13)
    assert np.allclose(chunked.rmatvec(y), dense.dense().T @ y, rtol=1e-13)


def test_the_newest_wake_vortex_loads_the_plate_only_in_unsteady_flow(monkeypatch):
    from aerorom.aero import lattice_geometry

    def gains(share: float, k: float) -> np.ndarray:
        monkeypatch.setattr(lattice_geometry, "TRAILING_EDGE_SHARE", share)
        ss = VortexLattice(bound=10, wake=60, elastic_axis=E, hinge=C, layout="resolved")
        ss = ss.statespace()
        z = np.exp(1j * k * (1 - C) / 3)  # the time step: three flap panels at M = 10
        return ss.C @ np.linalg.solve(z * np.eye(ss.n_states) - ss.A, ss.B) + ss.D

    # steady: the newest wake vortex is zero, so its share changes nothing
    assert np.allclose(gains(0.25, 0.0), gains(0.0, 0.0), rtol=1e-12, atol=1e-12)
    # unsteady: it loads the trailing edge, most the hinge moment (the longest arm there)
    change = np.abs(gains(0.25, 0.5) - gains(0.0, 0.5)) / np.abs(gains(0.0, 0.5))
    assert change[2].max() > 5 * change[0].max() > 0
