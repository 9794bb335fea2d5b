"""One point of a study: the flutter workflow of its model, on models shared by its group.

:func:`build_models` makes what the points of one group share (the full aerodynamic model and
its ROM, or for ``aero_states="auto"`` the prepared balancing every order is cut from),
once; :func:`evaluate_point` runs the flutter workflow of the point's model
(:func:`aerorom.cases.flutter`: :func:`~aerorom.cases.section_flutter` for a section,
:func:`~aerorom.cases.row_flutter.row_flutter` for a blade row, whose group shares the
balancing of the cascade's dense model as a section's does,
:func:`~aerorom.cases.wing_flutter` for a wing) on them, the same computation as ``aerorom
flutter`` for one case. Speeds and frequencies are in the workflow's units (reduced velocity
and ``omega/omega_alpha`` for a section or a blade row, m/s and rad/s for a wing); a speed of
``None`` means no flutter up to the documented search limit (no divergence for
``e <= -1/2``). A point that raises is returned with its error message, not raised
(:func:`evaluate_batch`).
"""

from __future__ import annotations

import dataclasses
import os
import socket
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from aerorom.aero import MODELS
from aerorom.cases import build_case, flutter
from aerorom.cases.discretisation import estimate_point, flutter_estimate
from aerorom.cases.section_flutter import section_flutter
from aerorom.cases.wing_flutter import reduce_projected
from aerorom.studies.spec import DEFAULT_MODEL, DENSE_WORKFLOWS, ESTIMATE_BLOCK, workflow

__all__ = ["SharedModels", "build_models", "evaluate_batch", "evaluate_point"]


@dataclass(frozen=True)
class SharedModels:
    """What the points of one group share.

    Attributes
    ----------
    values : dict
        The group's values of :meth:`aerorom.studies.Study.rom_fields`.
    full : StateSpace or None
        A section's full dense model (plain matrices, shipped to the workers).
    reduced : ReductionResult or None
        The ROM of a fixed order (a section's, or a wing's projected one).
    truncate : callable or None
        A section's prepared balancing for ``aero_states="auto"``.
    full_states : int or None
        States of the full model.
    error : str or None
        Why the models could not be built (then every point of the group fails with it).
    seconds : float
        Time taken to build them.
    """

    values: dict[str, Any]
    full: Any = None
    reduced: Any = None
    truncate: Any = None
    full_states: int | None = None
    error: str | None = None
    seconds: float = 0.0


def _error_text(exc: BaseException) -> str:
    return f"{type(exc).__name__}: {exc}"


def _strip(rom: Any) -> Any:
    """A reduction result without the model objects it came from (``source``)."""
    if rom is None:
        return None
    return dataclasses.replace(rom, model=rom.model.replace(source=None))


def build_models(
    values: Mapping[str, Any], need: Sequence[str], model: str = DEFAULT_MODEL
) -> SharedModels:
    """Build what the points with the group's ``values`` share, for the blocks in ``need``
    (``"full"``, ``"reduced"``); an error is returned in the result, not raised.

    Examples
    --------
    >>> m = build_models({"bound": 10, "wake": 100, "method": "balanced", "aero_states": 4},
    ...                  ["reduced"])
    >>> m.reduced.order, m.full.n_states, m.error
    (4, 110, None)
    """
    values = dict(values)
    if not {"full", "reduced"} & set(need):
        return SharedModels(values)
    t0 = time.perf_counter()
    try:
        case = build_case(model, {k: v for k, v in values.items() if k not in _REDUCTION})
        states, method = values.get("aero_states", 12), values.get("method", "balanced")
        name = workflow(model).NAME
        if name in DENSE_WORKFLOWS:
            from aerorom.cases.section_flutter import _dense
            from aerorom.methods import method_named

            # a blade row reduces the cascade's own model (the real form where it is
            # complex): every channel, as ``row_flutter`` checks
            full = case.model.statespace() if name == "row" else _dense(case.model, case.structure)
            reduced = truncate = None
            if "reduced" in need:
                if states == "auto":
                    prepare = method_named(method).prepare
                    truncate = prepare(full) if prepare is not None else None
                else:
                    if not 1 <= states <= full.n_states:
                        raise ValueError(
                            f"aero_states must be between 1 and the {full.n_states} states "
                            f"of the full model, got {states}"
                        )
                    reduced = _strip(method_named(method)(full, states))
            shared = SharedModels(
                values,
                # the row's workflow takes the cascade itself (its reference needs it)
                full=None if name == "row" else full.replace(source=None),
                reduced=reduced,
                truncate=truncate,
                full_states=full.n_states,
            )
        else:  # a wing: the ROM of the projected aerodynamics, independent of the density
            reduced = None
            if "reduced" in need:
                beam = case.structure.for_model(case.model)
                tol = values.get("tol", 1e-2)
                reduced = _strip(reduce_projected(case.model, beam, states, method, tol))
            shared = SharedModels(values, reduced=reduced, full_states=case.model.n_states)
    except Exception as exc:  # recorded for every point of the group
        return SharedModels(values, error=_error_text(exc), seconds=time.perf_counter() - t0)
    return SharedModels(**{**shared.__dict__, "seconds": time.perf_counter() - t0})


