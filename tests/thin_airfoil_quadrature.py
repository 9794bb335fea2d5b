"""An independent solution of unsteady thin-airfoil theory by quadrature (tests only).

Used by ``tests/test_flap_theory.py`` to check Theodorsen's flap coefficients (``T1 ...
T13``), the channel split of :mod:`aerorom.theory.flap` and the gust loads of
:mod:`aerorom.theory.kussner` without using any of them. It solves the linearised problem
of a flat plate on ``-1 <= x <= 1`` with a harmonic normal wash ``w(x) e^{iks}`` and a wake
``gamma_w(eta) = -ik Gamma e^{-ik(eta - 1)}`` (Kelvin), in aerorom's units and signs
(``b = U = rho = 1``, clockwise vorticity, wash positive up; ``docs/conventions.md``).

Derivation (``docs/theory.md``, Sec. 5):

* Bound vorticity that induces ``-u`` on the plate with zero net circulation,
  ``gamma_nc[u](x) = -(2 / (pi sqrt(1 - x^2))) PV int sqrt(1 - xi^2) u(xi) / (x - xi) dxi``;
  a wake vortex at ``eta > 1`` is cancelled by ``(1/pi) (1 - sqrt(eta^2 - 1)/(eta - x)) /
  sqrt(1 - x^2)`` per unit strength; the net circulation ``Gamma`` adds
  ``Gamma / (pi sqrt(1 - x^2))``, and Kutta's condition at ``x = 1`` fixes
  ``Gamma = 2 pi Q_w / (ik J(k))`` with ``Q_w = (1/pi) int w sqrt((1 + x)/(1 - x)) dx`` and
  ``J(k) = int_1^inf e^{-ik(eta - 1)} sqrt((eta + 1)/(eta - 1)) d eta``.
* Pressure jump ``dp = gamma + ik int_{-1}^x gamma``; a load with chordwise weight ``g``
  (lift ``1``, moment about ``e`` ``-(x - e)``, hinge moment ``-(x - c) H(x - c)``) is
  ``int (g + ik G) gamma dx`` with ``G(x) = int_x^1 g``.
* Collecting terms, ``load = A0 + ik A1 + 2 Q_w Phi(k)``: ``A0, A1`` are the
  zero-circulation integrals ``int w R[g]`` and ``int w R[G]`` with
  ``R[f](xi) = -(2/pi) sqrt(1 - xi^2) PV int f(x) / (sqrt(1 - x^2)(x - xi)) dx``, and
  ``Phi(k) = W(k) / (ik J(k))``, ``W(k) = int (g + ik G) K(x; k) / sqrt(1 - x^2) dx``,
  ``K(x; k) = ik int_1^inf e^{-ik(eta - 1)} sqrt(eta^2 - 1) / (eta - x) d eta``.

Numerics: weights are piecewise polynomials, so ``R`` is the sum of a regular
Gauss--Legendre integral in ``theta = arccos x`` and the closed-form principal value
``int d theta / (cos theta - cos theta0) = ln|sin((theta + theta0)/2) /
sin((theta - theta0)/2)| / sin theta0``; the outer integrals use adaptive QUADPACK with the
hinge as a break point; the wake integrals use ``t = u^2`` near the trailing edge and QAWF
(``quad(weight="cos"/"sin")``) for the oscillatory tail.
"""

from __future__ import annotations

import functools
import itertools
from collections.abc import Callable, Sequence

import numpy as np
from numpy.polynomial import polynomial as P
from scipy import integrate

Piece = tuple[float, float, np.ndarray]  # (x_a, x_b, ascending polynomial coefficients)

_GX, _GW = np.polynomial.legendre.leggauss(40)
_NX, _NW = np.polynomial.legendre.leggauss(24)


def _gauss(f: Callable[[np.ndarray], np.ndarray], a: float, b: float) -> float:
    t = 0.5 * (b - a) * _GX + 0.5 * (a + b)
    return 0.5 * (b - a) * float(np.sum(_GW * f(t)))


def _log_kernel(th: float, th0: float) -> float:
    return float(np.log(abs(np.sin(0.5 * (th + th0)) / np.sin(0.5 * (th - th0)))))


