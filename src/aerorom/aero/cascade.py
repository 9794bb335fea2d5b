"""A cascade of flat plates (a tuned blade row) as Hall's vortex lattice on one passage.

Hall's 1994 paper, the source of the 2-D lattice, treats aerofoils, **cascades** and wings;
this is the cascade. Every blade of an infinite row carries the lattice of
:mod:`aerorom.aero.lattice_model` (bound vortices, a convecting wake with a relaxed last
vortex, the Bernoulli loads) and moves like blade 0 shifted by the interblade phase angle
``sigma`` per blade. The other blades enter through the influence kernel of
:mod:`aerorom.aero.cascade_kernel` (an infinite row of vortices, phase-shifted, in closed
form), which the dense model, the matrix-free operator and ERA's Markov parameters all use.

**The model's form.** For ``sigma = 0`` or ``180`` deg, and for every ``sigma`` at zero
stagger (where the waves at ``+sigma`` and ``-sigma`` are the same), the kernel is real and the
model is the lattice's own form: ``N = M + N_w`` states, inputs ``alpha, hdot, alphadot`` (and
``h``, ``gust``), outputs ``lift, moment`` of blade 0 (at zero stagger: of the row moving in
the pattern ``cos(n sigma)``, the sine pattern behaving alike). Otherwise the single-passage
model is complex, and aerorom gives it in its
**real form** (:mod:`aerorom.aero.real_form`): ``2N`` states, the inputs and outputs of the
cosine pattern (blade 0's own motion and loads) followed by those of the sine pattern
(``alpha_sin``, ..., ``lift_sin``, ``moment_sin``), blade ``n`` moving as ``a cos(n sigma) +
b sin(n sigma)``. It is a real :class:`~aerorom.statespace.StateSpace`, so every reduction
(balanced truncation, ERA, BPOD) and the aeroelastic coupling take it unchanged; its Hankel
singular values come in equal pairs. The complex model itself is :meth:`CascadeLattice.
complex_matrices`, and :meth:`CascadeLattice.travelling_wave_response` its frequency response
(the loads of blade 0 when blade ``n`` moves as ``exp(i (k s + n sigma))``).

Loads are per blade, in Theodorsen's normalisation (:mod:`aerorom.conventions`): lift in
``rho U^2 b`` (up), moment about the pivot (the lattice's elastic axis ``e``) in
``rho U^2 b^2`` (nose up), plunge (bending) ``h`` down and pitch (torsion) ``alpha`` nose up.
The gust input is the wash of a convected disturbance (the wakes of an upstream row passing
at the same interblade phase), as for the isolated lattice.

Sources: K. C. Hall, "Eigenanalysis of unsteady flows about airfoils, cascades, and wings",
AIAA J. 32(12), 1994; D. S. Whitehead, AGARD-AG-298 Vol. 1 Ch. 3 (1987) for the cascade's
conventions.
"""

from __future__ import annotations

import weakref
from collections.abc import Sequence
from dataclasses import replace
from typing import Any

import numpy as np

from aerorom import conventions as cv
from aerorom.aero.base import AeroModel
from aerorom.aero.cascade_kernel import CascadeKernel
from aerorom.aero.cascade_parameters import CASCADE_SCHEMA, DEFAULT_BOUND, cascade_wake
from aerorom.aero.gust_operator import GustLatticeOperator
from aerorom.aero.lattice_geometry import VortexLatticeGeometry, downwash_map
from aerorom.aero.lattice_matrices import wash_matrices, with_gust
from aerorom.aero.real_form import RealFormOperator, real_form, sine_names
from aerorom.aero.vortex_lattice_operator import VortexLatticeOperator
from aerorom.conventions import Channel
from aerorom.limits import DENSE_LIMIT, dense_size_error
from aerorom.operators import DenseOperator, StateOperator
from aerorom.statespace import StateSpace, as_statespace
from aerorom.theory.responses import MOTIONS

__all__ = ["DEFAULT_BOUND", "DEFAULT_WAKE", "CascadeLattice", "cascade_lattice"]

#: Default wake vortices at the default panel count (a wake of 5 chords).
DEFAULT_WAKE = cascade_wake(DEFAULT_BOUND)

#: Inputs a cascade accepts: the lattice's geometric inputs and the gust (no flap).
CASCADE_INPUTS: tuple[str, ...] = (*cv.ALL_GEOMETRIC_INPUTS, cv.GUST_INPUT)


