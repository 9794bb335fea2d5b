"""Flutter of a tuned blade row (a cascade on its blades' sections), full, reduced and exact.

:func:`row_flutter` is the workflow of a cascade (:class:`aerorom.aero.CascadeLattice`) on a
:class:`~aerorom.structures.TunedBladeRow`: the row's structure at the model's interblade
phase angle (the blade's section where the model is real, its cosine and sine patterns for
the real form,
:meth:`~aerorom.structures.TunedBladeRow.for_model`), and the blocks

* ``exact`` - the reference: the k-method with the frequency-domain cascade loads of
  :mod:`aerorom.theory.cascade` for the waves travelling at ``+sigma`` and ``-sigma`` (the
  lower flutter speed; :func:`aerorom.aeroelastic.cascade_flutter.reference_flutter`) and the
  steady divergence of those loads;
* ``full`` - the row coupled to the full lattice, its flutter searched over the speeds and,
  with no crossing there, up to the documented limit;
* ``reduced`` - a balanced model of the smallest order the full model certifies
  (``aero_states="auto"``) or of a given order, checked against the full model.

Speeds are reduced velocities ``V = U/(b omega_alpha)``, frequencies ``omega/omega_alpha``,
as for a section (:mod:`aerorom.cases.section_flutter`); the coupled eigenvalues hold both
travelling waves, so every block answers for the pair ``+-sigma``.
"""

from __future__ import annotations

import functools
import time
from collections.abc import Callable, Iterable, Sequence
from typing import Any

import numpy as np

from aerorom.aeroelastic.cascade_flutter import reference_flutter
from aerorom.aeroelastic.coupling import AeroelasticSystem
from aerorom.aeroelastic.sweep import DEFAULT_SPEEDS
from aerorom.aeroelastic.theodorsen_flutter import theodorsen_divergence
from aerorom.cases.blocks import (
    accuracy_lattice,
    certified_block,
    estimate_block,
    full_block,
    reference_limit,
)
from aerorom.cases.results import FlutterResult
from aerorom.cases.section_flutter import size_line
from aerorom.cases.settings import AERO_STATES
from aerorom.limits import MAX_REFINED_STATES
from aerorom.reduction.base import ReductionResult
from aerorom.theory.cascade import cascade_loads

__all__ = ["BLOCKS", "NAME", "UNITS", "row_flutter", "run"]

#: The workflow's name (``aerorom.cases.flutter.workflow_for``).
NAME = "row"

#: The blocks of a blade-row flutter analysis, reference first.
BLOCKS: tuple[str, ...] = ("exact", "full", "reduced")

#: Units of the speeds and frequencies (those of a section).
UNITS = {"speed": "U/(b omega_alpha)", "frequency": "omega/omega_alpha"}

#: Default sweep (as for a section).
DEFAULT_SPEEDS = DEFAULT_SPEEDS


def _exact(aero: Any, blade: Any) -> dict[str, Any]:
    args = (aero.solidity, aero.stagger, aero.phase, blade)
    try:
        return dict(_reference(*args))
    except TypeError:  # a blade that cannot be hashed: computed afresh
        return dict(_reference.__wrapped__(*args))


@functools.lru_cache(maxsize=64)
def _reference(solidity: float, stagger: float, phase: float, blade: Any) -> dict[str, Any]:
    """The reference block of a row of ``blade`` sections (a pure function of the geometry
    and the blade, kept for the reduced models of one row that a comparison or a study
    flies one after the other)."""
    phases = sorted({phase, -phase if phase != 180.0 else 180.0})
    points = [reference_flutter(blade, solidity, stagger, p) for p in phases]
    found = [(p, pt) for p, pt in zip(phases, points, strict=True) if pt is not None]
    loads = cascade_loads(solidity, stagger, phase, blade.elastic_axis)
    divergence = theodorsen_divergence(blade, loads=loads)
    if not found:
        return {
            "speed": None,
            "frequency": None,
            "status": "none-below-limit",
            "divergence": divergence,
        }
    phase, (speed, frequency) = min(found, key=lambda item: item[1][0])
    return {
        "speed": speed,
        "frequency": frequency,
        "reduced_frequency": frequency / speed,
        "wave_phase": phase,
        "method": "k",
        "status": "flutter",
        "divergence": divergence,
    }