def _pv_piece(coef: np.ndarray, xa: float, xb: float, xi: float) -> float:
    """``PV int_xa^xb p(x) / (sqrt(1 - x^2) (x - xi)) dx`` for a polynomial ``p``.

    ``p(x) = p(xi) + (x - xi) q(x)`` with ``q(x) = sum_n a_n sum_{j < n} x^j xi^(n-1-j)``;
    the ``q`` part needs the moments ``int cos^j theta d theta`` of the piece.
    """
    tha, thb = float(np.arccos(xb)), float(np.arccos(xa))
    th0 = float(np.arccos(xi))
    moments = _moments(tha, thb, len(coef))
    regular = 0.0
    for n in range(1, len(coef)):
        regular += coef[n] * sum(moments[j] * xi ** (n - 1 - j) for j in range(n))
    singular = (_log_kernel(thb, th0) - _log_kernel(tha, th0)) / np.sin(th0)
    return regular + float(P.polyval(xi, coef)) * singular


@functools.lru_cache(maxsize=256)
def _moments(tha: float, thb: float, n: int) -> tuple[float, ...]:
    return tuple(_gauss(lambda t, j=j: np.cos(t) ** j, tha, thb) for j in range(max(n, 1)))


def _r_operator(pieces: Sequence[Piece], xi: float) -> float:
    total = sum(_pv_piece(cf, xa, xb, xi) for xa, xb, cf in pieces)
    return -(2.0 / np.pi) * np.sqrt(1.0 - xi * xi) * total


def _quad(f, a, b, **kw) -> float:
    val, _ = integrate.quad(f, a, b, epsabs=1e-14, epsrel=1e-12, limit=400, **kw)
    return val


def _split_points(lo: float, hi: float, breaks: Sequence[float]) -> list[float]:
    return sorted({lo, hi, *[b for b in breaks if lo < b < hi]})


def zero_circulation(
    wash: Callable[[float], float], lo: float, pieces: Sequence[Piece], breaks=()
) -> float:
    """``int_lo^1 w(xi) R[f](xi) dxi`` for a real wash ``w`` vanishing below ``lo``."""
    pts = _split_points(lo, 1.0, breaks)
    return sum(
        _quad(lambda x: wash(x) * _r_operator(pieces, x), a, b) for a, b in itertools.pairwise(pts)
    )


def wash_q(wash: Callable[[float], float], lo: float, breaks=()) -> float:
    """``Q_w = (1/pi) int w sqrt((1 + x)/(1 - x)) dx`` (QAWS weight ``(1 - x)^{-1/2}``)."""
    pts = _split_points(lo, 1.0, breaks)
    total = 0.0
    for a, b in itertools.pairwise(pts):
        if b == 1.0:
            total += _quad(lambda x: wash(x) * np.sqrt(1 + x), a, b, weight="alg", wvar=(0, -0.5))
        else:
            total += _quad(lambda x: wash(x) * np.sqrt((1 + x) / (1 - x)), a, b)
    return total / np.pi


def _fourier(f_near: Callable[[float], float], f_tail: Callable[[float], float], k: float):
    """``int_0^inf e^{-ikt} f(t) dt``, ``f_near(u) = 2 u f(u^2)`` on ``[0, 1]``."""
    re = _quad(lambda u: np.cos(k * u * u) * f_near(u), 0, 1)
    im = -_quad(lambda u: np.sin(k * u * u) * f_near(u), 0, 1)
    re += integrate.quad(f_tail, 1, np.inf, weight="cos", wvar=k, epsabs=1e-12, limlst=200)[0]
    im -= integrate.quad(f_tail, 1, np.inf, weight="sin", wvar=k, epsabs=1e-12, limlst=200)[0]
    return re + 1j * im


@functools.lru_cache(maxsize=64)
def ik_j(k: float) -> complex:
    """``ik J(k) = 1 + ik int_0^inf e^{-ikt} (sqrt((t + 2)/t) - 1) dt``."""
    val = _fourier(lambda u: 2 * (np.sqrt(u * u + 2) - u), lambda t: np.sqrt((t + 2) / t) - 1, k)
    return 1 + 1j * k * val


def _wake_kernel(x: float, k: float) -> complex:
    val = _fourier(
        lambda u: 2 * u * (u * np.sqrt(u * u + 2) / (u * u + 1 - x) - 1),
        lambda t: np.sqrt(t * (t + 2)) / (t + 1 - x) - 1,
        k,
    )
    return 1 + 1j * k * val


@functools.lru_cache(maxsize=64)
def _kernel_nodes(k: float, hinge: float) -> tuple[tuple[np.ndarray, np.ndarray, np.ndarray], ...]:
    out = []
    for tha, thb in ((0.0, np.arccos(hinge)), (np.arccos(hinge), np.pi)):
        th = 0.5 * (thb - tha) * _NX + 0.5 * (tha + thb)
        x = np.cos(th)
        kv = np.array([_wake_kernel(float(xx), k) for xx in x])
        out.append((x, 0.5 * (thb - tha) * _NW, kv))
    return tuple(out)


