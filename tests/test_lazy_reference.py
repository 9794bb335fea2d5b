"""The exact reference of a flutter workflow is computed only when the answer shows it or a
search needs its limit (it was most of a study point's time), and the answers are the same."""

from __future__ import annotations

import importlib

import numpy as np
import pytest

from aerorom import VortexLattice
from aerorom.aeroelastic.search import speed_limit
from aerorom.cases.section_flutter import section_flutter
from aerorom.structures import TypicalSection

workflow_module = importlib.import_module("aerorom.cases.section_flutter")


@pytest.fixture
def calls(monkeypatch):
    count = []
    original = workflow_module._reference

    def counted(section):
        count.append(section)
        return original(section)

    monkeypatch.setattr(workflow_module, "_reference", counted)
    return count


def test_a_crossing_within_the_speeds_needs_no_reference(calls):
    lattice = VortexLattice(bound=10, wake=100)
    kw = {"aero_states": 8, "speeds": np.linspace(0.5, 3.0, 26), "discretisation": False}
    alone = section_flutter(lattice, TypicalSection(), blocks=("reduced",), **kw)
    assert calls == [] and alone.block("reduced")["limit"] is None  # never needed
    shown = section_flutter(lattice, TypicalSection(), **kw)  # the defaults' blocks
    assert len(calls) == 1
    assert alone.speed("reduced") == shown.speed("reduced")
    assert shown.block("reduced")["limit"] == pytest.approx(speed_limit(TypicalSection(), 3.0))


def test_a_crossing_beyond_the_speeds_computes_the_limit_once(calls):
    section = TypicalSection(mass_ratio=80.0)  # flutter near V = 3.7, above the speeds
    kw = {"aero_states": 8, "speeds": np.linspace(0.5, 3.0, 26), "discretisation": False}
    lattice = VortexLattice(bound=10, wake=100)
    r = section_flutter(lattice, section, blocks=("full", "reduced"), **kw)
    assert len(calls) == 1 and r.block("full")["extended"] and r.speed("full") > 3.0
    assert r.block("full")["limit"] == pytest.approx(speed_limit(section, 3.0))
