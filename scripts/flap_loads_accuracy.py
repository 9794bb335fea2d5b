"""Lift, moment and hinge moment of the flapped lattice against exact theory, every input.

At the defaults of the commands that use a flap (``M = 20``, a 10-chord wake, ``e = -0.1``,
hinge ``c = 0.6``) and for ``0 < k <= 0.5``, the lattice's response of each load to each
input (``flap``: ``delta`` with ``deltadot = i k delta``; ``pitch``: ``alpha`` with
``alphadot = i k alpha``; ``plunge``: ``hdot = i k h``; ``gust``: a sinusoidal gust measured
at the leading edge) against the exact one, relative to the exact load's own magnitude at
each ``k``; beside it, the error the lattice estimates for itself (``aerorom freqresp``'s
``discretisation``: the lattice refined twice and four times and with the wake two and four
times as long). Exact: Theodorsen's flap theory (NACA Report 496, ``aerorom.theory.flap``) for
the motions, Sears's function for the gust's lift and moment, and for the gust's hinge moment,
which has no closed form in aerorom, the independent quadrature solution of thin-airfoil
theory of ``tests/thin_airfoil_quadrature.py``. About half a minute:

    OPENBLAS_NUM_THREADS=1 .venv/bin/python scripts/flap_loads_accuracy.py [--bound M]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
import thin_airfoil_quadrature as ta

from aerorom import VortexLattice
from aerorom.cases.discretisation import response_levels
from aerorom.cases.responses import frequency_response
from aerorom.theory.responses import thin_airfoil_response

E, C = -0.1, 0.6
K = np.array([0.05, 0.1, 0.2, 0.3, 0.4, 0.5])
INPUTS = ("flap", "pitch", "plunge", "gust")
OUTPUTS = ("lift", "moment", "hinge_moment")


def exact(name: str, output: str) -> np.ndarray:
    if name == "gust" and output == "hinge_moment":
        return np.array([ta.gust_load(output, float(k), E, C) for k in K])
    return thin_airfoil_response(name, output, K, E, C)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bound", type=int, default=20, help="bound vortices M (default 20)")
    parser.add_argument(
        "--layout", choices=("uniform", "resolved"), default="uniform", help="panel layout"
    )
    args = parser.parse_args()
    lattice = VortexLattice(bound=args.bound, elastic_axis=E, hinge=C, layout=args.layout)
    print(
        f"{args.layout} panels, M = {args.bound}, wake {lattice.geometry.wake_length / 2:g} "
        "chords; largest "
        "|lattice - exact| / |exact| over k = " + ", ".join(f"{k:g}" for k in K) + "\n"
    )
    print("| input | load | true error | at k | estimated | estimated / true at that k |")
    print("| --- | --- | --- | --- | --- | --- |")
    for name in INPUTS:
        for output in OUTPUTS:
            ref = exact(name, output)
            full = frequency_response(lattice, name, output, K, discretisation=False)["full"]
            true = np.abs(full - ref) / np.abs(ref)
            est = response_levels(lattice, name, output, K).estimates()["response"]
            estimated = np.abs(est.error) / np.abs(ref)
            i = int(np.argmax(true))
            print(
                f"| {name} | {output} | {100 * true[i]:.2f} % | {K[i]:g} | "
                f"{100 * estimated[i]:.2f} % | {estimated[i] / true[i]:.2f} |",
                flush=True,
            )


if __name__ == "__main__":
    main()
