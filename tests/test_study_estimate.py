"""A study's points with their discretisation error estimate (``--estimate-error``): the same
estimate as ``aerorom flutter`` gives for the point alone, and within a factor 2 of the true
error against Theodorsen's exact flutter (NACA Report 496, by the p-k method)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from aerorom.aeroelastic import theodorsen_flutter
from aerorom.cli.main import main
from aerorom.structures import TypicalSection
from aerorom.studies import Study, run_study

BASE = {"bound": 10, "wake": 100}


def test_study_points_carry_the_estimate_of_the_single_command(capsys):
    study = Study.grid({"mu": [10.0, 40.0]}, base=BASE, aero=("full",), estimate=True)
    frame = run_study(study, scheduler="sync").frame
    for mu, row in zip((10.0, 40.0), frame.itertuples(), strict=True):
        # the point alone, by the command (its defaults but the lattice)
        argv = ["flutter", "--bound", "10", "--wake", "100", "--mass-ratio", str(mu), "--json"]
        assert main(argv) == 0
        single = json.loads(capsys.readouterr().out)["discretisation"]["speed"]
        estimated = single["error"] / single["estimate"]
        assert row.discretisation_speed_error == pytest.approx(estimated, rel=1e-6)
        assert row.discretisation_status == "measured"
        true = row.full_speed / theodorsen_flutter(TypicalSection(mass_ratio=mu)).speed - 1
        assert 0.5 < row.discretisation_speed_error / true < 2, (mu, true)
        assert np.isfinite(row.discretisation_frequency_error)


def test_the_estimate_changes_the_points_keys_and_is_off_by_default():
    plain = Study.grid({"mu": [10.0]}, base=BASE)
    assert not plain.estimate and "estimate" not in plain.settings()
    estimated = Study.grid({"mu": [10.0]}, base=BASE, estimate=True)
    assert estimated.keys != plain.keys  # a checkpoint without estimates is not reused
    assert "discretisation_speed_error" not in run_study(plain, scheduler="sync").frame
    with pytest.raises(ValueError, match="estimate must be True or False"):
        Study.grid({"mu": [10.0]}, base=BASE, estimate="yes")


def test_a_deck_has_no_estimate_to_ask_for(capsys):
    deck = str(Path(__file__).parent / "data" / "goland_wing_4x4.bdf")
    with pytest.raises(SystemExit) as exc:
        main(["study", "--model", "nastran", "--deck", deck, "--estimate-error"])
    assert exc.value.code == 2  # a deck's panels are read as they are: nothing to refine
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--estimate-error" in err
