"""Flutter searches that say what they found: a searched range, a limit and a status.

:func:`flutter_search` runs the sweep of :func:`~aerorom.aeroelastic.sweep.flutter_point`
and, when it finds no crossing, continues it at the sweep's own step (at most ``dV = 0.05``)
in chunks, following the same modes (``eigen_sweep(..., start=...)``), up to a documented
limit (:func:`speed_limit`) guided by the exact-Theodorsen reference of the same structure
(:func:`~aerorom.aeroelastic.theodorsen_flutter`) and its divergence speed:
``V_lim = 1.5 max(V_F^Th, V_D^Th, V_end)``, or ``max(10, 1.5 V_D^Th, V_end)`` when the
reference has no flutter below ``V = 10`` (its own search range; the reference reports
oscillatory crossings only, the divergence is its own speed), and adding at most
four times as many speeds as the requested sweep holds, and at least 50
(:data:`~aerorom.limits.EXTENSION_FACTOR`, :data:`~aerorom.limits.MAX_EXTENSION_SPEEDS`): a
limit further away is lowered to what they reach when no crossing lies below it, and the
answer says so (``capped``). The answer's ``status`` is
``"flutter"``, ``"none-below-limit"`` (no oscillatory mode goes unstable up to the limit) or
``"unstable-at-start"`` (an eigenvalue already has ``Re(lambda) >= 0`` at the first speed:
the flutter or divergence speed lies below the sweep). See ``docs/aeroelasticity.md``.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import Any

import numpy as np

from aerorom.aeroelastic.coupling import AeroelasticSystem
from aerorom.aeroelastic.sweep import (
    DEFAULT_SPEEDS,
    FlutterPoint,
    SweepResult,
    eigen_sweep,
    flutter_point,
)
from aerorom.aeroelastic.theodorsen_flutter import theodorsen_divergence, theodorsen_flutter
from aerorom.limits import EXTENSION_FACTOR, MAX_EXTENSION_SPEEDS
from aerorom.structures.base import Structure
from aerorom.structures.typical_section import TypicalSection

__all__ = [
    "LIMIT_FACTOR",
    "REFERENCE_RANGE",
    "FlutterSearch",
    "flutter_search",
    "speed_limit",
    "unstable_at",
]

#: The search limit is this factor times the largest of the reference speeds.
LIMIT_FACTOR = 1.5
#: Upper end of the exact reference's own p-k search (``V = 0.05 .. 10``).
REFERENCE_RANGE = 10.0
#: Largest step of an extended sweep.
_MAX_STEP = 0.05


@dataclass(frozen=True)
class FlutterSearch:
    """Outcome of :func:`flutter_search`.

    Attributes
    ----------
    status : {"flutter", "none-below-limit", "unstable-at-start"}
        What was found (module docstring).
    point : FlutterPoint or None
        The lowest crossing (``status == "flutter"``).
    sweep : SweepResult
        The sweep that was run, including any extension.
    limit : float
        Highest reduced velocity the search would reach (the documented limit).
    extended : bool
        Whether the sweep was continued beyond the requested speeds.
    capped : int or None
        The most speeds the extension could add (``max_extension`` of :func:`flutter_search`)
        when that lowered ``limit`` from the documented one to what they reach and no
        crossing was found; None otherwise.
    """

    status: str
    point: FlutterPoint | None
    sweep: SweepResult
    #: The limit, or a function giving it (evaluated when :attr:`limit` is first read).
    _limit: float | Callable[[], float]
    extended: bool
    capped: int | None = None

    @property
    def limit(self) -> float:
        """Highest reduced velocity the search would reach (the documented limit)."""
        if callable(self._limit):
            object.__setattr__(self, "_limit", float(self._limit()))
        return float(self._limit)

    @property
    def searched(self) -> tuple[float, float]:
        """``(V_first, V_last)`` of the sweep that was run."""
        return float(self.sweep.speeds[0]), float(self.sweep.speeds[-1])

    def message(self) -> str:
        """One plain sentence saying what was found, in which range.

        Examples
        --------
        >>> from aerorom import vortex_lattice
        >>> s = flutter_search(AeroelasticSystem(vortex_lattice(bound=10, wake=100)),
        ...                    np.linspace(0.5, 1.5, 6), limit=1.6)
        >>> s.message()
        'no flutter below V = 1.6 (searched V = 0.5 .. 1.6)'
        """
        lo, hi = self.searched
        if self.status == "flutter":
            more = f", range extended to V = {hi:.4g}" if self.extended else ""
            return f"flutter at V = {self.point.speed:.6g}{more}"
        if self.status == "unstable-at-start":
            return (
                f"already unstable at the first speed V = {lo:.4g}: the flutter or "
                "divergence speed lies below the sweep; start the speeds lower"
            )
        searched = f"no flutter below V = {self.limit:.4g} (searched V = {lo:.4g} .. {hi:.4g})"
        if self.capped is not None:
            searched += (
                f"; the search adds at most {self.capped} speeds to the requested ones "
                "(aerorom.limits.MAX_EXTENSION_SPEEDS): speeds reaching higher search further"
            )
        return searched

    def as_dict(self) -> dict[str, Any]:
        """JSON fields: ``status``, ``speed``, ``frequency``, ``mode``, ``searched``,
        ``limit`` (``None`` if the search never needed its lazy limit), ``extended``,
        ``message`` (schema in ``docs/json.md``)."""
        point = (
            self.point.as_dict()
            if self.point is not None
            else {"speed": None, "frequency": None, "mode": None}
        )
        return {
            "status": self.status,
            **point,
            "searched": list(self.searched),
            # a limit never needed (a crossing within the speeds, no reference computed)
            "limit": None if callable(self._limit) else float(self._limit),
            "extended": self.extended,
            "message": self.message(),
        }


def _reference_speeds(structure: Structure) -> tuple[float | None, float | None]:
    """``(V_F, V_D)`` of the exact-Theodorsen reference, ``None`` where there is none or the
    structure has no exact loads."""
    try:
        vf: float | None = theodorsen_flutter(structure).speed  # oscillatory crossings only
    except ValueError:
        vf = None
    try:
        vd = theodorsen_divergence(structure)
    except ValueError:
        vd = None
    return vf, vd


def speed_limit(
    structure: Structure | None = None,
    end: float = float(DEFAULT_SPEEDS[-1]),
    reference: tuple[float | None, float | None] | None = None,
) -> float:
    """The documented upper end of an extended flutter search.

    ``V_lim = LIMIT_FACTOR * max(V_F^Th, V_D^Th, end)`` with the exact-Theodorsen flutter
    and divergence speeds of ``structure`` (``LIMIT_FACTOR = 1.5``); when the reference has
    no flutter below :data:`REFERENCE_RANGE` (10), ``max(10, 1.5 V_D^Th, end)``.

    Parameters
    ----------
    structure : Structure, optional
        Default: the note's Table 1 section.
    end : float
        Last speed of the requested sweep (never lowered).
    reference : (float or None, float or None), optional
        ``(V_F, V_D)`` of the reference if already known.

    Examples
    --------
    >>> round(speed_limit(TypicalSection(), end=2.0), 4)   # 1.5 V_D = 1.5 * 2.5
    3.75
    >>> speed_limit(TypicalSection())   # the default sweep's end, 3, is the largest
    4.5
    """
    structure = TypicalSection() if structure is None else structure
    vf, vd = _reference_speeds(structure) if reference is None else reference
    if vf is None:
        return max(REFERENCE_RANGE, LIMIT_FACTOR * (vd or 0.0), float(end))
    return LIMIT_FACTOR * max(vf, vd or 0.0, float(end))


def unstable_at(system: AeroelasticSystem, speed: float) -> bool:
    """Whether any eigenvalue of ``system`` at ``speed`` has ``Re(lambda) >= 0``."""
    lam = system.eigenvalues(speed)
    return bool(lam.real.max() >= 1e-9 * max(1.0, float(np.abs(lam).max())))


def flutter_search(
    system: AeroelasticSystem,
    speeds: Iterable[float] | None = None,
    limit: float | None = None,
    progress: bool = False,
    max_extension: int | None = None,
) -> FlutterSearch:
    """Flutter of ``system`` over ``speeds``, extended up to ``limit`` if none is found.

    Parameters
    ----------
    system : AeroelasticSystem
        Coupled model.
    speeds : iterable of float, optional
        Increasing reduced velocities (default those of :func:`eigen_sweep`).
    limit : float or callable, optional
        Highest speed of the extension (default :func:`speed_limit` of the system's
        structure). A limit at or below the last speed means no extension. A function of no
        arguments is called only when the search needs the limit (no crossing in ``speeds``)
        or the answer's :attr:`FlutterSearch.limit` is read: a limit from an expensive
        reference then costs nothing when the crossing lies within the speeds.
    progress : bool
        Progress bar on stderr.
    max_extension : int, optional
        Most speeds added beyond ``speeds`` (default four times their number, and at least
        :data:`~aerorom.limits.MAX_EXTENSION_SPEEDS`, 50): when no crossing lies within
        their reach at the extension's step, a ``limit`` further than that reach is lowered
        to it (``capped`` in the answer).

    Returns
    -------
    FlutterSearch

    Examples
    --------
    >>> from aerorom import vortex_lattice
    >>> sec = TypicalSection(50, 0.5, 0.25, 0.5, -0.4)
    >>> s = flutter_search(AeroelasticSystem(vortex_lattice(bound=10, wake=100, elastic_axis=-0.4),
    ...                                      sec), np.linspace(2.5, 3.0, 6))
    >>> s.status, s.extended, 3.2 < s.point.speed < 3.4
    ('flutter', True, True)
    """
    v = np.asarray(DEFAULT_SPEEDS if speeds is None else list(speeds), dtype=float)
    if v.ndim != 1 or v.size < 2 or np.any(v <= 0) or np.any(np.diff(v) <= 0):
        raise ValueError("speeds must be an increasing sequence of at least two values > 0")
    if limit is None:
        limit = speed_limit(system.structure, float(v[-1]))
    lazy = callable(limit)
    given = limit
    documented = functools.cache(lambda: _checked_limit(given() if lazy else given))
    if not lazy:
        documented()  # a bad number is refused before any work

    end = float(v[-1])
    if max_extension is None:
        max_extension = max(MAX_EXTENSION_SPEEDS, EXTENSION_FACTOR * int(v.size))
    if isinstance(max_extension, bool) or not isinstance(max_extension, (int, np.integer)):
        raise ValueError(f"max_extension must be an integer >= 0, got {max_extension!r}")
    if max_extension < 0:
        raise ValueError(f"max_extension must be an integer >= 0, got {max_extension}")
    # the extension continues at the sweep's own step, at most max_extension of them
    step = min(float(np.diff(v).max()), _MAX_STEP)
    reach = end + max_extension * step
    if unstable_at(system, float(v[0])):
        sweep = eigen_sweep(system, v[:2])
        limit = _at_least(documented, end, lazy)
        return FlutterSearch("unstable-at-start", None, sweep, limit, False)
    sweep = eigen_sweep(system, v, progress=progress)
    point = flutter_point(system, sweep=sweep)
    if point is not None:  # within the speeds: the limit decided nothing
        return FlutterSearch("flutter", point, sweep, _at_least(documented, end, lazy), False)
    limit = documented()
    capped = int(max_extension) if limit > reach * (1 + 1e-12) else None
    if capped is not None:
        limit = reach
    extended = False
    # Extend in chunks that double the swept span each time, continuing the tracking, so
    # that a crossing just above the requested range costs little.
    added = 0
    while point is None and limit > sweep.speeds[-1] * (1 + 1e-12) and added < max_extension:
        last = float(sweep.speeds[-1])
        stop = min(limit, last + max(last - float(v[0]), 4 * step))
        count = int(np.ceil((stop - last) / step * (1 - 1e-12)))
        if count > max_extension - added:
            count = max_extension - added
            stop = min(stop, last + count * step)
        more = np.linspace(last, stop, count + 1)[1:]
        added += count
        sweep = eigen_sweep(system, more, progress=progress, start=sweep)
        point = flutter_point(system, sweep=sweep)
        extended = True
    status = "flutter" if point is not None else "none-below-limit"
    if point is not None:  # found within reach: the cap did not decide anything
        limit, capped = documented(), None
    return FlutterSearch(status, point, sweep, max(limit, end), extended, capped)


def _checked_limit(limit: Any) -> float:
    value = float(limit)
    if not math.isfinite(value) or value <= 0:
        raise ValueError(f"limit must be a finite reduced velocity > 0, got {value}")
    return value


def _at_least(
    documented: Callable[[], float], end: float, lazy: bool
) -> float | Callable[[], float]:
    """The answer's limit, ``max(documented, end)``: a number when the limit was given as
    one, else a function evaluated when it is read."""
    return (lambda: max(documented(), end)) if lazy else max(documented(), end)
