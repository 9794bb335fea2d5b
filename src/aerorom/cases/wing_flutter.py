"""Flutter of a UVLM wing on its beam, full and balanced-reduced, against strip theory (SI).

:func:`wing_flutter` is the one place this workflow is written (``aerorom flutter --model
goland``, the studies, the scripts). For a UVLM wing (:class:`aerorom.aero.UVLMWing`, e.g.
:class:`aerorom.aero.GolandWing`) and a beam structure (a
:class:`~aerorom.structures.goland.GolandBeam` description or a
:class:`~aerorom.structures.ModalBeam`) it computes, as asked:

* ``strip`` - the independent reference: Theodorsen's exact loads on every strip of the same
  modes, p-k method (:class:`aerorom.aeroelastic.strip_theory.StripTheory`; rectangular
  unswept wings);
* ``full`` - the UVLM coupled at every span station to the beam's modes
  (:class:`~aerorom.aeroelastic.AeroelasticSystem`), airspeed swept at the beam's density with
  the section's mode tracking and flutter search, extended up to 1.5 times the largest of the
  reference's speed and the last speed when no crossing lies in the sweep;
* ``reduced`` - the UVLM projected on the modes (:mod:`aerorom.aeroelastic.modal_projection`:
  ``2 n`` inputs, ``n`` generalised forces, independent of the density), reduced by
  :func:`aerorom.methods.reduce` (dense balanced truncation up to
  :data:`aerorom.methods.DENSE_THRESHOLD` states, ERA matrix-free above) to the order its
  step-response output error asks for (``aero_states="auto"``, tolerance ``tol``) or to a
  given order, coupled the same way; certified against the full model when that is swept.

Speeds are in m/s, frequencies in rad/s. Data and published points: ``docs/wing.md``.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Iterable, Sequence
from typing import Any

import numpy as np

from aerorom.aeroelastic.certify import FREQUENCY_TOL, SPEED_TOL, certify
from aerorom.aeroelastic.coupling import AeroelasticSystem
from aerorom.aeroelastic.modal_projection import project_on_structure
from aerorom.aeroelastic.search import LIMIT_FACTOR, flutter_search
from aerorom.aeroelastic.strip_theory import StripTheory
from aerorom.aeroelastic.wing_flutter import WingSweep, check_speeds
from aerorom.cases.accuracy import refine_to_accuracy
from aerorom.cases.discretisation import (
    attached,
    flutter_levels,
    wing_estimate,
)
from aerorom.cases.results import FlutterResult
from aerorom.cases.settings import AERO_STATES
from aerorom.limits import MAX_REFINED_STATES
from aerorom.methods import reduce, resolved
from aerorom.reduction.error import output_error
from aerorom.structures.modal_beam import ModalBeam

__all__ = ["BLOCKS", "DEFAULT_SPEEDS", "NAME", "UNITS", "run", "wing_flutter"]

#: The workflow's name (``aerorom.cases.flutter.workflow_for``).
NAME = "wing"

#: The blocks a wing flutter analysis can compute, in order.
BLOCKS: tuple[str, ...] = ("strip", "full", "reduced")

#: Units of the speeds and frequencies.
UNITS = {"speed": "m/s", "frequency": "rad/s"}

#: Default airspeeds of the sweep (m/s): 20 to 250 in 24 steps of 10 m/s.
DEFAULT_SPEEDS: tuple[float, ...] = tuple(np.linspace(20.0, 250.0, 24).tolist())

#: Hankel singular values the scalable reduction computes for the order choice.
_N_HSV = 40


def _strip(wing: Any, beam: ModalBeam, modes: Any) -> StripTheory | None:
    """Strip theory on the same modes, for a rectangular unswept wing (else ``None``)."""
    plan = wing.planform
    if plan.taper != 1.0 or plan.sweep != 0.0 or modes is None:
        return None
    return StripTheory.from_modes(
        modes, plan.semichord, 2.0 * plan.elastic_axis - 1.0, beam.density
    )


def _point(search: Any, beam: ModalBeam, states: int, system: Any) -> dict[str, Any]:
    p = search.point
    w_ref = beam.reference_frequency
    vd = system.divergence_speed()
    return {
        "status": search.status,
        "speed": None if p is None else beam.speed(p.speed),
        "frequency": None if p is None else float(p.frequency * w_ref),
        "mode": None if p is None else int(p.mode),
        "density": beam.density,
        "states": int(states),
        "divergence": None if vd is None else beam.speed(vd),
        "searched": [beam.speed(s) for s in search.searched],
        "limit": beam.speed(search.limit),
        "extended": search.extended,
    }


def _curves(search: Any, beam: ModalBeam) -> dict[str, Any]:
    sweep = WingSweep(
        np.asarray([beam.speed(v) for v in search.sweep.speeds]),
        search.sweep.eigenvalues * beam.reference_frequency,
    )
    d = sweep.as_dict()
    return {"speed": d["speed"], "frequency": d["frequency"], "damping": d["damping"]}


def wing_flutter(
    wing: Any,
    structure: Any,
    *,
    aero_states: int | str = "auto",
    method: str = "auto",
    tol: float = 1e-2,
    speeds: Iterable[float] | None = None,
    blocks: Sequence[str] = BLOCKS,
    progress: Callable[[str], Any] | None = None,
    reduced: Any = None,
    discretisation: bool = False,
    accuracy: float | None = None,
    max_states: int | None = MAX_REFINED_STATES,
) -> FlutterResult:
    """Flutter of ``wing`` on ``structure`` (module docstring).

    Parameters
    ----------
    wing : UVLMWing
        The aerodynamic model.
    structure : GolandBeam or ModalBeam
        The beam (a description is attached to the wing's stations by its ``for_model``).
    aero_states : int or "auto"
        Order of the reduced model; ``"auto"``: the smallest whose output error is at most
        ``tol``.
    method : str
        Reduction method (default ``auto``: dense balancing up to 400 states, ERA above).
    tol : float
        Output-error tolerance of ``aero_states="auto"``.
    speeds : iterable of float, optional
        Increasing airspeeds, m/s (default 20 .. 250 m/s, 24 speeds).
    blocks : sequence of str
        Which of ``strip``, ``full``, ``reduced`` to compute (the full sweep, dense
        eigenvalues at every speed, is the costly part).
    progress : callable, optional
        Called with a short message before each stage.
    reduced : ReductionResult, optional
        The reduced projected model, already built (a study shares one across densities).
    discretisation : bool
        Estimate the UVLM's discretisation error: the flutter point with the chordwise and
        spanwise panels and the wake rows doubled and quadrupled, and Richardson's estimate
        (:func:`aerorom.cases.discretisation.wing_estimate`). Off by default: the finest
        lattice has 16 times the panels.
    accuracy : float, optional
        Refine the lattice first (by factors of two) until the estimated relative error of
        the flutter speed and frequency is at most ``accuracy``; every block is then
        computed on the refined wing.
    max_states : int or None
        The largest lattice ``accuracy`` refines to (default
        :data:`aerorom.limits.MAX_REFINED_STATES`; ``None``: no limit).

    Returns
    -------
    FlutterResult

    Examples
    --------
    >>> from aerorom.aero import GolandWing
    >>> from aerorom.structures import GolandBeam
    >>> r = wing_flutter(GolandWing(4, 4), GolandBeam(modes=2, elements=8),
    ...                  blocks=("strip", "reduced"))
    >>> r.speed("reduced") > r.speed("strip"), r.block("reduced")["method_used"]
    (True, 'balanced')
    """
    unknown = [b for b in blocks if b not in BLOCKS]
    if unknown or not blocks:
        raise ValueError(f"blocks must name some of {', '.join(BLOCKS)}, got {list(blocks)}")
    aero_states = AERO_STATES.check(aero_states)
    say = progress or (lambda msg: None)
    t0 = time.perf_counter()
    seconds: dict[str, float] = {}
    beam = structure.for_model(wing) if hasattr(structure, "for_model") else structure
    if not isinstance(beam, ModalBeam):
        raise ValueError(f"the structure must be a beam, got {type(beam).__name__}")
    modes = structure.beam_modes() if hasattr(structure, "beam_modes") else beam.modes
    u = check_speeds(DEFAULT_SPEEDS if speeds is None else speeds)
    to_v = 1.0 / (beam.semichord * beam.reference_frequency)
    out: dict[str, dict[str, Any]] = {}
    sweep: dict[str, Any] = {"speed": u.tolist()}
    details: dict[str, Any] = {"beam": beam}
    strip = _strip(wing, beam, modes)
    strip_point = None
    if strip is not None:
        say("strip theory (p-k)")
        strip_point = strip.flutter("pk").as_dict()
        strip_point["status"] = "flutter"
        details["strip"] = strip
    seconds["strip"] = time.perf_counter() - t0
    if "strip" in blocks:
        if strip_point is None:
            raise ValueError("strip theory needs a rectangular, unswept wing")
        out["strip"] = strip_point
    refined = None
    if accuracy is not None:
        if reduced is not None:
            raise ValueError("accuracy refines the lattice: give no reduced model")
        if strip_point is None:
            raise ValueError("accuracy starts from strip theory: it needs a rectangular, "
                             "unswept wing")  # fmt: skip
        say(f"refining the lattice to the accuracy {accuracy:g}")
        t = time.perf_counter()
        levels = flutter_levels(wing, structure, strip_point["speed"], strip_point["frequency"],
                                si=True)  # fmt: skip
        refined = refine_to_accuracy(levels, accuracy, max_states=max_states)
        wing = refined.model
        beam = attached(structure, wing)
        details["beam"] = beam
        seconds["accuracy"] = time.perf_counter() - t
    ref = max(u[-1], strip_point["speed"] if strip_point else 0.0)
    limit = LIMIT_FACTOR * ref * to_v
    v = u * to_v
    full_sys = full_search = None
    if "full" in blocks:
        say(f"full sweep ({wing.n_states} aerodynamic states, dense eigenvalues per speed)")
        t = time.perf_counter()
        full_sys = AeroelasticSystem(wing.statespace(), beam)
        full_search = flutter_search(full_sys, v, limit)
        out["full"] = _point(full_search, beam, wing.n_states, full_sys)
        sweep["full"] = _curves(full_search, beam)
        seconds["full_sweep"] = time.perf_counter() - t
        details.update(full_system=full_sys, full_search=full_search)
    certificate = None
    if "reduced" in blocks:
        t = time.perf_counter()
        proj = project_on_structure(
            wing.input_names, wing.output_names, beam, 1.0 / (math.pi * beam.mass_ratio)
        )
        rom = reduced
        if rom is None:
            say(
                f"balanced reduction of the {wing.n_states}-state UVLM projected on "
                f"{beam.n_dofs} modes"
            )
            rom = reduce_projected(wing, beam, aero_states, method, tol)
        seconds["reduction"] = time.perf_counter() - t
        say(f"reduced sweep ({rom.order} aerodynamic states)")
        t = time.perf_counter()
        red_sys = AeroelasticSystem(rom.model, proj.structure)
        search = flutter_search(red_sys, v, limit)
        out["reduced"] = {
            **_point(search, beam, rom.order, red_sys),
            **reduction_summary(rom, tol if aero_states == "auto" else None),
        }
        sweep["reduced"] = _curves(search, beam)
        if full_sys is not None:
            certificate = certify(
                red_sys, search, full_sys, SPEED_TOL, FREQUENCY_TOL, lambda: full_search
            )
            out["reduced"]["certificate"] = _certificate_si(certificate, beam)
        seconds["reduced_sweep"] = time.perf_counter() - t
        details.update(reduced_system=red_sys, reduced_search=search, reduction=rom)
    estimate = None
    if refined is not None:
        estimate = refined.block()
        details["accuracy"] = refined
    elif discretisation:
        say("discretisation levels (the UVLM refined twice and four times)")
        t = time.perf_counter()
        estimate = wing_estimate(wing, structure, out)
        seconds["discretisation"] = time.perf_counter() - t
    seconds["total"] = time.perf_counter() - t0
    lat = wing.lattice
    header = {
        "model": wing.describe(),
        "structure": {"kind": getattr(structure, "kind", "modal-beam"), **_as_dict(structure)},
        "density": beam.density,
        "wing": {
            "n_states": int(wing.n_states),
            "chordwise": lat.chordwise,
            "spanwise": lat.spanwise,
            "wake_rows": int(lat.wake),
            "semichord": beam.semichord,
            "reference_frequency": beam.reference_frequency,
            "natural_frequencies": [float(w) for w in beam.modes.frequencies],
            "mass_ratio": beam.mass_ratio,
        },
    }
    result = FlutterResult(UNITS, out, "strip", header, sweep, seconds, certificate, details)
    result.discretisation = estimate
    return result


def reduce_projected(wing: Any, beam: ModalBeam, aero_states: Any, method: str, tol: float):
    """The wing's aerodynamics projected on the beam's modes and reduced: dense up to
    :data:`aerorom.methods.DENSE_THRESHOLD` states, matrix-free above; to the output-error
    ``tol`` (``aero_states="auto"``) or to a given order. The projection does not depend on
    the density, so neither does the result (a study over densities shares it)."""
    proj = project_on_structure(
        wing.input_names, wing.output_names, beam, 1.0 / (math.pi * beam.mass_ratio)
    )
    if not resolved("auto", wing.n_states).scalable:
        model, options = proj.statespace(wing), {}
    else:
        model, options = proj.operator(wing), {"n_hsv": _N_HSV}
    if aero_states == "auto":
        return reduce(model, tol=tol, method=method, **options)
    if aero_states > wing.n_states:
        raise ValueError(
            f"aero_states must be at most the {wing.n_states} states of the full model, got "
            f"{aero_states}"
        )
    rom = reduce(model, int(aero_states), method=method, **options)
    if not options:  # dense: measure the output error of the given order
        rom.info["output_error"] = output_error(model, rom.model)
    return rom


def reduction_summary(rom: Any, tol: float | None) -> dict[str, Any]:
    """``order``, ``method_used``, ``tol``, ``output_error`` (max) and the leading HSVs."""
    err = rom.info.get("output_error")
    return {
        "order": int(rom.order),
        "method_used": rom.info.get("method_used", rom.method),
        "tol": tol,
        "output_error": float(err["max"]) if isinstance(err, dict) and "max" in err else None,
        "hsv": None
        if rom.hsv is None
        else [float(x) for x in np.asarray(rom.hsv)[: rom.order + 2]],
    }


def _certificate_si(cert: Any, beam: ModalBeam) -> dict[str, Any]:
    d = cert.as_dict()
    w_ref = beam.reference_frequency
    for key in ("full_speed", "full_divergence"):
        if d.get(key) is not None:
            d[key] = beam.speed(d[key])
    if d.get("full_frequency") is not None:
        d["full_frequency"] = float(d["full_frequency"] * w_ref)
    return d


def _as_dict(structure: Any) -> dict[str, Any]:
    as_dict = getattr(structure, "as_dict", None)
    return as_dict() if callable(as_dict) else {}


#: The workflow's entry point (:func:`aerorom.cases.flutter`).
run = wing_flutter
