"""Immutable, validated parameter pytrees.

A parameter set is a frozen, keyword-only dataclass whose fields are declared with :func:`param`
(unit, description, bounds) and which is registered with JAX as a pytree, so that it can be passed
through ``jax.jit``, ``jax.vmap`` and ``jax.grad``::

    @parameters
    class MassSpring:
        m: float = param("kg", "sprung mass", gt=0)
        c: float = param("N/m", "spring rate", gt=0)

    p = MassSpring(m=400.0, c=2.0e4)      # validated here
    p.replace(c=-1.0)                      # ParameterError: MassSpring.c = -1 [N/m]: expected > 0

Rules (see ``docs/architecture.md``):

* every field is required -- there are no silent defaults;
* numbers are stored as float64 NumPy arrays (scalars are 0-d arrays), so a field may also hold a
  table or a batch of values (validated element-wise);
* NaN is always rejected; bounds ``gt``/``ge``/``lt``/``le`` are checked element-wise;
* a class may define ``_validate(self)`` for cross-field rules and report a violation with
  :meth:`ParamsBase._fail`;
* fields declared ``static=True`` (strings, flags, integer sizes) become pytree metadata, not leaves;
* fields may hold other parameter pytrees (nested sub-systems, e.g. a tire inside a vehicle);
* values rebuilt by JAX transformations (tracers, batched arrays) skip validation: validation
  happens where the user constructs or replaces a parameter set;
* booleans, strings (also numeric strings such as ``"1500"``), ``None`` and empty arrays are
  refused as numbers;
* every number has a *plausible range* (``plausible=(lo, hi)`` in :func:`param`, else the range of
  its unit in :data:`PLAUSIBLE_BY_UNIT`, passenger car to heavy truck, ``docs/conventions.md``);
  values outside it are refused unless validation runs inside :func:`allow_out_of_range`;
* cross-field rules in ``_validate`` are written element-wise with :meth:`ParamsBase._require`, so
  a parameter set whose fields hold a batch of values validates every variant.

Nested fields are addressed by dotted paths (``"tire1.cz_N"``) in :meth:`ParamsBase.replace`,
:func:`replace_path`, :func:`get_path` and :func:`vary`.
"""

from __future__ import annotations

import contextlib
import contextvars
import dataclasses
import typing
from collections.abc import Callable, Iterator, Sequence
from typing import Any, TypeVar, dataclass_transform

import jax
import numpy as np

from vehdyn.core.errors import ParameterError, VehdynError

__all__ = [
    "PLAUSIBLE_BY_UNIT",
    "ParamsBase",
    "allow_out_of_range",
    "check_choice",
    "describe",
    "get_path",
    "is_parameters",
    "out_of_range_allowed",
    "param",
    "parameters",
    "plausible_range",
    "registered_parameter_classes",
    "replace_path",
    "stack_params",
    "vary",
]

T = TypeVar("T")

_BOUND_TEXT = {"gt": ">", "ge": ">=", "lt": "<", "le": "<="}
_BOUND_TEST: dict[str, Callable[[np.ndarray, float], np.ndarray]] = {
    "gt": np.greater,
    "ge": np.greater_equal,
    "lt": np.less,
    "le": np.less_equal,
}


