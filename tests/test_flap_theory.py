"""Theodorsen's flap theory and the gust functions against independent computations.

Independent truths used here (none of them calls the code under test):

* the defining integrals of each ``T_i`` in thin-airfoil theory, by QUADPACK;
* Glauert's steady thin-airfoil solution of a flapped plate (Fourier coefficients of the
  camber slope and the closed-form steady pressure), by quadrature;
* a complete quadrature solution of unsteady thin-airfoil theory with wake and Kutta
  condition (``tests/thin_airfoil_quadrature.py``), which gives every load of every wash
  channel, including the sinusoidal gust;
* the Fourier transform of the exact Küssner function.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import thin_airfoil_quadrature as ta
from scipy import integrate

from aerorom.theory import (
    flap_channel_coefficients,
    flap_channel_loads,
    flap_indicial_loads,
    flap_loads,
    gust_loads,
    kussner_function,
    kussner_loads,
    sears_function,
    theodorsen_channel_loads,
    theodorsen_function,
    theodorsen_t_functions,
    wagner_function,
)
from aerorom.theory.flap import FLAP_CHANNELS, FLAP_OUTPUTS

HINGES = (-0.5, 0.0, 0.3, 0.6, 0.9)
AXES = (-0.4, -0.1, 0.2)


def _quad(f, a, b, **kw):
    return integrate.quad(f, a, b, epsabs=1e-13, epsrel=1e-12, limit=400, **kw)[0]


def _sqrt1m(x):
    return np.sqrt(1.0 - x * x)


def _theodorsen_potential(x, c):
    """Zero-circulation potential jump of a unit flap wash (Theodorsen's source-sink flow).

    ``(2/pi) [sqrt(1 - x^2) arccos c - (x - c) ln|(1 - c x - sqrt(1-x^2) sqrt(1-c^2))/(x - c)|]``.
    """
    n = np.abs((1 - c * x - _sqrt1m(x) * _sqrt1m(c)) / (x - c))
    return (2 / np.pi) * (_sqrt1m(x) * np.arccos(c) - (x - c) * np.log(n))


# ---------------------------------------------------------------- each T_i, its integral
@pytest.mark.parametrize("c", HINGES)
@pytest.mark.parametrize("a", AXES)
def test_each_t_function_equals_its_defining_integral(c, a):
    t = theodorsen_t_functions(c, a)
    up = (lambda x: np.sqrt(1 + x), dict(weight="alg", wvar=(0, -0.5)))  # sqrt((1+x)/(1-x))
    down = (lambda x: 1 / np.sqrt(1 + x), dict(weight="alg", wvar=(0, 0.5)))  # sqrt((1-x)/(1+x))
    integrals = {
        # apparent mass of the flap: lift per unit deltaddot and per unit deltadot
        "T1": -2 * _quad(lambda x: (x - c) * _sqrt1m(x), c, 1),
        "T4": -2 * _quad(_sqrt1m, c, 1),
        # apparent inertia couplings (moment and hinge rows)
        "T7": -_quad(lambda x: (x - c) * (x - 2 * c) * _sqrt1m(x), c, 1),
        "T8": -_quad(lambda x: (x - 2 * c) * _sqrt1m(x), c, 1),
        "T9": 0.5 * _quad(lambda x: (x - 2 * a) * _sqrt1m(x), c, 1),
        "T13": 0.5 * _quad(lambda x: (x - c) * (x - 2 * a) * _sqrt1m(x), c, 1),
        # three-quarter-chord wash of the flap and its rate (Kutta condition)
        "T10": _quad(up[0], c, 1, **up[1]),
        "T11": 2 * _quad(lambda x: (x - c) * up[0](x), c, 1, **up[1]),
        # hinge moment of the circulatory pressure sqrt((1 - x)/(1 + x))
        "T12": 2 * _quad(lambda x: (x - c) * down[0](x), c, 1, **down[1]),
        # steady zero-circulation hinge moment of a unit flap wash
        "T5": -np.pi * _quad(lambda x: _theodorsen_potential(x, c), c, 1),
    }
    for name, value in integrals.items():
        assert t[name] == pytest.approx(value, abs=1e-12), name


def test_t3_is_the_apparent_hinge_inertia_of_the_quadrature_solution():
    # T3 / pi is the hinge moment per unit deltaddot; no 1-D integral, so it is checked
    # here and in the full table below against the zero-circulation quadrature.
    for c in (0.6, -0.2):
        a1 = ta.channel_parts("hinge_moment", "deltadot", -0.1, c)[1]
        assert theodorsen_t_functions(c)["T3"] == pytest.approx(np.pi * a1, abs=1e-11)


def test_reprint_t9_with_sqrt_instead_of_its_cube_is_wrong():
    # Some reprints give T9 = (sqrt(1 - c^2)/3 + a T4)/2; the defining integral rules it out.
    c, a = 0.6, -0.4
    t = theodorsen_t_functions(c, a)
    wrong = 0.5 * (math.sqrt(1 - c * c) / 3 + a * t["T4"])
    right = 0.5 * _quad(lambda x: (x - 2 * a) * _sqrt1m(x), c, 1)
    assert abs(wrong - right) > 0.2 * abs(right)  # (s - s^3)/6 = 0.048 at c = 0.6
    assert t["T9"] == pytest.approx(right, abs=1e-13)


def test_t_functions_vanish_for_a_vanishing_flap():
    t = theodorsen_t_functions(1 - 1e-12, -0.1)
    for name in ("T1", "T3", "T4", "T5", "T7", "T8", "T10", "T11", "T12"):
        assert abs(t[name]) < 1e-5, name


# ---------------------------------------------------------------- steady thin-airfoil theory
def _glauert_coefficients(c, n_max=2):
    """Glauert's A_n for a flap of unit angle: camber slope -1 aft of the hinge.

    ``x = -cos(theta)`` (leading edge ``theta = 0``); ``A0 = alpha - (1/pi) int dz/dx``,
    ``A_n = (2/pi) int dz/dx cos(n theta)``.
    """
    th_h = math.acos(-c)
    a = [-_quad(lambda t: -1.0, th_h, math.pi) / math.pi]
    for n in range(1, n_max + 1):
        a.append(2 / math.pi * _quad(lambda t, n=n: -math.cos(n * t), th_h, math.pi))
    return a


@pytest.mark.parametrize("c", HINGES)
def test_steady_flap_lift_and_moment_are_glauerts(c):
    a0, a1, a2 = _glauert_coefficients(c)
    cl = math.pi * (2 * a0 + a1)  # C_L per unit delta
    cm_quarter = math.pi / 4 * (a2 - a1)
    # the brief's closed form of the flap effectiveness, per unit delta
    assert cl == pytest.approx(2 * (math.acos(c) + math.sqrt(1 - c * c)), abs=1e-12)
    steady = flap_channel_loads(0.0, -0.5, c)
    assert float(steady["lift", "delta"].real) == pytest.approx(cl, abs=1e-12)
    # C_m = M / 2 (conventions.moment_coefficient); about the quarter chord a = -1/2
    assert float(steady["moment", "delta"].real) / 2 == pytest.approx(cm_quarter, abs=1e-12)
    # deltadot is a rate: nothing steady except through the linear wash (x - c)
    assert float(steady["lift", "deltadot"].real) == pytest.approx(
        2 * _quad(lambda x: (x - c) * np.sqrt(1 + x), c, 1, weight="alg", wvar=(0, -0.5)),
        abs=1e-12,
    )


@pytest.mark.parametrize("c", (0.0, 0.3, 0.6, 0.9))
def test_steady_hinge_moment_from_glauerts_pressure(c):
    # Steady vortex sheet of a unit flap deflection, x = -cos(theta), th_h the hinge:
    # gamma = 2 [(1 - th_h/pi) cot(theta/2) + (1/pi) ln|sin((theta+th_h)/2)/sin((theta-th_h)/2)|]
    # (Glauert's series summed); the hinge moment is -int_c^1 (x - c) gamma dx.
    th_h = math.acos(-c)

    def gamma(t):
        return 2 * (
            (1 - th_h / math.pi) / math.tan(t / 2)
            + math.log(abs(math.sin((t + th_h) / 2) / math.sin((t - th_h) / 2))) / math.pi
        )

    lift = _quad(lambda t: gamma(t) * math.sin(t), 0, th_h) + _quad(
        lambda t: gamma(t) * math.sin(t), th_h, math.pi
    )
    hinge = -_quad(lambda t: (-math.cos(t) - c) * gamma(t) * math.sin(t), th_h, math.pi)
    steady = flap_channel_loads(0.0, -0.1, c)
    assert float(steady["lift", "delta"].real) == pytest.approx(lift, abs=1e-10)
    assert float(steady["hinge_moment", "delta"].real) == pytest.approx(hinge, abs=1e-10)
    # a uniform wash (steady pitch) pushes the flap up by -T12
    assert float(steady["hinge_moment", "alpha"].real) == pytest.approx(
        -theodorsen_t_functions(c)["T12"], abs=1e-14
    )


# ---------------------------------------------------------------- full unsteady theory
@pytest.fixture(scope="module", params=[(0.6, -0.1), (-0.2, 0.15)])
def quadrature_table(request):
    """Every (n0, n1, nc) from the independent quadrature solution, fitted on three k."""
    c, a = request.param
    ks = np.array([0.05, 0.3, 1.0])
    cs = theodorsen_function(ks)
    factors = {}
    for out in FLAP_OUTPUTS:
        g, big_g = ta.load_weight(out, a, c)
        phi = np.array([ta.circulation_factor(g, big_g, k, c) for k in ks])
        # Phi(k) = phi0 + phi1 ik + phic C(k): three real unknowns, six equations
        lhs = np.block(
            [
                [np.ones((3, 1)), np.zeros((3, 1)), cs.real[:, None]],
                [np.zeros((3, 1)), ks[:, None], cs.imag[:, None]],
            ]
        )
        rhs = np.concatenate([phi.real, phi.imag])
        sol = np.linalg.lstsq(lhs, rhs, rcond=None)[0]
        assert np.abs(lhs @ sol - rhs).max() < 1e-11  # the form n0 + n1 p + nc C(p) holds
        factors[out] = sol
    table = {}
    for out in FLAP_OUTPUTS:
        for ch in ("alpha", "alphadot", "delta", "deltadot"):
            a0, a1, q = ta.channel_parts(out, ch, a, c)
            p0, p1, pc = factors[out]
            table[out, ch] = (a0 + 2 * q * p0, a1 + 2 * q * p1, 2 * q * pc)
        table[out, "hdot"] = table[out, "alpha"]
    return a, c, factors, table


def test_every_channel_coefficient_matches_the_quadrature_solution(quadrature_table):
    a, c, _, table = quadrature_table
    coeffs = flap_channel_coefficients(a, c)
    assert set(coeffs) == {(o, ch) for o in FLAP_OUTPUTS for ch in FLAP_CHANNELS}
    for key, ref in table.items():
        np.testing.assert_allclose(coeffs[key], ref, atol=1e-10, err_msg=str(key))


def test_circulatory_pressure_is_the_flat_plate_shape_for_every_weight(quadrature_table):
    # Phi = phi0 + phic C with no rate term; for the hinge weight phi0 = T4/2, phic = -T12/2
    a, c, factors, _ = quadrature_table
    t = theodorsen_t_functions(c, a)
    np.testing.assert_allclose(factors["lift"], [0, 0, np.pi], atol=1e-12)
    np.testing.assert_allclose(factors["moment"], [-np.pi / 2, 0, np.pi * (a + 0.5)], atol=1e-12)
    np.testing.assert_allclose(
        factors["hinge_moment"], [t["T4"] / 2, 0, -t["T12"] / 2], atol=1e-12
    )


def test_quadrature_loads_at_an_unfitted_frequency():
    # the fitted form must hold at k values that were not used in the fit
    a, c = -0.1, 0.6
    for k in (0.12,):
        exact = flap_channel_loads(k, a, c)
        for out in FLAP_OUTPUTS:
            for ch in ("delta", "deltadot"):
                ref = ta.channel_load(out, ch, k, a, c)
                assert abs(exact[out, ch] - ref) < 1e-10 * max(1.0, abs(ref)), (out, ch, k)


# ---------------------------------------------------------------- structure of the result
def test_pitch_and_plunge_channels_are_theodorsens():
    k = np.linspace(0.0, 2.0, 21)
    flap = flap_channel_loads(k, -0.3, 0.5)
    plain = theodorsen_channel_loads(k, -0.3)
    for key, val in plain.items():
        np.testing.assert_array_equal(flap[key], val)


def test_physical_flap_is_delta_plus_ik_deltadot():
    k = np.array([0.0, 0.2, 1.3])
    ch = flap_channel_loads(k, -0.1, 0.6)
    phys = flap_loads(k, -0.1, 0.6)
    for out in FLAP_OUTPUTS:
        np.testing.assert_allclose(
            phys[out, "flap"], ch[out, "delta"] + 1j * k * ch[out, "deltadot"]
        )
        np.testing.assert_allclose(phys[out, "h"], 1j * k * ch[out, "hdot"])


def test_flap_hinged_at_the_leading_edge_is_a_pitch_about_it():
    # c -> -1: the flap is the whole plate rotating about the leading edge, so delta is the
    # uniform wash, deltadot the wash (x + 1) = alphadot + (a + 1) alpha, and the hinge
    # moment is the moment about x = -1 (error O(sqrt(1 + c))).
    a, c, k = 0.2, -1 + 1e-12, np.array([0.0, 0.4, 1.7])
    ch = flap_channel_loads(k, a, c)
    about_le = theodorsen_channel_loads(k, -1.0)
    plain = theodorsen_channel_loads(k, a)
    for out in ("lift", "moment"):
        np.testing.assert_allclose(ch[out, "delta"], plain[out, "alpha"], atol=1e-5)
        np.testing.assert_allclose(
            ch[out, "deltadot"], plain[out, "alphadot"] + (a + 1) * plain[out, "alpha"], atol=1e-5
        )
    np.testing.assert_allclose(ch["hinge_moment", "delta"], about_le["moment", "alpha"], atol=1e-5)
    np.testing.assert_allclose(
        ch["hinge_moment", "deltadot"], about_le["moment", "alphadot"], atol=1e-5
    )


def test_apparent_mass_matrix_is_symmetric_positive_definite():
    # generalized forces (-L, M, H) per unit (hddot, alphaddot, deltaddot): the n1 of the
    # channels driven by accelerations (hdot, alphadot, deltadot) and minus it for lift
    for a, c in ((-0.1, 0.6), (-0.4, 0.3), (0.3, -0.5)):
        co = flap_channel_coefficients(a, c)
        sign = {"lift": -1.0, "moment": 1.0, "hinge_moment": 1.0}
        m = -np.array(
            [
                [sign[o] * co[o, ch][1] for ch in ("hdot", "alphadot", "deltadot")]
                for o in FLAP_OUTPUTS
            ]
        )
        np.testing.assert_allclose(m, m.T, atol=1e-14)
        assert np.all(np.linalg.eigvalsh(m) > 0)


def test_indicial_loads_limits():
    co = flap_channel_coefficients(-0.1, 0.6)
    r = flap_indicial_loads(np.array([0.0, 1.0, 1e9]), -0.1, 0.6)
    steady = flap_channel_loads(0.0, -0.1, 0.6)
    for key, (n0, _, nc) in co.items():
        assert r[key][0] == pytest.approx(n0 + nc / 2, abs=1e-14)
        assert r[key][1] == pytest.approx(n0 + nc * float(wagner_function(1.0)), abs=1e-14)
        assert r[key][2] == pytest.approx(float(steady[key].real), abs=1e-8)


@pytest.mark.parametrize("hinge", [-1.0, 1.0, 1.5, float("nan"), "x"])
def test_invalid_hinge_raises(hinge):
    with pytest.raises(ValueError, match="hinge"):
        flap_channel_loads(0.1, -0.1, hinge)


def test_invalid_frequency_and_axis_raise():
    with pytest.raises(ValueError, match="reduced frequency"):
        flap_loads(-0.1)
    with pytest.raises(ValueError, match="elastic_axis"):
        theodorsen_t_functions(0.6, float("inf"))


# ---------------------------------------------------------------- gusts
@pytest.mark.parametrize("k", [0.3, 1.0])
def test_sears_lift_at_the_leading_edge_from_the_quadrature_solution(k):
    # A gust with speed e^{iks} at the leading edge gives the wash e^{-ik(x + 1)}; solve the
    # thin-airfoil problem for it directly (real and imaginary wash parts separately).
    c = 0.6  # only sets the break points of the weights; no flap here
    for a in (0.3,):
        loads = {}
        for out in ("lift", "moment"):
            loads[out] = ta.gust_load(out, k, a, c)
        exact = gust_loads(k, elastic_axis=a)
        assert abs(loads["lift"] - exact["lift", "gust"]) < 1e-10
        assert abs(loads["moment"] - exact["moment", "gust"]) < 1e-10
        # the midchord convention: w0 = w_LE e^{-ik}
        assert abs(loads["lift"] - 2 * np.pi * sears_function(k) * np.exp(-1j * k)) < 1e-10


@pytest.mark.parametrize("k", [0.2, 0.7, 2.0])
def test_fourier_transform_of_kussner_rate_is_sears_at_the_leading_edge(k):
    # int_0^inf psi'(s) e^{-iks} ds = 1 - ik int_0^inf (1 - psi) e^{-iks} ds = S(k) e^{-ik}
    def rest(s):
        return 1.0 - float(kussner_function(s))

    split = 40.0
    head = _quad(lambda s: rest(s) * math.cos(k * s), 0, split) - 1j * _quad(
        lambda s: rest(s) * math.sin(k * s), 0, split
    )
    tail_c = integrate.quad(rest, split, np.inf, weight="cos", wvar=k, limlst=200)[0]
    tail_s = integrate.quad(rest, split, np.inf, weight="sin", wvar=k, limlst=200)[0]
    transform = 1 - 1j * k * (head + tail_c - 1j * tail_s)
    assert abs(transform - sears_function(k, reference="leading_edge")) < 1e-8


def test_kussner_loads_act_at_the_quarter_chord():
    s = np.array([0.0, 0.5, 3.0, 50.0])
    r = kussner_loads(s, elastic_axis=0.25)
    np.testing.assert_allclose(r["lift", "gust"], 2 * np.pi * kussner_function(s))
    np.testing.assert_allclose(r["moment", "gust"], 0.75 * r["lift", "gust"])


def test_sears_reference_must_be_known():
    with pytest.raises(ValueError, match="reference"):
        sears_function(0.3, reference="trailing_edge")