_REDUCTION = ("aero_states", "method")


def evaluate_point(
    point: Mapping[str, Any],
    models: SharedModels,
    aero: Sequence[str],
    speeds: Sequence[float],
    model: str = DEFAULT_MODEL,
    estimate: bool = False,
) -> dict[str, Any]:
    """Flutter and divergence of one point for each block in ``aero``; with ``estimate``
    also ``"discretisation"``, the estimated error of the point's full-model flutter
    (:func:`aerorom.cases.discretisation.estimate_point`).

    Returns ``{"reduced": {...}, "full": {...}, "<reference>": {...}}`` (the blocks asked
    for), each with ``speed``, ``frequency``, ``divergence``, ``states`` and (for the
    models) ``mode`` (0 = the mode starting from the lowest in-vacuo frequency). Raises what
    the case or the models raise.

    Examples
    --------
    >>> from aerorom.studies.spec import Study
    >>> s = Study.grid({"mu": [20.0]}, base={"bound": 10, "wake": 100})
    >>> m = build_models(s.points[0], ["reduced"])
    >>> r = evaluate_point(s.points[0], m, ["reduced"], s.speeds)["reduced"]
    >>> 1.9 < r["speed"] < 2.1, r["states"]
    (True, 12)
    """
    if models.error is not None:
        raise RuntimeError(f"aerodynamic model: {models.error}")
    case = build_case(model, {k: v for k, v in point.items() if k not in _REDUCTION})
    settings = {
        "aero_states": point.get("aero_states", 12),
        "method": point.get("method", "balanced"),
        "speeds": speeds,
        "blocks": tuple(aero),
    }
    name = workflow(model).NAME
    if name == "row":  # the cascade itself: the reference needs its geometry
        result = flutter(
            case.model,
            case.structure,
            reduced=models.reduced,
            truncate=models.truncate,
            model=case.model.describe(),
            **settings,
        )
    elif name == "section":
        aero_model = models.full if models.full is not None else case.model
        result = section_flutter(
            aero_model,
            case.structure,
            reduced=models.reduced,
            truncate=models.truncate,
            model=case.model.describe(),
            discretisation=False,  # a study keeps the points only (docs/studies.md)
            **settings,
        )
    else:
        result = flutter(case.model, case.structure, reduced=models.reduced, **settings)
    out = {name: result.point(name) for name in aero}
    if estimate:  # on the point's lattice itself (a shared dense model does not refine)
        block = flutter_estimate(name, case.model, case.structure, result.blocks)
        if block is None:
            raise ValueError(f"model {model} has no lattice to refine: no estimate")
        out[ESTIMATE_BLOCK] = estimate_point(block)
    return out


def _stage(model: str) -> str:
    """``section`` or ``structure``: what a point's structure is called in an error."""
    kinds = MODELS[model].structures
    return "section" if kinds and kinds[0].endswith("section") else "structure"


def _worker_name() -> str:
    try:
        from distributed import get_worker

        return get_worker().address
    except (ImportError, ValueError):
        return f"{socket.gethostname()}:{os.getpid()}"


def evaluate_batch(
    items: Sequence[tuple[int, str, Mapping[str, Any]]],
    models: SharedModels,
    aero: Sequence[str],
    speeds: Sequence[float],
    model: str = DEFAULT_MODEL,
    estimate: bool = False,
) -> list[dict[str, Any]]:
    """Evaluate ``(index, key, point)`` items that share ``models``; one record per item
    (``estimate``: with each point's discretisation estimate, :func:`evaluate_point`).

    A record is ``{"index", "key", "point", <blocks>, "error", "seconds", "worker"}``; a
    point that raises gets ``error = "<stage>: <Exception>: <message>"`` and the batch goes
    on.
    """
    worker = _worker_name()
    records = []
    for index, key, point in items:
        t0 = time.perf_counter()
        record: dict[str, Any] = {"index": int(index), "key": key, "point": dict(point)}
        record["error"] = _evaluate_into(record, point, models, aero, speeds, model, estimate)
        record["seconds"] = time.perf_counter() - t0
        record["worker"] = worker
        records.append(record)
    return records


def _evaluate_into(record, point, models, aero, speeds, model, estimate=False) -> str | None:
    """Add the blocks of ``point`` to ``record``; the error text, or None."""
    if models.error is not None:
        return f"aerodynamic model: {models.error}"
    values = {k: v for k, v in point.items() if k not in _REDUCTION}
    try:
        own = MODELS[model].schema.names
        build_case(model, {k: v for k, v in values.items() if k in own}, structure=False)
    except Exception as exc:
        return f"model: {_error_text(exc)}"
    try:
        case = build_case(model, values)
    except Exception as exc:
        return f"{_stage(model)}: {_error_text(exc)}"
    del case
    try:
        record.update(evaluate_point(point, models, aero, speeds, model, estimate))
    except Exception as exc:
        return f"flutter: {_error_text(exc)}"
    return None
