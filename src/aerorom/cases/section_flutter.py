"""Flutter of a 2-D section (typical or flapped), full and reduced, with the exact reference.

:func:`section_flutter` is the one place this workflow is written; ``aerorom flutter``, the
studies, ``aerorom reproduce`` and the scripts call it. For a section (a
:class:`~aerorom.structures.TypicalSection` or :class:`~aerorom.structures.FlappedSection`)
and a 2-D aerodynamic model it computes, as asked:

* ``theodorsen`` - the exact reference: Theodorsen's loads by the p-k method
  (:func:`aerorom.aeroelastic.theodorsen_flutter`) and the exact divergence speed;
* ``full`` - the section coupled to the full model
  (:class:`aerorom.aeroelastic.AeroelasticSystem`), its flutter searched over the speeds and,
  when no crossing lies there, beyond them up to the documented limit
  (:func:`aerorom.aeroelastic.certify.speed_limit`, guided by the reference);
* ``reduced`` - the same with a reduced model: ``aero_states="auto"`` is the smallest order
  whose flutter and divergence the full model certifies
  (:func:`aerorom.aeroelastic.certify.certified_flutter`); a fixed order is certified too
  when the full model is computed, and otherwise reported without a certificate.

Speeds are reduced velocities ``V = U/(b omega_alpha)``, frequencies ``omega/omega_alpha``.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable, Sequence
from typing import Any

import numpy as np

from aerorom.aeroelastic.certify import flutter_search
from aerorom.aeroelastic.coupling import AeroelasticSystem
from aerorom.aeroelastic.sweep import DEFAULT_SPEEDS
from aerorom.aeroelastic.theodorsen_flutter import theodorsen_divergence, theodorsen_flutter
from aerorom.cases.blocks import (
    accuracy_lattice,
    certified_block,
    estimate_block,
    full_block,
    reference_limit,
)
from aerorom.cases.results import FlutterResult
from aerorom.cases.settings import AERO_STATES
from aerorom.limits import MAX_REFINED_STATES
from aerorom.statespace import StateSpace, as_statespace

__all__ = ["BLOCKS", "NAME", "UNITS", "run", "section_flutter"]

#: The workflow's name (``aerorom.cases.flutter.workflow_for``).
NAME = "section"

#: The blocks a section flutter analysis can compute, in order.
BLOCKS: tuple[str, ...] = ("theodorsen", "full", "reduced")

#: Units of the speeds and frequencies.
UNITS = {"speed": "U/(b omega_alpha)", "frequency": "omega/omega_alpha"}


def _dense(aero: Any, section: Any) -> StateSpace:
    """The dense model with the inputs the section drives (a gust input would only cost
    reduced states)."""
    full = aero if isinstance(aero, StateSpace) else None
    if full is None:
        build = getattr(aero, "statespace", None)
        full = build() if callable(build) else as_statespace(aero)
    driven = [u for u in full.input_names if u in section.motion_map()]
    return full.select(inputs=driven) if len(driven) != full.n_inputs else full


def _reference(section: Any) -> dict[str, Any]:
    try:
        theo = theodorsen_flutter(section).as_dict()
        theo["status"] = "flutter"
    except ValueError as exc:
        if "no flutter" not in str(exc):
            raise
        theo = {"speed": None, "frequency": None, "status": "none-below-limit"}
    theo["divergence"] = theodorsen_divergence(section)
    return theo


def section_flutter(
    aero: Any,
    section: Any,
    *,
    aero_states: int | str = "auto",
    method: str = "balanced",
    speeds: Iterable[float] | None = None,
    blocks: Sequence[str] = BLOCKS,
    progress: bool = False,
    truncate: Callable[[int], Any] | None = None,
    reduced: Any = None,
    model: dict[str, Any] | None = None,
    full_given: tuple[Any, Any] | None = None,
    discretisation: bool = True,
    accuracy: float | None = None,
    max_states: int | None = MAX_REFINED_STATES,
) -> FlutterResult:
    """Flutter and divergence of ``section`` with the aerodynamic model ``aero``.

    Parameters
    ----------
    aero : AeroModel, StateSpace or system
        The full aerodynamic model (its inputs the section drives are used).
    section : TypicalSection or FlappedSection
        The structure.
    aero_states : int or "auto"
        Order of the reduced model (module docstring).
    method : str
        Reduction method (:data:`aerorom.methods.METHODS`).
    speeds : iterable of float, optional
        Increasing reduced velocities of the sweep (default ``0.25 .. 3``, 56); the search
        continues beyond them up to the documented limit if no crossing lies there.
    blocks : sequence of str
        Which of ``theodorsen``, ``full``, ``reduced`` to compute.
    progress : bool
        Progress bar of the full sweep on stderr.
    truncate : callable, optional
        ``order -> ReductionResult`` already prepared (one balancing shared by many calls).
    reduced : ReductionResult or StateSpace, optional
        A reduced model already built (fixed order; a study shares one per group).
    model : dict, optional
        How to describe the aerodynamic model in the result (default ``aero.describe()``).
    full_given : (AeroelasticSystem, FlutterSearch), optional
        The full coupled system and its search from an earlier call on the same model and
        section (they are reused, not recomputed).
    discretisation : bool
        Estimate the full model's discretisation error (default): the flutter point on the
        lattice refined twice and four times and Richardson's estimate
        (:func:`aerorom.cases.discretisation.flutter_levels`; needs a lattice model, or a
        dense model whose ``source`` is one).
    accuracy : float, optional
        Refine the lattice first, by factors of two, until the estimated relative error of
        the flutter speed and frequency is at most ``accuracy``
        (:func:`aerorom.cases.accuracy.refine_to_accuracy`); every block is then
        computed on the refined lattice.
    max_states : int or None
        The largest lattice ``accuracy`` refines to (default
        :data:`aerorom.limits.MAX_REFINED_STATES`; ``None``: no limit).

    Returns
    -------
    FlutterResult

    Examples
    --------
    >>> from aerorom import VortexLattice
    >>> from aerorom.structures import TypicalSection
    >>> r = section_flutter(VortexLattice(bound=10, wake=100), TypicalSection())
    >>> r.certificate.certified, abs(r.speed("reduced") / r.speed("theodorsen") - 1) < 0.02
    (True, True)
    """
    unknown = [b for b in blocks if b not in BLOCKS]
    if unknown or not blocks:
        raise ValueError(f"blocks must name some of {', '.join(BLOCKS)}, got {list(blocks)}")
    aero_states = AERO_STATES.check(aero_states)
    t0 = time.perf_counter()
    seconds: dict[str, float] = {}
    v = np.asarray(DEFAULT_SPEEDS if speeds is None else list(speeds), dtype=float)
    eager = "theodorsen" in blocks or accuracy is not None
    theo, limit = reference_limit(lambda: _reference(section), section, float(v[-1]), eager,
                                  seconds)  # fmt: skip
    refined = None
    if accuracy is not None:
        given = (full_given, reduced, truncate)
        refined = accuracy_lattice(aero, section, theo, accuracy, max_states, seconds, given)
        aero = refined.model
        if model is not None:
            model = {**_describe(aero), "size": size_line(aero)}
    need_full = "full" in blocks or ("reduced" in blocks and reduced is None)
    full = None
    if full_given is None and (need_full or aero_states == "auto"):
        full = _dense(aero, section)
    out: dict[str, dict[str, Any]] = {}
    details: dict[str, Any] = {"limit": limit}
    sweep: dict[str, Any] = {"speed": v.tolist()}
    if "theodorsen" in blocks:
        out["theodorsen"] = theo
    full_sys = full_search = None
    if full_given is not None:
        full_sys, full_search = full_given
        full = full_sys.aero
        details["full_system"] = full_sys
    elif full is not None:
        full_sys = AeroelasticSystem(full, section)
        details["full_system"] = full_sys
    record = (out, sweep, details, seconds)
    if "full" in blocks and full_given is None:
        full_search = full_block(full, full_sys, v, limit, record, progress)
    certificate = None
    if "reduced" in blocks:
        if reduced is not None and full_sys is None:  # a given ROM, nothing to certify it
            t = time.perf_counter()
            rom = reduced.model if hasattr(reduced, "model") else reduced
            red_sys = AeroelasticSystem(rom, section)
            search = flutter_search(red_sys, v, limit)
            out["reduced"] = {
                **search.as_dict(),
                "states": rom.n_states,
                "order_choice": "fixed",
                "method": getattr(reduced, "method", method),
                "coupled_states": red_sys.n_states,
                "divergence": red_sys.divergence_speed(),
                "certificate": None,
            }
            details.update(reduced_search=search, reduced_system=red_sys)
            sweep["reduced"] = search.sweep.as_dict()
            seconds["reduced"] = time.perf_counter() - t
        else:
            if reduced is not None:
                prepared = reduced
                truncate = (lambda r, given=prepared: given) if truncate is None else truncate
            certificate = certified_block(
                full,
                section,
                aero_states,
                method,
                v,
                limit,
                full_sys,
                full_search,
                truncate,
                record,
            ).certificate
    estimate = estimate_block(aero, section, refined, discretisation, record, "theodorsen")
    seconds["total"] = time.perf_counter() - t0
    header = {
        "model": model if model is not None else _describe(aero),
        "section": section.as_dict(),
        "structure": {"kind": getattr(section, "kind", ""), **section.as_dict()},
    }
    result = FlutterResult(UNITS, out, "theodorsen", header, sweep, seconds, certificate, details)
    result.discretisation = estimate
    return result


def size_line(aero: Any) -> str:
    """One line naming the model and its size."""
    line = getattr(aero, "size_line", None)
    return line() if callable(line) else f"{getattr(aero, 'kind', '?')}: {aero.n_states} states"


def _describe(aero: Any) -> dict[str, Any]:
    describe = getattr(aero, "describe", None)
    if callable(describe):
        return describe()
    source = getattr(aero, "source", None)
    if source is not None and callable(getattr(source, "describe", None)):
        return source.describe()
    return {"kind": type(aero).__name__}


#: The workflow's entry point (:func:`aerorom.cases.flutter`).
run = section_flutter