def row_flutter(
    aero: Any,
    row: Any,
    *,
    aero_states: int | str = "auto",
    method: str = "balanced",
    speeds: Iterable[float] | None = None,
    blocks: Sequence[str] = BLOCKS,
    progress: bool = False,
    model: dict[str, Any] | None = None,
    truncate: Callable[[int], Any] | None = None,
    reduced: Any = None,
    full_given: tuple[Any, Any] | None = None,
    discretisation: bool = False,
    accuracy: float | None = None,
    max_states: int | None = MAX_REFINED_STATES,
) -> FlutterResult:
    """Flutter and divergence of the tuned row ``row`` with the cascade model ``aero``
    (module docstring). ``truncate`` (``order -> ReductionResult`` of one balancing),
    ``reduced`` (a reduced model of ``aero``'s channels, used at its order) and
    ``full_given`` (the full coupled system and its search) are as for
    :func:`aerorom.cases.section_flutter.section_flutter`: a study shares them.
    ``discretisation`` (off by default: it costs several times the answer) estimates the
    full model's discretisation error on the cascade refined twice and four times and with
    its wake twice and four times as long; ``accuracy`` refines the cascade first until that
    estimate is at most ``accuracy`` (at most ``max_states`` states), as for a section.

    Examples
    --------
    >>> from aerorom.aero import CascadeLattice
    >>> from aerorom.structures import TunedBladeRow
    >>> r = row_flutter(CascadeLattice(phase=180.0, bound=10, wake=50), TunedBladeRow(),
    ...                 speeds=np.linspace(1.0, 2.5, 16))
    >>> r.certificate.certified, abs(r.speed("reduced") / r.speed("exact") - 1) < 0.02
    (True, True)
    """
    unknown = [b for b in blocks if b not in BLOCKS]
    if unknown or not blocks:
        raise ValueError(f"blocks must name some of {', '.join(BLOCKS)}, got {list(blocks)}")
    aero_states = AERO_STATES.check(aero_states)
    t0 = time.perf_counter()
    seconds: dict[str, float] = {}
    v = np.asarray(DEFAULT_SPEEDS if speeds is None else list(speeds), dtype=float)
    blade = row.blade
    eager = "exact" in blocks or accuracy is not None
    reference = functools.partial(_exact, aero, blade)
    exact, limit = reference_limit(reference, blade, float(v[-1]), eager, seconds)
    refined = None
    if accuracy is not None:
        given = (full_given, reduced, truncate)
        refined = accuracy_lattice(aero, row, exact, accuracy, max_states, seconds, given)
        aero = refined.model
        if model is not None:
            model = {**aero.describe(), "size": size_line(aero)}
    structure = row.for_model(aero)
    out: dict[str, dict[str, Any]] = {}
    if "exact" in blocks:
        out["exact"] = exact
    details: dict[str, Any] = {"limit": limit, "structure": structure}
    sweep: dict[str, Any] = {"speed": v.tolist()}
    full = aero.statespace()
    if reduced is not None:
        rom = reduced.model if hasattr(reduced, "model") else reduced
        if (rom.input_names, rom.output_names) != (full.input_names, full.output_names):
            raise ValueError(
                "reduced must be a reduced model of this cascade (its channels differ: inputs "
                f"{list(rom.input_names)}, outputs {list(rom.output_names)})"
            )
        if not hasattr(reduced, "model"):
            reduced = ReductionResult(rom, "given", full.n_states)
        truncate = (lambda r, given=reduced: given) if truncate is None else truncate
        aero_states = rom.n_states
    full_search = None
    if full_given is not None:
        full_sys, full_search = full_given
    else:
        full_sys = AeroelasticSystem(full, structure)
    details["full_system"] = full_sys
    record = (out, sweep, details, seconds)
    if "full" in blocks and full_search is None:
        full_search = full_block(full, full_sys, v, limit, record, progress)
    elif "full" in blocks:  # given: its sweep and search, no new block
        sweep["full"] = full_search.sweep.as_dict()
        details["full_search"] = full_search
    certificate = None
    if "reduced" in blocks:
        result = certified_block(
            full,
            structure,
            aero_states,
            method,
            v,
            limit,
            full_sys,
            full_search,
            truncate,
            record,
        )
        certificate = result.certificate
        if "full_search" not in details:
            details["full_search"] = result.search
    estimate = estimate_block(aero, row, refined, discretisation, record, "exact")
    seconds["total"] = time.perf_counter() - t0
    header = {
        "model": model if model is not None else aero.describe(),
        "section": blade.as_dict(),
        "structure": {"kind": getattr(row, "kind", ""), **row.as_dict()},
        "phase": aero.phase,
        "coupled_dofs": list(structure.dofs),
    }
    result = FlutterResult(UNITS, out, "exact", header, sweep, seconds, certificate, details)
    result.discretisation = estimate
    return result


#: The workflow's entry point (:func:`aerorom.cases.flutter`).
run = row_flutter
