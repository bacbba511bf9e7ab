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
  happens where the user constructs or replaces a parameter set.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Sequence
from typing import Any, TypeVar, dataclass_transform

import jax
import numpy as np

from vehdyn.core.errors import ParameterError

__all__ = [
    "ParamsBase",
    "describe",
    "is_parameters",
    "param",
    "parameters",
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


def param(
    unit: str,
    doc: str = "",
    *,
    gt: float | None = None,
    ge: float | None = None,
    lt: float | None = None,
    le: float | None = None,
    static: bool = False,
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
    static
        Store the value as pytree metadata (strings, flags, sizes) instead of a leaf.
    """
    bounds = {k: v for k, v in {"gt": gt, "ge": ge, "lt": lt, "le": le}.items() if v is not None}
    return dataclasses.field(
        metadata={"unit": unit, "doc": doc, "bounds": bounds, "static": static},
    )


def _is_tracer(value: Any) -> bool:
    return any(isinstance(leaf, jax.core.Tracer) for leaf in jax.tree_util.tree_leaves(value))


def _fmt(value: Any) -> str:
    arr = np.asarray(value)
    if arr.ndim == 0:
        return f"{float(arr):.6g}"
    return f"array{arr.shape}"


class ParamsBase:
    """Common methods of every ``@parameters`` class (added by the decorator)."""

    def replace(self: T, **changes: Any) -> T:
        """Return a copy with some fields changed; the copy is validated again."""
        return dataclasses.replace(self, **changes)  # type: ignore[type-var]

    def to_dict(self) -> dict[str, Any]:
        """Plain-Python view (floats, lists, nested dicts), e.g. for YAML files."""
        out: dict[str, Any] = {}
        for f in dataclasses.fields(self):  # type: ignore[arg-type]
            v = getattr(self, f.name)
            if is_parameters(v):
                out[f.name] = v.to_dict()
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

    def _validate(self) -> None:
        """Cross-field checks; override in subclasses."""


def _unit_of(cls: type, name: str) -> str:
    for f in dataclasses.fields(cls):
        if f.name == name:
            return f.metadata.get("unit", "?")
    return "?"


def _convert(cls_name: str, f: dataclasses.Field, value: Any) -> Any:
    meta = f.metadata
    if meta.get("static"):
        return value
    if is_parameters(value) or _is_tracer(value) or isinstance(value, jax.Array):
        return value
    if isinstance(value, Callable):  # type: ignore[arg-type]
        raise ParameterError(
            f"{cls_name}.{f.name} = {value!r}: expected a number or array, got a callable"
        )
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise ParameterError(
            f"{cls_name}.{f.name} = {value!r} [{meta.get('unit', '?')}]: expected a number or array"
        ) from None
    return arr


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
                f"{cls_name}.{f.name} = {_fmt(bad)} [{unit}]: expected {_BOUND_TEXT[key]} {bound:g}"
            )


@dataclass_transform(kw_only_default=True, frozen_default=True, field_specifiers=(param,))
def parameters(cls: type[T]) -> type[T]:
    """Turn a class into a frozen, validated, JAX-registered parameter dataclass."""
    for meth in ("replace", "to_dict", "_fail", "_validate"):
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
    return dc


def is_parameters(obj: Any) -> bool:
    """True for instances (and classes) made by :func:`parameters`."""
    return getattr(obj, "__vehdyn_parameters__", False) is True


def describe(cls: type) -> list[dict[str, Any]]:
    """Field table of a parameter class: name, unit, doc, bounds, static."""
    rows = []
    for f in dataclasses.fields(cls):
        rows.append(
            {
                "name": f.name,
                "unit": f.metadata.get("unit", ""),
                "doc": f.metadata.get("doc", ""),
                "bounds": dict(f.metadata.get("bounds", {})),
                "static": bool(f.metadata.get("static", False)),
            }
        )
    return rows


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

    Every variant is validated as a full parameter set; the result has a leading batch axis on
    every leaf (ready for ``simulate_batch(..., batch_params=True)``).
    """
    if not fields:
        raise ParameterError("vary: expected at least one field=values keyword")
    columns = {k: list(np.asarray(v, dtype=np.float64)) for k, v in fields.items()}
    sizes = {k: len(v) for k, v in columns.items()}
    if len(set(sizes.values())) != 1:
        raise ParameterError(f"vary: fields have different numbers of values {sizes}")
    n = next(iter(sizes.values()))
    return stack_params(
        [base.replace(**{k: columns[k][i] for k in columns}) for i in range(n)]  # type: ignore[attr-defined]
    )
