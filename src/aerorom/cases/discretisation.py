"""The discretisation error of every answer: the same answer on refined lattices, extrapolated.

The reduction error of a reduced model is certified against its full model; this module gives
the full model's own error, that of its lattice. Each answer is computed on the chosen lattice
and on lattices refined twice and four times (:func:`aerorom.cases.refinement.levels`: the
chord's panels and the wake's vortices together, the wake's length kept), and Richardson's
extrapolation with the order measured from the three (:func:`aerorom.cases.refinement.
richardson`) gives the converged answer and the chosen lattice's error. The refined lattices
are never formed densely: each answer is computed from the model's exact transfer function
(the structured operators of the 2-D and 3-D lattices; :class:`aerorom.aeroelastic.
frequency_loop.FrequencyLoop`), which the full dense model reproduces to rounding:

* :func:`flutter_levels` - flutter speed and frequency: the p-k crossing of the branch through
  the chosen answer, on each lattice (exact for the coupled model at ``Re p = 0``);
* :func:`response_levels` - a frequency response (``aerorom freqresp``);
* :func:`indicial_levels` - the lift after a step of angle of attack (Wagner) or of a
  sharp-edged gust (Küssner), from the exact Markov parameters, at the chosen lattice's
  sample times;
* :func:`gust_levels` - peaks in a ``1 - cos`` gust (the loop discretised by Tustin's rule at
  each lattice's step, by FFT) and RMS in turbulence (the same quadrature as
  :func:`aerorom.aeroelastic.gust_response.rms_response`).

:func:`aerorom.cases.accuracy.refine_to_accuracy` refines the chosen lattice until the
estimated error is below a tolerance or a size limit is reached. Each function returns the
JSON block
``{"levels", QUANTITY: {"estimate", "error", "relative_error", "order", "status", "levels"}}``
(``docs/json.md``).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from aerorom.aeroelastic.frequency_loop import FrequencyLoop, ModelTransfer
from aerorom.aeroelastic.gust_response import one_minus_cosine_gust
from aerorom.aeroelastic.gust_study import SPECTRA, response_outputs
from aerorom.cases.motions import driven_model, motion_of
from aerorom.cases.refinement import (
    RATIO,
    Estimate,
    lengthened,
    level_size,
    refined,
    richardson,
)

__all__ = [
    "LEVELS",
    "Levels",
    "estimate_point",
    "flutter_estimate",
    "flutter_levels",
    "gust_levels",
    "indicial_levels",
    "refinable",
    "response_levels",
    "section_estimate",
    "wing_estimate",
]

#: Lattices per estimate: the chosen one and two refinements (three measure the order).
LEVELS = 3


class Levels:
    """The answer ``value(model, previous)`` on a model's refined lattices, each computed once:
    lattice ``(a, b)`` has its panels refined ``RATIO**a`` times (the wake's step with them,
    its length kept) and its wake ``RATIO**b`` times longer; ``previous`` is the answer on the
    next coarser lattice (``None`` on the chosen one, ``(0, 0)``).

    Examples
    --------
    >>> from aerorom import VortexLattice
    >>> lv = Levels(VortexLattice(bound=10, wake=40), lambda m, prev: {"n": float(m.n_states)})
    >>> [lv.value(a)["n"] for a in range(3)], lv.value(0, 2)["n"]
    ([50.0, 100.0, 200.0], 170.0)
    """

    def __init__(
        self,
        model: Any,
        value: Callable[[Any, Any], dict[str, Any]],
        pointwise: bool = True,
        wake: bool = True,
    ) -> None:
        self.base = model
        self._value = value
        #: Relative errors of an array answer point by point (a frequency response) or
        #: relative to its peak (a time history).
        self.pointwise = pointwise
        #: Whether the wake's length is a direction of the estimate.
        self.wake = wake
        self._models: dict[tuple[int, int], Any] = {(0, 0): model}
        self._values: dict[tuple[int, int], dict[str, Any]] = {}

    def model(self, a: int, b: int = 0) -> Any:
        """The lattice with panels ``RATIO**a`` times finer and a wake ``RATIO**b`` times
        longer."""
        if (a, b) not in self._models:
            self._models[a, b] = lengthened(refined(self.base, RATIO**a), RATIO**b)
        return self._models[a, b]

    def value(self, a: int, b: int = 0) -> dict[str, Any]:
        """The answer on lattice ``(a, b)`` (quantity name -> value)."""
        if (a, b) not in self._values:
            previous = self.value(a - 1, b) if a > 0 else self.value(a, b - 1) if b > 0 else None
            self._values[a, b] = self._value(self.model(a, b), previous)
        return self._values[a, b]

    def _lines(self, a: int, b: int) -> tuple[list[tuple[int, int]], list[tuple[int, int]]]:
        panels = [(a + i, b) for i in range(LEVELS)]
        wake = [(a, b + i) for i in range(LEVELS)] if self.wake else []
        return panels, wake

    def estimates(self, a: int = 0, b: int = 0) -> dict[str, Estimate]:
        """Richardson's estimate of every quantity from lattices ``(a .. a + 2, b)`` (the
        panels) and ``(a, b .. b + 2)`` (the wake's length)."""
        panels, wake = self._lines(a, b)
        pv = [self.value(*ij) for ij in panels]
        wv = [self.value(*ij) for ij in wake]
        return {
            q: Estimate(
                richardson([v[q] for v in pv]), richardson([v[q] for v in wv]) if wv else None
            )
            for q in pv[0]
        }

    def block(self, a: int = 0, b: int = 0) -> dict[str, Any]:
        """The JSON block of the estimates from lattice ``(a, b)``: ``levels`` (the
        lattices: the chosen one, the panels refined, the wake lengthened), ``ratio`` and
        one entry per quantity (:meth:`aerorom.cases.refinement.Estimate.as_dict`)."""
        panels, wake = self._lines(a, b)
        ps = [level_size(self.model(*ij)) for ij in panels]
        ws = [level_size(self.model(*ij)) for ij in wake] or None
        out: dict[str, Any] = {"levels": ps + (ws or [])[1:], "ratio": RATIO}
        for q, e in self.estimates(a, b).items():
            out[q] = e.as_dict(ps, ws, self.pointwise)
        return out


def largest_error(estimates: dict[str, Estimate], pointwise: bool = True) -> dict[str, float]:
    """The largest relative error of each direction over the quantities (``panels``,
    ``wake``); where a direction's order is not measured, twice its change to the finest
    lattice."""
    worst = {"panels": 0.0, "wake": 0.0}
    for e in estimates.values():
        for name, part in (("panels", e.panels), ("wake", e.wake)):
            if part is None:
                continue
            factor = 2.0 if part.status == "not-asymptotic" else 1.0
            rel = part.largest_relative_error(pointwise=pointwise)
            worst[name] = max(worst[name], factor * rel)
    return worst


# ---------------------------------------------------------------------- flutter
def attached(structure: Any, model: Any) -> Any:
    """The structure as coupled to ``model``: a beam description or a modal beam is
    attached to the model's span stations."""
    from aerorom.structures.modal_beam import ModalBeam

    if isinstance(structure, ModalBeam):
        return ModalBeam.for_wing(
            model,
            structure.modes,
            structure.density,
            reference_frequency=structure.reference_frequency,
            damping_ratios=structure.damping_ratios,
        )
    return structure.for_model(model) if hasattr(structure, "for_model") else structure


def flutter_levels(
    aero: Any, structure: Any, speed: float, frequency: float, *, si: bool = False
) -> Levels:
    """Flutter speed and frequency on the refined lattices of ``aero``, each found on the
    branch through the coarser lattice's point (the chosen lattice's from ``(speed,
    frequency)``, in the workflow's units: reduced for a section, m/s and rad/s for a
    wing with ``si``).

    Examples
    --------
    >>> from aerorom import VortexLattice
    >>> from aerorom.structures import TypicalSection
    >>> lv = flutter_levels(VortexLattice(bound=10, wake=100), TypicalSection(), 2.0, 0.61)
    >>> e = lv.estimates()["speed"]
    >>> e.status, round(e.order, 2), round(float(e.estimate), 3)   # Theodorsen: 1.9912
    ('measured', 0.88, 1.991)
    """

    def value(model: Any, previous: dict[str, Any] | None) -> dict[str, Any]:
        beam = attached(structure, model)
        v0 = speed if previous is None else previous["speed"]
        w0 = frequency if previous is None else previous["frequency"]
        if si:
            w_ref = beam.reference_frequency
            vf, wf = FrequencyLoop(model, beam).flutter_near(beam.reduced_velocity(v0), w0 / w_ref)
            return {"speed": beam.speed(vf), "frequency": wf * w_ref}
        vf, wf = FrequencyLoop(model, beam).flutter_near(v0, w0)
        return {"speed": vf, "frequency": wf}

    return Levels(aero, value)


def refinable(aero: Any) -> Any | None:
    """The lattice model behind ``aero`` (itself, or the ``source`` of its dense model) when
    it has discretisation levels, else ``None``.

    Examples
    --------
    >>> from aerorom import VortexLattice, vortex_lattice
    >>> type(refinable(vortex_lattice(bound=10, wake=40))).__name__, refinable(None)
    ('VortexLattice', None)
    """
    from aerorom.aero import UVLMWing, VortexLattice

    cand = getattr(aero, "source", None) if hasattr(aero, "A") else aero
    if cand is None:
        return None
    if type(cand) is VortexLattice or isinstance(cand, UVLMWing):
        return cand
    return cand if callable(getattr(cand, "refined", None)) else None


def _driven(lattice: Any, structure: Any) -> Any:
    """The lattice with only the inputs the structure drives (no gust: it costs states)."""
    with_inputs = getattr(lattice, "with_inputs", None)
    motions = attached(structure, lattice).motion_map()
    keep = [u for u in lattice.input_names if u in motions]
    if callable(with_inputs) and len(keep) != lattice.n_inputs:
        return with_inputs(keep)
    return lattice


def _first_point(blocks: dict[str, dict[str, Any]], order: Sequence[str]) -> tuple | None:
    for name in order:
        b = blocks.get(name) or {}
        if b.get("status", "flutter") == "flutter" and b.get("speed") and b.get("frequency"):
            return float(b["speed"]), float(b["frequency"])
    return None


def _failed(exc: Exception) -> dict[str, Any]:
    return {"status": "failed", "reason": str(exc)}


def section_estimate(
    aero: Any, section: Any, blocks: dict[str, dict[str, Any]], reference: str = "theodorsen"
) -> dict | None:
    """The discretisation block of a section's (or a blade row's) flutter answer: the levels
    of the lattice behind ``aero`` from the full model's flutter point (else the reduced
    model's, else the ``reference`` block's); ``None`` when ``aero`` is not a lattice; a
    ``reason`` when there is no flutter point or a refined lattice finds no crossing near the
    coarser one's. Each level is flown with ``section`` as coupled to it
    (:func:`attached`: a blade row takes the level's interblade phase pattern)."""
    lattice = refinable(aero)
    if lattice is None:
        return None
    start = _first_point(blocks, ("full", "reduced", reference))
    if start is None:
        return {"status": "no-flutter", "reason": "no flutter point to refine"}
    try:
        return flutter_levels(_driven(lattice, section), section, *start).block()
    except ValueError as exc:
        return _failed(exc)


def wing_estimate(wing: Any, structure: Any, blocks: dict[str, dict[str, Any]]) -> dict | None:
    """The discretisation block of a wing's flutter answer (m/s, rad/s): the levels of the
    UVLM (chordwise and spanwise panels and wake rows doubled, then quadrupled) from the full
    model's flutter point, else the reduced model's, else strip theory's."""
    if refinable(wing) is None:
        return None
    start = _first_point(blocks, ("full", "reduced", "strip"))
    if start is None:
        return {"status": "no-flutter", "reason": "no flutter point to refine"}
    try:
        return flutter_levels(wing, structure, *start, si=True).block()
    except ValueError as exc:
        return _failed(exc)


# ---------------------------------------------------------------------- responses
def response_levels(model: Any, name: str, output: str, k: Any) -> Levels:
    """The response of ``output`` to the unit harmonic ``name`` at reduced frequencies ``k``
    (as :func:`aerorom.cases.responses.frequency_response`) on the refined lattices of the
    part of ``model`` the motion drives; the quantity is ``response``.

    Examples
    --------
    >>> from aerorom import VortexLattice
    >>> lv = response_levels(VortexLattice(bound=10, wake=100), "pitch", "lift", [0.5])
    >>> e = lv.estimates()["response"]
    >>> e.status, bool(abs(e.relative_error()[0]) < 0.05), lv.base.input_names
    ('measured', True, ('alpha', 'alphadot'))
    """
    driven = motion_of(model, name)[0]
    if callable(getattr(driven, "with_inputs", None)):  # only the channels the motion uses
        driven = driven_model(driven, name)[0]
    kk = np.atleast_1d(np.asarray(k, dtype=float))

    def value(level: Any, previous: Any) -> dict[str, Any]:
        _, u0, u1 = motion_of(level, name)
        H = ModelTransfer(level)
        names = list(H.output_names)
        if output not in names:
            raise ValueError(f"output must be one of {', '.join(names)}, got {output!r}")
        row = H.at(np.exp(1j * kk * H.dt))[:, names.index(output), :]
        return {"response": row @ u0 + 1j * kk * (row @ u1)}

    return Levels(driven, value)


def _markov(model: Any, count: int) -> np.ndarray:
    """``h_0 .. h_{count-1}`` of a discrete model: exact samples of its transfer on a grid
    long enough that the aliasing ``h_{k+n}`` of its relaxed wake is negligible."""
    op = model.operator()
    markov = getattr(op, "markov_parameters", None)
    if callable(markov) and getattr(op, "markov_aliasing", False):
        # the relaxed last wake vortex decays by 1 - 1/N_w a step: 40 N_w steps are e^-40
        wake = int(level_size(model).get("wake", 0))
        n = 1 << int(np.ceil(np.log2(max(4 * count, 40 * wake, model.n_states + 2, 64))))
        return markov(n)[:count]
    from aerorom.operators import markov_parameters

    return markov_parameters(op, count)


def indicial_levels(model: Any, kind: str, n_steps: int, lift: Any = None) -> Levels:
    """``C_L / (2 pi)`` after a unit step (``kind`` ``wagner`` or ``kussner``, as
    :func:`aerorom.cases.responses.indicial_response`) at the chosen lattice's sample times
    ``s = n dt``, ``n < n_steps``, on the refined lattices; the quantity is ``lift``. For
    Wagner's step the sample at ``s = 0``, the impulse of the sudden start (``1/dt`` on the
    lattice, a Dirac impulse in exact theory), has no limit and is left out: the samples are
    ``n = 1 .. n_steps - 1``. ``lift``: the output weights of ``C_L / (2 pi)`` when
    ``model`` is already the gust-only lattice of Küssner's problem (default those of
    :meth:`~aerorom.aero.AeroModel.lift_weights`).

    Examples
    --------
    >>> from aerorom import VortexLattice
    >>> lv = indicial_levels(VortexLattice(bound=10, wake=100), "wagner", 51)
    >>> e = lv.estimates()["lift"]
    >>> e.status, e.values[0].shape
    ('measured', (50,))
    """
    if kind not in ("wagner", "kussner"):
        raise ValueError(f"kind must be 'wagner' or 'kussner', got {kind!r}")
    weights = model.lift_weights() if lift is None or kind == "wagner" else (None, lift)
    if weights is None:
        raise ValueError(f"model {model.kind} has no lift coefficient")
    u, c = weights
    if kind == "kussner":
        model = model.with_gust()
        with_inputs = getattr(model, "with_inputs", None)
        if callable(with_inputs):
            model = with_inputs(["gust"])
        u = model.motion("gust")[0]
    base_dt = model.dt
    skip = 1 if kind == "wagner" else 0

    def value(level: Any, previous: Any) -> dict[str, Any]:
        stride = round(base_dt / level.dt)
        count = (n_steps - 1) * stride + 1
        h = _markov(level, count)
        step = np.cumsum(h @ u, axis=0) @ c
        return {"lift": step[::stride][skip:n_steps]}

    return Levels(model, value, pointwise=False)


# ---------------------------------------------------------------------- gust
def gust_levels(
    model: Any,
    structure: Any,
    *,
    speed: float,
    gradient: float,
    amplitude: float,
    duration: float,
    spectrum: str = "von-karman",
    scale: float = 100.0,
    sigma: float = 0.01,
) -> Levels:
    """Peaks in a ``1 - cos`` gust and RMS in turbulence of every output of the gust study
    (:func:`aerorom.aeroelastic.gust_study.compare_gust`) on the refined lattices; the
    quantities are ``peak_NAME`` and ``rms_NAME``.

    Examples
    --------
    >>> from aerorom import VortexLattice
    >>> from aerorom.structures import TypicalSection
    >>> lv = gust_levels(VortexLattice(bound=8, wake=40), TypicalSection(), speed=1.5,
    ...                  gradient=10.0, amplitude=0.01, duration=60.0)
    >>> sorted(lv.value(0))[:3]
    ['peak_alpha', 'peak_lift', 'peak_moment']
    """
    if spectrum not in SPECTRA:
        raise ValueError(f"spectrum must be one of {sorted(SPECTRA)}, got {spectrum!r}")
    with_gust = getattr(model, "with_gust", None)
    gusty = with_gust() if callable(with_gust) else model
    kk = np.geomspace(1e-4, 20.0, 2000)
    phi = SPECTRA[spectrum](kk, scale, sigma)
    lk = np.log(kk)

    def value(level: Any, previous: Any) -> dict[str, Any]:
        loop = FrequencyLoop(level, attached(structure, level))
        names = response_outputs(loop.structure, loop.outputs)
        pick = [loop.outputs.index(n) for n in names]
        s = np.arange(0.0, duration + 0.5 * level.dt, level.dt)
        y = loop.time_response(speed, one_minus_cosine_gust(s, gradient, amplitude), "gust")
        H = loop.response(1j * kk, speed)[:, :, loop.inputs.index("gust")]
        f = np.abs(H) ** 2 * (phi * kk)[:, None]
        rms = np.sqrt(np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(lk)[:, None], axis=0))
        out = {f"peak_{n}": float(np.abs(y[:, i]).max()) for n, i in zip(names, pick, strict=True)}
        out.update({f"rms_{n}": float(rms[i]) for n, i in zip(names, pick, strict=True)})
        return out

    return Levels(gusty, value)


