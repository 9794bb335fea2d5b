"""Refine a lattice until its answer's estimated discretisation error is below a tolerance.

:func:`refine_to_accuracy` takes the levels of an answer (:class:`aerorom.cases.
discretisation.Levels`: the answer on the lattice refined twice and four times and with its
wake twice and four times as long, Richardson's estimate) and doubles the panels, the wake's
length or both while their estimated error is above half the tolerance, up to a size limit
(:data:`aerorom.limits.MAX_REFINED_STATES`); :func:`section_accuracy` does it for the
flutter point of a section or a blade row from its exact reference. The outcome,
:class:`Accuracy`, says what was reached in one line (``--accuracy`` on the command line,
``docs/discretisation.md``).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from aerorom.aeroelastic.frequency_loop import FrequencyLoop
from aerorom.cases.discretisation import (
    Levels,
    _driven,
    attached,
    flutter_levels,
    largest_error,
    refinable,
)
from aerorom.cases.refinement import level_size
from aerorom.limits import MAX_REFINED_STATES

__all__ = ["Accuracy", "refine_to_accuracy", "section_accuracy"]


@dataclass
class Accuracy:
    """The outcome of :func:`refine_to_accuracy`.

    Attributes
    ----------
    model : AeroModel
        The lattice reached (the chosen one refined ``RATIO**level`` times).
    level : int
        How many refinements of the panels.
    reached : bool
        Whether the estimated error is at most the tolerance.
    error : float
        The largest estimated relative error of the answer on ``model``.
    tol : float
        The tolerance.
    limit : int or None
        The size limit that stopped the refinement (``None`` if it did not).
    history : list of dict
        Each lattice tried: its sizes and estimated relative errors (``error``, the sum of
        ``panel_error`` and ``wake_error``).
    seconds : float
        Time spent on the estimates.
    """

    model: Any
    level: int
    reached: bool
    error: float
    tol: float
    limit: int | None = None
    history: list[dict[str, Any]] = field(default_factory=list)
    seconds: float = 0.0
    levels: Levels | None = field(default=None, repr=False)
    #: How many times the wake was lengthened.
    wake_level: int = 0

    def block(self) -> dict[str, Any]:
        """The discretisation block of the lattice reached, with ``accuracy``."""
        return {**self.levels.block(self.level, self.wake_level), "accuracy": self.as_dict()}

    def as_dict(self) -> dict[str, Any]:
        """JSON fields: ``tol``, ``reached``, ``error``, ``level``, ``wake_level``, ``limit``,
        ``history`` and the one-line ``message``."""
        return {
            "tol": self.tol,
            "reached": self.reached,
            "error": None if not np.isfinite(self.error) else self.error,
            "level": self.level,
            "wake_level": self.wake_level,
            "limit": self.limit,
            "history": self.history,
            "message": self.message(),
        }

    def message(self) -> str:
        """One line saying what was reached."""
        size = level_size(self.model)
        where = ", ".join(
            f"{k} {v:g}" if isinstance(v, float) else f"{k} {v}" for k, v in size.items()
        )
        err = "not measured" if not np.isfinite(self.error) else f"{100 * self.error:.3g} %"
        if self.reached:
            return f"accuracy {self.tol:g} reached on the lattice with {where} (estimated {err})"
        return (
            f"accuracy {self.tol:g} not reached: the lattice with {where} is the size limit of "
            f"{self.limit} states for the refined lattices (estimated error {err}); add "
            f"--allow-large to refine further{_faster_layout(self.model)}"
        )


def _faster_layout(model: Any) -> str:
    """The advice for a flapped lattice on equal panels, whose errors are first order and
    large at a high reduced frequency: the ``resolved`` layout converges faster."""
    geometry = getattr(model, "geometry", None)
    if getattr(geometry, "hinge", None) is None or getattr(geometry, "layout", None) != "uniform":
        return ""
    return (
        ", or --layout resolved, which converges faster with a flap (aerorom docs discretisation)"
    )


def refine_to_accuracy(
    levels: Levels,
    tol: float,
    *,
    max_states: int | None = MAX_REFINED_STATES,
) -> Accuracy:
    """Refine the chosen lattice until the answer's estimated relative error (the panels'
    and the wake's, summed; an array's point by point or relative to its peak,
    :attr:`Levels.pointwise`) is at most ``tol``: each step doubles the panels (with the
    wake's step) if their error is above ``tol / 2`` and the wake's length if its error is,
    until the next lattice would have more than ``max_states`` states (``None``: no limit).

    Examples
    --------
    >>> from aerorom import VortexLattice
    >>> from aerorom.structures import TypicalSection
    >>> acc = refine_to_accuracy(flutter_levels(VortexLattice(bound=10, wake=100),
    ...                                         TypicalSection(), 2.0, 0.61), 0.01)
    >>> acc.reached, (acc.level, acc.wake_level), [h["bound"] for h in acc.history]
    (True, (2, 0), [10, 20, 40])
    """
    if not (isinstance(tol, float | int) and np.isfinite(tol) and tol > 0):
        raise ValueError(f"tol must be a finite number > 0, got {tol!r}")
    t0 = time.perf_counter()
    history: list[dict[str, Any]] = []
    a = b = 0
    while True:
        parts = largest_error(levels.estimates(a, b), levels.pointwise)
        err = parts["panels"] + parts["wake"]
        history.append(
            {
                **level_size(levels.model(a, b)),
                "error": err,
                "panel_error": parts["panels"],
                "wake_error": parts["wake"],
            }
        )
        done = dict(levels=levels, wake_level=b)
        if err <= tol:
            return Accuracy(levels.model(a, b), a, True, err, float(tol), None, history,
                            time.perf_counter() - t0, **done)  # fmt: skip
        step_a = 1 if parts["panels"] > 0.5 * tol or parts["wake"] <= 0.5 * tol else 0
        step_b = 1 if parts["wake"] > 0.5 * tol else 0
        nxt = levels.model(a + step_a, b + step_b)
        if max_states is not None and nxt.n_states > max_states:
            return Accuracy(levels.model(a, b), a, False, err, float(tol), int(max_states),
                            history, time.perf_counter() - t0, **done)  # fmt: skip
        a, b = a + step_a, b + step_b


def section_accuracy(
    aero: Any, section: Any, reference: dict[str, Any], tol: float, max_states: int | None
) -> Accuracy:
    """Refine the lattice behind ``aero`` until the flutter speed's and frequency's
    estimated relative errors are at most ``tol`` (:func:`refine_to_accuracy`), starting
    from the lattice's crossing nearest the exact ``reference`` (else its lowest, by the
    k-method)."""
    lattice = refinable(aero)
    if lattice is None:
        raise ValueError(
            f"accuracy needs a lattice model (its panels are refined), got "
            f"{getattr(aero, 'kind', type(aero).__name__)}"
        )
    lattice = _driven(lattice, section)
    loop = FrequencyLoop(lattice, attached(section, lattice))
    start = None
    if reference.get("speed") and reference.get("frequency"):
        try:
            start = loop.flutter_near(reference["speed"], reference["frequency"])
        except ValueError:
            start = None
    if start is None:
        start = loop.lowest_flutter()
    return refine_to_accuracy(flutter_levels(lattice, section, *start), tol, max_states=max_states)
