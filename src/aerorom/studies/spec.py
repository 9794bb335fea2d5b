"""What a parametric flutter study computes: its model, its parameters, points and keys.

A study is a list of points of one model (any registered model that flies with a
structure: the 2-D lattice on its typical or flapped section, the Goland wing on its beam);
each point is one complete set of the case's parameters — the model's, its structure's
(:func:`aerorom.cases.case_schema`) and the reduction's (``aero_states``, ``method``,
:mod:`aerorom.cases.settings`) — so every field of those schemas can be a grid axis or a
column of a points file, with its aliases (``mu``, ``e``, ``rho``, ...). Points come from a
grid (the Cartesian product of named axes, :func:`parse_axis` reads ``NAME=a:b:n``), from an
explicit list or DataFrame, or from :func:`monte_carlo` sampling. Parameters not given take
their schema defaults.

Each point has a key: a hash of its parameters and of the study settings that change its
result (the model, the blocks computed, the speeds of the sweep), so a checkpoint can tell
which points of a study are already done, whatever their order. Points that share the
parameters of the reduced model (:meth:`Study.rom_fields`: the model's, the reduction's and,
for a wing, the beam's modes) share one full model and ROM (:meth:`Study.groups`).

Only names, types and the syntax of axes are checked here; physically invalid points (say
``|x_alpha| >= r_alpha``, which a Monte-Carlo spread may produce) are evaluated, fail, and are
recorded with the error message (see :mod:`aerorom.studies.evaluate`).
"""

from __future__ import annotations

import functools
import hashlib
import itertools
import json
import math
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from aerorom.aero import MODELS
from aerorom.cases.case import case_schema, model_class
from aerorom.cases.flutter import workflow_for
from aerorom.cases.settings import AERO_STATES, METHOD, with_default
from aerorom.schema import Schema, parse_float, parse_int
from aerorom.structures import STRUCTURES

__all__ = [
    "AERO_MODELS",
    "AERO_PARAMETERS",
    "ALIASES",
    "DEFAULT_MODEL",
    "DEFAULT_SPEEDS",
    "DENSE_WORKFLOWS",
    "MAX_POINTS",
    "PARAMETERS",
    "SECTION_PARAMETERS",
    "Study",
    "canonical_name",
    "grid_points",
    "monte_carlo",
    "parse_axis",
    "study_schema",
    "workflow",
]

#: The model a study is of unless told.
DEFAULT_MODEL = "vortex-lattice"

#: Most points a study may have (each is a flutter analysis); ``allow_large=True`` (the
#: command line's ``--allow-large``) lifts it.
MAX_POINTS = 100_000

#: Default aerodynamic states of a study's reduced model: within 1 % of exact Theodorsen
#: wherever the lattice itself is, over mu 5..100, e -0.5..0.3, x_alpha 0..0.3 (the note's 4
#: states miss by up to 7 % there, docs/studies.md).
STUDY_STATES = 12

#: Every block a study can compute, over all workflows.
AERO_MODELS: tuple[str, ...] = ("reduced", "full", "theodorsen", "strip", "exact")

#: The workflows whose reduced model is cut from the dense aerodynamic model, one balancing
#: per group of points (a section, a blade row); a wing's is projected on its beam's modes.
DENSE_WORKFLOWS: tuple[str, ...] = ("section", "row")

#: Reduced velocities of the section's eigen-sweep, as in ``aerorom flutter``.
DEFAULT_SPEEDS: tuple[float, ...] = tuple(np.linspace(0.25, 3.0, 56).tolist())


def workflow(model: str) -> Any:
    """The flutter workflow module of ``model``'s structure; refuses a model without one."""
    cls = model_class(model)
    if not cls.structures:
        raise ValueError(
            f"model {model} flies with no structure, so it has no flutter to study; models "
            f"with one: {', '.join(k for k, c in MODELS.items() if c.structures)}"
        )
    return workflow_for.dispatch(STRUCTURES[cls.structures[0]])(None)


