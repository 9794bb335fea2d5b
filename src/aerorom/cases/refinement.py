"""Discretisation levels of a model and Richardson's extrapolation with a measured order.

A lattice's answer ``Q(h)`` at panel size ``h`` (``h = 2/M`` on the chord, the wake's step the
same, so the wake keeps its length) tends to the converged ``Q*`` as ``Q(h) = Q* + c h^p +
...``. From the answer at the chosen lattice and at lattices refined ``r`` and ``r^2`` times
(:func:`refined`, :func:`levels`; ``r = 2``) the differences ``d_1 = Q(h) - Q(h/r)`` and
``d_2 = Q(h/r) - Q(h/r^2)`` give the order ``p = log(|d_1| / |d_2|) / log r`` and Richardson's
estimate ``Q* = Q(h/r^2) - d_2 / (r^p - 1)`` (L. F. Richardson, Phil. Trans. R. Soc. A 210,
1911; P. J. Roache, *Verification and Validation in Computational Science and Engineering*,
Hermosa, 1998, Ch. 5), so the chosen lattice's error is ``Q(h) - Q*``. The order is
*measured*, not assumed: :func:`richardson` accepts it only when the differences shrink in the
same direction at an order between :data:`MIN_ORDER` and :data:`MAX_ORDER`; otherwise the
status says the levels are not yet asymptotic, and the estimate is the finest answer.

For an array answer (a frequency response, a time history) one order is measured from the
largest differences over the array and the estimate is made pointwise with it.

A model refines itself when it has a ``refined(factor)`` method; otherwise :func:`refined`
knows the 2-D lattice (``bound`` and ``wake`` times the factor, the relaxation of the last
wake vortex at the same decay per unit time, the panel layout kept: a ``resolved`` lattice
refines into the same clustering with more panels) and the UVLM wings (``chordwise``, ``spanwise``
and the wake rows times the factor).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from functools import singledispatch
from typing import Any

import numpy as np

from aerorom.aero import UVLMWing, VortexLattice
from aerorom.aero.lattice_geometry import VortexLatticeGeometry, default_relaxation

__all__ = [
    "MAX_ORDER",
    "MIN_ORDER",
    "RATIO",
    "Estimate",
    "Extrapolation",
    "lengthened",
    "level_size",
    "levels",
    "refined",
    "richardson",
]

#: Refinement ratio between successive levels.
RATIO = 2
#: Smallest order accepted as measured (slower convergence is not yet asymptotic).
MIN_ORDER = 0.3
#: Largest order accepted as measured.
MAX_ORDER = 6.0


# ---------------------------------------------------------------------- refinement
@singledispatch
def _refine(model: Any, factor: int) -> Any:
    raise ValueError(
        f"model {getattr(model, 'kind', type(model).__name__)} has no discretisation levels "
        "(a lattice model refines its panels)"
    )


def _relaxation(beta: float, wake: int, factor: int) -> float | None:
    """``None`` for the default ``1 - 1/N_w``; a given ``beta`` keeps its decay per unit
    time, ``1 - (1 - beta)/factor`` at a step ``factor`` times shorter."""
    if abs(beta - default_relaxation(wake)) <= 1e-15:
        return None
    return 1.0 - (1.0 - beta) / factor


@_refine.register(VortexLattice)
def _(model: VortexLattice, factor: int) -> VortexLattice:
    if type(model) is not VortexLattice:
        return _refine.dispatch(object)(model, factor)
    g = model.geometry
    geometry = VortexLatticeGeometry(
        g.bound * factor,
        g.wake * factor,
        _relaxation(g.relaxation, g.wake, factor),
        g.elastic_axis,
        g.rate_correction,
        g.hinge,
        layout=g.layout,
    )
    return VortexLattice(geometry=geometry, inputs=model.input_names)


@_refine.register(UVLMWing)
def _(model: UVLMWing, factor: int) -> UVLMWing:
    p = model.parameters()
    lat = model.lattice
    p.update(
        chordwise=lat.chordwise * factor,
        spanwise=lat.spanwise * factor,
        wake=lat.wake * factor,
        relaxation=None
        if lat.relaxation is None
        else _relaxation(float(lat.relaxation), lat.wake, factor),
    )
    if "planform" in p:
        p["planform"] = model.planform
    return type(model)(**p)


def refined(model: Any, factor: int) -> Any:
    """``model`` with its lattice refined ``factor`` times (module docstring).

    Examples
    --------
    >>> m = refined(VortexLattice(bound=10, wake=40, hinge=0.5), 2)
    >>> m.geometry.bound, m.geometry.wake, m.geometry.hinge
    (20, 80, 0.5)
    """
    if isinstance(factor, bool) or int(factor) != factor or factor < 1:
        raise ValueError(f"factor must be an integer >= 1, got {factor!r}")
    if int(factor) == 1:
        return model
    own = getattr(model, "refined", None)
    if callable(own):
        return own(int(factor))
    return _refine(model, int(factor))


@singledispatch
def _lengthen(model: Any, factor: int) -> Any:
    raise ValueError(
        f"model {getattr(model, 'kind', type(model).__name__)} has no wake to lengthen"
    )


@_lengthen.register(VortexLattice)
def _(model: VortexLattice, factor: int) -> VortexLattice:
    if type(model) is not VortexLattice:
        return _lengthen.dispatch(object)(model, factor)
    g = model.geometry
    default = abs(g.relaxation - default_relaxation(g.wake)) <= 1e-15
    geometry = VortexLatticeGeometry(
        g.bound,
        g.wake * factor,
        None if default else g.relaxation,
        g.elastic_axis,
        g.rate_correction,
        g.hinge,
        layout=g.layout,
    )
    return VortexLattice(geometry=geometry, inputs=model.input_names)


@_lengthen.register(UVLMWing)
def _(model: UVLMWing, factor: int) -> UVLMWing:
    p = model.parameters()
    lat = model.lattice
    default = lat.relaxation is None or abs(lat.relaxation - (1 - 1 / lat.wake)) <= 1e-15
    p.update(wake=lat.wake * factor, relaxation=None if default else lat.relaxation)
    if "planform" in p:
        p["planform"] = model.planform
    return type(model)(**p)


def lengthened(model: Any, factor: int) -> Any:
    """``model`` with its wake ``factor`` times longer (the panels and the wake's step as
    they are; the default relaxation of the last wake vortex follows the wake, a given one
    is kept). A model lengthens itself when it has a ``lengthened(factor)`` method.

    Examples
    --------
    >>> m = lengthened(VortexLattice(bound=10, wake=40), 2)
    >>> m.geometry.bound, m.geometry.wake, round(m.geometry.relaxation, 6)
    (10, 80, 0.9875)
    """
    if isinstance(factor, bool) or int(factor) != factor or factor < 1:
        raise ValueError(f"factor must be an integer >= 1, got {factor!r}")
    if int(factor) == 1:
        return model
    own = getattr(model, "lengthened", None)
    if callable(own):
        return own(int(factor))
    return _lengthen(model, int(factor))


def levels(model: Any, count: int = 3, ratio: int = RATIO) -> list[Any]:
    """The chosen model and ``count - 1`` refinements by ``ratio``, ``ratio^2``, ...

    Examples
    --------
    >>> [m.geometry.bound for m in levels(VortexLattice(bound=10, wake=40))]
    [10, 20, 40]
    """
    if count < 3:
        raise ValueError(f"count must be at least 3 (the order is measured), got {count}")
    return [model, *(refined(model, ratio**j) for j in range(1, count))]


def level_size(model: Any) -> dict[str, Any]:
    """The sizes that define a level: ``bound`` and ``wake`` (a 2-D lattice or cascade),
    ``chordwise``, ``spanwise`` and ``wake`` (3-D), and ``states``.

    Examples
    --------
    >>> level_size(VortexLattice(bound=10, wake=40))
    {'bound': 10, 'wake': 40, 'wake_chords': 4.0, 'states': 50}
    """
    g = getattr(model, "geometry", None)
    if isinstance(g, VortexLatticeGeometry):  # the 2-D lattice and the cascade
        return {
            "bound": g.bound,
            "wake": g.wake,
            "wake_chords": g.wake_length / 2.0,
            "states": int(model.n_states),
        }
    if isinstance(model, UVLMWing):
        lat = model.lattice
        return {
            "chordwise": lat.chordwise,
            "spanwise": lat.spanwise,
            "wake": lat.wake,
            "wake_chords": lat.wake / lat.chordwise,
            "states": int(model.n_states),
        }
    size = getattr(model, "level_size", None)
    return size() if callable(size) else {"states": int(model.n_states)}


# ---------------------------------------------------------------------- Richardson
@dataclass(frozen=True)
class Extrapolation:
    """Richardson's estimate from answers at refined levels (module docstring).

    Attributes
    ----------
    values : tuple
        The answer at each level, the chosen lattice first (scalars or equal-shape arrays,
        real or complex).
    estimate
        The converged answer ``Q*`` (the finest answer when the order is not measured).
    error
        ``Q(h) - Q*``: the chosen lattice's discretisation error (signed).
    order : float or None
        The measured order ``p`` (``None`` when the levels agree to rounding).
    status : {"measured", "oscillating", "converged", "not-asymptotic"}
        ``measured``: the differences shrink in one direction at an order in
        ``[MIN_ORDER, MAX_ORDER]``; ``oscillating``: they shrink as fast but change
        direction (a wake's length: the starting vortex's phase), so ``error`` is the change
        to the finest level; ``converged``: the levels agree to rounding;
        ``not-asymptotic``: none of these, so ``error`` is only the change to the finest
        level and may be far from the truth.
    ratio : int
        Refinement ratio between levels.
    """

    values: tuple[Any, ...]
    estimate: Any
    error: Any
    order: float | None
    status: str
    ratio: int = RATIO

    def relative_error(self) -> Any:
        """``error / estimate`` for a real number (signed), ``|error| / |estimate|`` for a
        complex one or pointwise for an array (``nan`` where the estimate is zero)."""
        if np.ndim(self.estimate) == 0 and not np.iscomplexobj(self.estimate):
            est = float(self.estimate)
            return float(self.error) / est if est else float("nan")
        est = np.abs(np.asarray(self.estimate))
        err = np.abs(np.asarray(self.error))
        with np.errstate(divide="ignore", invalid="ignore"):
            rel = np.where(est > 0, err / np.where(est > 0, est, 1.0), np.nan)
        return float(rel) if rel.ndim == 0 else rel

    def largest_relative_error(self, floor: float = 1e-9, pointwise: bool = True) -> float:
        """The largest ``|error| / |estimate|``: point by point over the points whose estimate
        is above ``floor`` times the largest (a zero response has no relative error), or,
        with ``pointwise=False``, relative to the largest ``|estimate|`` (a time history's
        peak)."""
        est = np.abs(np.atleast_1d(np.asarray(self.estimate)))
        err = np.abs(np.atleast_1d(np.asarray(self.error)))
        top = float(est.max()) if est.size else 0.0
        if top <= 0:
            return 0.0
        if not pointwise:
            return float(err.max() / top)
        keep = est > floor * top
        return float((err[keep] / est[keep]).max())

    def as_dict(
        self, sizes: Sequence[dict[str, Any]] | None = None, pointwise: bool = True
    ) -> dict[str, Any]:
        """``{"estimate", "error", "relative_error", "order", "status", "levels"}`` (JSON:
        complex arrays as ``{"re", "im"}``; ``levels`` the sizes with each level's value when
        it is a number; for an array ``relative_error`` is the largest, pointwise or relative
        to the peak, :meth:`largest_relative_error`)."""
        scalar = np.ndim(self.values[0]) == 0
        levels_out = []
        for i, value in enumerate(self.values):
            entry = dict(sizes[i]) if sizes is not None else {}
            if scalar:
                entry["value"] = _json(value)
            levels_out.append(entry)
        rel = self.relative_error() if scalar else self.largest_relative_error(pointwise=pointwise)
        return {
            "estimate": _json(self.estimate),
            "error": _json(self.error if scalar else np.abs(self.error)),
            "relative_error": None if isinstance(rel, float) and math.isnan(rel) else rel,
            "order": self.order,
            "status": self.status,
            "levels": levels_out,
        }


def _json(value: Any) -> Any:
    arr = np.asarray(value)
    if np.iscomplexobj(arr):
        if arr.ndim == 0:
            return {"re": float(arr.real), "im": float(arr.imag)}
        return {"re": arr.real.tolist(), "im": arr.imag.tolist()}
    return float(arr) if arr.ndim == 0 else arr.tolist()


def richardson(values: Sequence[Any], ratio: int = RATIO, rtol: float = 1e-11) -> Extrapolation:
    """Richardson's estimate from the answer at ``len(values) >= 3`` levels refined by
    ``ratio`` each, the chosen (coarsest) first: the order from the three finest, the
    estimate from the two finest, the error of the first (module docstring). Levels that
    agree to ``rtol`` of the answer's size are ``converged``.

    Examples
    --------
    >>> e = richardson([1.0 + 0.4, 1.0 + 0.2, 1.0 + 0.1])   # Q(h) = 1 + 0.4 (h / h0)
    >>> round(float(e.estimate), 12), round(float(e.error), 12), round(e.order, 12), e.status
    (1.0, 0.4, 1.0, 'measured')
    """
    if len(values) < 3:
        raise ValueError(
            f"values must hold at least 3 levels (the order is measured), got {len(values)}"
        )
    q = [np.asarray(v) for v in values]
    if any(x.shape != q[0].shape for x in q):
        raise ValueError("values must have one shape at every level")
    d1, d2 = q[-3] - q[-2], q[-2] - q[-1]
    n1, n2 = float(np.abs(d1).max()), float(np.abs(d2).max())
    floor = rtol * max(float(np.abs(q[-1]).max()), 1e-300)

    def out(estimate: Any, order: float | None, status: str) -> Extrapolation:
        est = estimate[()] if np.ndim(estimate) == 0 else estimate
        err = q[0] - estimate
        return Extrapolation(
            tuple(x[()] if x.ndim == 0 else x for x in q),
            est,
            err[()] if np.ndim(err) == 0 else err,
            order,
            status,
            int(ratio),
        )

    if n1 <= floor and n2 <= floor:
        return out(q[-1], None, "converged")
    if n1 <= floor or n2 <= floor:
        return out(q[-1], None, "not-asymptotic")
    same_way = float(np.real(np.vdot(d1, d2))) > 0
    order = math.log(n1 / n2) / math.log(ratio)
    if same_way and MIN_ORDER <= order <= MAX_ORDER:
        return out(q[-1] - d2 / (ratio**order - 1.0), order, "measured")
    if not same_way and order >= MIN_ORDER:  # shrinking, changing direction: the finest
        return out(q[-1], None, "oscillating")
    return out(q[-1], order, "not-asymptotic")


@dataclass(frozen=True)
class Estimate:
    """A discretisation estimate in two directions: the panels (the lattice refined, the wake
    keeping its length) and the wake's length (the wake lengthened, the panels kept). The
    chosen lattice's error is the sum of the two (their errors are independent to first
    order): ``error = panels.error + wake.error``, ``estimate = Q - error``.

    Examples
    --------
    >>> e = Estimate(richardson([1.4, 1.2, 1.1]), richardson([1.4, 1.38, 1.375]))
    >>> round(float(e.estimate), 12), round(float(e.error), 12), e.status, round(e.order, 9)
    (0.973333333333, 0.426666666667, 'measured', 1.0)
    """

    panels: Extrapolation
    wake: Extrapolation | None = None

    @property
    def value(self) -> Any:
        """The answer on the chosen lattice."""
        return self.panels.values[0]

    @property
    def values(self) -> tuple[Any, ...]:
        """The answer on the chosen lattice and the refined ones (the panels' direction)."""
        return self.panels.values

    @property
    def error(self) -> Any:
        """The chosen lattice's estimated error (signed)."""
        return self.panels.error + (0.0 if self.wake is None else self.wake.error)

    @property
    def estimate(self) -> Any:
        """The converged answer."""
        return (
            np.asarray(self.value) - np.asarray(self.error)
            if np.ndim(self.value)
            else (self.value - self.error)
        )

    @property
    def order(self) -> float | None:
        """The measured order of the panels' error."""
        return self.panels.order

    @property
    def status(self) -> str:
        """``converged`` when both directions agree to rounding, ``not-asymptotic`` when one
        is, ``measured`` otherwise (each direction measured, oscillating or converged)."""
        parts = [self.panels.status] + ([] if self.wake is None else [self.wake.status])
        if all(p == "converged" for p in parts):
            return "converged"
        return "not-asymptotic" if "not-asymptotic" in parts else "measured"

    def _combined(self) -> Extrapolation:
        return Extrapolation(
            self.panels.values,
            self.estimate,
            self.error,
            self.order,
            self.status,
            self.panels.ratio,
        )

    def relative_error(self) -> Any:
        """As :meth:`Extrapolation.relative_error`, of the sum."""
        return self._combined().relative_error()

    def largest_relative_error(self, floor: float = 1e-9, pointwise: bool = True) -> float:
        """As :meth:`Extrapolation.largest_relative_error`, of the sum; a direction whose
        order is not measured counts twice its change to the finest lattice."""
        parts = [self.panels] + ([] if self.wake is None else [self.wake])
        total = 0.0
        for part in parts:
            factor = 2.0 if part.status == "not-asymptotic" else 1.0
            total += factor * part.largest_relative_error(floor, pointwise)
        return max(total, self._combined().largest_relative_error(floor, pointwise))

    def as_dict(
        self,
        panel_sizes: Sequence[dict[str, Any]],
        wake_sizes: Sequence[dict[str, Any]] | None = None,
        pointwise: bool = True,
    ) -> dict[str, Any]:
        """``{"estimate", "error", "relative_error", "order", "status", "levels", "panels",
        "wake"}``: the sum, and each direction's :meth:`Extrapolation.as_dict`."""
        out = self._combined().as_dict(panel_sizes, pointwise)
        out["panels"] = self.panels.as_dict(panel_sizes, pointwise)
        if self.wake is not None:
            out["wake"] = self.wake.as_dict(wake_sizes, pointwise)
            out["levels"] = out["levels"] + out["wake"]["levels"][1:]
        return out