def flutter_estimate(
    workflow: str, aero: Any, structure: Any, blocks: dict[str, dict[str, Any]]
) -> dict | None:
    """The discretisation block of a flutter answer of the workflow named ``workflow``
    (``section``, ``row`` or ``wing``; ``None`` for the others, which have no lattice to
    refine): :func:`section_estimate` or :func:`wing_estimate` from the answer's ``blocks``.

    Examples
    --------
    >>> from aerorom import VortexLattice
    >>> from aerorom.structures import TypicalSection
    >>> b = flutter_estimate("section", VortexLattice(bound=10, wake=100), TypicalSection(),
    ...                      {"full": {"speed": 2.0, "frequency": 0.61}})
    >>> estimate_point(b)["status"], round(estimate_point(b)["speed_error"], 3)  # V_F 0.8 % high
    ('measured', 0.008)
    """
    if workflow == "wing":
        return wing_estimate(aero, structure, blocks)
    reference = {"section": "theodorsen", "row": "exact"}.get(workflow)
    if reference is None:
        return None
    return section_estimate(aero, structure, blocks, reference=reference)


def estimate_point(block: dict[str, Any] | None) -> dict[str, Any]:
    """The columns a study keeps of a flutter answer's discretisation block: the estimated
    relative errors ``speed_error`` and ``frequency_error`` (``error / estimate``, signed:
    positive when the lattice's answer is above the converged one), the measured ``order``
    and the ``status`` of the speed's estimate (the block's ``status`` when it has no
    speed, e.g. ``no-flutter``)."""
    block = block or {}

    def relative(q: dict[str, Any] | None) -> float | None:
        if not q or q.get("error") is None or not q.get("estimate"):
            return None
        return float(q["error"]) / float(q["estimate"])

    speed = block.get("speed")
    return {
        "speed_error": relative(speed),
        "frequency_error": relative(block.get("frequency")),
        "order": None if not speed else speed.get("order"),
        "status": (speed or {}).get("status", block.get("status")),
    }