#: Plausible magnitude ``|x| <= hi`` of a field by its unit, from a passenger car to a heavy
#: truck (60 t, 3.5 m track, 150 km/h), a rig or a road of 1000 km; a field may declare a tighter
#: ``plausible=(lo, hi)`` in :func:`param`.  The table is documented in ``docs/conventions.md``.
PLAUSIBLE_BY_UNIT: dict[str, tuple[float, float]] = {
    "-": (-1e6, 1e6),
    "m": (-1e6, 1e6),
    "m^3": (0.0, 10.0),
    "kg": (0.0, 1e5),
    "kg m^2": (0.0, 1e6),
    "N": (-1e7, 1e7),
    "N m": (-1e7, 1e7),
    "N/m": (-1e9, 1e9),
    "N/rad": (-1e8, 1e8),
    "N m/rad": (-1e8, 1e8),
    "N s/m": (-1e7, 1e7),
    "N m/s": (-1e7, 1e7),
    "N m s/rad": (-1e7, 1e7),
    "m/s": (-150.0, 150.0),
    "m/s^2": (-1e3, 1e3),
    "s": (-1e5, 1e5),
    "s/m": (-1e4, 1e4),
    "1/s": (-1e6, 1e6),
    "Hz": (0.0, 1e6),
    "rad": (-2.0 * np.pi, 2.0 * np.pi),
    "rad/s": (-1e4, 1e4),
    "rad/s^2": (-1e6, 1e6),
    "rad/m": (-1e3, 1e3),
    "m/rad": (-1e3, 1e3),
    "1/m": (-1e6, 1e6),
    "m^3 (rad/m)^(w-1)": (0.0, 1e-2),
    "m^3/rad": (0.0, 1e-2),
    "m^2": (0.0, 10.0),
    "Pa": (-1e9, 1e9),
    "s/rad": (-1e4, 1e4),
    "1/rad": (-1e6, 1e6),
    "rad s^2/m": (-1e3, 1e3),
    "rad/s / rad": (-1e4, 1e4),
    "rad/(m/s^2)": (-1.0, 1.0),  # understeer gradient (passenger car ~0.002-0.01)
    "1/(m^2 s)": (-1e3, 1e3),  # integral gain of a path-following driver
    "N s^2/m^2": (0.0, 1e3),  # aerodynamic drag factor rho c_d A / 2
    "N/m^3": (-1e13, 1e13),  # cubic hardening of a seat cushion
    "kg/m^3": (0.0, 2.0),  # air density (sea level 1.2, altitude and cold up to ~1.5)
}

_ALLOW_OUT_OF_RANGE: contextvars.ContextVar[bool] = contextvars.ContextVar(
    "vehdyn_allow_out_of_range", default=False
)


@contextlib.contextmanager
def allow_out_of_range(allow: bool = True) -> Iterator[None]:
    """Context in which parameter sets may hold values outside their plausible ranges.

    For research values (a 1000 t vehicle, a tire of 1e10 N/m).  Bounds (``gt``/``ge``/...), NaN
    and types are still checked.  The CLI's ``--allow-out-of-range`` enters this context::

        with vehdyn.allow_out_of_range():
            p = base.replace(m=1.0e6)
    """
    token = _ALLOW_OUT_OF_RANGE.set(bool(allow))
    try:
        yield
    finally:
        _ALLOW_OUT_OF_RANGE.reset(token)


def out_of_range_allowed() -> bool:
    """True inside :func:`allow_out_of_range`."""
    return _ALLOW_OUT_OF_RANGE.get()


def plausible_range(f: dataclasses.Field) -> tuple[float, float] | None:
    """Plausible ``(lo, hi)`` of a field: its own, else its unit's; None for nested/static."""
    meta = f.metadata
    if meta.get("static"):
        return None
    own = meta.get("plausible")
    if own is not None:
        return (float(own[0]), float(own[1]))
    return PLAUSIBLE_BY_UNIT.get(meta.get("unit", ""))


def param(
    unit: str,
    doc: str = "",
    *,
    gt: float | None = None,
    ge: float | None = None,
    lt: float | None = None,
    le: float | None = None,
    plausible: tuple[float, float] | None = None,
    static: bool = False,
    empty_ok: bool = False,
) -> Any:
    """Declare a required parameter field.

    Parameters
    ----------
    unit
        SI unit of the field, e.g. ``"N/m"``; ``"-"`` for dimensionless, ``""`` for nested
        parameter sets and static options.
    doc
        One-line description.
    gt, ge, lt, le
        Element-wise bounds (strictly greater, greater-or-equal, ...).
    plausible
        Plausible range ``(lo, hi)`` (passenger car to heavy truck); default: the unit's range in
        :data:`PLAUSIBLE_BY_UNIT`.  Values outside it are refused except inside
        :func:`allow_out_of_range`.
    static
        Store the value as pytree metadata (strings, flags, sizes) instead of a leaf.
    empty_ok
        The field may hold an empty array (a list of things that may have no entry, e.g. the
        attachment points of a vehicle without attached sub-systems); otherwise refused.
    """
    bounds = {k: v for k, v in {"gt": gt, "ge": ge, "lt": lt, "le": le}.items() if v is not None}
    meta: dict[str, Any] = {
        "unit": unit,
        "doc": doc,
        "bounds": bounds,
        "static": static,
        "empty_ok": empty_ok,
    }
    if plausible is not None:
        lo, hi = plausible
        if not lo < hi:
            raise TypeError(f"param: plausible range ({lo}, {hi}) must have lo < hi")
        meta["plausible"] = (float(lo), float(hi))
    return dataclasses.field(metadata=meta)


