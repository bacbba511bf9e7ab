"""Named signals: states, inputs and outputs with units.

Physics code never indexes a state vector by a bare integer; it unpacks it into a named tuple::

    s = MODEL.states.unpack(x)          # s.v_y, s.yaw_rate, ...
    dx = MODEL.states.pack(v_y=..., yaw_rate=...)
"""

from __future__ import annotations

import collections
import dataclasses
import keyword
from collections.abc import Iterable, Mapping
from typing import Any

import jax.numpy as jnp

from vehdyn.core.errors import VehdynError

__all__ = ["Signal", "SignalLayout"]


@dataclasses.dataclass(frozen=True)
class Signal:
    """One named channel.

    Parameters
    ----------
    name
        Python identifier, unique within a model.
    unit
        SI unit, e.g. ``"m/s"``; ``"-"`` for dimensionless.
    doc
        One-line description.
    """

    name: str
    unit: str
    doc: str = ""

    def __post_init__(self) -> None:
        if not self.name.isidentifier() or keyword.iskeyword(self.name):
            raise VehdynError(f"Signal.name = {self.name!r}: expected a Python identifier")


@dataclasses.dataclass(frozen=True)
class SignalLayout:
    """Ordered set of signals; maps between vectors and named tuples."""

    signals: tuple[Signal, ...]
    typename: str = "Signals"

    def __post_init__(self) -> None:
        sigs = tuple(s if isinstance(s, Signal) else Signal(*s) for s in self.signals)
        object.__setattr__(self, "signals", sigs)
        names = [s.name for s in sigs]
        dup = {n for n in names if names.count(n) > 1}
        if dup:
            raise VehdynError(f"SignalLayout {self.typename}: duplicate names {sorted(dup)}")
        object.__setattr__(self, "_tuple", collections.namedtuple(self.typename, names))
        object.__setattr__(self, "_index", {n: i for i, n in enumerate(names)})

    @classmethod
    def of(
        cls, typename: str, *signals: Signal | tuple[str, str] | tuple[str, str, str]
    ) -> SignalLayout:
        """Build a layout from ``Signal`` objects or ``(name, unit[, doc])`` tuples."""
        return cls(tuple(s if isinstance(s, Signal) else Signal(*s) for s in signals), typename)

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(s.name for s in self.signals)

    @property
    def units(self) -> tuple[str, ...]:
        return tuple(s.unit for s in self.signals)

    def __len__(self) -> int:
        return len(self.signals)

    def __iter__(self) -> Iterable[Signal]:  # type: ignore[override]
        return iter(self.signals)

    def index(self, name: str) -> int:
        """Position of ``name``; a clear error lists the known names."""
        try:
            return self._index[name]  # type: ignore[attr-defined]
        except KeyError:
            raise VehdynError(
                f"{self.typename}: unknown signal {name!r}; known: {', '.join(self.names)}"
            ) from None

    def unpack(self, vec: Any) -> Any:
        """Split the last axis of ``vec`` into a named tuple of arrays."""
        if vec.shape[-1] != len(self):
            raise VehdynError(
                f"{self.typename}: vector has {vec.shape[-1]} entries, expected {len(self)} "
                f"({', '.join(self.names)})"
            )
        return self._tuple(*(vec[..., i] for i in range(len(self))))  # type: ignore[attr-defined]

    def pack(self, values: Mapping[str, Any] | Any = None, /, **kwargs: Any) -> Any:
        """Stack named values (mapping, named tuple or keywords) into a vector, in layout order."""
        if values is not None and hasattr(values, "_asdict"):
            values = values._asdict()
        data = dict(values or {}, **kwargs)
        missing = [n for n in self.names if n not in data]
        extra = [n for n in data if n not in self._index]  # type: ignore[attr-defined]
        if missing or extra:
            raise VehdynError(
                f"{self.typename}: missing {missing or 'none'}, unknown {extra or 'none'}; "
                f"expected exactly {', '.join(self.names)}"
            )
        if not self.names:
            return jnp.zeros((0,))
        return jnp.stack([jnp.asarray(data[n], dtype=jnp.float64) for n in self.names], axis=-1)

    def zeros(self) -> Any:
        return jnp.zeros((len(self),))

    def describe(self) -> list[tuple[str, str, str]]:
        return [(s.name, s.unit, s.doc) for s in self.signals]