@functools.lru_cache(maxsize=32)
def study_schema(model: str = DEFAULT_MODEL) -> Schema:
    """Every parameter of a point of ``model``: the case's fields a study may vary and the
    reduction's (``aero_states`` default 12, ``method`` the workflow's default).

    Examples
    --------
    >>> study_schema().names[:3], study_schema("goland").resolve("rho")
    (('mass_ratio', 'frequency_ratio', 'static_imbalance'), 'density')
    """
    wf = workflow(model)
    method = "balanced" if wf.NAME in DENSE_WORKFLOWS else "auto"
    base = case_schema(model)
    # the structure's parameters first (the section's, as the note's Table 1), then the
    # model's; a shared field keeps the model's declaration (the lattice's hinge: no flap)
    kinds = model_class(model).structures
    first = list(STRUCTURES[kinds[0]].schema.names)
    rest = [n for s in kinds[1:] for n in STRUCTURES[s].schema.names]
    order = list(dict.fromkeys([*first, *model_class(model).schema.names, *rest, *base.names]))
    fields = [base[n] for n in order if base[n].axis]
    reduction = (with_default(AERO_STATES, STUDY_STATES), with_default(METHOD, method))
    return Schema((*fields, *reduction), derive=base.derive, validate=base.validate)


def canonical_name(name: str, model: str = DEFAULT_MODEL) -> str:
    """The parameter called ``name`` (an alias, or with dashes for underscores).

    Examples
    --------
    >>> canonical_name("mu"), canonical_name("static-imbalance")
    ('mass_ratio', 'static_imbalance')
    """
    try:
        return study_schema(model).resolve(name)
    except ValueError as exc:
        raise ValueError(
            str(exc).replace("unknown parameter", "unknown study parameter")
        ) from None


#: The default model's parameters and defaults, in column order (``wake`` derived).
PARAMETERS: dict[str, Any] = study_schema().defaults()
#: The typical section's parameters and defaults (the note's Table 1).
SECTION_PARAMETERS: dict[str, Any] = STRUCTURES["typical-section"].schema.defaults()
#: Short names of the default model's parameters.
ALIASES: dict[str, str] = {a: f.name for f in study_schema() for a in f.aliases}


def _rom_fields(model: str) -> tuple[str, ...]:
    cls = model_class(model)
    names = list(cls.schema.names)
    if workflow(model).NAME not in DENSE_WORKFLOWS:
        # the projected aerodynamics depends on the beam's modes, not on the density
        names += [n for s in cls.structures for n in STRUCTURES[s].schema.names]
        names = [n for n in names if n != "density"]
    names += ["method", "aero_states"]
    schema = study_schema(model)
    return tuple(n for n in dict.fromkeys(names) if n in schema)


#: The default model's parameters that define its aerodynamic model and ROM.
AERO_PARAMETERS: tuple[str, ...] = _rom_fields(DEFAULT_MODEL)


def parse_axis(text: str, model: str = DEFAULT_MODEL) -> tuple[str, np.ndarray]:
    """One grid axis from ``NAME=a:b:n`` (``n`` values from ``a`` to ``b``), ``NAME=a:b:n:log``
    (geometric spacing, ``0 < a, b``) or ``NAME=v1,v2,...``.

    Examples
    --------
    >>> name, values = parse_axis("mu=5:20:4")
    >>> name, values.tolist()
    ('mass_ratio', [5.0, 10.0, 15.0, 20.0])
    >>> parse_axis("e=-0.3,-0.1")[1].tolist()
    [-0.3, -0.1]
    >>> parse_axis("mu=1:100:3:log")[1].tolist()
    [1.0, 10.0, 100.0]
    """
    name, sep, spec = str(text).partition("=")
    if not sep or not name.strip() or not spec.strip():
        raise ValueError(f"a grid axis must be NAME=a:b:n or NAME=v1,v2,..., got {text!r}")
    schema = study_schema(model)
    name = canonical_name(name, model)
    f = schema[name]
    if f.type in (str, bool) or (f.words and not any(c in spec for c in ":")):
        values = [f.check(v.strip(), name, ranges=False) for v in spec.split(",")]
        return name, np.array(values, dtype=object)
    try:
        if ":" in spec:
            parts = spec.split(":")
            if len(parts) not in (3, 4) or (len(parts) == 4 and parts[3] != "log"):
                raise ValueError
            a, b, n = parse_float(parts[0]), parse_float(parts[1]), parse_int(parts[2])
            if n < 1 or (n > 1 and a == b):
                raise ValueError
            if n > MAX_POINTS:
                raise OverflowError
            if len(parts) == 4:
                if a <= 0 or b <= 0:
                    raise ValueError
                values = np.geomspace(a, b, n)
            else:
                values = np.linspace(a, b, n)
        else:
            values = np.array([parse_float(v) for v in spec.split(",")])
    except OverflowError:
        raise ValueError(f"grid axis {text!r}: at most {MAX_POINTS} values per axis") from None
    except ValueError:
        raise ValueError(
            f"grid axis {text!r}: need NAME=a:b:n (finite a != b, integer n >= 1), "
            "NAME=a:b:n:log (a, b > 0) or NAME=v1,v2,... (finite numbers)"
        ) from None
    if f.type is int:
        if not np.all(values == np.round(values)):
            raise ValueError(f"grid axis {text!r}: {name} takes integers")
        values = values.astype(int)
    return name, values


