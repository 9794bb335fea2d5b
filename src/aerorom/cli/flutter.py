"""``aerorom flutter``: flutter boundary of any model on its structure, full and reduced.

The workflow is the one the model's structure calls for (:func:`aerorom.cases.flutter`):

* a 2-D section (the lattice's default; with ``--flap-hinge C`` the flapped section with its
  third degree of freedom, ``--flap-frequency``, ``--flap-imbalance``, ``--flap-gyration``):
  exact Theodorsen theory (p-k), the full model and a reduced one whose order is by default
  the smallest the full model certifies; speeds are reduced velocities ``U/(b omega_alpha)``;
* a wing on its beam (``--model goland``, ``--density``, ``--modes``, ``--elements``): strip
  theory, the full UVLM and the balanced ROM of the UVLM projected on the modes, in m/s and
  rad/s;
* a Nastran deck on its modes (``--model nastran --deck DECK.bdf``, ``--density``): the
  certified ROM's crossing and the full model's, velocities in the deck's units and
  frequencies in Hz (:func:`aerorom.cases.deck_flutter.run`; ``aerorom nastran`` runs every
  analysis of the deck's FLUTTER card).

When no crossing lies in ``--speeds`` the sweep is extended up to the documented limit
(:func:`aerorom.aeroelastic.certify.speed_limit`). JSON fields and units: ``aerorom docs
json``.
"""

from __future__ import annotations

import argparse
import sys
import textwrap
from typing import Any

import numpy as np

from aerorom.aeroelastic.certify import FREQUENCY_TOL, SPEED_TOL
from aerorom.cases import flutter
from aerorom.cases.flutter import blocks_for, workflow_for
from aerorom.cases.settings import AERO_STATES, METHOD, with_default
from aerorom.cli import discretisation as disc
from aerorom.cli.common import emit_json, print_table
from aerorom.cli.models import DEFAULT_MODEL, add_model_options, build_case_from_args, size_line
from aerorom.cli.options import figure_file, positive_float
from aerorom.limits import MAX_SPEED, MAX_SPEEDS, MIN_SPEED
from aerorom.schema import parse_int

DESCRIPTION = (
    "Flutter and divergence of the model on its structure: the independent reference (exact "
    "Theodorsen for a section, strip theory for a wing), the full aerodynamic model and a "
    "reduced one (--aero-states auto, the default: for a section the smallest order the full "
    "model certifies; for a wing the order of --tol). With --flap-hinge C a section has a "
    "third degree of freedom, the flap. JSON fields and units: `aerorom docs json`."
)

__all__ = [
    "SETTINGS",
    "add_parser",
    "parse_speeds",
    "run",
    "speeds_for",
    "speeds_type",
    "workflow_name",
]

#: What the command needs of a model.
NEEDS = ("structure",)

#: Published points of the Goland wing drawn on the plot and printed beside the results.
PUBLISHED = {
    1.225: {"speed": 137.0, "frequency": 70.7, "label": "Goland (1945), strip theory"},
    1.02: {"speed": 165.0, "frequency": 70.3, "label": "SHARPy UVLM (164-166 m/s)"},
}

#: Each workflow's settings: its default speeds (``a:b:n`` in its units), the units' limits
#: and the defaults of the reduction.
SETTINGS: dict[str, dict[str, Any]] = {
    "section": {
        "speeds": "0.25:3:56",
        "limits": (MIN_SPEED, MAX_SPEED, "U/(b omega_alpha)"),
        "method": "balanced",
    },
    "wing": {"speeds": "20:250:24", "limits": (0.1, 1e4, "m/s"), "method": "auto"},
    "row": {
        "speeds": "0.25:3:56",
        "limits": (MIN_SPEED, MAX_SPEED, "U/(b omega_alpha)"),
        "method": "balanced",
    },
    "deck": {"speeds": None, "limits": (1e-9, 1e12, "deck units"), "method": "balanced"},
}


#: Whether each workflow estimates its discretisation error by default (it costs less than
#: the answer: ``docs/discretisation.md``).
ESTIMATE_BY_DEFAULT = {"section": True, "wing": True, "row": False}


