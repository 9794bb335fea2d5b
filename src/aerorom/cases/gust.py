"""Gust response of a section, full and reduced aerodynamics: the workflow of ``aerorom gust``.

:func:`gust_response` gives the model its gust input (:meth:`~aerorom.aero.VortexLattice.
with_gust`), reduces it to ``aero_states`` by ``method`` and couples both to the structure at
one reduced velocity: peaks in a ``1 - cos`` gust and RMS in von Kármán or Dryden turbulence
(:func:`aerorom.aeroelastic.gust_study.compare_gust`; equations and units in
``docs/aeroelasticity.md``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from aerorom.aeroelastic.gust_study import compare_gust
from aerorom.cases.accuracy import refine_to_accuracy
from aerorom.cases.discretisation import gust_levels, refinable
from aerorom.limits import MAX_REFINED_STATES
from aerorom.methods import method_named

__all__ = ["GustResult", "gust_response"]


@dataclass(frozen=True)
class GustResult:
    """The answer of :func:`gust_response`.

    Attributes
    ----------
    study : GustComparison
        Full against reduced: peaks, RMS, time and frequency responses.
    reduction : ReductionResult
        The reduced model and what the method learned.
    discretisation : dict or None
        The full model's peaks and RMS on refined lattices and Richardson's estimates
        (``None`` when not estimated).
    model : AeroModel
        The full aerodynamic model (with its gust input; the refined lattice after
        ``accuracy``).
    """

    study: Any
    reduction: Any
    discretisation: dict[str, Any] | None
    model: Any


def gust_response(
    aero: Any,
    structure: Any,
    *,
    aero_states: int = 12,
    method: str = "balanced",
    speed: float = 1.5,
    gradient: float = 10.0,
    amplitude: float = 0.01,
    duration: float = 150.0,
    spectrum: str = "von-karman",
    scale: float = 100.0,
    sigma: float = 0.01,
    discretisation: bool = True,
    accuracy: float | None = None,
    max_states: int | None = MAX_REFINED_STATES,
) -> GustResult:
    """The full and reduced gust responses of ``structure`` with ``aero`` at reduced
    velocity ``speed`` (:class:`GustResult`).

    With ``discretisation`` (default, for a lattice) the comparison's ``discretisation``
    attribute holds the full model's peaks and RMS on the lattice refined twice and four
    times and Richardson's estimates (:func:`aerorom.cases.discretisation.gust_levels`);
    ``accuracy`` refines the lattice first until every estimated relative error is at most
    ``accuracy`` (up to ``max_states`` states), and both models are then the refined
    lattice's.

    Examples
    --------
    >>> from aerorom import VortexLattice
    >>> from aerorom.structures import TypicalSection
    >>> r = gust_response(VortexLattice(bound=8, wake=40), TypicalSection(),
    ...                   aero_states=10, duration=20.0)
    >>> r.reduction.order, sorted(r.study.peak_errors())[:2], r.discretisation["ratio"]
    (10, ['alpha', 'lift'], 2)
    """
    options = dict(speed=speed, gradient=gradient, amplitude=amplitude, duration=duration,
                   spectrum=spectrum, scale=scale, sigma=sigma)  # fmt: skip
    lattice = refinable(aero)
    if accuracy is not None and lattice is None:
        raise ValueError(
            f"accuracy needs a lattice model (its panels are refined), got {aero.kind}"
        )
    estimate = None
    if accuracy is not None:
        levels = gust_levels(aero, structure, **options)
        acc = refine_to_accuracy(levels, accuracy, max_states=max_states)
        aero = acc.model
        estimate = acc.block()
    with_gust = getattr(aero, "with_gust", None)
    model = with_gust() if callable(with_gust) else aero
    if "gust" not in model.input_names:
        raise ValueError(f"model {getattr(model, 'kind', '?')} has no gust input")
    full = model.statespace()
    if aero_states == "auto" or not 1 <= int(aero_states) <= full.n_states:
        raise ValueError(
            f"aero_states must be an integer in 1..{full.n_states} (the full model's states), "
            f"got {aero_states!r}"
        )
    structure = structure.for_model(model) if hasattr(structure, "for_model") else structure
    rom = method_named(method)(full, int(aero_states))
    study = compare_gust(
        full,
        rom.model,
        structure,
        speed,
        gradient,
        amplitude,
        duration,
        spectrum=spectrum,
        scale=scale,
        sigma=sigma,
    )
    if discretisation and estimate is None and lattice is not None:
        estimate = gust_levels(aero, structure, **options).block()
    return GustResult(study, rom, estimate, model)