def grid_points(axes: Mapping[str, Sequence[Any]]) -> list[dict[str, Any]]:
    """The Cartesian product of named axes, the last axis varying fastest.

    Examples
    --------
    >>> grid_points({"mu": [10, 20], "e": [-0.1, 0.0]})[1]
    {'mu': 10, 'e': 0.0}
    """
    names = list(axes)
    values = [list(np.asarray(axes[n]).tolist()) for n in names]
    for n, v in zip(names, values, strict=True):
        if not v:
            raise ValueError(f"grid axis {n!r} has no values")
    return [dict(zip(names, combo, strict=True)) for combo in itertools.product(*values)]


def _sampler(name: str, spec: Any) -> Callable[[np.random.Generator, int], np.ndarray]:
    if callable(getattr(spec, "rvs", None)):  # a frozen scipy.stats distribution
        return lambda rng, n: np.asarray(spec.rvs(size=n, random_state=rng), dtype=float)
    if isinstance(spec, tuple | list) and len(spec) == 3 and spec[0] in ("uniform", "normal"):
        kind, p, q = spec[0], float(spec[1]), float(spec[2])
        if math.isfinite(p) and math.isfinite(q):
            if kind == "uniform" and p < q:
                return lambda rng, n: rng.uniform(p, q, n)
            if kind == "normal" and q > 0:
                return lambda rng, n: rng.normal(p, q, n)
    raise ValueError(
        f"distribution of {name!r} must be ('uniform', low, high) with low < high, "
        f"('normal', mean, sd) with sd > 0, or a frozen scipy.stats distribution; got {spec!r}"
    )


def monte_carlo(
    n: int, distributions: Mapping[str, Any], seed: int | None = 0, model: str = DEFAULT_MODEL
) -> list[dict[str, float]]:
    """``n`` points with the named parameters drawn independently (NumPy's PCG64, ``seed``).

    Parameters
    ----------
    n : int
        Number of points, ``1 <= n <=`` :data:`MAX_POINTS`.
    distributions : mapping
        Parameter name -> ``("uniform", low, high)``, ``("normal", mean, sd)`` or a frozen
        ``scipy.stats`` distribution. Parameters are drawn in the order given.
    seed : int or None
        Seed of :func:`numpy.random.default_rng`; the same seed gives the same points.
    model : str
        The model whose parameters are named.

    Examples
    --------
    >>> pts = monte_carlo(3, {"mu": ("normal", 20, 1), "x_alpha": ("uniform", 0.1, 0.3)})
    >>> len(pts), sorted(pts[0])
    (3, ['mass_ratio', 'static_imbalance'])
    """
    if isinstance(n, bool) or not isinstance(n, int | np.integer) or not 1 <= n <= MAX_POINTS:
        raise ValueError(f"n must be an integer in [1, {MAX_POINTS}], got {n!r}")
    rng = np.random.default_rng(seed)
    columns = {
        canonical_name(k, model): _sampler(k, v)(rng, int(n)) for k, v in distributions.items()
    }
    return [{k: float(v[i]) for k, v in columns.items()} for i in range(int(n))]


def _key(point: Mapping[str, Any], settings: Mapping[str, Any]) -> str:
    text = json.dumps({"point": point, "settings": settings}, sort_keys=True, allow_nan=False)
    return hashlib.sha256(text.encode()).hexdigest()[:24]


def _plain(value: Any) -> Any:
    if isinstance(value, np.generic):
        return value.item()
    return value