def workflow_name(model: str) -> str:
    """``section`` or ``wing``: the flutter workflow of model ``model``'s structure."""
    from aerorom.aero import MODELS
    from aerorom.structures import STRUCTURES

    cls = MODELS.get(model, MODELS[DEFAULT_MODEL])
    if not cls.structures:
        return "section"
    return workflow_for.dispatch(STRUCTURES[cls.structures[0]])(None).NAME


def parse_speeds(text: str, limits: tuple[float, float, str] = SETTINGS["section"]["limits"]):
    """``a:b:n`` -> ``n`` speeds from ``a`` to ``b`` within ``limits`` (``(low, high,
    unit)``), ``2 <= n <= MAX_SPEEDS`` (:mod:`aerorom.limits`; checked before anything is
    allocated).

    Examples
    --------
    >>> parse_speeds("0.5:2.5:5").tolist()
    [0.5, 1.0, 1.5, 2.0, 2.5]
    """
    low, high, unit = limits
    parts = text.split(":")
    try:
        if len(parts) != 3:
            raise ValueError
        a, b, n = float(parts[0]), float(parts[1]), parse_int(parts[2])
        if "_" in parts[0] + parts[1]:
            raise ValueError
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"--speeds must be a:b:n (start:stop:count), got {text!r}"
        ) from None
    if not (np.isfinite(a) and np.isfinite(b) and 0 < a < b and n >= 2):
        raise argparse.ArgumentTypeError(f"--speeds needs 0 < a < b and n >= 2, got {text!r}")
    if a < low:
        raise argparse.ArgumentTypeError(
            f"--speeds starts at {a:g}, below the limit of {low:g} {unit}, got {text!r}"
        )
    if b > high:
        raise argparse.ArgumentTypeError(
            f"--speeds ends at {b:g}, above the limit of {high:g} {unit}, got {text!r}"
        )
    if n > MAX_SPEEDS:
        raise argparse.ArgumentTypeError(
            f"--speeds asks for {n} speeds, above the limit of {MAX_SPEEDS} (one eigenvalue "
            f"problem each); split the range into several runs, got {text!r}"
        )
    return np.linspace(a, b, n)


def speeds_for(text: str | np.ndarray | None, workflow: str) -> np.ndarray:
    """The speeds of ``--speeds`` (or the workflow's default) in the workflow's units."""
    if isinstance(text, np.ndarray):
        return text
    s = SETTINGS[workflow]
    if text is None and s["speeds"] is None:
        return None  # the workflow's own (a deck's FLUTTER card)
    return parse_speeds(s["speeds"] if text is None else text, s["limits"])


def speeds_type(workflow: str):
    """An argparse type: ``a:b:n`` speeds in the workflow's units (:func:`parse_speeds`)."""

    def parse(text: str) -> np.ndarray:
        return speeds_for(text, workflow)

    parse.__name__ = "speeds a:b:n"
    return parse


def add_reduction_options(parser: Any, workflow: str, states_default: Any = "auto") -> None:
    """``--aero-states``, ``--method`` (and for a wing ``--tol``) with the workflow's
    defaults."""
    with_default(AERO_STATES, states_default).add_argument(parser)
    with_default(METHOD, SETTINGS[workflow]["method"]).add_argument(parser)
    if workflow == "wing":
        parser.add_argument(
            "--tol",
            type=positive_float,
            default=None,
            metavar="TOL",
            help="output-error tolerance of --aero-states auto (default 0.01)",
        )


def add_parser(subparsers: Any, model: str = DEFAULT_MODEL) -> argparse.ArgumentParser:
    """Register the ``flutter`` subcommand on an argparse ``subparsers`` object."""
    p = subparsers.add_parser(
        "flutter",
        help="flutter boundary: reference, full and reduced models",
        description=DESCRIPTION,
    )
    # flutter drives the model through its structure: a gust input would change nothing
    add_model_options(p, model, structure=True, exclude=("gust",), needs=NEEDS)
    workflow = workflow_name(model)
    add_reduction_options(p, workflow)
    unit = SETTINGS[workflow]["limits"][2]
    p.add_argument(
        "--speeds",
        type=speeds_type(workflow),
        default=None,
        metavar="A:B:N",
        help=f"speeds of the sweep in {unit} (default "
        f"{SETTINGS[workflow]['speeds'] or 'the FLUTTER card velocities'}); with no crossing "
        "in it, the sweep continues to the documented limit (not for a deck)",
    )
    if workflow == "wing":
        p.add_argument(
            "--skip-full",
            action="store_true",
            help="do not sweep the full UVLM (the dense eigenvalues at every speed are the "
            "costly part); 'full' is then null",
        )
    if workflow in ESTIMATE_BY_DEFAULT:  # the others have no estimate: no such options
        disc.add_options(p, default_on=ESTIMATE_BY_DEFAULT[workflow])
    p.add_argument("--json", action="store_true", help="print JSON instead of a table")
    p.add_argument("--plot", type=figure_file, metavar="FILE", default=None, help="V-g plot")
    p.set_defaults(run=run, _workflow=workflow)
    return p