def _is_tracer(value: Any) -> bool:
    return any(isinstance(leaf, jax.core.Tracer) for leaf in jax.tree_util.tree_leaves(value))


def _fmt(value: Any) -> str:
    arr = np.asarray(value)
    if arr.ndim == 0:
        return f"{float(arr):.6g}"
    return f"array{arr.shape}"


def _index_text(idx: tuple[int, ...]) -> str:
    return f"[{', '.join(str(i) for i in idx)}]" if idx else ""


def at(value: Any, idx: tuple[int, ...], shape: tuple[int, ...] | None = None) -> float:
    """Element ``idx`` of ``value`` broadcast to ``shape`` (for messages of batched checks)."""
    arr = np.asarray(value, dtype=np.float64)
    if arr.ndim == 0 or not idx:
        return float(arr.flat[0]) if arr.size else float("nan")
    try:
        return float(np.broadcast_to(arr, shape if shape is not None else arr.shape)[idx])
    except (ValueError, IndexError):
        return float(arr.flat[0])


def _first_bad(ok: np.ndarray) -> tuple[int, ...]:
    if ok.ndim == 0:
        return ()
    return tuple(int(i) for i in np.argwhere(~ok)[0])


class ParamsBase:
    """Common methods of every ``@parameters`` class (added by the decorator)."""

    def replace(self: T, **changes: Any) -> T:
        """Return a copy with some fields changed; the copy is validated again.

        Keys may be dotted paths into nested parameter sets, e.g.
        ``p.replace(**{"tire1.cz_N": 2.1e5, "m": 1500.0})``; changes to one nested set are
        applied together (its cross-field rules see all of them).
        """
        return _replace(self, changes)

    def to_dict(self) -> dict[str, Any]:
        """Plain-Python view (floats, lists, nested dicts), e.g. for YAML files.

        A nested parameter set in a field whose declared type is not exactly its class (a
        polymorphic field such as a road surface typed ``Any`` or a base class) carries
        ``type: ClassName``, so that :func:`vehdyn.io.config.params_from_mapping` rebuilds the
        same set from the mapping.
        """
        out: dict[str, Any] = {}
        hints = _field_hints(type(self))
        for f in dataclasses.fields(self):  # type: ignore[arg-type]
            v = getattr(self, f.name)
            if is_parameters(v):
                sub = v.to_dict()
                if hints.get(f.name) is not type(v):
                    sub = {"type": type(v).__name__, **sub}
                out[f.name] = sub
            elif isinstance(v, np.ndarray | jax.Array):
                arr = np.asarray(v)
                out[f.name] = arr.item() if arr.ndim == 0 else arr.tolist()
            else:
                out[f.name] = v
        return out

    def _fail(self, name: str, expected: str, value: Any = None) -> None:
        """Raise the one-line :class:`ParameterError` for field ``name``."""
        if value is None:
            value = getattr(self, name)
        unit = _unit_of(type(self), name)
        raise ParameterError(
            f"{type(self).__name__}.{name} = {_fmt(value)} [{unit}]: expected {expected}"
        )

    def _require(
        self,
        name: str,
        ok: Any,
        expected: str | Callable[..., str],
        value: Any = None,
    ) -> None:
        """Element-wise cross-field check: raise for the first element where ``ok`` is False.

        ``ok`` is a boolean array (broadcast over batched fields); ``expected`` is the text after
        "expected", or a function of the failing index (to quote the other fields' values there).
        The message names the index of a batched field: ``TMeasyParams.cz_2N[1] = ...``.
        """
        okarr = np.asarray(ok, dtype=bool)
        if bool(np.all(okarr)):
            return
        idx = _first_bad(okarr)
        text = expected(idx) if callable(expected) else expected
        val = getattr(self, name) if value is None else value
        unit = _unit_of(type(self), name)
        raise ParameterError(
            f"{type(self).__name__}.{name}{_index_text(idx)} = "
            f"{at(val, idx, okarr.shape):.6g} [{unit}]: expected {text}"
        )

    def _validate(self) -> None:
        """Cross-field checks; override in subclasses (element-wise, see :meth:`_require`)."""


def _unit_of(cls: type, name: str) -> str:
    for f in dataclasses.fields(cls):
        if f.name == name:
            return f.metadata.get("unit", "?")
    return "?"


