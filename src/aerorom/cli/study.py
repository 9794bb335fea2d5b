"""``aerorom study``: a parametric flutter study over a grid, a list or a Monte-Carlo spread.

Each point is the ``aerorom flutter`` computation for one case of the model (any registered
model that flies with a structure: the 2-D lattice on its section, the Goland wing on its
beam): flutter and divergence speeds and the flutter frequency from the reduced model and,
with ``--aero``, the full model and the reference, run on an embedded Dask cluster
(default), in process (``--scheduler sync``) or on an existing cluster (``--scheduler
tcp://HOST:8786``); results are checkpointed beside ``--out`` and a rerun resumes. Every
parameter of the model, its structure and the reduction is a possible axis. See
``docs/studies.md``.
"""

from __future__ import annotations

import argparse
import os
import re
import sys
from pathlib import Path
from typing import Any

from aerorom.cli.common import emit_json, print_table
from aerorom.cli.flutter import (
    SETTINGS,
    add_reduction_options,
    speeds_for,
    speeds_type,
    workflow_name,
)
from aerorom.cli.models import DEFAULT_MODEL, add_model_options, build_case_from_args
from aerorom.cli.options import OutputPath, figure_file, int_at_least
from aerorom.studies import AERO_MODELS, Study, monte_carlo, parse_axis, run_study
from aerorom.studies.spec import ESTIMATE_BLOCK, MAX_POINTS, STUDY_STATES, study_schema

__all__ = ["add_parser", "parse_sample", "run"]

#: What the command needs of a model.
NEEDS = ("structure",)

_ADDRESS = re.compile(r"^(tcp|tls|inproc|ucx|ws|wss)://[^\s]+$|^[\w.-]+:[0-9]{1,5}$")


def parse_sample(text: str) -> tuple[str, tuple[str, float, float]]:
    """``NAME=uniform:LOW:HIGH`` or ``NAME=normal:MEAN:SD`` -> ``(name, distribution)``.

    Examples
    --------
    >>> parse_sample("mu=normal:20:2")
    ('mu', ('normal', 20.0, 2.0))
    """
    from aerorom.schema import parse_float

    name, sep, spec = text.partition("=")
    parts = spec.split(":")
    try:
        if not sep or len(parts) != 3 or parts[0] not in ("uniform", "normal"):
            raise ValueError
        return name, (parts[0], parse_float(parts[1]), parse_float(parts[2]))
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"--sample must be NAME=uniform:LOW:HIGH or NAME=normal:MEAN:SD, got {text!r}"
        ) from None


def _axis_type(model: str):
    def parse(text: str) -> tuple[str, Any]:
        try:
            return parse_axis(text, model)
        except ValueError as exc:
            raise argparse.ArgumentTypeError(str(exc)) from None

    parse.__name__ = "grid axis"
    return parse


def table_file(text: str) -> OutputPath:
    """An argparse type: a ``.csv``, ``.parquet`` or ``.pq`` file name, used as given."""
    path = OutputPath(text)
    if text.strip() == "" or text.endswith(("/", os.sep)):
        raise argparse.ArgumentTypeError(f"needs a file name, got {text!r}")
    if path.suffix.lower() not in (".csv", ".parquet", ".pq"):
        raise argparse.ArgumentTypeError(
            f"must end in .csv, .parquet or .pq (the name is used as given), got {text!r}"
        )
    return path


