"""The cascade's discretisation error estimate: its levels, and the estimate against the true
error, true meaning against the frequency-domain cascade theory of :mod:`aerorom.theory.cascade`
(Whitehead's method) for the loads and the k-method with those loads for the row's flutter.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from aerorom.aero import CascadeLattice
from aerorom.cases.refinement import lengthened, level_size, refined
from aerorom.cases.responses import frequency_response
from aerorom.cases.row_flutter import row_flutter
from aerorom.cli.main import main
from aerorom.structures import TunedBladeRow


def test_the_cascade_refines_and_lengthens_itself_keeping_its_row():
    row = CascadeLattice(solidity=1.5, stagger=30.0, phase=90.0, bound=10, wake=50)
    fine, long = refined(row, 2), lengthened(row, 2)
    for m in (fine, long):
        assert (m.solidity, m.stagger, m.phase) == (1.5, 30.0, 90.0) and m.is_complex
    assert level_size(fine) == {"bound": 20, "wake": 100, "wake_chords": 5.0, "states": 240}
    assert level_size(long) == {"bound": 10, "wake": 100, "wake_chords": 10.0, "states": 220}
    # the far-wake closure follows each lattice (it is not carried over as a number)
    assert fine.geometry.relaxation != row.geometry.relaxation
    given = CascadeLattice(bound=10, wake=50, relaxation=0.9)
    assert refined(given, 2).geometry.relaxation == pytest.approx(0.95)  # same decay per time
    assert lengthened(given, 2).geometry.relaxation == 0.9


def test_the_load_estimate_brackets_the_true_error_of_a_staggered_row():
    row = CascadeLattice(stagger=30.0, bound=10, wake=50)  # the defaults but the panels
    r = frequency_response(row, "pitch", "lift", [0.3])
    true = abs(r["full"][0] - r["exact"][0]) / abs(r["exact"][0])
    est = r["discretisation"]["response"]
    estimated = est["relative_error"]  # |error| / |estimate|
    assert 0.005 < true < 0.05 and 0.5 < estimated / true < 2, (true, estimated)
    assert est["status"] == "measured" and 0.7 < est["order"] < 1.3  # first order in M


def test_row_flutter_estimate_and_accuracy_against_the_exact_flutter():
    row = TunedBladeRow()  # the note's section on every blade
    aero = CascadeLattice(phase=180.0, bound=10, wake=50)
    speeds = np.linspace(1.0, 2.5, 16)
    plain = row_flutter(aero, row, speeds=speeds, blocks=("exact", "full"))
    assert plain.discretisation is None  # off by default for a row: it costs more than the answer
    r = row_flutter(aero, row, speeds=speeds, blocks=("exact", "full"), discretisation=True)
    exact, full = r.speed("exact"), r.speed("full")
    block = r.discretisation["speed"]
    true = full / exact - 1
    estimated = block["error"] / block["estimate"]
    assert abs(true) > 0.005 and 0.5 < estimated / true < 2, (true, estimated)
    acc = row_flutter(aero, row, speeds=speeds, blocks=("exact", "full"), accuracy=0.005)
    reached = acc.discretisation["accuracy"]
    assert reached["reached"] and reached["level"] >= 1
    assert abs(acc.speed("full") / exact - 1) < 0.005 < abs(true)


def test_cli_row_flutter_estimates_on_request(capsys):
    argv = ["flutter", "--model", "cascade", "--phase", "180", "--bound", "10", "--wake", "50"]
    assert main([*argv, "--json"]) == 0
    assert json.loads(capsys.readouterr().out).get("discretisation") is None
    assert main([*argv, "--estimate-error"]) == 0
    out = capsys.readouterr().out
    assert "discretisation (M = 10, 20, 40; wake 5, 10, 20 chords): V_F of the full model" in out
