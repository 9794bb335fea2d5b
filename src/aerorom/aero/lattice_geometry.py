"""Geometry of Hall's flat-plate vortex lattice: positions, time step, load weights.

:class:`VortexLatticeGeometry` holds the one set of lattice parameters (bound and wake
vortices, relaxation of the last wake vortex, elastic axis, rate scheme) that every part of
aerorom passes around instead of a parameter list, and the influence kernel
(:mod:`aerorom.aero.kernel`) from which every form of the model takes its influence
coefficients; :func:`downwash_map` maps the geometric inputs onto the collocation wash. The
discretisation is described in :mod:`aerorom.aero.lattice_model`; units and signs in
:mod:`aerorom.conventions`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from aerorom import conventions as cv
from aerorom.aero.kernel import FREE_AIR, InfluenceKernel
from aerorom.limits import MIN_RELAXATION_GAP

__all__ = [
    "LAYOUTS",
    "VortexLatticeGeometry",
    "default_relaxation",
    "downwash_map",
    "gust_delay_weights",
    "panel_edges",
    "time_step",
]

#: The chordwise panel layouts: ``uniform`` (the note's equal panels) and ``resolved``
#: (a flap's panels equal and fine, the wake and the time step at their spacing, the panels
#: ahead of the hinge closing in on it; :func:`panel_edges`).
LAYOUTS: tuple[str, ...] = ("uniform", "resolved")
#: The share of the panels that the ``resolved`` layout puts on the flap: of 0.2 to 0.6,
#: 0.3 keeps every hinge moment within 2 % and every lift within 1 % of exact theory for
#: ``k <= 0.5`` at ``M = 20`` with the hinge at 0.2, 0.6 or 0.8 semichords, and the fewest
#: wake vortices but one (``scripts/resolved_layout_share.py``).
FLAP_PANEL_SHARE = 0.3
#: The share of the newest wake vortex that lies on the plate: its cell runs from the last
#: collocation point, a quarter panel ahead of the trailing edge, to three quarters behind
#: it (:meth:`VortexLatticeGeometry.load_weights`).
TRAILING_EDGE_SHARE = 0.25


def _flap_panels(bound: int) -> int:
    return min(int(bound) - 1, max(1, round(FLAP_PANEL_SHARE * int(bound))))


def panel_edges(bound: int, layout: str = "uniform", hinge: float | None = None) -> np.ndarray:
    """The ``M + 1`` panel edges on the chord ``[-1, 1]`` (semichords from midchord).

    ``uniform``: equal panels ``2/M``. ``resolved`` (needs a hinge ``c``):
    :data:`FLAP_PANEL_SHARE` of the panels on the flap, equal, and the others ahead of the
    hinge, equal from the leading edge to the middle of that stretch and then closing in on
    the hinge like cosine spacing.

    Examples
    --------
    >>> panel_edges(4).tolist()
    [-1.0, -0.5, 0.0, 0.5, 1.0]
    >>> e = panel_edges(20, "resolved", 0.6)
    >>> int((e > 0.6).sum()), float(e[14]), round(float(e[-1] - e[-2]), 6)
    (6, 0.6, 0.066667)
    """
    M = int(bound)
    if layout == "uniform":
        return cv.LEADING_EDGE + (2.0 / M) * np.arange(M + 1)
    if layout != "resolved":
        raise ValueError(f"layout must be one of {', '.join(LAYOUTS)}, got {layout!r}")
    if hinge is None:
        raise ValueError("layout 'resolved' needs a flap hinge: it resolves the flap")
    aft = _flap_panels(M)
    t = np.linspace(0.0, 1.0, M - aft + 1)
    ahead = np.where(t < 0.5, t, 0.5 * (1.0 - np.cos(np.pi * t)))
    edges = np.concatenate(
        [
            cv.LEADING_EDGE + (hinge - cv.LEADING_EDGE) * ahead,
            np.linspace(hinge, cv.TRAILING_EDGE, aft + 1)[1:],
        ]
    )
    edges[0], edges[M - aft], edges[-1] = cv.LEADING_EDGE, hinge, cv.TRAILING_EDGE
    return edges


def time_step(bound: int, layout: str = "uniform", hinge: float | None = None) -> float:
    """The lattice's time step in reduced time, which is also its wake's spacing: the panel at
    the trailing edge (``2/M`` on equal panels; the flap's panel on ``resolved`` ones), so
    that the vortex sheet keeps one spacing as it leaves the trailing edge.

    Examples
    --------
    >>> time_step(20), round(time_step(20, "resolved", 0.6), 6)
    (0.1, 0.066667)
    """
    if layout == "uniform":
        return 2.0 / int(bound)
    edges = panel_edges(bound, layout, hinge)
    return float(edges[-1] - edges[-2])


def default_relaxation(wake: int) -> float:
    """Default relaxation factor of the last wake vortex, ``beta = 1 - 1/N_w``.

    Once the starting vortex reaches the end of a wake of length ``L_w = N_w ds``, a real
    vortex would keep moving away and its influence on the plate would fall like ``1/d``
    with ``d`` its distance, i.e. at the relative rate ``1/L_w`` per unit reduced time on
    arrival. The relaxed vortex decays by ``beta`` per step ``ds``; matching the two rates,
    ``(1 - beta)/ds = 1/L_w``, gives ``beta = 1 - ds/L_w = 1 - 1/N_w``, independent of the
    panel count. ``docs/conventions.md`` shows how little the Wagner and flutter results move
    with ``beta``.

    Examples
    --------
    >>> default_relaxation(200)
    0.995
    """
    return 1.0 - 1.0 / _check_int("wake", wake, 1)


def _check_int(name: str, value: int, minimum: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int | np.integer):
        if isinstance(value, float) and value.is_integer():
            value = int(value)
        else:
            raise ValueError(f"{name} must be an integer >= {minimum}, got {value!r}")
    if value < minimum:
        raise ValueError(f"{name} must be an integer >= {minimum}, got {value}")
    return int(value)


def _check_finite(name: str, value: float) -> float:
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"{name} must be a finite number, got {value}")
    return value


@dataclass(frozen=True)
class VortexLatticeGeometry:
    """Positions and step of a flat-plate vortex lattice (semichords, reduced time).

    Parameters
    ----------
    bound : int
        Number of bound vortices (panels) ``M >= 2``.
    wake : int
        Number of wake vortices ``N_w >= 1``.
    relaxation : float, optional
        Relaxation factor ``0 < beta <= 1 - 1e-9`` of the last wake vortex
        (:data:`aerorom.limits.MIN_RELAXATION_GAP`); default :func:`default_relaxation`.
        With a complex kernel it may be complex, ``0 < |beta| <= 1 - 1e-9`` (the far-wake
        closure of a cascade, :mod:`aerorom.aero.cascade_kernel`).
    elastic_axis : float
        Elastic-axis position ``-1 < e < 1`` (semichords from midchord).
    rate_correction : bool
        Raise the net-circulation part of the Bernoulli rate term to second order (needs
        ``wake >= 2``); the default ``False`` is the plain backward difference of the
        classical scheme. See :meth:`load_weights`.
    hinge : float, optional
        Trailing-edge flap hinge ``c`` (semichords from midchord, ``-1 < c < 1``); default
        none. With a hinge the lattice gains the flap wash channels ``delta``/``deltadot``
        (:func:`downwash_map`) and the ``hinge_moment`` output (:meth:`load_weights`).
    kernel : InfluenceKernel
        The influence kernel ``K(x - xi)`` (default :data:`aerorom.aero.kernel.FREE_AIR`, the
        isolated aerofoil): the dense model, the structured operator and its basis
        synthesis all take their influence coefficients from it. A geometry for another
        problem (ground effect, a cascade) passes its kernel here; overriding
        :meth:`influence` in a subclass is refused, since the structured forms would not
        see it.
    layout : {"uniform", "resolved"}
        The chordwise panels (:func:`panel_edges`): ``uniform``, the note's equal panels
        (default), or ``resolved`` (with a hinge): three tenths of the panels on the flap,
        equal, the others closing in on the hinge. Each panel keeps the 1/4-3/4 rule (its
        vortex at its quarter point, its collocation point at three quarters); the time step
        and the wake's spacing are the trailing-edge panel (:func:`time_step`), so the sheet
        of vortices keeps one spacing from the flap into the wake, as on equal panels (a wake
        coarser or finer than the last panel makes the lattice inconsistent: its hinge
        moment stops converging). ``resolved`` gives the flap's wash to each collocation point
        as its mean over the point's cell (from its vortex to the next,
        :func:`downwash_map`), so the wash's step at the hinge is seen where it lies, and
        takes the rate term to second order for every bound vortex (:meth:`lag_weights`; the
        previous step's bound circulations are ``M`` more states).

    Examples
    --------
    >>> g = VortexLatticeGeometry(bound=4, wake=8)
    >>> g.dx, g.x_bound.tolist()
    (0.5, [-0.875, -0.375, 0.125, 0.625])
    """

    bound: int = cv.DEFAULT_BOUND_VORTICES
    wake: int = cv.DEFAULT_WAKE_VORTICES
    relaxation: float | complex | None = None
    elastic_axis: float = cv.DEFAULT_ELASTIC_AXIS
    rate_correction: bool = False
    hinge: float | None = None
    kernel: InfluenceKernel = FREE_AIR
    layout: str = "uniform"

    def __init_subclass__(cls, **kwargs: object) -> None:
        super().__init_subclass__(**kwargs)
        if "influence" in vars(cls):
            raise TypeError(
                f"{cls.__name__} overrides influence(): pass kernel= (an "
                "aerorom.aero.kernel.InfluenceKernel) instead, so that the dense model, the "
                "structured operator and its synthesis all use it"
            )

    def __post_init__(self) -> None:
        if self.layout not in LAYOUTS:
            raise ValueError(f"layout must be one of {', '.join(LAYOUTS)}, got {self.layout!r}")
        if self.layout != "uniform" and self.hinge is None:
            raise ValueError(
                f"layout {self.layout!r} needs a flap hinge (hinge in (-1, 1)): it resolves "
                "the flap"
            )
        if self.layout != "uniform" and self.rate_correction:
            raise ValueError(
                f"rate_correction is for equal panels: layout {self.layout!r} takes the rate "
                "of every bound vortex to second order already"
            )
        if not isinstance(self.kernel, InfluenceKernel):
            raise ValueError(
                "kernel must be an aerorom.aero.kernel.InfluenceKernel, got "
                f"{type(self.kernel).__name__}"
            )
        if self.hinge is not None:
            c = _check_finite("hinge", self.hinge)
            if not cv.LEADING_EDGE < c < cv.TRAILING_EDGE:
                raise ValueError(f"hinge must lie in (-1, 1) semichords from midchord, got {c}")
            object.__setattr__(self, "hinge", c)
        object.__setattr__(self, "bound", _check_int("bound", self.bound, 2))
        object.__setattr__(self, "wake", _check_int("wake", self.wake, 1))
        if self.relaxation is None and self.wake == 1:
            raise ValueError(
                "wake = 1 needs an explicit relaxation in the open interval (0, 1): the "
                "default 1 - 1/wake is 0"
            )
        beta = default_relaxation(self.wake) if self.relaxation is None else self.relaxation
        if isinstance(beta, complex | np.complexfloating):
            object.__setattr__(self, "relaxation", self._complex_relaxation(complex(beta)))
            beta = None
        else:
            beta = _check_finite("relaxation", beta)
            if not 0.0 < beta < 1.0:
                raise ValueError(f"relaxation must lie in the open interval (0, 1), got {beta}")
        if beta is not None and beta > 1.0 - MIN_RELAXATION_GAP:
            raise ValueError(
                f"relaxation must be at most 1 - {MIN_RELAXATION_GAP:g}, got {beta!r}: closer "
                "to 1 the steady loads lose digits to rounding (about 1.6e-17/(1 - relaxation) "
                "relative) and the spectral radius can round to 1 or above"
            )
        if beta is not None:
            object.__setattr__(self, "relaxation", beta)
        e = _check_finite("elastic_axis", self.elastic_axis)
        if not -1.0 < e < 1.0:
            raise ValueError(
                f"elastic_axis must lie on the chord, in the open interval (-1, 1) semichords "
                f"from midchord, got {e}"
            )
        object.__setattr__(self, "elastic_axis", e)
        if not isinstance(self.rate_correction, bool | np.bool_):
            raise ValueError(
                f"rate_correction must be True or False, got {self.rate_correction!r}"
            )
        object.__setattr__(self, "rate_correction", bool(self.rate_correction))
        if self.rate_correction and self.wake < 2:
            raise ValueError(
                "rate_correction needs wake >= 2 (the newest wake vortex must hold only the "
                f"circulation shed in the last step), got wake = {self.wake}; pass "
                "rate_correction=False for a one-vortex wake"
            )

    def _complex_relaxation(self, beta: complex) -> complex:
        """A complex relaxation: the far-wake closure of a complex kernel (a cascade's
        :meth:`~aerorom.aero.cascade_kernel.CascadeKernel.far_wake_decay`)."""
        if not self.kernel.is_complex:
            raise ValueError(
                f"relaxation must be a real number in (0, 1) for a real kernel, got {beta}"
            )
        if not (np.isfinite(beta.real) and np.isfinite(beta.imag)):
            raise ValueError(f"relaxation must be finite, got {beta}")
        if not 0.0 < abs(beta) <= 1.0 - MIN_RELAXATION_GAP:
            raise ValueError(
                f"a complex relaxation must have 0 < |relaxation| <= 1 - {MIN_RELAXATION_GAP:g}, "
                f"got |{beta}| = {abs(beta)}"
            )
        return beta

    @property
    def n_states(self) -> int:
        """The states: ``M + N_w`` vortices and, on ``resolved`` panels, the ``M`` bound
        circulations of the previous step (:attr:`lag_states`)."""
        return self.bound + self.wake + self.lag_states

    @property
    def lag_states(self) -> int:
        """The previous step's bound circulations held for the second-order rate term
        (:meth:`lag_weights`): ``M`` on ``resolved`` panels, none on equal ones."""
        return 0 if self.uniform else self.bound

    @property
    def outputs(self) -> tuple[str, ...]:
        """The loads, in order: lift, moment and, with a hinge, the hinge moment."""
        return cv.OUTPUTS if self.hinge is None else (*cv.OUTPUTS, cv.HINGE_MOMENT)

    @property
    def dx(self) -> float:
        """The wake's spacing and the trailing-edge panel in semichords (:func:`time_step`;
        ``2/M``, the panel, on equal panels)."""
        return 2.0 / self.bound if self.uniform else time_step(self.bound, self.layout, self.hinge)

    @property
    def dt(self) -> float:
        """Time step in reduced time; equal to ``dx`` since the wake moves one panel a step."""
        return self.dx

    @property
    def wake_length(self) -> float:
        """Length of the modelled wake in semichords, ``N_w dx``."""
        return self.wake * self.dx

    @property
    def uniform(self) -> bool:
        """Whether the panels are equal (then every influence block is Toeplitz)."""
        return self.layout == "uniform"

    @property
    def panel_edges(self) -> np.ndarray:
        """The ``M + 1`` panel edges (:func:`panel_edges`)."""
        return panel_edges(self.bound, self.layout, self.hinge)

    @property
    def x_bound(self) -> np.ndarray:
        """Bound-vortex positions (quarter-panel points)."""
        if self.uniform:
            return cv.LEADING_EDGE + (np.arange(self.bound) + 0.25) * self.dx
        edges = self.panel_edges
        return edges[:-1] + 0.25 * np.diff(edges)

    @property
    def x_collocation(self) -> np.ndarray:
        """Collocation points (three-quarter-panel points)."""
        if self.uniform:
            return cv.LEADING_EDGE + (np.arange(self.bound) + 0.75) * self.dx
        edges = self.panel_edges
        return edges[:-1] + 0.75 * np.diff(edges)

    @property
    def x_wake(self) -> np.ndarray:
        """Wake-vortex positions, continuing the bound spacing behind the trailing edge."""
        return cv.TRAILING_EDGE + (np.arange(self.wake) + 0.25) * self.dx

    @property
    def gust_delays(self) -> int:
        """The gust's delay states (``M`` on equal panels; the steps the gust takes to cross
        the chord on ``resolved`` ones, :func:`gust_delay_weights`)."""
        return self.bound if self.uniform else gust_delay_weights(self).shape[1] - 1

    @property
    def x_vortices(self) -> np.ndarray:
        """All vortex positions, bound first then wake (the state order)."""
        return np.concatenate([self.x_bound, self.x_wake])

    def influence(self, x_targets: np.ndarray, x_vortices: np.ndarray) -> np.ndarray:
        """``K_ij = K(x_i - xi_j)``: minus the upwash at ``x_i`` per unit vortex, from
        :attr:`kernel` (``1/(2 pi (x_i - xi_j))`` in free air)."""
        return self.kernel.influence(x_targets, x_vortices)

    def load_weights(self) -> tuple[np.ndarray, np.ndarray]:
        """Load weights ``(P, Q)``: ``y[n+1] = P Gamma_b[n+1] + Q [Gamma_b[n]; Gamma_w0[n]]``.

        Rows are lift, moment about the elastic axis and, with a hinge ``c``, the hinge
        moment (``g = -(x - c)`` for ``x > c``, zero ahead of the hinge). ``P`` has a
        column per bound vortex; ``Q`` has one more, for the newest wake vortex
        ``Gamma_w0[n]`` (the other wake vortices carry no load). The circulatory part
        ``U Gamma_i g(x_i)`` acts at the vortex; the unsteady part integrates the rate of the
        potential jump ``Phi(x) = int_{-1}^{x} gamma``, which steps by ``Gamma_i`` at
        ``x_i``: vortex ``i`` contributes ``r_i dGamma_i/ds`` with ``r_i = int_{x_i}^{1} g(x)
        dx``, ``g = 1`` for lift and ``-(x - e)`` for moment.
        Placing the step at the quarter-panel point is the lumped-vortex reading of the panel:
        its circulation's centroid, like that of a flat plate's loading, lies a quarter of the
        way along it.

        The rate is the backward difference ``(Gamma[n+1] - Gamma[n]) / ds``, which lags by
        half a step. With ``rate_correction`` the part of the rate term carried by the net
        bound circulation ``S = sum_i Gamma_i`` is raised to the second-order backward
        difference ``(3 S[n+1] - 4 S[n] + S[n-1]) / (2 ds)``: ``S[n-1] = S[n] + Gamma_w0[n]``
        by Kelvin's theorem, so the state holds it. That part is lumped at the lattice's
        steady centre of circulation ``x = -1/2`` (exact for every ``M``), and the correction
        added to the load is ``r(-1/2) (S[n+1] - S[n] + Gamma_w0[n]) / (2 ds)``. The chordwise
        redistribution of circulation keeps the first-order difference: its history is not in
        the state.

        On ``resolved`` panels (second-order rate, :meth:`lag_weights`) the loads also count
        the part of the vortex sheet that the newest wake vortex carries on the plate. Each
        lumped vortex stands for the sheet between the collocation points either side of it
        (on the steady flat plate ``Gamma_i`` is that integral of the exact loading to about
        2 % of the largest ``Gamma``), so the newest wake vortex, a quarter step behind the
        trailing edge, stands for the sheet from the last collocation point, a quarter panel
        ahead of the edge, to three quarters behind it: a quarter of it,
        :data:`TRAILING_EDGE_SHARE`, lies on the plate. In steady flow it is zero; in unsteady
        flow the sheet is continuous across the edge (Kutta: ``gamma(1) = gamma_w(1)``), and
        that quarter carries the load ``g(1) Gamma_w0[n+1] / 4`` (no rate part: ``r`` is zero
        at the edge), with ``Gamma_w0[n+1] = S[n] - S[n+1]`` by Kelvin. Without it the hinge
        moment, whose arm is longest at the edge, is first order in ``k dx``.
        """
        x, e, ds, c = self.x_bound, self.elastic_axis, self.dt, self.hinge
        rates = _rate_weights(x, e, c)
        circulatory = [np.ones_like(x), -(x - e)]
        if c is not None:
            circulatory.append(np.where(x > c, -(x - c), 0.0))
        P = np.vstack([g + r / ds for g, r in zip(circulatory, rates, strict=True)])
        Q = np.zeros((len(rates), self.bound + 1))
        Q[:, : self.bound] = -np.vstack(rates) / ds
        if not self.uniform:  # the second-order rate of every bound vortex
            R = np.vstack(rates)
            P = np.vstack(circulatory) + 1.5 * R / ds
            Q[:, : self.bound] = -2.0 * R / ds
            # the newest wake vortex's share of the plate, Gamma_w0[n+1] / 4 at the edge
            edge = TRAILING_EDGE_SHARE * self._edge_weights()[:, None]
            P -= edge  # Gamma_w0[n+1] = sum Gamma_b[n] - sum Gamma_b[n+1] (+ beta Gamma_w0[n])
            Q[:, : self.bound] += edge
            if self.wake == 1:
                Q[:, self.bound] += self.relaxation * edge[:, 0]
            return P, Q
        if self.rate_correction:
            net = np.array(_rate_weights(np.array([cv.QUARTER_CHORD]), e, c))[:, 0] / (2.0 * ds)
            P += net[:, None]
            Q[:, : self.bound] -= net[:, None]
            Q[:, self.bound] = net
        return P, Q

    def _edge_weights(self) -> np.ndarray:
        """The loads' circulatory weights ``g`` at the trailing edge (lift ``1``, moment
        ``-(1 - e)``, hinge moment ``-(1 - c)``)."""
        g = [1.0, -(cv.TRAILING_EDGE - self.elastic_axis)]
        if self.hinge is not None:
            g.append(-(cv.TRAILING_EDGE - self.hinge))
        return np.array(g)

    def lag_weights(self) -> np.ndarray | None:
        """The loads' weights on the previous step's bound circulations, ``y[n+1] += Q2
        Gamma_b[n-1]`` (``None`` on equal panels).

        On ``resolved`` panels the rate term is the second-order backward difference of
        every bound vortex, ``(3 Gamma[n+1] - 4 Gamma[n] + Gamma[n-1]) / (2 ds)``: with
        :meth:`load_weights` ``P = g + 3 r / (2 ds)``, ``Q = -2 r / ds`` and ``Q2 = r / (2 ds)``
        (``r`` the rate weights). Their short time step already makes the half-step lag of
        the first-order difference small; the second order removes it, which is what the
        apparent-mass loads of a light section fluttering at a high reduced frequency need.
        """
        if self.uniform:
            return None
        return np.vstack(_rate_weights(self.x_bound, self.elastic_axis, self.hinge)) / (
            2.0 * self.dt
        )


def _rate_weights(x: np.ndarray, e: float, c: float | None = None) -> tuple[np.ndarray, ...]:
    """Lift and moment weights ``int_x^1 dx'`` and ``-int_x^1 (x' - e) dx'`` of a unit step
    of the potential jump at ``x``; with a hinge ``c`` also the hinge-moment weight
    ``-int_{max(x, c)}^1 (x' - c) dx'``."""
    out = (1.0 - x, -0.5 * ((1.0 - e) ** 2 - (x - e) ** 2))
    if c is None:
        return out
    return (*out, -0.5 * ((1.0 - c) ** 2 - (np.maximum(x, c) - c) ** 2))


def downwash_map(
    geometry: VortexLatticeGeometry, inputs: tuple[str, ...] = cv.GEOMETRIC_INPUTS
) -> np.ndarray:
    """Matrix ``T`` with ``w = T u`` from geometric inputs ``u`` to collocation normal wash.

    ``w(x) = alpha + hdot + alphadot (x - e)``; a column for ``h`` is zero. With a hinge
    ``c`` the flap channels add ``w(x) = delta + deltadot (x - c)`` at the collocation points
    aft of the hinge (:data:`aerorom.conventions.FLAP_INPUTS`; Theodorsen's flap wash).

    Examples
    --------
    >>> g = VortexLatticeGeometry(bound=2, wake=2, elastic_axis=0.0)
    >>> downwash_map(g, ("h", "alpha", "alphadot")).tolist()
    [[0.0, 1.0, -0.25], [0.0, 1.0, 0.75]]
    """
    xc = geometry.x_collocation
    columns = []
    for name in inputs:
        if name in cv.FLAP_INPUTS:
            c = geometry.hinge
            if c is None:
                raise ValueError(f"input {name!r} needs a flap: pass hinge in (-1, 1)")
            if geometry.uniform:
                columns.append(np.where(xc > c, 1.0 if name == "delta" else xc - c, 0.0))
            else:
                columns.append(_cell_mean_flap_wash(geometry, name))
        else:
            columns.append([cv.downwash_weights(name, x, geometry.elastic_axis) for x in xc])
    return np.column_stack(columns) if columns else np.zeros((geometry.bound, 0))


def _cell_mean_flap_wash(geometry: VortexLatticeGeometry, name: str) -> np.ndarray:
    """The flap's wash (``delta``: 1, ``deltadot``: ``x - c`` aft of the hinge ``c``) averaged
    over each collocation point's cell, from its vortex to the next (the last to the
    trailing edge): a point ahead of the hinge whose cell reaches past it sees the part that
    does."""
    c = geometry.hinge
    lo = geometry.x_bound
    hi = np.append(lo[1:], cv.TRAILING_EDGE)
    start = np.maximum(lo, c)
    share = np.clip((hi - start) / (hi - lo), 0.0, 1.0)
    if name == "delta":
        return share
    return share * (0.5 * (start + hi) - c)


def gust_delay_weights(geometry: VortexLatticeGeometry) -> np.ndarray:
    """Matrix ``W`` (``M x (M + 1)``) of the convected gust: ``w_i[n] = sum_j W_ij u[n - j]``.

    A frozen gust ``u`` (its vertical speed at the leading edge, upward positive) reaches
    collocation point ``i``, at ``(i + 3/4) dx`` behind the leading edge, ``i + 3/4`` steps
    later (one step convects one panel). The delay is interpolated linearly between the
    samples ``i`` and ``i + 1`` steps back, ``w_i[n] = u[n - i]/4 + 3 u[n - i - 1]/4``:
    exact for a gust linear in time, phase error ``O((k dx)^2)`` for a sinusoid. On a
    ``resolved`` layout the delay ``(xc_i + 1)/dt`` is interpolated the same way between the
    whole steps around it; the line then holds :attr:`VortexLatticeGeometry.gust_delays`
    samples (the chord's crossing time in steps, more than ``M`` there).

    Examples
    --------
    >>> gust_delay_weights(VortexLatticeGeometry(bound=2, wake=2)).tolist()
    [[0.25, 0.75, 0.0], [0.0, 0.25, 0.75]]
    """
    M = geometry.bound
    W = np.zeros((M, M + 1))
    i = np.arange(M)
    if geometry.uniform:
        W[i, i] = 0.25
        W[i, i + 1] = 0.75
        return W
    delay = (geometry.x_collocation - cv.LEADING_EDGE) / geometry.dt
    j = np.floor(delay).astype(int)
    frac = delay - j
    W = np.zeros((M, int(j.max()) + 2))
    W[i, j] = 1.0 - frac
    W[i, j + 1] = frac
    return W