def add_parser(subparsers: Any, model: str = DEFAULT_MODEL) -> argparse.ArgumentParser:
    """Register the ``study`` subcommand on an argparse ``subparsers`` object."""
    workflow = workflow_name(model)
    unit = SETTINGS[workflow]["limits"][2]
    p = subparsers.add_parser(
        "study",
        help="parametric flutter study (grid, list or Monte Carlo) on Dask",
        description="A parametric flutter study over a grid, a list or a Monte-Carlo spread of "
        "the model's, its structure's and the reduction's parameters: flutter and divergence "
        "from the reduced model and, on request, the full model and the reference, on an "
        "embedded Dask cluster, in process or on a running cluster; checkpointed beside --out, "
        "and a rerun resumes. Units as `aerorom flutter` (docs/studies.md).",
    )
    g = p.add_argument_group("points")
    g.add_argument(
        "--grid",
        action="append",
        type=_axis_type(model),
        default=[],
        metavar="NAME=a:b:n",
        help="a grid axis: n values from a to b (a:b:n:log for geometric spacing, or "
        "v1,v2,...); repeat for a Cartesian product. NAME: any parameter of the model, its "
        "structure or the reduction, or an alias (mu, sigma, x_alpha, r_alpha, e, rho, ...)",
    )
    g.add_argument(
        "--points",
        metavar="FILE",
        default=None,
        help="CSV of explicit points, one row each, parameters as columns",
    )
    g.add_argument(
        "--sample",
        action="append",
        type=parse_sample,
        default=[],
        metavar="NAME=DIST:P:Q",
        help="Monte Carlo: draw NAME from uniform:LOW:HIGH or normal:MEAN:SD (repeatable)",
    )
    g.add_argument(
        "--samples",
        type=int_at_least(1),
        default=None,
        metavar="N",
        help=f"Monte-Carlo points, at most {MAX_POINTS} (default 100)",
    )
    g.add_argument(
        "--seed", type=int_at_least(0), default=None, help="Monte-Carlo seed (default 0)"
    )
    add_model_options(p, model, structure=True, exclude=("gust",), needs=NEEDS)
    m = p.add_argument_group("what to compute")
    add_reduction_options(m, workflow, STUDY_STATES)
    blocks = ("reduced", "full", {"section": "theodorsen", "row": "exact"}.get(workflow, "strip"))
    m.add_argument(
        "--aero",
        nargs="+",
        choices=AERO_MODELS,
        default=["reduced"],
        help=f"blocks evaluated at each point: {', '.join(blocks)} (default: reduced)",
    )
    if workflow in ("section", "row", "wing"):  # the workflows whose lattice refines
        m.add_argument(
            "--estimate-error",
            action="store_true",
            help="estimate each point's discretisation error too (the full model's flutter on "
            "the lattice refined twice and four times and its wake twice and four times as "
            "long): columns discretisation_speed_error, discretisation_frequency_error "
            "(relative), discretisation_order, discretisation_status; several flutter "
            "searches per point (`aerorom docs discretisation`) (default: off)",
        )
    m.add_argument(
        "--speeds",
        type=speeds_type(workflow),
        default=None,
        metavar="A:B:N",
        help=f"speeds of the sweeps in {unit}: the range searched first (default "
        f"{SETTINGS[workflow]['speeds']}); with no crossing in it the search continues to the "
        "documented limit, as `aerorom flutter` does",
    )
    x = p.add_argument_group("execution and output")
    x.add_argument(
        "--scheduler",
        default="local",
        metavar="local|sync|ADDRESS",
        help="embedded LocalCluster (default), in process, or a Dask scheduler address "
        "(tcp://HOST:PORT)",
    )
    x.add_argument(
        "--workers",
        type=int_at_least(1),
        default=None,
        metavar="N",
        help="local worker processes (default: one per core); with an address, wait for N",
    )
    x.add_argument(
        "--batch-size", type=int_at_least(1), default=None, metavar="N", help="points per task"
    )
    x.add_argument(
        "--out",
        type=table_file,
        metavar="FILE",
        default=None,
        help="write the table (.csv or .parquet); checkpointed to FILE.checkpoint.jsonl, "
        "and a rerun with the same FILE resumes",
    )
    x.add_argument("--fresh", action="store_true", help="ignore and replace the checkpoint")
    x.add_argument(
        "--retry-failed", action="store_true", help="recompute checkpointed points that failed"
    )
    x.add_argument(
        "--plot", type=figure_file, metavar="FILE", default=None, help="a figure of the study"
    )
    x.add_argument(
        "--plot-kind",
        choices=("family", "map"),
        default=None,
        help="with --plot: family: V_F against the first axis, one curve per value of the "
        "second; map: V_F over the first two axes (default family)",
    )
    x.add_argument("--json", action="store_true", help="print JSON instead of a table")
    p.set_defaults(run=run, _workflow=workflow)
    return p


def _base(args: argparse.Namespace) -> dict[str, Any]:
    """The point values the user typed as options (model, structure and reduction)."""
    schema = study_schema(args.model)
    return {
        f.name: getattr(args, f.name)
        for f in schema
        if f.on_cli and getattr(args, f.name, None) is not None
    }