def _complete(
    point: Mapping[str, Any], base: Mapping[str, Any] | None, schema: Schema
) -> dict[str, Any]:
    """A full point: ``base`` then ``point`` over the defaults, names and types checked, the
    derived values filled (ranges are the evaluation's to check)."""
    merged: dict[str, Any] = {}
    for source in (base or {}, point):
        for name, value in source.items():
            try:
                merged[schema.resolve(name)] = _plain(value)
            except ValueError as exc:
                raise ValueError(
                    str(exc).replace("unknown parameter", "unknown study parameter")
                ) from None
    out = schema.complete(merged, ranges=False)
    return {k: _plain(v) for k, v in out.items()}


#: The block of a point's discretisation estimate (:attr:`Study.estimate`).
ESTIMATE_BLOCK = "discretisation"


@dataclass(frozen=True)
class Study:
    """A parametric flutter study: its model, its points and what to compute at each.

    Build one with :meth:`grid` or :meth:`from_points`; run it with
    :func:`aerorom.studies.run_study`.

    Attributes
    ----------
    points : tuple of dict
        Complete points, every parameter of :func:`study_schema` present.
    aero : tuple of str
        Blocks evaluated at each point: ``"reduced"`` (the ROM), ``"full"`` (the full model)
        and the workflow's reference (``"theodorsen"`` for a section, ``"strip"`` for a
        wing, ``"exact"`` for a blade row); see :mod:`aerorom.cases.flutter`.
    speeds : tuple of float
        Increasing speeds of the eigen-sweeps in the workflow's units (reduced velocities
        for a section, m/s for a wing): the range in which flutter is looked for first; with
        no crossing there the search continues up to the documented limit, as ``aerorom
        flutter`` does.
    axes : tuple of str
        The varied parameters (grid axes or the columns of the given points).
    model : str
        The model (:data:`aerorom.aero.MODELS`), default the 2-D lattice.
    allow_large : bool
        Lift the limit of :data:`MAX_POINTS` points.
    estimate : bool
        Estimate each point's discretisation error too (the flutter point on the lattice
        refined twice and four times and with its wake twice and four times as long,
        :func:`aerorom.cases.discretisation.flutter_estimate`): the table gains the columns
        ``discretisation_speed_error``, ``discretisation_frequency_error`` (relative),
        ``discretisation_order`` and ``discretisation_status``. Off by default: it costs
        several flutter searches per point.

    Examples
    --------
    >>> s = Study.grid({"mu": [10, 20], "e": [-0.2, -0.1, 0.0]})
    >>> s.n_points, s.axes, len(s.groups())
    (6, ('mass_ratio', 'elastic_axis'), 3)
    """

    points: tuple[dict[str, Any], ...]
    aero: tuple[str, ...] = ("reduced",)
    speeds: tuple[float, ...] | None = None
    axes: tuple[str, ...] = ()
    model: str = DEFAULT_MODEL
    allow_large: bool = False
    estimate: bool = False
    _keys: tuple[str, ...] = field(default=(), repr=False, compare=False)

    def __post_init__(self) -> None:
        wf = workflow(self.model)
        aero = tuple(dict.fromkeys(self.aero))
        if not aero or any(a not in wf.BLOCKS for a in aero):
            raise ValueError(
                f"aero must be a non-empty subset of {', '.join(wf.BLOCKS)} for model "
                f"{self.model}, got {list(self.aero)}"
            )
        speeds = self.speeds
        if speeds is None:
            speeds = DEFAULT_SPEEDS if wf.NAME == "section" else wf.DEFAULT_SPEEDS
        v = np.asarray(speeds, dtype=float)
        if v.ndim != 1 or v.size < 2 or not np.all(np.isfinite(v)) or np.any(v <= 0):
            raise ValueError("speeds must be at least two finite speeds > 0")
        if np.any(np.diff(v) <= 0):
            raise ValueError("speeds must be increasing")
        if not isinstance(self.estimate, bool | np.bool_):
            raise ValueError(f"estimate must be True or False, got {self.estimate!r}")
        object.__setattr__(self, "estimate", bool(self.estimate))
        if not self.points:
            raise ValueError("a study needs at least one point")
        if len(self.points) > MAX_POINTS and not self.allow_large:
            raise ValueError(
                f"a study has at most {MAX_POINTS} points (each a flutter analysis), this one "
                f"{len(self.points)}; add --allow-large (allow_large=True) if the time is there"
            )
        schema = study_schema(self.model)
        points = tuple(_complete(p, None, schema) for p in self.points)
        object.__setattr__(self, "points", points)
        object.__setattr__(self, "aero", tuple(a for a in wf.BLOCKS if a in aero))
        object.__setattr__(self, "speeds", tuple(v.tolist()))
        object.__setattr__(self, "axes", tuple(schema.resolve(a) for a in self.axes))
        settings = self.settings()
        keys = tuple(_key(p, settings) for p in points)
        if len(set(keys)) != len(keys):
            first: dict[str, int] = {}
            for i, k in enumerate(keys):
                if k in first:
                    raise ValueError(f"points {first[k]} and {i} of the study are identical")
                first[k] = i
        object.__setattr__(self, "_keys", keys)

    # ------------------------------------------------------------------ constructors
    @classmethod
    def grid(
        cls,
        axes: Mapping[str, Sequence[Any]],
        base: Mapping[str, Any] | None = None,
        aero: Iterable[str] = ("reduced",),
        speeds: Iterable[float] | None = None,
        model: str = DEFAULT_MODEL,
        allow_large: bool = False,
        estimate: bool = False,
    ) -> Study:
        """The Cartesian product of ``axes`` (name -> values), other parameters from
        ``base`` or the defaults."""
        schema = study_schema(model)
        names = [schema.resolve(a) for a in axes]
        if len(set(names)) != len(names):
            raise ValueError(f"grid axes name a parameter twice: {list(axes)}")
        count = math.prod(len(list(v)) for v in axes.values()) if axes else 1
        if count > MAX_POINTS and not allow_large:
            raise ValueError(
                f"the grid has {count} points, above the limit of {MAX_POINTS}; add "
                "--allow-large (allow_large=True) if the time is there"
            )
        points = [_complete(p, base, schema) for p in grid_points(axes)]
        return cls(
            tuple(points),
            tuple(aero),
            None if speeds is None else tuple(speeds),
            tuple(names),
            model,
            allow_large,
            estimate,
        )

    @classmethod
    def from_points(
        cls,
        points: Iterable[Mapping[str, Any]] | Any,
        base: Mapping[str, Any] | None = None,
        aero: Iterable[str] = ("reduced",),
        speeds: Iterable[float] | None = None,
        model: str = DEFAULT_MODEL,
        allow_large: bool = False,
        estimate: bool = False,
    ) -> Study:
        """A study over explicit points: dicts, or a DataFrame with one row per point and
        one column per parameter (extra columns are refused)."""
        if hasattr(points, "to_dict") and hasattr(points, "columns"):
            points = points.to_dict(orient="records")
        points = list(points)
        schema = study_schema(model)
        names = list(dict.fromkeys(schema.resolve(k) for p in points for k in p))
        full = tuple(_complete(p, base, schema) for p in points)
        return cls(
            full,
            tuple(aero),
            None if speeds is None else tuple(speeds),
            tuple(names),
            model,
            allow_large,
            estimate,
        )

    # ------------------------------------------------------------------ queries
    @property
    def n_points(self) -> int:
        """Number of points."""
        return len(self.points)

    @property
    def keys(self) -> tuple[str, ...]:
        """Key of each point (a hash of its parameters and :meth:`settings`)."""
        return self._keys

    @property
    def parameters(self) -> tuple[str, ...]:
        """Every parameter of a point, in column order."""
        return study_schema(self.model).names

    @property
    def reference(self) -> str:
        """The name of the workflow's reference block."""
        return workflow(self.model).BLOCKS[0]

    @property
    def units(self) -> dict[str, str]:
        """The units of the speeds and frequencies."""
        return dict(workflow(self.model).UNITS)

    def rom_fields(self) -> tuple[str, ...]:
        """The parameters that define the full model and the ROM of a point."""
        return _rom_fields(self.model)

    def settings(self) -> dict[str, Any]:
        """The settings shared by all points: ``model``, ``aero``, ``speeds`` and, when the
        points estimate their discretisation error, ``estimate``."""
        out = {"model": self.model, "aero": list(self.aero), "speeds": list(self.speeds)}
        if self.estimate:  # the keys of a study without the estimate are as they were
            out["estimate"] = True
        return out

    def groups(self) -> dict[tuple, list[int]]:
        """Point indices by :meth:`rom_fields`, in the order of first appearance; each group
        shares one full model and ROM."""
        names = self.rom_fields()
        out: dict[tuple, list[int]] = {}
        for i, p in enumerate(self.points):
            out.setdefault(tuple(p[n] for n in names), []).append(i)
        return out
