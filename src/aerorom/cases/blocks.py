"""The blocks every lattice flutter workflow shares: the full model's sweep, the reduced
model certified against it, and the full model's discretisation error.

:func:`full_block` sweeps the full aeroelastic system (:func:`aerorom.aeroelastic.certify.
flutter_search`) and records its point, states and divergence; :func:`certified_block` reduces
the aerodynamics, sweeps the reduced system and certifies its flutter against the full one
(:func:`aerorom.aeroelastic.certify.certified_flutter`); :func:`accuracy_lattice` refines the
lattice first until its estimated error is below a tolerance, and :func:`estimate_block` is
the estimate of the lattice's error (:mod:`aerorom.cases.discretisation`). Each writes its
entry of the workflow's ``out`` (the JSON blocks), ``sweep``, ``details`` and ``seconds``.
Used by :mod:`aerorom.cases.section_flutter` and :mod:`aerorom.cases.row_flutter`.
"""

from __future__ import annotations

import functools
import time
from collections.abc import Callable
from typing import Any

from aerorom.aeroelastic.certify import CertifiedFlutter, certified_flutter, flutter_search
from aerorom.aeroelastic.search import speed_limit
from aerorom.cases.accuracy import Accuracy, section_accuracy
from aerorom.cases.discretisation import section_estimate

__all__ = [
    "accuracy_lattice",
    "certified_block",
    "estimate_block",
    "full_block",
    "reference_limit",
]


def reference_limit(
    reference: Callable[[], dict[str, Any]],
    structure: Any,
    end: float,
    eager: bool,
    seconds: dict[str, float],
) -> tuple[dict[str, Any] | None, float | Callable[[], float]]:
    """The workflow's exact reference (``reference()``: Theodorsen's p-k for a section, the
    cascade's k-method for a blade row) and the documented limit of its flutter searches,
    :func:`aerorom.aeroelastic.search.speed_limit` from the reference's flutter and
    divergence speeds. The reference is most of a study point's time: unless the answer
    shows it (``eager``), it is computed only if a search needs the limit (no crossing in the
    speeds), and the limit is returned as a function for :func:`~aerorom.aeroelastic.
    search.flutter_search`."""
    if eager:
        t = time.perf_counter()
        ref = reference()
        seconds["reference"] = time.perf_counter() - t
        return ref, speed_limit(structure, end, (ref["speed"], ref["divergence"]))
    once = functools.cache(reference)

    @functools.cache
    def limit() -> float:
        ref = once()
        return speed_limit(structure, end, (ref["speed"], ref["divergence"]))

    return None, limit


def accuracy_lattice(
    aero: Any,
    structure: Any,
    reference: dict[str, Any],
    tol: float,
    max_states: int | None,
    seconds: dict[str, float],
    given: tuple[Any, ...] = (),
) -> Accuracy:
    """The lattice behind ``aero`` refined until the flutter point's estimated relative
    error is at most ``tol`` (:func:`aerorom.cases.accuracy.section_accuracy`, from the
    ``reference`` block's point); ``given`` are the workflow's shared models (a full system,
    a reduced model, a truncation), which a refined lattice cannot use."""
    if any(g is not None for g in given):
        raise ValueError("accuracy refines the lattice: give no full_given, reduced or truncate")
    t = time.perf_counter()
    refined = section_accuracy(aero, structure, reference, tol, max_states)
    seconds["accuracy"] = time.perf_counter() - t
    return refined


def estimate_block(
    aero: Any,
    structure: Any,
    refined: Accuracy | None,
    discretisation: bool,
    record: tuple[dict, dict, dict, dict],
    reference: str,
) -> dict[str, Any] | None:
    """The discretisation block of the answer: that of the lattice ``accuracy`` reached, else
    (with ``discretisation``) the estimate from the full model's flutter point
    (:func:`aerorom.cases.discretisation.section_estimate`), else ``None``."""
    out, _, details, seconds = record
    if refined is not None:
        details["accuracy"] = refined
        return refined.block()
    if not discretisation:
        return None
    t = time.perf_counter()
    estimate = section_estimate(aero, structure, out, reference=reference)
    seconds["discretisation"] = time.perf_counter() - t
    return estimate


def full_block(
    full: Any,
    full_sys: Any,
    speeds: Any,
    limit: float,
    record: tuple[dict, dict, dict, dict],
    progress: Callable[[str], None] | None = None,
) -> Any:
    """Sweep the full system ``full_sys`` (aerodynamics ``full``) over ``speeds`` up to
    ``limit``; ``record`` is the workflow's ``(out, sweep, details, seconds)``. Returns the
    :class:`~aerorom.aeroelastic.search.FlutterSearch`."""
    out, sweep, details, seconds = record
    t = time.perf_counter()
    search = flutter_search(full_sys, speeds, limit, progress=progress)
    seconds["full_sweep"] = time.perf_counter() - t
    out["full"] = {
        **search.as_dict(),
        "states": full.n_states,
        "coupled_states": full_sys.n_states,
        "divergence": full_sys.divergence_speed(),
    }
    sweep["full"] = search.sweep.as_dict()
    details["full_search"] = search
    return search


def certified_block(
    full: Any,
    structure: Any,
    aero_states: Any,
    method: str,
    speeds: Any,
    limit: float,
    full_sys: Any,
    full_search: Any,
    truncate: Callable[[int], Any] | None,
    record: tuple[dict, dict, dict, dict],
) -> CertifiedFlutter:
    """The reduced block: :func:`~aerorom.aeroelastic.certify.certified_flutter` of ``full``
    on ``structure`` against the full system and its search; ``record`` as in
    :func:`full_block`."""
    out, sweep, details, seconds = record
    t = time.perf_counter()
    result = certified_flutter(
        full,
        structure,
        aero_states,
        method,
        speeds,
        limit,
        full_system=full_sys,
        full_search=full_search,
        truncate=truncate,
    )
    out["reduced"] = result.as_dict()
    details.update(reduced_search=result.search, reduced_system=result.system, certified=result)
    sweep["reduced"] = result.search.sweep.as_dict()
    seconds["reduced"] = time.perf_counter() - t
    return result