def circulation_factor(g: Sequence[Piece], G: Sequence[Piece], k: float, hinge: float) -> complex:
    """``Phi(k) = W(k) / (ik J(k))`` for the weight ``g`` (pieces broken at ``hinge``)."""
    total = 0.0j
    for x, w, kv in _kernel_nodes(float(k), float(hinge)):
        gval = _piecewise(g, x) + 1j * k * _piecewise(G, x)
        total += np.sum(w * gval * kv)
    return total / ik_j(float(k))


def _piecewise(pieces: Sequence[Piece], x: np.ndarray) -> np.ndarray:
    out = np.zeros_like(x)
    for xa, xb, cf in pieces:
        inside = (x >= xa) & (x <= xb)
        out[inside] = P.polyval(x[inside], cf)
    return out


# ---------------------------------------------------------------- weights and washes
def load_weight(output: str, elastic_axis: float, hinge: float) -> tuple[tuple, tuple]:
    """``(g, G)`` pieces of a load: ``lift``, ``moment`` (about ``e``), ``hinge_moment``."""
    e, c = float(elastic_axis), float(hinge)
    if output == "lift":
        g = [(-1.0, c, np.array([1.0])), (c, 1.0, np.array([1.0]))]
        G = [(-1.0, c, np.array([1.0, -1.0])), (c, 1.0, np.array([1.0, -1.0]))]
    elif output == "moment":
        gm = np.array([e, -1.0])
        Gm = 0.5 * P.polysub(P.polypow([-e, 1.0], 2), [(1 - e) ** 2])
        g = [(-1.0, c, gm), (c, 1.0, gm)]
        G = [(-1.0, c, Gm), (c, 1.0, Gm)]
    elif output == "hinge_moment":
        g = [(-1.0, c, np.array([0.0])), (c, 1.0, np.array([c, -1.0]))]
        Gin = 0.5 * P.polysub(P.polypow([-c, 1.0], 2), [(1 - c) ** 2])
        G = [(-1.0, c, np.array([-0.5 * (1 - c) ** 2])), (c, 1.0, Gin)]
    else:
        raise ValueError(output)
    return g, G


def channel_wash(channel: str, elastic_axis: float, hinge: float):
    """``(w, lower end, break points)`` of a wash channel."""
    e, c = float(elastic_axis), float(hinge)
    if channel in ("alpha", "hdot"):
        return (lambda x: 1.0), -1.0, (c,)
    if channel == "alphadot":
        return (lambda x: x - e), -1.0, (c,)
    if channel == "delta":
        return (lambda x: 1.0), c, ()
    if channel == "deltadot":
        return (lambda x: x - c), c, ()
    raise ValueError(channel)


def channel_parts(output: str, channel: str, elastic_axis: float, hinge: float):
    """``(A0, A1, Q_w)`` of ``load = A0 + ik A1 + 2 Q_w Phi(k)``."""
    g, G = load_weight(output, elastic_axis, hinge)
    w, lo, breaks = channel_wash(channel, elastic_axis, hinge)
    bk = (*breaks, hinge)
    return (
        zero_circulation(w, lo, g, bk),
        zero_circulation(w, lo, G, bk),
        wash_q(w, lo, breaks),
    )


def channel_load(output: str, channel: str, k: float, elastic_axis: float, hinge: float):
    """The complex load per unit amplitude of a wash channel at reduced frequency ``k > 0``."""
    a0, a1, q = channel_parts(output, channel, elastic_axis, hinge)
    g, G = load_weight(output, elastic_axis, hinge)
    return a0 + 1j * k * a1 + 2 * q * circulation_factor(g, G, k, hinge)


def gust_load(output: str, k: float, elastic_axis: float, hinge: float) -> complex:
    """The complex load per unit gust ``e^{iks}`` measured at the leading edge (the wash
    ``e^{-ik(x + 1)}``), its real and imaginary wash parts solved separately; ``hinge`` sets
    the hinge moment's arm (and the weights' break point)."""
    g, G = load_weight(output, elastic_axis, hinge)
    total = 0.0j
    for part, unit in ((np.cos, 1.0), (np.sin, -1j)):
        w = lambda x, part=part: part(k * (x + 1))  # noqa: E731
        a0 = zero_circulation(w, -1.0, g, (hinge,))
        a1 = zero_circulation(w, -1.0, G, (hinge,))
        q = wash_q(w, -1.0)
        total += unit * (a0 + 1j * k * a1 + 2 * q * circulation_factor(g, G, k, hinge))
    return total