def _percent(value: float | None) -> str:
    return "-" if value is None else f"{100 * value:.3g} %"


def run(args: argparse.Namespace) -> int:
    """Run the flutter analysis described by ``args``; returns the exit status."""
    case = build_case_from_args(args)
    workflow = args._workflow
    speeds = speeds_for(args.speeds, workflow)
    states = AERO_STATES.check(args.aero_states or "auto", "--aero-states")
    method = args.method or SETTINGS[workflow]["method"]
    settings: dict[str, Any] = {"aero_states": states, "method": method, "speeds": speeds}
    if workflow in ESTIMATE_BY_DEFAULT:
        settings.update(disc.settings(args))
    if workflow == "deck":
        if not args.json:
            settings["progress"] = lambda msg: print(msg, file=sys.stderr, flush=True)
    elif workflow in ("section", "row"):
        if states != "auto" and states > case.model.n_states:
            raise ValueError(
                f"--aero-states must be at most the {case.model.n_states} states of the full "
                f"model, got {states}"
            )
        settings["progress"] = not args.json
        settings["model"] = {**case.model.describe(), "size": size_line(case.model)}
    else:
        settings["tol"] = 1e-2 if args.tol is None else args.tol
        if args.tol is not None and states != "auto":
            raise ValueError("--tol sets the order of --aero-states auto; give one of the two")
        blocks = blocks_for(case.structure)
        settings["blocks"] = tuple(b for b in blocks if not (args.skip_full and b == "full"))
        if not args.json:
            settings["progress"] = lambda msg: print(msg, file=sys.stderr, flush=True)
    result = flutter(case.model, case.structure, **settings)
    out = result.as_dict()
    if workflow == "wing":
        out["full"] = out.get("full")
    if args.plot:
        _plot(result, workflow, args.plot)
    disc.report_accuracy(result.discretisation)
    if args.json:
        emit_json(out)
        return 0
    if workflow in ("section", "row"):
        _print_section(result, out)
    elif workflow == "deck":
        _print_deck(result, out)
    else:
        _print_wing(result, out)
    if args.plot:
        print(f"wrote {args.plot}", file=sys.stderr)
    return 0


def _print_section(result, out: dict[str, Any]) -> None:
    rows = []
    for name in (result.reference, "full", "reduced"):
        d = out[name]
        rows.append([name, d.get("states", "-"), d["speed"], d["frequency"], d["divergence"]])
    print_table(rows, ["model", "aero states", "V_F", "omega_F/omega_a", "V_D"])
    full, red = result.details["full_search"], result.details["certified"]
    cert = result.certificate
    lines = [f"full: {out['model']['size']}; {full.message()}"]
    choice = "smallest certified order" if red.auto else "fixed order"
    verdict = "certified" if cert.certified else "NOT certified"
    lines.append(
        f"reduced: {red.order} states ({choice}, {red.method}), {verdict} against the "
        f"full model: speed error {_percent(cert.speed_error)}, frequency error "
        f"{_percent(cert.frequency_error)}, divergence error {_percent(cert.divergence_error)}"
        f" (tolerances {100 * SPEED_TOL:g} %, {100 * FREQUENCY_TOL:g} %); {cert.reason}"
    )
    if red.search.status != "flutter":
        lines.append(f"reduced: {red.search.message()}")
    line = disc.estimate_line(result.discretisation, QUANTITIES)
    if line:
        lines.append(line + "; the reduced model's error is its certified one plus this")
    for line in lines:
        print(textwrap.fill(line, 100, subsequent_indent="  "))