def _study(args: argparse.Namespace) -> Study:
    base = _base(args)
    sources = sum([bool(args.grid), args.points is not None, bool(args.sample)])
    if sources > 1:
        raise ValueError("give the points by one of --grid, --points and --sample")
    if (args.samples is not None or args.seed is not None) and not args.sample:
        raise ValueError("--samples and --seed set a Monte-Carlo spread: give --sample")
    options = {
        "aero": args.aero,
        "speeds": tuple(speeds_for(args.speeds, args._workflow).tolist()),
        "model": args.model,
        "allow_large": args.allow_large,
        "estimate": bool(getattr(args, "estimate_error", False)),
    }
    schema = study_schema(args.model)
    if args.points is not None:
        import pandas as pd

        if args.out is not None and Path(args.points).resolve() == Path(args.out).resolve():
            raise ValueError(
                f"--out {args.out} is the --points file: the results would replace the points"
            )
        try:
            table = pd.read_csv(args.points)
        except (OSError, ValueError) as exc:
            raise ValueError(f"--points {args.points!r}: cannot read it as CSV ({exc})") from None
        _no_clash(base, [schema.resolve(c) for c in table.columns], "--points column")
        return Study.from_points(table, base=base, **options)
    if args.sample:
        dists = dict(args.sample)
        _no_clash(base, [schema.resolve(n) for n in dists], "--sample")
        n = 100 if args.samples is None else args.samples
        if n > MAX_POINTS and not args.allow_large:
            raise ValueError(f"--samples must be at most {MAX_POINTS}, got {n} (--allow-large)")
        seed = 0 if args.seed is None else args.seed
        points = monte_carlo(n, dists, seed, args.model)
        return Study.from_points(points, base=base, **options)
    axes = dict(args.grid)
    if len(axes) != len(args.grid):
        raise ValueError("--grid names a parameter twice")
    _no_clash(base, list(axes), "--grid")
    total = 1
    for values in axes.values():
        total *= len(values)
    if total > MAX_POINTS and not args.allow_large:
        raise ValueError(
            f"--grid gives {total} points, above the limit of {MAX_POINTS} (each a flutter "
            "computation); add --allow-large to run them all"
        )
    if not axes:  # one point: the options' case, shown by its structure's first parameter
        from aerorom.aero import MODELS
        from aerorom.structures import STRUCTURES

        first = STRUCTURES[MODELS[args.model].structures[0]].schema.fields[0].name
        axes = {first: [schema.complete(base, ranges=False)[first]]}
        base = {k: v for k, v in base.items() if k != first}
    return Study.grid(axes, base=base, **options)


def _check_execution(args: argparse.Namespace) -> None:
    """Refuse, before any work, more local workers than cores (without --allow-large), a
    scheduler address nothing answers at, and a checkpoint beside --out that cannot be
    written (a folder, a link to a device)."""
    from aerorom.studies.execute import machine_workers

    cores = machine_workers()
    if args.scheduler == "local" and args.workers is not None and args.workers > cores:
        if not args.allow_large:
            raise ValueError(
                f"--workers {args.workers} is more than the {cores} cores of this machine "
                "(each worker is a process computing points); add --allow-large to start "
                "them anyway"
            )
    if args.scheduler not in ("local", "sync"):
        _check_reachable(args.scheduler)
    if args.out is not None:
        from aerorom.cli.options import check_output
        from aerorom.studies.store import checkpoint_path

        check_output(checkpoint_path(args.out))


def _check_reachable(address: str) -> None:
    """Refuse at once a scheduler address with no server listening (Dask would wait 30 s
    and print its teardown warnings)."""
    import socket

    where = address.split("://", 1)[-1]
    host, _, port_text = where.rpartition(":")
    port = int(port_text) if port_text.isdigit() else -1
    if not 1 <= port <= 65535:
        raise ValueError(f"--scheduler {address}: the port must lie in [1, 65535]")
    if address.startswith(("tcp://", "tls://")) or "://" not in address:
        try:
            socket.create_connection((host.strip("[]") or "localhost", port), timeout=10).close()
        except OSError as exc:
            reason = exc.strerror or type(exc).__name__
            raise ValueError(
                f"--scheduler {address}: no Dask scheduler answers there ({reason.lower()})"
            ) from None


def _check_aero_states(args: argparse.Namespace, case) -> None:
    """``--aero-states`` above the full model's states is refused as by `aerorom flutter`
    (every point would fail)."""
    states = getattr(args, "aero_states", None)
    if isinstance(states, int) and not isinstance(states, bool):
        full = case.model.n_states
        if states > full:
            raise ValueError(
                f"--aero-states must be at most the {full} states of the full model, got {states}"
            )


def _no_clash(base: dict[str, Any], names: list[str], where: str) -> None:
    clash = [n for n in names if n in base]
    if clash:
        raise ValueError(
            f"{where} varies {', '.join(clash)}, which an option also sets; give it once"
        )


