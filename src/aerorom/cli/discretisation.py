"""The discretisation options of the analysis commands and how their estimate is printed.

``--accuracy TOL`` (refine the lattice until the estimated error is at most ``TOL``) and the
switch of the estimate, ``--no-estimate-error`` where a command makes it by default (it costs
less than the answer) or ``--estimate-error`` where it does not, are the fields of
:data:`aerorom.cases.settings.DISCRETISATION`; :func:`settings` turns them into the workflow
keywords of :mod:`aerorom.cases.discretisation`. The table of which command does what, and
what each costs, is in ``docs/discretisation.md``.
"""

from __future__ import annotations

import argparse
import sys
from typing import Any

from aerorom.cases.settings import ACCURACY, ESTIMATE_ERROR, NO_ESTIMATE_ERROR
from aerorom.limits import MAX_REFINED_STATES

__all__ = [
    "add_options",
    "array_line",
    "estimate_line",
    "report_accuracy",
    "settings",
]


def add_options(parser: argparse.ArgumentParser, default_on: bool) -> None:
    """``--accuracy`` and the estimate's switch (``--no-estimate-error`` when the command
    estimates by default, ``--estimate-error`` otherwise)."""
    group = parser.add_argument_group("discretisation error (`aerorom docs discretisation`)")
    ACCURACY.add_argument(group)
    (NO_ESTIMATE_ERROR if default_on else ESTIMATE_ERROR).add_argument(group)
    parser.set_defaults(_estimate_default=default_on)


def settings(args: argparse.Namespace) -> dict[str, Any]:
    """``discretisation``, ``accuracy`` and ``max_states`` for the workflow."""
    on = bool(getattr(args, "_estimate_default", False))
    if getattr(args, "no_estimate_error", None):
        on = False
    if getattr(args, "estimate_error", None):
        on = True
    accuracy = getattr(args, "accuracy", None)
    if accuracy is not None and getattr(args, "no_estimate_error", None):
        raise ValueError(
            "--accuracy refines the lattice by its estimate: drop --no-estimate-error"
        )
    return {
        "discretisation": on,
        "accuracy": accuracy,
        "max_states": None if getattr(args, "allow_large", False) else MAX_REFINED_STATES,
    }


def _percent(x: float | None) -> str:
    return "-" if x is None else f"{100 * x:+.3g} %"


def _sizes(block: dict[str, Any]) -> str:
    """The lattices of an estimate: ``M = 20, 40, 80; wake 10, 20, 40 chords`` (2-D) or
    ``8 x 16, 16 x 32, 32 x 64 panels; wake 5, 10, 20 chords`` (a wing)."""
    levels = block.get("levels") or []
    if not levels:
        return ""
    panels = levels[:3]
    if "bound" in panels[0]:
        size = "M = " + ", ".join(str(lv["bound"]) for lv in panels)
    elif "chordwise" in panels[0]:
        size = ", ".join(f"{lv['chordwise']} x {lv['spanwise']}" for lv in panels) + " panels"
    else:
        size = ", ".join(f"{lv['states']}" for lv in panels) + " states"
    chords = [levels[0], *levels[3:]]
    if len(chords) > 1 and "wake_chords" in chords[0]:
        size += "; wake " + ", ".join(f"{lv['wake_chords']:g}" for lv in chords) + " chords"
    return size


def estimate_line(block: dict[str, Any] | None, quantities: dict[str, str]) -> str | None:
    """One line: each quantity's converged estimate, the chosen lattice's error and the
    measured order (``quantities``: name -> label), and the lattices; ``None`` without a
    block."""
    if block is None:
        return None
    if "reason" in block:
        return f"discretisation: not estimated ({block['reason']})"
    parts = []
    for name, label in quantities.items():
        q = block.get(name)
        if q is None:
            continue
        est = q["estimate"]
        value = f"{est:.6g}" if isinstance(est, float) else "see --json"
        rel = q.get("relative_error")
        if q["status"] == "measured":
            order = "-" if q.get("order") is None else f"{q['order']:.2f}"
            parts.append(f"{label} -> {value} (error {_percent(rel)}, order {order})")
        elif q["status"] == "converged":
            parts.append(f"{label}: the lattices agree to rounding")
        else:
            parts.append(f"{label}: order not measured (change to the finest {_percent(rel)})")
    return f"discretisation ({_sizes(block)}): " + "; ".join(parts)


def array_line(block: dict[str, Any], quantity: str) -> str:
    """One line on an array estimate: what the ``disc. error`` column is, the largest
    error, the measured order and the lattices."""
    q = block[quantity]
    order = "-" if q["order"] is None else f"{q['order']:.2f}"
    largest = max(q["error"]) if q["error"] else 0.0
    return (
        f"disc. error: |full - estimate| of the full model (largest {largest:.3g}); order "
        f"{order} ({q['status']}) from the lattices {_sizes(block)}"
    )


def report_accuracy(block: dict[str, Any] | None) -> None:
    """Print the one-line outcome of ``--accuracy`` on stderr."""
    acc = (block or {}).get("accuracy")
    if not acc:
        return
    prefix = "--" if acc["reached"] else "aerorom: --"
    print(prefix + acc["message"], file=sys.stderr)