def _convert(cls_name: str, f: dataclasses.Field, value: Any) -> Any:
    meta = f.metadata
    if meta.get("static"):
        if f.type in (bool, "bool") and not isinstance(value, bool | np.bool_):
            raise ParameterError(
                f"{cls_name}.{f.name} = {_short_repr(value)}: expected true or false"
            )
        return value
    if is_parameters(value) or _is_tracer(value) or isinstance(value, jax.Array):
        return value
    if isinstance(value, Callable):  # type: ignore[arg-type]
        raise ParameterError(
            f"{cls_name}.{f.name} = {value!r}: expected a number or array, got a callable"
        )
    unit = meta.get("unit", "?")
    bad = _not_a_number(value)
    if bad is not None:
        raise ParameterError(
            f"{cls_name}.{f.name} = {_short_repr(value)} [{unit}]: expected a number or array "
            f"of numbers, got {bad}"
        )
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError, OverflowError):
        raise ParameterError(
            f"{cls_name}.{f.name} = {_short_repr(value)} [{unit}]: expected a number or array"
        ) from None
    if arr.size == 0 and not meta.get("empty_ok"):
        raise ParameterError(
            f"{cls_name}.{f.name} = {_short_repr(value)} [{unit}]: expected a number or a "
            "non-empty array"
        )
    return arr


def _short_repr(value: Any, limit: int = 60) -> str:
    text = repr(value)
    text = text.encode("unicode_escape").decode("ascii") if not text.isprintable() else text
    return text if len(text) <= limit else text[: limit - 3] + "..."


def check_choice(
    where: str,
    value: Any,
    allowed: Sequence[Any],
    *,
    error: type[VehdynError] = ParameterError,
) -> None:
    """Refuse a static option outside ``allowed`` in one line: ``"{where} = {value!r}: expected
    one of a, b"`` (``error``: the error class, :class:`ParameterError` unless the caller reads a
    file or command line).  A value matches only an allowed value of its own type (a ``str``
    subclass matches a string; ``True`` is not ``1``; a list or array is no option), so any
    value gets the message, never a comparison error."""
    if not any(
        (isinstance(value, str) and value == a) if isinstance(a, str)
        else (type(value) is type(a) and value == a)
        for a in allowed
    ):  # fmt: skip
        raise error(
            f"{where} = {_short_repr(value)}: expected one of {', '.join(map(str, allowed))}"
        )


def _not_a_number(value: Any) -> str | None:
    """Why ``value`` is not a number or a (nested) sequence of numbers, else None.

    Booleans are not numbers here (``m: true`` must not mean 1 kg), nor are strings, also numeric
    ones (``"1500"``), nor ``None``.
    """
    if value is None:
        return "None"
    if isinstance(value, bool | np.bool_):
        return "a boolean"
    if isinstance(value, str | bytes):
        return "a string"
    if isinstance(value, np.ndarray):
        if value.dtype.kind in "iuf":
            return None
        return "a boolean array" if value.dtype.kind == "b" else f"an array of dtype {value.dtype}"
    if isinstance(value, list | tuple):
        for item in value:
            why = _not_a_number(item)
            if why is not None:
                return why
        return None
    if isinstance(value, dict):
        return "a mapping"
    return None


def _check_field(cls_name: str, f: dataclasses.Field, value: Any) -> None:
    meta = f.metadata
    if meta.get("static") or is_parameters(value) or _is_tracer(value):
        return
    arr = np.asarray(value)
    unit = meta.get("unit", "?")
    if not np.all(np.isfinite(arr)):
        bad = arr[~np.isfinite(arr)].flat[0] if arr.ndim else arr
        raise ParameterError(
            f"{cls_name}.{f.name} = {_fmt(bad)} [{unit}]: expected a finite number"
        )
    for key, bound in meta.get("bounds", {}).items():
        ok = _BOUND_TEST[key](arr, bound)
        if not np.all(ok):
            bad = arr[~ok].flat[0] if arr.ndim else arr
            raise ParameterError(
                f"{cls_name}.{f.name}{_index_text(_first_bad(ok))} = {_fmt(bad)} [{unit}]: "
                f"expected {_BOUND_TEXT[key]} {bound:g}"
            )
    rng = plausible_range(f)
    if rng is not None and not out_of_range_allowed():
        lo, hi = rng
        ok = (arr >= lo) & (arr <= hi)
        if not np.all(ok):
            bad = arr[~ok].flat[0] if arr.ndim else arr
            raise ParameterError(
                f"{cls_name}.{f.name}{_index_text(_first_bad(ok))} = {_fmt(bad)} [{unit}]: "
                f"outside the plausible range [{lo:g}, {hi:g}] {unit} (passenger car to heavy "
                "truck); for research values use vehdyn.allow_out_of_range() or "
                "--allow-out-of-range"
            )