def _check_inputs(inputs: Sequence[str] | None) -> tuple[str, ...]:
    if inputs is None:
        return cv.GEOMETRIC_INPUTS
    if isinstance(inputs, str):
        inputs = (inputs,)
    names = tuple(str(n) for n in inputs)
    if not names or len(set(names)) != len(names) or any(n not in CASCADE_INPUTS for n in names):
        raise ValueError(
            f"inputs must be distinct names among {', '.join(CASCADE_INPUTS)}, got {list(names)}"
        )
    return names


def _sine_channel(channel: Channel) -> Channel:
    return Channel(f"{channel.name}_sin", channel.unit, f"sine pattern of: {channel.description}")


class CascadeLattice(AeroModel):
    """A cascade of flat plates on Hall's vortex lattice (see the module docstring).

    Parameters
    ----------
    solidity : float
        Chord over gap ``c / s > 0`` (default 1).
    stagger : float
        Stagger angle ``xi`` in degrees between the chord and the axial direction,
        ``|xi| < 90`` (default 0); with ``xi > 0`` the blade above lies downstream.
    phase : float
        Interblade phase angle ``sigma`` in degrees (default 0), wrapped into
        ``(-180, 180]``: blade ``n + 1`` leads blade ``n`` by ``sigma``.
    relaxation : float, optional
        Relaxation of the last wake vortex. Default: the cascade's far-wake closure
        (:meth:`~aerorom.aero.cascade_kernel.CascadeKernel.far_wake_decay`; complex unless
        ``phase`` is 0 or 180), which continues the blades' infinite wakes in the kernel's
        slowest modes and tends to the isolated lattice's ``1 - 1/N_w`` as the solidity goes
        to zero. A number given here is used as it is.
    bound, wake : int
        Bound and wake vortices; default 40 and a wake of ``wake_chords`` chords, ``N_w =
        round(L M)`` (200).
    wake_chords : float, optional
        Wake length in chords when ``wake`` is not given (default 5); giving both is refused
        unless they agree.
    gust : bool
        Add the ``gust`` input to the default (or given) inputs.
    elastic_axis, inputs, rate_correction :
        As for :class:`~aerorom.aero.lattice_model.VortexLattice` (``elastic_axis`` is the
        blades' pivot); ``inputs`` among ``h, alpha, hdot, alphadot, gust``.

    The parameters are declared once in :attr:`schema`
    (:data:`aerorom.aero.cascade_parameters.CASCADE_SCHEMA`).

    Examples
    --------
    >>> row = CascadeLattice(solidity=1.0, stagger=30.0)
    >>> row.n_states, row.input_names, row.output_names
    (240, ('alpha', 'hdot', 'alphadot'), ('lift', 'moment'))
    >>> round(row.lift_slope(), 3)  # Weinig's exact value: 2.202
    2.202
    >>> wave = CascadeLattice(stagger=30.0, phase=90.0, bound=10, wake=100)
    >>> wave.n_states, wave.output_names
    (220, ('lift', 'moment', 'lift_sin', 'moment_sin'))
    """

    kind = "cascade"
    title = "a cascade of flat plates (a tuned blade row) on Hall's lattice, one passage"
    schema = CASCADE_SCHEMA
    structures = ("blade-row",)

    def __init__(
        self,
        solidity: float = 1.0,
        stagger: float = 0.0,
        phase: float = 0.0,
        bound: int = DEFAULT_BOUND,
        wake: int | None = None,
        relaxation: float | None = None,
        elastic_axis: float = cv.DEFAULT_ELASTIC_AXIS,
        inputs: Sequence[str] | None = None,
        rate_correction: bool = False,
        *,
        wake_chords: float | None = None,
        gust: bool = False,
    ) -> None:
        kernel = CascadeKernel(solidity, stagger, phase)
        if wake_chords is not None and wake is not None:
            if int(wake) != cascade_wake(bound, None, wake_chords):
                raise ValueError(
                    f"give wake or wake_chords, not both (wake = {wake} vortices, "
                    f"wake_chords = {wake_chords:g} chords)"
                )
        if wake is None:
            wake = cascade_wake(bound, None, wake_chords)
        self._relaxation = None if relaxation is None else float(relaxation)
        closure = self._relaxation is None
        beta = 0.5 if closure else self._relaxation  # replaced below by the closure
        geometry = VortexLatticeGeometry(
            bound, wake, beta, elastic_axis, rate_correction, kernel=kernel
        )
        if closure:
            beta = kernel.far_wake_decay(geometry.dx, geometry.wake_length)
            geometry = replace(geometry, relaxation=beta)
        self.geometry = geometry
        self.kernel = kernel
        if not isinstance(gust, bool | np.bool_):
            raise ValueError(f"gust must be True or False, got {gust!r}")
        names = _check_inputs(inputs)
        if gust and cv.GUST_INPUT not in names:
            names = (*names, cv.GUST_INPUT)
        self._inputs = names
        self._dense: weakref.ReferenceType[StateSpace] | None = None

    # ------------------------------------------------------------------ the cascade
    @property
    def solidity(self) -> float:
        """Chord over gap ``c / s``."""
        return self.kernel.solidity

    @property
    def stagger(self) -> float:
        """Stagger angle in degrees."""
        return self.kernel.stagger

    @property
    def phase(self) -> float:
        """Interblade phase angle in degrees, in ``(-180, 180]``."""
        return self.kernel.phase

    @property
    def is_complex(self) -> bool:
        """Whether the single-passage model is complex (``phase`` not 0 or 180 and a
        staggered row): then the model is given in its real form of twice the size."""
        return self.kernel.is_complex

    @property
    def elastic_axis(self) -> float:
        """The pivot ``e`` in semichords from midchord (the moment reference)."""
        return self.geometry.elastic_axis

    # ------------------------------------------------------------------ interface
    @property
    def _base_inputs(self) -> tuple[Channel, ...]:
        return tuple(cv.CHANNELS[n] for n in self._inputs)

    @property
    def inputs(self) -> tuple[Channel, ...]:
        base = self._base_inputs
        return (*base, *map(_sine_channel, base)) if self.is_complex else base

    @property
    def outputs(self) -> tuple[Channel, ...]:
        base = tuple(cv.CHANNELS[n] for n in cv.OUTPUTS)
        return (*base, *map(_sine_channel, base)) if self.is_complex else base

    @property
    def has_gust(self) -> bool:
        """Whether ``gust`` is an input (``M`` delay states per pattern)."""
        return cv.GUST_INPUT in self._inputs

    @property
    def passage_states(self) -> int:
        """States of the single-passage (complex) model: vortices and gust delays."""
        return self.geometry.n_states + (self.geometry.bound if self.has_gust else 0)

    @property
    def n_states(self) -> int:
        return self.passage_states * (2 if self.is_complex else 1)

    @property
    def dt(self) -> float:
        return self.geometry.dt

    @property
    def _passage_state_names(self) -> tuple[str, ...]:
        g = self.geometry
        delays = [f"gust_d{j}" for j in range(g.bound)] if self.has_gust else []
        return tuple(
            [f"gamma_b{i}" for i in range(g.bound)]
            + [f"gamma_w{j}" for j in range(g.wake)]
            + delays
        )

    @property
    def state_names(self) -> tuple[str, ...]:
        """The lattice's state names; in the real form followed by ``<name>_sin``."""
        names = self._passage_state_names
        return sine_names(names) if self.is_complex else names

    def parameters(self) -> dict[str, Any]:
        g = self.geometry
        return {
            "solidity": self.solidity,
            "stagger": self.stagger,
            "phase": self.phase,
            "bound": g.bound,
            "wake": g.wake,
            "relaxation": self._relaxation,
            "elastic_axis": g.elastic_axis,
            "inputs": list(self._inputs),
            "rate_correction": g.rate_correction,
        }

    # ------------------------------------------------------------------ realizations
    def complex_matrices(self, *, max_states: int = DENSE_LIMIT) -> tuple[np.ndarray, ...]:
        """``(A, B, C, D)`` of the single-passage model driven by the blade motion (complex
        unless ``phase`` is 0 or 180), inputs and outputs as :attr:`inputs` without the sine
        pattern."""
        if self.passage_states * (2 if self.is_complex else 1) > max_states:
            raise dense_size_error(
                self.n_states, max_states, "bound + wake", "pass max_states= a larger limit"
            )
        A, B, C, D = wash_matrices(self.geometry)
        wash = [n for n in self._inputs if n != cv.GUST_INPUT]
        T = downwash_map(self.geometry, tuple(wash))
        Bu, Du = B @ T, D @ T
        if not self.has_gust:
            return A, Bu, C, Du
        A, b, C, d = with_gust(A, B, C, D, self.geometry)
        M = self.geometry.bound
        cols = {n: (np.concatenate([Bu[:, i], np.zeros(M)]), Du[:, i]) for i, n in enumerate(wash)}
        cols[cv.GUST_INPUT] = (b, d)
        Bg = np.column_stack([cols[n][0] for n in self._inputs])
        Dg = np.column_stack([cols[n][1] for n in self._inputs])
        return A, Bg, C, Dg

    def statespace(self, *, max_states: int = DENSE_LIMIT) -> StateSpace:
        """The dense model: the lattice's form where the kernel is real (phase 0 or 180, or
        zero stagger), the real form of twice the size otherwise (module docstring). Refused
        above ``max_states`` states."""
        cached = self._dense() if self._dense is not None else None
        if cached is not None:
            return cached
        A, B, C, D = self.complex_matrices(max_states=max_states)
        base_in = tuple(c.name for c in self._base_inputs)
        if self.is_complex:
            sys = real_form(
                A, B, C, D, self.dt, base_in, cv.OUTPUTS, self._passage_state_names, self
            )
        else:
            sys = StateSpace(
                A, B, C, D, self.dt, base_in, cv.OUTPUTS, self._passage_state_names, source=self
            )
        self._dense = weakref.ref(sys)
        return sys

    def _passage_operator(self) -> VortexLatticeOperator | GustLatticeOperator:
        if self.has_gust:
            wash = tuple(n for n in self._inputs if n != cv.GUST_INPUT)
            return GustLatticeOperator(VortexLatticeOperator(self.geometry, wash), self._inputs)
        return VortexLatticeOperator(self.geometry, self._inputs)

    def operator(self) -> StateOperator:
        """The matrix-free model with the cascade kernel: the structured lattice operator at
        a real kernel, its :class:`~aerorom.aero.real_form.RealFormOperator`
        otherwise (``N_w >= 2``; a one-vortex wake is wrapped densely)."""
        if self.geometry.wake < 2:
            return DenseOperator(self.statespace())
        op = self._passage_operator()
        if self.is_complex:
            base_in = tuple(c.name for c in self._base_inputs)
            return RealFormOperator(op, base_in, cv.OUTPUTS, source=self)
        op.source = self
        return op

    # ------------------------------------------------------------------ results
    def travelling_wave_response(self, k: Any) -> np.ndarray:
        """Loads of blade 0 per unit input when blade ``n`` moves as ``exp(i (k s + n
        sigma))``: the exact transfer function of the single-passage model at
        ``z = exp(i k dt)``, shape ``(len(k), 2, m)`` (inputs as :attr:`inputs` without the
        sine pattern). ``k < 0`` gives the backward wave's conjugate.

        Examples
        --------
        >>> row = CascadeLattice(stagger=30.0, phase=45.0, bound=10, wake=100)
        >>> H = row.travelling_wave_response([0.3])
        >>> from aerorom.aero.real_form import complex_response
        >>> Hs = complex_response(row.statespace().frequency_response([0.3]))
        >>> bool(np.allclose(H, Hs))
        True
        """
        k = np.atleast_1d(np.asarray(k, dtype=float))
        z = np.exp(1j * k * self.dt)
        if self.geometry.wake < 2:
            A, B, C, D = self.complex_matrices()
            eye = np.eye(A.shape[0])
            return np.stack([C @ np.linalg.solve(p * eye - A, B) + D for p in z])
        return self._passage_operator().transfer(z)

    def lift_slope(self) -> float:
        """Steady lift per blade per radian of blade pitch, the upstream flow fixed, at zero
        interblade phase (``2 pi`` for an isolated aerofoil; Weinig's exact value,
        :func:`aerorom.theory.cascade_steady.weinig_lift_slope`, for a cascade), in
        ``rho U^2 b``. Independent of this model's ``phase``."""
        steady = CascadeLattice(
            self.solidity,
            self.stagger,
            0.0,
            self.geometry.bound,
            self.geometry.wake,
            self._relaxation,
            self.geometry.elastic_axis,
            ("alpha",),
        )
        return float(steady._passage_operator().transfer(np.array([1.0]))[0, 0, 0].real)

    # ------------------------------------------------------------------ capabilities
    def capabilities(self) -> frozenset[str]:
        """A blade row to fly with, rigid pitch and plunge, the gust (as a variant,
        :meth:`with_gust`), the lift and the frequency-domain reference
        (:mod:`aerorom.theory.cascade`). Its states are vortex strengths only at phases 0 and
        180."""
        return frozenset({"structure", "pitch", "plunge", "gust", "lift", "exact"})

    def motion(self, name: str) -> tuple[np.ndarray, np.ndarray] | None:
        """Rigid ``pitch`` (``alpha``, ``alphadot``) or ``plunge`` (``hdot``) of the row at
        its phase (the cosine pattern: blade 0 moves, blade ``n`` follows at ``n sigma``), or
        one input channel."""
        if name not in MOTIONS or name == "flap":
            return super().motion(name)
        disp, rate = MOTIONS[name]
        if any(c is not None and c not in self._inputs for c in (disp, rate)):
            return None
        u0, u1 = np.zeros(self.n_inputs), np.zeros(self.n_inputs)
        if disp is not None:
            u0[self.input_names.index(disp)] = 1.0
        u1[self.input_names.index(rate)] = 1.0
        return u0, u1

    def output_weights(self, output: str) -> np.ndarray:
        """Complex weights ``c`` with ``c . y`` the complex amplitude of blade 0's ``output``
        in the travelling wave: the output itself for a real model, ``y - i y_sin`` in the
        real form (:func:`aerorom.aero.real_form.complex_response`)."""
        if output not in cv.OUTPUTS:
            raise ValueError(f"output must be one of {', '.join(cv.OUTPUTS)}, got {output!r}")
        c = np.zeros(self.n_outputs, dtype=complex)
        c[self.output_names.index(output)] = 1.0
        if self.is_complex:
            c[self.output_names.index(f"{output}_sin")] = -1j
        return c

    def lift_weights(self) -> tuple[np.ndarray, np.ndarray] | None:
        """A unit step of the row's ``alpha`` (cosine pattern) and blade 0's
        ``lift / (2 pi)``."""
        if "alpha" not in self._inputs:
            return None
        u = np.zeros(self.n_inputs)
        u[self.input_names.index("alpha")] = 1.0
        c = np.zeros(self.n_outputs)
        c[self.output_names.index("lift")] = 1.0 / (2.0 * np.pi)
        return u, c

    def with_inputs(self, inputs: Sequence[str]) -> CascadeLattice:
        """The same cascade driven by ``inputs`` only."""
        params = self.parameters()
        params["inputs"] = list(inputs)
        return CascadeLattice(**params)

    def refined(self, factor: int) -> CascadeLattice:
        """The same row on a lattice ``factor`` times finer: bound and wake vortices times
        ``factor`` (the wake keeps its length); the far-wake closure follows the new lattice,
        a given relaxation keeps its decay per unit time (``1 - (1 - beta)/factor``), as for
        the isolated lattice (:func:`aerorom.cases.refinement.refined`).

        Examples
        --------
        >>> fine = CascadeLattice(stagger=30.0, bound=10, wake=50).refined(2)
        >>> fine.geometry.bound, fine.geometry.wake, fine.geometry.wake_length
        (20, 100, 10.0)
        """
        p = self.parameters()
        beta = p["relaxation"]
        p.update(
            bound=p["bound"] * int(factor),
            wake=p["wake"] * int(factor),
            relaxation=None if beta is None else 1.0 - (1.0 - beta) / int(factor),
        )
        return CascadeLattice(**p)

    def lengthened(self, factor: int) -> CascadeLattice:
        """The same row with its wake ``factor`` times longer (the far-wake closure follows
        it; a given relaxation is kept).

        Examples
        --------
        >>> CascadeLattice(bound=10, wake=50).lengthened(2).geometry.wake_length
        20.0
        """
        p = self.parameters()
        p.update(wake=p["wake"] * int(factor))
        return CascadeLattice(**p)

    def with_gust(self) -> CascadeLattice:
        """This cascade with the ``gust`` input added (itself if it has one)."""
        return self if self.has_gust else self.with_inputs((*self._inputs, cv.GUST_INPUT))

    def response(self, name: str, output: str, k: Any, system: Any = None) -> np.ndarray:
        """Blade 0's ``output`` per unit amplitude of the travelling-wave input ``name``
        (``pitch``, ``plunge``, ``gust`` or a channel) at reduced frequencies ``k``: from
        ``system`` (this model's dense form or a reduced model of it) or, by default, from
        the exact transfer function of the structured operator.

        Examples
        --------
        >>> row = CascadeLattice(stagger=30.0, phase=60.0, bound=10, wake=50)
        >>> a = row.response("pitch", "moment", [0.3])
        >>> b = row.response("pitch", "moment", [0.3], system=row.statespace())
        >>> bool(np.allclose(a, b))
        True
        """
        kk = np.atleast_1d(np.asarray(k, dtype=float))
        weights = self.motion(name)
        if weights is None:
            raise ValueError(
                f"input {name!r} needs channels this model lacks ({self.input_names})"
            )
        u = weights[0][None, :] + 1j * kk[:, None] * weights[1][None, :]
        if system is None:
            H = self.travelling_wave_response(kk)
            m = len(self._inputs)
            return np.einsum("kj,kj->k", H[:, cv.OUTPUTS.index(output), :], u[:, :m])
        sys = as_statespace(system)
        if (sys.input_names, sys.output_names) != (self.input_names, self.output_names):
            raise ValueError("system's channels differ from this cascade's")
        H = sys.frequency_response(kk)
        return np.einsum("p,kpm,km->k", self.output_weights(output), H, u)

    def exact_response(self, name: str, output: str, k: Any) -> np.ndarray | None:
        """The frequency-domain reference (:func:`aerorom.theory.cascade.cascade_coefficients`)
        for blade 0's ``output`` per unit amplitude of the travelling-wave input ``name``."""
        from aerorom.theory.cascade import cascade_coefficients

        if output not in cv.OUTPUTS:
            return None
        kk = np.atleast_1d(np.asarray(k, dtype=float))
        g = self.geometry
        if name in MOTIONS and name != "flap":
            disp, rate = MOTIONS[name]
            chans = tuple(c for c in (disp, rate) if c is not None)
        elif name in ("alpha", "hdot", "alphadot", "gust"):
            chans = (name,)
        else:
            return None
        c = cascade_coefficients(
            kk, self.solidity, self.stagger, self.phase, g.elastic_axis, channels=chans
        )
        if name in MOTIONS:
            out = 1j * kk * c[output, rate]
            return out + c[output, disp] if disp is not None else out
        return c[output, name]

    def summary(self) -> dict[str, Any]:
        """The cascade, the lattice's size, the form of the model and the steady lift slope
        per blade at zero interblade phase, upstream flow fixed (:meth:`lift_slope`; Weinig's
        exact value for comparison)."""
        from aerorom.theory.cascade_steady import weinig_lift_slope

        g = self.geometry
        slope = self.lift_slope()
        exact = weinig_lift_slope(self.solidity, self.stagger)
        beta = g.relaxation
        return {
            "model": self.kind,
            "solidity": self.solidity,
            "stagger": self.stagger,
            "phase": self.phase,
            "gap": self.kernel.gap,
            "bound": g.bound,
            "wake": g.wake,
            "wake_chords": g.wake_length / 2.0,
            "relaxation": beta if isinstance(beta, float) else {"re": beta.real, "im": beta.imag},
            "elastic_axis": g.elastic_axis,
            "rate_correction": g.rate_correction,
            "form": "real form (cosine and sine patterns)" if self.is_complex else "real",
            "n_states": self.n_states,
            "inputs": list(self.input_names),
            "outputs": list(self.output_names),
            "dt": self.dt,
            "lift_slope": slope,
            "lift_slope_over_2pi": slope / (2 * np.pi),
            "lift_slope_exact": exact,
            "lift_slope_error": slope / exact - 1.0,
        }

    def size_line(self) -> str:
        """One line naming the cascade and its size."""
        g = self.geometry
        form = f"real form, 2 x {self.passage_states}" if self.is_complex else "real"
        return (
            f"{self.kind}: c/s = {self.solidity:g}, stagger {self.stagger:g} deg, phase "
            f"{self.phase:g} deg; M = {g.bound}, N_w = {g.wake} (wake {g.wake_length / 2:.4g} "
            f"chords), {self.n_states} states ({form})"
        )


def cascade_lattice(*args: Any, max_states: int = DENSE_LIMIT, **kwargs: Any) -> StateSpace:
    """The dense cascade model: ``CascadeLattice(*args, **kwargs).statespace()``.

    Examples
    --------
    >>> cascade_lattice(solidity=0.5, phase=180.0, bound=10, wake=50).n_states
    60
    """
    return CascadeLattice(*args, **kwargs).statespace(max_states=max_states)
