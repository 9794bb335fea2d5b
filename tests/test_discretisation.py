"""The discretisation estimates: Richardson with a measured order, the refined lattices through
their exact transfer function, and the estimated error against the true one (exact theory).

The references are independent of the lattice: Theodorsen's flutter (p-k with exact ``C(k)``,
:func:`aerorom.aeroelastic.theodorsen_flutter`), Wagner's function, Theodorsen's flap loads;
the frequency-domain loop is checked against the dense coupled model it replaces.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from aerorom import VortexLattice
from aerorom.aero import GolandWing
from aerorom.aeroelastic import AeroelasticSystem, theodorsen_flutter
from aerorom.aeroelastic.certify import flutter_search
from aerorom.aeroelastic.frequency_loop import FrequencyLoop
from aerorom.aeroelastic.gust_response import (
    gust_closed_loop,
    gust_time_response,
    one_minus_cosine_gust,
)
from aerorom.aeroelastic.gust_study import compare_gust
from aerorom.cases import section_flutter
from aerorom.cases.accuracy import Accuracy, refine_to_accuracy
from aerorom.cases.discretisation import (
    flutter_levels,
    gust_levels,
    indicial_levels,
    response_levels,
)
from aerorom.cases.gust import gust_response
from aerorom.cases.refinement import level_size, levels, refined, richardson
from aerorom.cases.responses import frequency_response, indicial_response
from aerorom.cli.main import main
from aerorom.structures import FlappedSection, GolandBeam, TypicalSection
from aerorom.theory import wagner_function
from aerorom.theory.responses import thin_airfoil_response


# ---------------------------------------------------------------------- Richardson
@pytest.mark.parametrize("order", [0.5, 1.0, 1.5, 2.0])
def test_richardson_recovers_the_limit_and_the_order_of_a_power_law(order):
    q = [3.0 + 0.7 * (0.5**j) ** order for j in range(3)]
    e = richardson(q)
    assert e.status == "measured"
    assert e.order == pytest.approx(order, rel=1e-12)
    assert e.estimate == pytest.approx(3.0, rel=1e-13)
    assert e.error == pytest.approx(0.7, rel=1e-11)


def test_richardson_on_arrays_uses_one_order_and_complex_values():
    h = 0.5 ** np.arange(3)
    limit = np.array([1.0 + 2j, -0.5j, 4.0])
    q = [limit + (0.3 - 0.1j) * hh * np.array([1.0, 2.0, -1.0]) for hh in h]
    e = richardson(q)
    assert e.status == "measured" and e.order == pytest.approx(1.0, rel=1e-12)
    np.testing.assert_allclose(e.estimate, limit, atol=1e-13)
    assert e.largest_relative_error(pointwise=False) == pytest.approx(
        np.abs(q[0] - limit).max() / np.abs(limit).max()
    )


def test_richardson_says_when_the_levels_are_not_asymptotic_or_agree():
    wobbly = richardson([1.0, 1.2, 1.1])  # the differences shrink and change sign
    assert wobbly.status == "oscillating" and wobbly.estimate == 1.1
    assert wobbly.error == pytest.approx(-0.1)
    growing = richardson([1.0, 1.1, 1.3])
    assert growing.status == "not-asymptotic" and growing.estimate == 1.3
    flat = richardson([2.0, 2.0 + 1e-15, 2.0])
    assert flat.status == "converged" and flat.order is None
    with pytest.raises(ValueError, match="at least 3 levels"):
        richardson([1.0, 2.0])


# ---------------------------------------------------------------------- refinement
def test_refined_lattice_keeps_the_wake_length_hinge_inputs_and_decay_rate():
    base = VortexLattice(bound=10, wake=35, relaxation=0.9, hinge=0.5, inputs=["alpha", "gust"])
    fine = refined(base, 4)
    g, f = base.geometry, fine.geometry
    assert (f.bound, f.wake, f.hinge) == (40, 140, 0.5)
    assert f.wake_length == pytest.approx(g.wake_length)
    assert fine.input_names == ("alpha", "gust")
    assert (1 - f.relaxation) / f.dt == pytest.approx((1 - g.relaxation) / g.dt)
    default = refined(VortexLattice(bound=10, wake=40), 2).geometry
    assert default.relaxation == pytest.approx(1 - 1 / 80)  # the default stays the default
    assert [level_size(m)["bound"] for m in levels(VortexLattice(bound=6, wake=12))] == [6, 12, 24]


def test_refined_wing_doubles_panels_strips_and_wake_rows():
    wing = GolandWing(chordwise=4, spanwise=4)
    fine = refined(wing, 2)
    assert type(fine) is GolandWing
    assert level_size(fine) == {
        "chordwise": 8,
        "spanwise": 8,
        "wake": 2 * wing.lattice.wake,
        "wake_chords": wing.lattice.wake / 4,
        "states": fine.n_states,
    }


def test_models_without_levels_are_refused_in_one_line():
    from aerorom.aero.theodorsen_jones import theodorsen_jones

    with pytest.raises(ValueError, match="no discretisation levels"):
        refined(theodorsen_jones(), 2)


# ---------------------------------------------------------------------- the frequency loop
@pytest.mark.parametrize(
    "section",
    [TypicalSection(), FlappedSection(), TypicalSection(20, 0.4, -0.1, 0.5, -0.2)],
    ids=["table1", "flapped", "beyond-divergence"],
)
def test_frequency_loop_flutter_is_the_dense_coupled_models(section):
    lattice = VortexLattice(
        bound=10,
        wake=100,
        elastic_axis=section.elastic_axis,
        hinge=getattr(section, "hinge", None),
    )
    full = AeroelasticSystem(lattice.statespace(), section)
    dense = flutter_search(full, np.linspace(0.5, 6.0, 56)).point
    v, w = FrequencyLoop(lattice, section).flutter_near(dense.speed * 1.05, dense.frequency)
    assert v == pytest.approx(dense.speed, rel=1e-8)
    assert w == pytest.approx(dense.frequency, rel=1e-7)


def test_frequency_loop_gust_response_is_the_dense_closed_loops():
    lattice = VortexLattice(bound=10, wake=60, hinge=0.6, gust=True)
    section = FlappedSection()
    loop = FrequencyLoop(lattice, section)
    closed = gust_closed_loop(AeroelasticSystem(lattice.statespace(), section), 1.5)
    assert loop.outputs == closed.output_names and loop.inputs == closed.input_names
    k = np.array([0.0, 0.05, 0.4, 1.5])
    H = closed.frequency_response(k)
    np.testing.assert_allclose(loop.response(1j * k, 1.5), H, atol=1e-11 * np.abs(H).max())
    s = np.arange(0.0, 60.0, lattice.dt)
    w = one_minus_cosine_gust(s, 5.0, 0.01)
    y = gust_time_response(closed, s, w)
    Y = np.column_stack([y.outputs[n] for n in closed.output_names])
    np.testing.assert_allclose(loop.time_response(1.5, w, "gust"), Y, atol=1e-11)


# ---------------------------------------------------------------------- estimates vs truth
def test_flutter_estimate_brackets_the_true_error_of_the_default_lattice():
    # the default lattice (M = 20, 10-chord wake) on the note's section; truth: exact p-k
    section = TypicalSection()
    exact = theodorsen_flutter(section)
    result = section_flutter(VortexLattice(), section, blocks=("theodorsen", "reduced"))
    est = result.discretisation
    assert [lv["bound"] for lv in est["levels"]] == [20, 40, 80, 20, 20]
    assert [lv["wake_chords"] for lv in est["levels"]] == [10, 10, 10, 20, 40]
    for q, true in (("speed", exact.speed), ("frequency", exact.frequency)):
        block = est[q]
        assert block["status"] == "measured" and 0.7 < block["order"] < 1.2
        assert block["panels"]["status"] == "measured"
        chosen = block["levels"][0]["value"]
        ratio = block["error"] / (chosen - true)
        assert 0.5 < ratio < 2.0, (q, ratio)
    # the chosen level is the full lattice's own crossing (the dense model's, 1.999986)
    assert est["speed"]["levels"][0]["value"] == pytest.approx(1.9999864, rel=1e-6)


def test_flap_hinge_moment_estimate_brackets_the_true_error():
    k = np.array([0.1, 0.3, 0.5])
    lattice = VortexLattice(bound=20, wake=200, hinge=0.6)
    e = response_levels(lattice, "flap", "hinge_moment", k).estimates()["response"]
    true = e.values[0] - thin_airfoil_response("flap", "hinge_moment", k, -0.1, 0.6)
    ratio = np.abs(e.error) / np.abs(true)
    assert e.status == "measured" and np.all((ratio > 0.5) & (ratio < 2.0)), ratio


def test_wagner_estimate_brackets_the_true_error_at_early_times():
    e = indicial_levels(VortexLattice(bound=10, wake=100), "wagner", 51).estimates()["lift"]
    s = 0.2 * np.arange(1, 51)
    true = e.values[0] - wagner_function(s)
    early = (s >= 0.4) & (s <= 4.0)  # later the 10-chord wake, not the panels, sets the error
    ratio = np.abs(e.error[early]) / np.abs(true[early])
    assert e.status == "measured" and np.all((ratio > 0.5) & (ratio < 2.0)), ratio


def test_markov_indicial_levels_are_the_dense_simulation():
    model = VortexLattice(bound=10, wake=60)
    for kind in ("wagner", "kussner"):
        lv = indicial_levels(model, kind, 41)
        dense = indicial_response(model, kind, 41, discretisation=False)["full"]
        skip = 1 if kind == "wagner" else 0
        np.testing.assert_allclose(lv.value(0)["lift"], dense[skip:], atol=1e-11)


def test_gust_levels_start_from_the_gust_studys_answer():
    lattice = VortexLattice(bound=8, wake=60, hinge=0.6)
    section = FlappedSection()
    options = {"speed": 1.5, "gradient": 5.0, "amplitude": 0.01, "duration": 60.0}
    value = gust_levels(lattice, section, **options).value(0)
    full = lattice.with_gust().statespace()
    study = compare_gust(full, full, section, **options)
    peaks = study.full.peaks()
    for name in study.outputs:
        assert value[f"peak_{name}"] == pytest.approx(peaks[name], rel=1e-9)
        assert value[f"rms_{name}"] == pytest.approx(study.rms["full"][name], rel=1e-8)


def test_wing_levels_start_from_the_full_uvlm_crossing():
    wing, beam = GolandWing(chordwise=4, spanwise=4), GolandBeam(modes=2, elements=8)
    lv = flutter_levels(wing, beam, 150.0, 68.0, si=True)
    attached = beam.for_model(wing)
    full = AeroelasticSystem(wing.statespace(), attached)
    to_v = 1 / (attached.semichord * attached.reference_frequency)
    dense = flutter_search(full, np.linspace(100, 250, 16) * to_v).point
    assert lv.value(0)["speed"] == pytest.approx(attached.speed(dense.speed), rel=1e-7)
    assert lv.model(1).lattice.chordwise == 8


# ---------------------------------------------------------------------- accuracy
def test_accuracy_refines_until_the_estimate_is_below_the_tolerance():
    lv = flutter_levels(VortexLattice(bound=10, wake=100), TypicalSection(), 2.0, 0.61)
    acc = refine_to_accuracy(lv, 0.005)
    assert acc.reached and acc.error <= 0.005
    assert [h["bound"] for h in acc.history] == [10, 20, 40, 80]
    assert all(h["error"] > 0.005 for h in acc.history[:-1])
    for h in acc.history:
        assert h["error"] == pytest.approx(h["panel_error"] + h["wake_error"])
        assert h["wake_chords"] == 10  # the wake's own error is below tol / 2 throughout
    capped = refine_to_accuracy(lv, 0.001, max_states=300)
    assert not capped.reached and capped.limit == 300 and capped.model.n_states <= 300
    assert "not reached" in capped.message() and "--allow-large" in capped.message()


def test_accuracy_not_reached_on_equal_panels_with_a_flap_names_the_resolved_layout():
    def capped(lattice: VortexLattice) -> str:
        return Accuracy(lattice, 0, False, 0.1, 0.01, 300).message()

    flapped = capped(VortexLattice(bound=10, hinge=0.6))  # the defaults' equal panels
    assert "not reached" in flapped and "--layout resolved" in flapped
    assert "--layout" not in capped(VortexLattice(bound=10, hinge=0.6, layout="resolved"))
    assert "--layout" not in capped(VortexLattice(bound=10))  # no flap: nothing to resolve
    reached = Accuracy(VortexLattice(bound=10, hinge=0.6), 0, True, 0.001, 0.01).as_dict()
    assert (
        reached["message"].startswith("accuracy 0.01 reached")
        and "--layout" not in (reached["message"])
    )


def test_section_flutter_with_accuracy_computes_every_block_on_the_refined_lattice():
    r = section_flutter(
        VortexLattice(bound=6, wake=60), TypicalSection(), accuracy=0.02, speeds=[1.5, 2.5]
    )
    acc = r.discretisation["accuracy"]
    assert acc["reached"] and acc["level"] >= 1
    bound = acc["history"][-1]["bound"]
    assert r.header["model"]["parameters"]["bound"] == bound
    assert r.block("full")["states"] == bound + 10 * bound
    assert r.discretisation["speed"]["levels"][0]["value"] == pytest.approx(
        r.speed("full"), rel=1e-7
    )


def test_frequency_and_gust_answers_carry_the_estimate_by_default():
    r = frequency_response(VortexLattice(bound=8, wake=40), "pitch", "lift", [0.2])
    assert r["discretisation"]["response"]["status"] in ("measured", "converged")
    g = gust_response(VortexLattice(bound=8, wake=40), TypicalSection(), aero_states=8,
                      duration=30.0)  # fmt: skip
    assert {"peak_alpha", "rms_lift"} <= set(g.discretisation)
    off = frequency_response(VortexLattice(bound=8, wake=40), "pitch", "lift", [0.2],
                             discretisation=False)  # fmt: skip
    assert off["discretisation"] is None


# ---------------------------------------------------------------------- the command line
def test_cli_flutter_reports_the_estimate_in_json_and_text(capsys):
    assert main(["flutter", "--bound", "8", "--wake", "40", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)["discretisation"]
    assert set(out["speed"]) >= {"estimate", "error", "order", "levels"}
    assert main(["flutter", "--bound", "8", "--wake", "40"]) == 0
    text = capsys.readouterr().out
    assert "discretisation (M = 8, 16, 32; wake 5, 10, 20 chords)" in text


def test_cli_accuracy_at_the_size_limit_says_so_in_one_line(capsys):
    code = main(["freqresp", "--bound", "200", "--wake", "1800", "--input", "pitch",
                 "--output", "lift", "--k", "0.3", "--accuracy", "1e-9", "--json"])  # fmt: skip
    err = capsys.readouterr().err
    assert code == 0
    assert err.count("\n") == 1 and "not reached" in err and "--allow-large" in err


def test_cli_refuses_accuracy_without_the_estimate(capsys):
    code = main(["flutter", "--bound", "6", "--wake", "12", "--accuracy", "0.1",
                 "--no-estimate-error"])  # fmt: skip
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and "--no-estimate-error" in err
