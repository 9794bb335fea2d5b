"""Order for 1 % over every input-output pair of the flapped lattice with a gust, per method.

The model is the lattice at the issue's defaults (M = 20, N_w = 200, e = -0.1, hinge at
c = 0.6) with all six inputs (alpha, hdot, alphadot, delta, deltadot, gust) and three
outputs (lift, moment, hinge moment). For every method of :data:`aerorom.methods.METHODS`
the script finds the smallest order whose step-response error (``aerorom.reduction.error``:
the worst relative deviation over all input-output pairs) is at most 1 %, and the
frequency-domain error of the flap and gust transfer functions at that order, for three
input sets: the motions and the flap (5 inputs), the gust alone, and all six. The scalable
methods run on the structured operator (never the dense ``A``). Run (a few minutes):

    python scripts/flap_gust_orders.py [--json] [--layout resolved] [--methods balanced era]
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np

from aerorom.aero import VortexLattice
from aerorom.analysis.frequency import input_response
from aerorom.methods import METHODS

INPUTS = ["alpha", "hdot", "alphadot", "delta", "deltadot", "gust"]
CASES = {"motions+flap": INPUTS[:5], "gust": ["gust"], "all six": INPUTS}
PAIRS = (("flap", "lift"), ("flap", "moment"), ("flap", "hinge_moment"), ("gust", "lift"))


def orders(
    inputs: list[str], tol: float, layout: str = "uniform", methods: list[str] | None = None
) -> list[dict]:
    """One row per method: order for ``tol``, its errors and time."""
    if layout == "uniform":
        lattice = VortexLattice(20, 200, hinge=0.6, inputs=inputs)
    else:  # the same 10-chord wake at the layout's spacing
        lattice = VortexLattice(bound=20, hinge=0.6, inputs=inputs, layout=layout)
    full = lattice.statespace()
    k = np.linspace(0.0, 2.0, 81)
    pairs = [(i, o) for i, o in PAIRS if (i == "gust") == ("gust" in inputs) or i != "gust"]
    pairs = [(i, o) for i, o in pairs if i != "flap" or "delta" in inputs]
    rows = []
    for name, method in METHODS.items():
        if methods and name not in methods:
            continue
        options = {"n_hsv": 60} if method.scalable and name != "auto" else {}
        t0 = time.perf_counter()
        try:
            res = method(lattice, tol=tol, max_order=60, **options)
        except ValueError as exc:
            rows.append({"method": name, "order": None, "note": str(exc)})
            continue
        seconds = time.perf_counter() - t0
        freq = {}
        for inp, out in pairs:
            ref = input_response(full, inp, out, k)
            red = input_response(res.model, inp, out, k)
            freq[f"{out}/{inp}"] = float(np.abs(red - ref).max() / np.abs(ref).max())
        err = res.info.get("output_error", {}).get("max")
        rows.append(
            {
                "method": name,
                "order": res.order,
                "step_error": err,
                "freq_error_k_le_2": freq,
                "seconds": seconds,
            }
        )
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--tol", type=float, default=0.01)
    parser.add_argument("--layout", choices=("uniform", "resolved"), default="uniform")
    parser.add_argument("--methods", nargs="+", choices=list(METHODS), help="default: all")
    args = parser.parse_args()
    results = {
        case: orders(inputs, args.tol, args.layout, args.methods) for case, inputs in CASES.items()
    }
    if args.json:
        print(json.dumps({"tol": args.tol, "cases": results}, indent=2))
        return
    for case, rows in results.items():
        print(f"\n{case}: M = 20 ({args.layout}), 10-chord wake, hinge 0.6, tol {args.tol}")
        print(f"{'method':18s} {'order':>5s} {'step err':>9s} {'freq err k<=2':>14s} {'s':>6s}")
        for r in rows:
            if r["order"] is None:
                print(f"{r['method']:18s}     -  {r['note']}")
                continue
            err = r["step_error"]
            print(
                f"{r['method']:18s} {r['order']:5d} "
                f"{err if err is not None else float('nan'):9.4f} "
                f"{max(r['freq_error_k_le_2'].values()):14.4f} {r['seconds']:6.1f}"
            )


if __name__ == "__main__":
    main()