@dataclass_transform(kw_only_default=True, frozen_default=True, field_specifiers=(param,))
def parameters(cls: type[T]) -> type[T]:
    """Turn a class into a frozen, validated, JAX-registered parameter dataclass."""
    for meth in ("replace", "to_dict", "_fail", "_require", "_validate"):
        if meth not in cls.__dict__ and not any(
            meth in base.__dict__ for base in cls.__mro__[1:] if base is not object
        ):
            setattr(cls, meth, getattr(ParamsBase, meth))
    for name, value in list(cls.__dict__.items()):
        if isinstance(value, dataclasses.Field) and value.default is not dataclasses.MISSING:
            raise TypeError(f"{cls.__name__}.{name}: parameter fields may not have defaults")
    user_post_init = cls.__dict__.get("__post_init__")

    def __post_init__(self: Any) -> None:  # noqa: N807  (installed as the dataclass hook)
        name = type(self).__name__
        for f in dataclasses.fields(self):
            value = _convert(name, f, getattr(self, f.name))
            object.__setattr__(self, f.name, value)
            _check_field(name, f, value)
        if not any(_is_tracer(getattr(self, f.name)) for f in dataclasses.fields(self)):
            self._validate()
        if user_post_init is not None:
            user_post_init(self)

    cls.__post_init__ = __post_init__  # type: ignore[attr-defined]
    dc = dataclasses.dataclass(frozen=True, kw_only=True, eq=False)(cls)
    fields = dataclasses.fields(dc)  # type: ignore[arg-type]
    data_names = tuple(f.name for f in fields if not f.metadata.get("static"))
    meta_names = tuple(f.name for f in fields if f.metadata.get("static"))

    def flatten_with_keys(obj: Any) -> tuple[list[tuple[Any, Any]], tuple[Any, ...]]:
        children = [(jax.tree_util.GetAttrKey(n), getattr(obj, n)) for n in data_names]
        return children, tuple(getattr(obj, n) for n in meta_names)

    def flatten(obj: Any) -> tuple[list[Any], tuple[Any, ...]]:
        return [getattr(obj, n) for n in data_names], tuple(getattr(obj, n) for n in meta_names)

    def unflatten(aux: tuple[Any, ...], children: Sequence[Any]) -> Any:
        obj = object.__new__(dc)
        for n, v in zip(data_names, children, strict=True):
            object.__setattr__(obj, n, v)
        for n, v in zip(meta_names, aux, strict=True):
            object.__setattr__(obj, n, v)
        return obj

    jax.tree_util.register_pytree_with_keys(dc, flatten_with_keys, unflatten, flatten)  # type: ignore[arg-type]
    dc.__vehdyn_parameters__ = True  # type: ignore[attr-defined]
    _REGISTERED.append(dc)
    return dc


_REGISTERED: list[type] = []


def registered_parameter_classes() -> list[type]:
    """Every class made by :func:`parameters` so far (for ``type:`` names in YAML files)."""
    return list(_REGISTERED)


_HINTS: dict[type, dict[str, Any]] = {}


def _field_hints(cls: type) -> dict[str, Any]:
    """Resolved field annotations of a parameter class (empty where they do not resolve)."""
    if cls not in _HINTS:
        try:
            _HINTS[cls] = typing.get_type_hints(cls)
        except Exception:  # pragma: no cover - an annotation that names an unimportable type
            _HINTS[cls] = {}
    return _HINTS[cls]


def is_parameters(obj: Any) -> bool:
    """True for instances (and classes) made by :func:`parameters`."""
    return getattr(obj, "__vehdyn_parameters__", False) is True


def describe(cls: type) -> list[dict[str, Any]]:
    """Field table of a parameter class: name, unit, doc, bounds, plausible range, static."""
    rows = []
    for f in dataclasses.fields(cls):
        rows.append(
            {
                "name": f.name,
                "unit": f.metadata.get("unit", ""),
                "doc": f.metadata.get("doc", ""),
                "bounds": dict(f.metadata.get("bounds", {})),
                "plausible": plausible_range(f),
                "static": bool(f.metadata.get("static", False)),
            }
        )
    return rows


def _field_names(obj: Any) -> list[str]:
    return [f.name for f in dataclasses.fields(obj)]