#: The flutter quantities of the discretisation estimate and their labels.
QUANTITIES = {"speed": "V_F of the full model", "frequency": "omega_F"}


def _print_wing(result, out: dict[str, Any]) -> None:
    rows = []
    for name in ("full", "reduced", "strip"):
        d = out.get(name)
        if d is None:
            rows.append([name, "-", "skipped", "-"])
            continue
        states = d.get("states", "-") if name != "strip" else "-"
        rows.append([name, states, d["speed"], d["frequency"]])
    published = PUBLISHED.get(round(out["density"], 3))
    if published is not None:
        rows.append([published["label"], "-", published["speed"], published["frequency"]])
    print(
        f"{out['model']['kind']} wing, rho = {out['density']:g} kg/m^3, "
        f"{out['wing']['n_states']}-state UVLM"
    )
    print_table(rows, ["model", "aero states", "U_F (m/s)", "omega_F (rad/s)"])
    cert = result.certificate
    if cert is not None:
        verdict = "certified" if cert.certified else "NOT certified"
        print(
            textwrap.fill(
                f"reduced: {verdict} against the full model: speed error "
                f"{_percent(cert.speed_error)}, frequency error "
                f"{_percent(cert.frequency_error)}; {cert.reason}",
                100,
                subsequent_indent="  ",
            )
        )
    line = disc.estimate_line(
        result.discretisation, {"speed": "U_F (m/s) of the full UVLM", "frequency": "omega_F"}
    )
    if line:
        print(textwrap.fill(line, 100, subsequent_indent="  "))


def _print_deck(result, out: dict[str, Any]) -> None:
    from aerorom.cases.deck_flutter import summary_text

    h = result.header
    print(
        f"{out['model']['parameters']['deck'] or 'the Goland example deck'}: FLUTTER "
        f"{h['flutter_id']} at Mach {h['mach']:g}, density {h['density']:g} (deck units)"
    )
    print(summary_text(result))
    rows = []
    for name in ("full", "reduced"):
        d = out.get(name)
        if d is not None:
            rows.append([name, d["states"], d["speed"], d["frequency"], d["divergence"]])
    print_table(rows, ["model", "aero states", "V_F (deck)", "f_F (Hz)", "V_D (deck)"])
    cert = result.certificate
    if cert is not None:
        verdict = "certified" if cert.certified else "NOT certified"
        print(f"reduced: {verdict} against the full model; {cert.reason}")


def _plot(result, workflow: str, path) -> None:
    if workflow == "deck":
        from aerorom.report.nastran_figures import vg_figure

        vg_figure([result], path)
        return
    if workflow in ("section", "row"):
        from aerorom.report.figures import flutter_figure

        d = result.details
        red = d["certified"]
        flutter_figure(
            d["full_search"].sweep,
            red.search.sweep,
            path,
            d["full_search"].point,
            red.point,
            red.order,
        )
        return
    from aerorom.report.wing_figures import wing_flutter_figure

    d = result.details
    beam = d["beam"]
    speeds = np.asarray(result.sweep["speed"])
    curves: dict[str, np.ndarray] = {}
    points: dict[str, Any] = {}
    if "full_search" in d:
        curves[f"full UVLM ({result.header['wing']['n_states']} states)"] = (
            d["full_search"].sweep.eigenvalues[: speeds.size] * beam.reference_frequency
        )
        points["full"] = argparse.Namespace(**result.blocks["full"])
    red = result.blocks["reduced"]
    curves[f"balanced ROM ({red['order']} states)"] = (
        d["reduced_search"].sweep.eigenvalues[: speeds.size] * beam.reference_frequency
    )
    points["ROM"] = argparse.Namespace(**red)
    if "strip" in d:
        curves["strip theory (p-k)"] = d["strip"].pk_method(speeds)
        points["strip"] = argparse.Namespace(**d["strip"].flutter("pk").as_dict())
    wing_flutter_figure(
        speeds,
        curves,
        points,
        PUBLISHED.get(round(result.header["density"], 3)),
        path,
        title=f"Goland wing at rho = {result.header['density']:g} kg/m^3",
    )
