"""The parameters of Hall's 2-D vortex lattice, declared once: :data:`LATTICE_SCHEMA`.

The schema is :attr:`aerorom.aero.VortexLattice.schema`; the command line's lattice options,
the study axes, the ``aerorom model`` table and the documentation's parameter table are
generated from it (:mod:`aerorom.schema`). The wake is given either as a number of vortices
(``wake``) or as a length in chords (``wake_chords``, ``N_w = round(L M)``: the wake spacing is
the panel length ``c/M``); by default 10 chords, the note's 200 vortices at ``M = 20``.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from aerorom import conventions as cv
from aerorom.aero.lattice_geometry import LAYOUTS, time_step
from aerorom.limits import MAX_BOUND, MAX_STATES, MIN_RELAXATION_GAP
from aerorom.parameters import ELASTIC_AXIS, FLAP_HINGE
from aerorom.schema import Field, Schema

__all__ = ["LATTICE_SCHEMA", "wake_vortices"]


def wake_vortices(
    bound: int,
    wake: int | None = None,
    wake_chords: float | None = None,
    step: float | None = None,
) -> int:
    """``wake`` if given, else ``round(L M)`` for a wake of ``L = wake_chords`` chords
    (default :data:`aerorom.conventions.DEFAULT_WAKE_CHORDS`), at least one vortex; with the
    wake's spacing ``step`` (semichords; a ``resolved`` layout's,
    :func:`aerorom.aero.lattice_geometry.time_step`) ``round(2 L / step)``.

    Examples
    --------
    >>> wake_vortices(20), wake_vortices(20, wake_chords=2.5), wake_vortices(20, 37)
    (200, 50, 37)
    >>> wake_vortices(20, step=0.05)
    400
    """
    if wake is not None:
        return int(wake)
    chords = cv.DEFAULT_WAKE_CHORDS if wake_chords is None else float(wake_chords)
    if step is not None:
        return max(1, round(2.0 * chords / float(step)))
    return max(1, round(chords * int(bound)))


def _step(values: dict[str, Any]) -> float | None:
    """The wake's spacing of a ``resolved`` layout (``None`` on equal panels)."""
    if values.get("layout", "uniform") == "uniform" or values.get("hinge") is None:
        return None
    return time_step(values["bound"], values["layout"], values["hinge"])


def _derive(values: dict[str, Any]) -> dict[str, Any]:
    values["wake"] = wake_vortices(
        values["bound"], values["wake"], values["wake_chords"], _step(values)
    )
    if values["relaxation"] is None and values["wake"] >= 2:
        values["relaxation"] = 1.0 - 1.0 / values["wake"]  # the default, written out
    return values


def _validate(values: dict[str, Any], label: Callable[[str], str], limits: bool) -> None:
    chords = values["wake_chords"]
    if values.get("layout", "uniform") != "uniform" and values.get("hinge") is None:
        raise ValueError(
            f"{label('layout')} {values['layout']} needs {label('hinge')}: it resolves the flap"
        )
    step = _step(values)
    if chords is not None and values["wake"] != wake_vortices(values["bound"], None, chords, step):
        raise ValueError(
            f"give {label('wake')} or {label('wake_chords')}, not both (the wake is "
            f"{label('wake')} vortices, or {label('wake_chords')} chords of them)"
        )
    bound, wake = values["bound"], values["wake"]
    if limits and bound + wake > MAX_STATES:
        raise ValueError(
            f"{label('bound')} + {label('wake')} give {bound + wake} states, above the limit "
            f"of {MAX_STATES}; add --allow-large if the memory is there"
        )
    hinge = values.get("hinge")
    if hinge is not None and values.get("layout", "uniform") == "uniform":
        # a flap needs a collocation point aft of its hinge (a resolved layout puts panels there)
        last = -1.0 + (2 * (bound - 1) + 1.5) / bound  # 3/4 of the last panel
        if hinge >= last:
            raise ValueError(
                f"{label('hinge')} {hinge:.10g} leaves no panel on the flap: the last of the "
                f"{bound} panels has its collocation point at {last:g}, so the flap would "
                f"move no air; give {label('hinge')} below {last:g} or more {label('bound')}"
            )
    if values["rate_correction"] and wake < 2:
        raise ValueError(
            f"{label('rate_correction')} needs {label('wake')} >= 2, got {label('wake')} {wake}"
        )
    if wake == 1 and values["relaxation"] is None:
        raise ValueError(
            f"{label('wake')} 1 needs {label('relaxation')} in the open interval (0, 1): the "
            "default 1 - 1/N_w is 0"
        )


#: The 2-D lattice's parameters (:class:`aerorom.aero.VortexLattice`).
LATTICE_SCHEMA = Schema(
    (
        Field(
            "bound",
            int,
            cv.DEFAULT_BOUND_VORTICES,
            "bound vortices (equal panels) on the chord",
            symbol="M",
            low=2,
            limit=(2, MAX_BOUND),
            metavar="M",
        ),
        Field(
            "wake",
            int,
            None,
            "wake vortices",
            symbol="N_w",
            low=1,
            nullable=True,
            none_means=f"round(L M) from --wake-chords ({cv.DEFAULT_WAKE_VORTICES} at M = "
            f"{cv.DEFAULT_BOUND_VORTICES})",
            limit=(1, MAX_STATES),
            metavar="N",
        ),
        Field(
            "wake_chords",
            float,
            None,
            "wake length in chords when the number of wake vortices is not given, N_w = "
            "round(L M) (at low reduced frequency the wake must be long: `aerorom docs "
            "wake_length`)",
            unit="c",
            symbol="L",
            low=0.0,
            open_low=True,
            nullable=True,
            none_means=f"{cv.DEFAULT_WAKE_CHORDS:g}",
            metavar="L",
        ),
        Field(
            "relaxation",
            float,
            None,
            "relaxation factor of the last wake vortex",
            symbol="beta",
            low=0.0,
            high=1.0 - MIN_RELAXATION_GAP,
            open_low=True,
            nullable=True,
            none_means="1 - 1/N_w",
            aliases=("beta",),
            metavar="BETA",
            range_label=f"a number in (0, 1 - {MIN_RELAXATION_GAP:g}]",
        ),
        ELASTIC_AXIS,
        Field(
            "rate_correction",
            bool,
            False,
            "take the net-circulation part of the Bernoulli rate term to second order (needs "
            "N_w >= 2; closer to Theodorsen for smooth motion, worse for steps, harder to "
            "reduce; `aerorom docs conventions`)",
            flag="--second-order-rate",
        ),
        FLAP_HINGE,
        Field(
            "layout",
            str,
            "uniform",
            "chordwise panels: uniform (the note's equal panels) or resolved (with a flap: "
            "three tenths of the panels on the flap, the wake and time step at the flap "
            "panel's spacing, the flap's wash averaged over each cell; `aerorom docs "
            "discretisation`)",
            choices=LAYOUTS,
            metavar="LAYOUT",
            axis=False,
        ),
        Field(
            "gust",
            bool,
            False,
            "add the input gust (vertical gust velocity at the leading edge, in U, convected "
            "over the chord; M delay states)",
            axis=False,
        ),
    ),
    derive=_derive,
    validate=_validate,
)