def _replace(obj: Any, changes: dict[str, Any]) -> Any:
    cls_name = type(obj).__name__
    names = _field_names(obj)
    direct: dict[str, Any] = {}
    nested: dict[str, dict[str, Any]] = {}
    for key, value in changes.items():
        head, _, rest = str(key).partition(".")
        if head not in names:
            raise ParameterError(
                f"{cls_name}: no field {_short_repr(head)} (in {_short_repr(key)}); fields: "
                f"{', '.join(names)}"
            )
        if rest:
            nested.setdefault(head, {})[rest] = value
        else:
            direct[head] = value
    for head, sub in nested.items():
        if head in direct:
            raise ParameterError(
                f"{cls_name}.{head}: given both as a whole and by path ({', '.join(sub)})"
            )
        child = getattr(obj, head)
        if not is_parameters(child):
            raise ParameterError(
                f"{cls_name}.{head} is not a nested parameter set; cannot set "
                f"{', '.join(f'{head}.{k}' for k in sub)}"
            )
        try:
            direct[head] = _replace(child, sub)
        except ParameterError as exc:
            raise ParameterError(f"{cls_name}.{head}: {exc}") from None
    return dataclasses.replace(obj, **direct)


def get_path(p: Any, path: str) -> Any:
    """The value at a dotted ``path`` in a parameter set, e.g. ``get_path(p, "tire1.cz_N")``."""
    obj = p
    done: list[str] = []
    for part in path.split("."):
        if not is_parameters(obj) or part not in _field_names(obj):
            where = ".".join(done) or type(p).__name__
            fields = ", ".join(_field_names(obj)) if is_parameters(obj) else "none (not nested)"
            raise ParameterError(
                f"{type(p).__name__}: no field {_short_repr(part)} at {where} (path "
                f"{_short_repr(path)}); fields there: {fields}"
            )
        obj = getattr(obj, part)
        done.append(part)
    return obj


def replace_path(p: T, path: str, value: Any) -> T:
    """Copy of ``p`` with the field at dotted ``path`` set to ``value``, validated at every level.

    ``replace_path(car, "tire1.cz_N", 2.1e5)`` equals ``car.replace(**{"tire1.cz_N": 2.1e5})``.
    """
    return _replace(p, {path: value})


def stack_params(variants: Sequence[T]) -> T:
    """Stack validated parameter sets of one type into a batch (leading axis = variant)."""
    if len(variants) == 0:
        raise ParameterError("stack_params: expected at least one parameter set, got none")
    first_type = type(variants[0])
    for i, v in enumerate(variants):
        if type(v) is not first_type:
            raise ParameterError(
                f"stack_params: variant {i} is {type(v).__name__}, expected {first_type.__name__}"
            )
    return jax.tree_util.tree_map(lambda *xs: np.stack([np.asarray(x) for x in xs]), *variants)


def vary(base: T, **fields: Any) -> T:
    """Batch of variants of ``base``: each keyword gives one value per variant (same count).

    Keys may be dotted paths into nested sets: ``vary(car, **{"tire1.cz_N": [1.9e5, 2.1e5]})``.
    Every variant is validated as a full parameter set; the result has a leading batch axis on
    every leaf (ready for ``simulate_batch(..., batch_params=True)``).
    """
    if not fields:
        raise ParameterError("vary: expected at least one field=values keyword")
    columns: dict[str, list[Any]] = {}
    for k, v in fields.items():
        why = _not_a_number(v)
        if why is not None:
            raise ParameterError(f"vary: {k} = {_short_repr(v)}: expected numbers, got {why}")
        try:
            arr = np.asarray(v, dtype=np.float64)
        except (TypeError, ValueError):
            raise ParameterError(
                f"vary: {k} = {_short_repr(v)}: expected one value per variant"
            ) from None
        if arr.ndim == 0:
            raise ParameterError(
                f"vary: {k} = {_short_repr(v)}: expected a sequence (one value per variant)"
            )
        columns[k] = list(arr)
    sizes = {k: len(v) for k, v in columns.items()}
    if len(set(sizes.values())) != 1:
        raise ParameterError(f"vary: fields have different numbers of values {sizes}")
    n = next(iter(sizes.values()))
    if n == 0:
        raise ParameterError("vary: expected at least one variant, got none")
    variants = []
    for i in range(n):
        try:
            variants.append(_replace(base, {k: columns[k][i] for k in columns}))
        except ParameterError as exc:
            raise ParameterError(f"vary: variant {i}: {exc}") from None
    return stack_params(variants)
