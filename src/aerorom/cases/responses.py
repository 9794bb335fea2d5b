"""Frequency and indicial responses of any model to its rigid motions and its gust.

A model says what its rigid motions are (:meth:`aerorom.aero.AeroModel.motion`: the input
vector ``u0 x + u1 x'`` of a motion ``x``, e.g. pitch of the whole surface) and how its lift
coefficient is read (:meth:`~aerorom.aero.AeroModel.lift_weights`). On that:

* :func:`frequency_response` - one output per unit amplitude of a motion at reduced
  frequencies ``k``, ``H(e^{i k dt}) (u0 + i k u1)``, for the full model (dense, or its exact
  matrix-free transfer function above the dense limit), for a model reduced from the part of
  it the motion drives, and from the model's exact reference where it has one (thin-aerofoil
  theory for the 2-D lattice, :meth:`~aerorom.aero.VortexLattice.exact_response`);
* :func:`indicial_response` - ``C_L(s) / (2 pi)`` after a unit step of angle of attack
  (Wagner's problem) or of a sharp-edged gust (Küssner's), full and for reduced models of
  several orders.

Units: those of the model's channels (:mod:`aerorom.conventions`); ``docs/json.md``.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from aerorom.cases.accuracy import refine_to_accuracy
from aerorom.cases.discretisation import (
    indicial_levels,
    refinable,
    response_levels,
)
from aerorom.cases.motions import _motion, driven_model
from aerorom.cases.refinement import RATIO
from aerorom.limits import DENSE_LIMIT, MAX_REFINED_STATES
from aerorom.methods import METHODS, method_named

__all__ = ["driven_model", "frequency_response", "indicial_response", "response_of"]


#: Up to this many states a frequency response solves the dense model (``n^3`` per
#: frequency, a fraction of a second); above, a structured operator's exact transfer
#: function is cheaper by far (the 2-D lattice: one bound-system solve per frequency; at
#: 6000 states 0.3 s for 21 frequencies against minutes dense).
DENSE_RESPONSE_STATES = 500


def _cheapest_exact(driven: Any) -> Any:
    """The exact form of ``driven`` cheapest to evaluate on the unit circle: the dense model
    when small, else its structured operator when it has an exact ``transfer``, else the
    dense model up to :data:`aerorom.limits.DENSE_LIMIT` states."""
    if driven.n_states <= DENSE_RESPONSE_STATES:
        return driven.statespace()
    from aerorom.operators import DenseOperator

    op = driven.operator()
    if callable(getattr(op, "transfer", None)) and not isinstance(op, DenseOperator):
        return op
    return driven.statespace() if driven.n_states <= DENSE_LIMIT else op


def response_of(
    system: Any,
    output: str,
    u0: np.ndarray,
    u1: np.ndarray,
    k: Any,
    weights: np.ndarray | None = None,
) -> np.ndarray:
    """``e_output' H(e^{i k dt}) (u0 + i k u1)`` of a state space (``frequency_response``)
    or of an operator with an exact ``transfer(z)``; with ``weights`` (a model's
    ``output_weights(output)``, e.g. a cascade's travelling wave ``lift - i lift_sin``)
    ``weights' H (u0 + i k u1)`` instead."""
    names = list(system.output_names)
    if output not in names:
        raise ValueError(f"output must be one of {', '.join(names)}, got {output!r}")
    kk = np.atleast_1d(np.asarray(k, dtype=float))
    if hasattr(system, "frequency_response"):
        H = system.frequency_response(kk)
    else:
        H = system.transfer(np.exp(1j * kk * system.dt))
    row = H[:, names.index(output), :] if weights is None else np.einsum("p,kpm->km", weights, H)
    return row @ u0 + 1j * kk * (row @ u1)


def _output_weights(model: Any, output: str) -> np.ndarray | None:
    """The model's complex output weights for ``output`` (``None``: the output itself)."""
    hook = getattr(model, "output_weights", None)
    return hook(output) if callable(hook) else None


def frequency_response(
    model: Any,
    name: str,
    output: str,
    k: Any,
    *,
    order: int | None = None,
    method: str = "auto",
    discretisation: bool = True,
    accuracy: float | None = None,
    max_states: int | None = MAX_REFINED_STATES,
) -> dict[str, Any]:
    """The response of ``output`` to a unit harmonic ``name`` (a motion, an input channel or
    ``gust``): ``{"k", "full", "exact", "reduced", "n_states", "unit", "discretisation"}``
    with complex arrays (``exact`` ``None`` where the model has no reference, ``reduced``
    only with ``order``). ``discretisation`` (default on, for a lattice model) is the full
    model's response on the lattice refined twice and four times and Richardson's estimate
    (:func:`aerorom.cases.discretisation.response_levels`); ``accuracy`` refines the
    lattice first until the estimated error relative to the response's own magnitude is at
    most ``accuracy`` at every ``k`` (up to ``max_states`` states), and every answer is
    then the refined lattice's.

    Examples
    --------
    >>> from aerorom import VortexLattice
    >>> r = frequency_response(VortexLattice(bound=10, wake=100), "pitch", "lift", [0.0, 0.5])
    >>> bool(abs(r["full"][0] / r["exact"][0] - 1) < 1e-3), r["n_states"]
    (True, 110)
    """
    driven, u0, u1 = _motion(model, name)
    kk = np.atleast_1d(np.asarray(k, dtype=float))
    estimate = _response_estimate(model, name, output, kk, discretisation, accuracy, max_states)
    if estimate is not None and "accuracy" in estimate:
        driven, u0, u1 = _motion(estimate.pop("_model"), name)
    full = _cheapest_exact(driven)
    weights = _output_weights(driven, output)
    out: dict[str, Any] = {
        "k": kk,
        "n_states": driven.n_states,
        "full": response_of(full, output, u0, u1, kk, weights),
        "discretisation": estimate,
    }
    if estimate is not None and "accuracy" in estimate:
        out["model"] = driven
    exact = getattr(driven, "exact_response", None)
    out["exact"] = exact(name, output, kk) if callable(exact) else None
    if order is not None:
        sub, w0, w1 = driven_model(driven, name)
        if order > sub.n_states:
            raise ValueError(f"order must not exceed the {sub.n_states} states, got {order}")
        rom = method_named(method)(sub, int(order))
        out["reduced"] = response_of(rom.model, output, w0, w1, kk, _output_weights(sub, output))
        out["reduction"] = {"method": rom.info.get("method_used", rom.method), "order": rom.order}
    return out


def _response_estimate(
    model: Any,
    name: str,
    output: str,
    k: np.ndarray,
    discretisation: bool,
    accuracy: float | None,
    max_states: int | None,
) -> dict[str, Any] | None:
    """The discretisation block of a frequency response (with ``accuracy`` also the refined
    model, under ``_model``)."""
    if not discretisation and accuracy is None:
        return None
    if refinable(_motion(model, name)[0]) is None:
        if accuracy is not None:
            raise ValueError(
                f"accuracy needs a lattice model (its panels are refined), got {model.kind}"
            )
        return None
    levels = response_levels(model, name, output, k)
    if accuracy is None:
        return levels.block()
    acc = refine_to_accuracy(levels, accuracy, max_states=max_states)
    return {**acc.block(), "_model": acc.model}


def indicial_response(
    model: Any,
    kind: str,
    n_steps: int,
    *,
    method: str | None = None,
    orders: Sequence[int] = (),
    strict: bool = False,
    discretisation: bool = False,
    accuracy: float | None = None,
    max_states: int | None = MAX_REFINED_STATES,
) -> dict[str, Any]:
    """``C_L / (2 pi)`` after a unit step: ``kind="wagner"`` (angle of attack, the model's
    :meth:`~aerorom.aero.AeroModel.lift_weights`) or ``"kussner"`` (a sharp-edged gust
    whose front reaches the leading edge at ``s = 0``), full and reduced by ``method`` to
    each of ``orders`` (dense methods; an order the method cannot build is skipped with its
    reason, or refused with ``strict``).

    Returns ``{"s", "full", "reduced": {order: array}, "orders_used", "orders_skipped",
    "n_states", "discretisation"}``; sample ``n`` is at ``s = n dt``. ``discretisation``
    (for a lattice; off by default: it costs more than the answer) is the full lift on the
    lattice refined twice and four times, and with the wake twice and four times as long,
    at the same times, and Richardson's estimate
    (:func:`aerorom.cases.discretisation.indicial_levels`; Wagner's without the impulse
    sample at ``s = 0``); ``accuracy`` refines the lattice first until the estimated error
    is at most ``accuracy`` (in units of the steady value) at every sample, keeping the
    duration ``(n_steps - 1) dt``, and every answer is then the refined lattice's.

    Examples
    --------
    >>> from aerorom import VortexLattice
    >>> r = indicial_response(VortexLattice(), "wagner", 101)
    >>> round(float(r["full"][10]), 2), round(float(r["full"][100]), 2)  # Wagner: 0.60, 0.88
    (0.61, 0.88)
    """
    if kind not in ("wagner", "kussner"):
        raise ValueError(f"kind must be 'wagner' or 'kussner', got {kind!r}")
    weights = model.lift_weights()
    if weights is None:
        raise ValueError(f"model {model.kind} has no lift coefficient")
    u, c = weights
    estimate = None
    if discretisation or accuracy is not None:
        if refinable(model) is not None:
            levels = indicial_levels(model, kind, n_steps)
            if accuracy is not None:
                acc = refine_to_accuracy(levels, accuracy, max_states=max_states)
                if acc.level or acc.wake_level:
                    n_steps = (int(n_steps) - 1) * RATIO**acc.level + 1
                    model = acc.model
                    levels = indicial_levels(model, kind, n_steps, lift=c)
                estimate = {**levels.block(), "accuracy": acc.as_dict()}
            else:
                estimate = levels.block()
        elif accuracy is not None:
            raise ValueError(
                f"accuracy needs a lattice model (its panels are refined), got {model.kind}"
            )
    if kind == "kussner":  # the gust drives the model (the lattice: the gust alone)
        model = model.with_gust()
        with_inputs = getattr(model, "with_inputs", None)
        if callable(with_inputs):
            model = with_inputs(["gust"])
        u = model.motion("gust")[0]
    full = model.statespace(max_states=max(model.n_states, DENSE_LIMIT))
    steps = np.tile(u, (int(n_steps), 1))
    out: dict[str, Any] = {
        "s": np.arange(int(n_steps)) * full.dt,
        "full": full.simulate(steps) @ c,
        "n_states": full.n_states,
        "reduced": {},
        "orders_used": {},
        "orders_skipped": {},
        "discretisation": estimate,
        "model": model,
    }
    if method is None:
        return out
    prepare = METHODS[method].prepare
    if prepare is None:
        raise ValueError(f"method {method!r} is matrix-free; indicial responses use dense ones")
    truncate = prepare(full)
    for r in orders:
        if r > full.n_states:
            raise ValueError(f"orders must not exceed the {full.n_states} states, got {r}")
        try:
            rom = truncate(int(r))
        except ValueError as err:
            if strict:
                raise ValueError(f"order {r}: method {method} cannot: {err}") from None
            out["orders_skipped"][str(r)] = str(err)
            continue
        out["reduced"][str(r)] = rom.model.simulate(steps) @ c
        out["orders_used"][str(r)] = rom.order
    return out