def _plot(args: argparse.Namespace, result) -> None:
    from aerorom.report.study_figures import flutter_family_figure, flutter_map_figure

    axes = list(result.study.axes)
    kind = args.plot_kind or "family"
    if not 1 <= len(axes) <= 2 or (kind == "map" and len(axes) != 2):
        need = "two" if kind == "map" else "one or two"
        raise ValueError(f"--plot --plot-kind {kind} needs {need} varied parameters")
    frame = result.frame
    if kind == "map":
        flutter_map_figure(frame, axes[0], axes[1], args.plot, model=args.model)
    else:
        family = axes[1] if len(axes) > 1 else None
        flutter_family_figure(frame, axes[0], family, args.plot, model=args.model)


def run(args: argparse.Namespace) -> int:
    """Run the study described by ``args``; returns the exit status."""
    if args._workflow == "deck":
        raise ValueError(
            f"--model {args.model} cannot be used here: a deck's flutter analyses are its "
            "FLUTTER card's densities, Mach numbers and velocities; run `aerorom nastran DECK`"
        )
    if args.plot_kind is not None and args.plot is None:
        raise ValueError("--plot-kind needs --plot")
    if args.scheduler not in ("local", "sync") and not _ADDRESS.match(args.scheduler):
        raise ValueError(
            f"--scheduler must be local, sync or a Dask scheduler address such as "
            f"tcp://HOST:8786, got {args.scheduler!r}"
        )
    for option, given in (("--workers", args.workers), ("--batch-size", args.batch_size)):
        if given is not None and args.scheduler == "sync":
            raise ValueError(f"{option} applies to --scheduler local or an address, not sync")
    for option, given in (("--fresh", args.fresh), ("--retry-failed", args.retry_failed)):
        if given and args.out is None:
            raise ValueError(f"{option} acts on the checkpoint of --out FILE: give --out")
    case = build_case_from_args(args)  # the model has a structure, and the options are valid
    _check_execution(args)
    _check_aero_states(args, case)
    study = _study(args)
    raw = os.environ.get("AEROROM_BLAS_THREADS", "1")
    blas = int(raw) if raw.isdigit() and int(raw) >= 1 else 1
    try:
        result = run_study(
            study,
            scheduler=args.scheduler,
            workers=args.workers,
            out=args.out,
            resume=not args.fresh,
            retry_failed=args.retry_failed,
            batch_size=args.batch_size,
            blas_threads=blas,
        )
    except ImportError as exc:
        raise ValueError(str(exc)) from None
    if args.plot:
        _plot(args, result)
    for index, error in result.failures[:10]:
        print(f"aerorom study: point {index} failed: {error}", file=sys.stderr)
    if result.n_failed > 10:
        print(f"aerorom study: ... {result.n_failed - 10} more failures", file=sys.stderr)
    if args.json:
        emit_json(result.to_json())
        return 0
    _print(study, result)
    for path in (args.out, args.plot):
        if path:
            print(f"wrote {path}", file=sys.stderr)
    return 0


def _print(study: Study, result) -> None:
    axes = list(study.axes)
    section = study.units["speed"] != "m/s"
    v, w = ("V_F", "w_F/w_a") if section else ("U_F (m/s)", "w_F (rad/s)")
    header = [*axes]
    for m in study.aero:
        header += [f"{m} {v}", f"{m} {w}"]
    ref = study.reference
    checked = [m for m in ("reduced", "full") if m in study.aero and ref in study.aero]
    header += [f"{m} vs {ref} (%)" for m in checked]
    if study.estimate:
        header += [f"disc. {v} (%)", f"disc. {w} (%)"]
    rows = []
    for r in result.records[:50]:
        row = [r["point"][a] for a in axes]
        for m in study.aero:
            block = r.get(m) or {}
            row += [_cell(block.get("speed")), _cell(block.get("frequency"))]
        exact = (r.get(ref) or {}).get("speed")
        for m in checked:
            speed = (r.get(m) or {}).get("speed")
            ok = speed is not None and exact is not None
            row.append(100.0 * (speed / exact - 1.0) if ok else "-")
        if study.estimate:
            est = r.get(ESTIMATE_BLOCK) or {}
            for q in ("speed_error", "frequency_error"):
                row.append("-" if est.get(q) is None else 100.0 * est[q])
        rows.append(row)
    print_table(rows, header)
    if result.n_points > 50:
        print(f"... {result.n_points - 50} more points (see --out or --json)")
    print(
        f"{result.n_points} points ({result.n_computed} computed, {result.n_resumed} from the "
        f"checkpoint), {result.n_failed} failed, {result.seconds:.1f} s"
    )


def _cell(value: Any) -> Any:
    return "-" if value is None else value
