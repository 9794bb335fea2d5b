"""How the ``resolved`` layout's share of flap panels was chosen: errors against exact theory.

For each share of the panels on the flap (``aerorom.aero.lattice_geometry.FLAP_PANEL_SHARE``)
and hinges ``c = 0.2, 0.6, 0.8`` (``e = -0.1``), the largest relative error over
``0.05 <= k <= 0.5`` of the lift and the hinge moment of the resolved lattice at ``M = 20``
(a 40-chord wake, so that the wake's own error at ``k = 0.05`` does not hide the panels'),
for the flap, pitch and plunge inputs, against Theodorsen's flap theory (NACA Report 496,
``aerorom.theory.flap``); and the low-mass flapped section's flutter speed (``mu = 2``,
``w_h/w_a = 1``, exact ``k_F = 1.34``) at ``M = 20`` and ``40`` against the exact p-k. About
a minute:

    OPENBLAS_NUM_THREADS=1 .venv/bin/python scripts/resolved_layout_share.py [--shares 0.2 0.3]
"""

from __future__ import annotations

import argparse

import numpy as np

from aerorom import VortexLattice
from aerorom.aero import lattice_geometry
from aerorom.aeroelastic import theodorsen_flutter
from aerorom.aeroelastic.frequency_loop import FrequencyLoop
from aerorom.cases.responses import frequency_response
from aerorom.structures import FlappedSection
from aerorom.theory.responses import thin_airfoil_response

K = np.array([0.05, 0.1, 0.2, 0.3, 0.4, 0.5])
E = -0.1
HINGES = (0.2, 0.6, 0.8)


def worst_load_errors(hinge: float) -> tuple[float, float, int]:
    """The largest lift and hinge-moment errors (per cent) over the inputs and ``K``."""
    lattice = VortexLattice(bound=20, elastic_axis=E, hinge=hinge, layout="resolved",
                            wake_chords=40)  # fmt: skip
    worst = {"lift": 0.0, "hinge_moment": 0.0}
    for name in ("flap", "pitch", "plunge"):
        for output in worst:
            ref = thin_airfoil_response(name, output, K, E, hinge)
            full = frequency_response(lattice, name, output, K, discretisation=False)["full"]
            worst[output] = max(worst[output], 100 * float(np.max(np.abs(full / ref - 1))))
    return worst["lift"], worst["hinge_moment"], lattice.geometry.wake


def flutter_errors() -> list[float]:
    section = FlappedSection(mass_ratio=2, frequency_ratio=1.0)
    exact = theodorsen_flutter(section)
    out = []
    for bound in (20, 40):
        lattice = VortexLattice(bound=bound, elastic_axis=section.elastic_axis,
                                hinge=section.hinge, layout="resolved")  # fmt: skip
        speed, _ = FrequencyLoop(lattice, section).flutter_near(exact.speed, exact.frequency)
        out.append(100 * (speed / exact.speed - 1))
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--shares", type=float, nargs="+", default=[0.2, 0.25, 0.3, 0.4, 0.6])
    args = parser.parse_args()
    head = " | ".join(f"c = {c}: lift / hinge % (wake vortices)" for c in HINGES)
    print(f"| share | {head} | low-mass V_F error, M = 20 / 40 |")
    print("|---" * (len(HINGES) + 2) + "|")
    for share in args.shares:
        lattice_geometry.FLAP_PANEL_SHARE = share
        cells = []
        for c in HINGES:
            lift, hinge, wake = worst_load_errors(c)
            cells.append(f"{lift:.2f} / {hinge:.2f} ({wake})")
        v20, v40 = flutter_errors()
        print(f"| {share:g} | " + " | ".join(cells) + f" | {v20:+.2f} / {v40:+.2f} % |",
              flush=True)  # fmt: skip


if __name__ == "__main__":
    main()
