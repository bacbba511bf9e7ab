"""Blocks and their interconnection (python-control's ``interconnect`` in spirit).

A :class:`Block` is a sub-system with named (possibly structured) states, inputs and outputs, a
parameter type and two pure functions of *named* arguments::

    def rhs(t, x, u, p):        # x, u: named tuples from the layouts (per-corner arrays stay arrays)
        return {"v": ..., "travel": ...}     # one derivative per state
    def output_fn(t, x, u, p):
        return {"M_B": ...}                  # one value per output

:func:`compose` connects blocks by signal name into a :class:`~vehdyn.core.model.Model` that runs
with :func:`vehdyn.simulate` like any other model.  Names inside a composition are namespaced by
block (``"abs.M_B"``); the composition's parameters are a generated ``@parameters`` class with one
field per block (``p.abs``, ``p.car``), so dotted paths reach every parameter.

Direct feed-through
    ``feedthrough`` declares which inputs each output depends on *directly* (in the same instant):
    ``None`` -- every output depends on every input (the conservative default); a tuple of input
    names -- every output depends on those; a mapping ``{output: (inputs...)}`` -- per output
    (outputs not listed depend on no input).  The composition evaluates outputs in dependency
    order, signal by signal; a cycle through feed-through dependencies is an *algebraic loop* and
    is refused with the loop spelled out.  The declaration is a contract of the block:
    :func:`check_feedthrough` verifies it with ``jax.jacfwd`` at a given point (use it in the
    block's tests).

Connections
    ``(source, destination)`` pairs of ``"block.output"`` and ``"block.input"`` names; either end
    may select one row of a structured signal by label (``"car.omega[fl]"``).  Several connections
    into the same destination are summed; the rows of a structured input that nothing feeds are
    zero.  Inputs with no connection become inputs of the composition under their dotted name,
    unless ``inputs`` names them (``inputs={"M_demand": ["abs.M_demand"]}``, one external input may
    feed several block inputs).

A composition is cached on its structure (block definitions, connections, names): building the
same composition twice returns the same model object, so it compiles once.
"""

from __future__ import annotations

import dataclasses
import functools
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from vehdyn.core.errors import VehdynError
from vehdyn.core.model import Model
from vehdyn.core.params import is_parameters, param, parameters
from vehdyn.core.prepare import prepare_blocks
from vehdyn.core.signals import Signal, SignalLayout, parse_channel

__all__ = ["Block", "Composite", "check_feedthrough", "compose", "registered_compositions"]

_REGISTRY: dict[str, Composite] = {}


def registered_compositions() -> tuple[Composite, ...]:
    """Every composition built so far (the model registry lists them with the built-in models)."""
    return tuple(_REGISTRY.values())


NamedFn = Callable[[Any, Any, Any, Any], Any]
Feedthrough = tuple[str, ...] | Mapping[str, tuple[str, ...]] | None


@dataclasses.dataclass(frozen=True)
class Block:
    """A sub-system with named states, inputs and outputs (see the module docstring).

    Blocks compare and hash by their definition (layouts, parameter type, functions), which is
    what makes a composition's cache key structural.
    """

    name: str
    states: SignalLayout
    inputs: SignalLayout
    outputs: SignalLayout
    params_type: type
    rhs: NamedFn
    output_fn: NamedFn | None = None
    feedthrough: Feedthrough = None
    description: str = ""
    vector_io: bool = False
    prepare: Callable[[Any], Any] | None = None
    """Optional derived-parameter hook (:mod:`vehdyn.core.prepare`), kept by compositions."""

    def __post_init__(self) -> None:
        if not is_parameters(self.params_type):
            raise VehdynError(
                f"Block {self.name!r}: params_type {self.params_type!r} is not a @parameters class"
            )
        if len(self.outputs) and self.output_fn is None:
            raise VehdynError(f"Block {self.name!r}: output names given but no output_fn")
        ft = self.feedthrough
        if isinstance(ft, Mapping):
            object.__setattr__(
                self, "feedthrough", tuple(sorted((k, tuple(v)) for k, v in ft.items()))
            )
        elif ft is not None:
            object.__setattr__(self, "feedthrough", tuple(ft))
        for out, ins in self._deps_items():
            if out not in self.outputs.names:
                raise VehdynError(f"Block {self.name!r}: feedthrough names unknown output {out!r}")
            for i in ins:
                if i not in self.inputs.names:
                    raise VehdynError(
                        f"Block {self.name!r}: feedthrough of {out!r} names unknown input {i!r}; "
                        f"inputs: {', '.join(self.inputs.names) or 'none'}"
                    )

    def _deps_items(self) -> list[tuple[str, tuple[str, ...]]]:
        ft: Any = self.feedthrough
        if ft is None:
            return [(o, self.inputs.names) for o in self.outputs.names]
        if ft and isinstance(ft[0], tuple):  # normalised mapping
            given = dict(ft)
            return [(o, tuple(given.get(o, ()))) for o in self.outputs.names]
        return [(o, tuple(ft)) for o in self.outputs.names]

    def output_deps(self) -> dict[str, tuple[str, ...]]:
        """Output name -> the inputs it depends on directly."""
        return dict(self._deps_items())

    # ------------------------------------------------------------------ flat evaluation
    def flat_rhs(self, t: Any, x: Any, u: Any, p: Any) -> Any:
        """``dx`` as a flat vector from flat ``x``, ``u``."""
        if self.vector_io:
            return self.rhs(t, x, u, p)
        dx = self.rhs(t, self.states.unpack(x), self.inputs.unpack(u), p)
        return self.states.pack(dx)

    def flat_outputs(self, t: Any, x: Any, u: Any, p: Any) -> Any:
        """Outputs as a flat vector (empty if the block has none)."""
        if self.output_fn is None or not len(self.outputs):
            return jnp.zeros((0,))
        if self.vector_io:
            return self.outputs.pack(self.output_fn(t, x, u, p))
        y = self.output_fn(t, self.states.unpack(x), self.inputs.unpack(u), p)
        return self.outputs.pack(y)

    @classmethod
    def from_model(cls, model: Model, *, feedthrough: Feedthrough = None) -> Block:
        """An existing :class:`~vehdyn.Model` (flat ``rhs``/``outputs``) as a block."""
        if isinstance(model, Composite):
            return model.as_block()
        return _from_model(model, feedthrough)

    def as_model(self, name: str | None = None) -> Model:
        """The block alone as a model (its own names, no namespacing)."""
        return _block_model(self, name or self.name)


@functools.cache
def _from_model(model: Model, feedthrough: Feedthrough) -> Block:
    def outputs(t: Any, x: Any, u: Any, p: Any) -> Any:
        return model.output_fn(t, x, u, p) if model.output_fn is not None else {}

    return Block(
        name=model.name,
        states=model.states,
        inputs=model.inputs,
        outputs=model.output_layout,
        params_type=model.params_type,
        rhs=model.rhs,
        output_fn=outputs if len(model.output_layout) else None,
        feedthrough=feedthrough,
        description=model.description,
        vector_io=True,
        prepare=model.prepare,
    )


@functools.cache
def _block_model(block: Block, name: str) -> Model:
    return Model(
        name=name,
        states=block.states,
        inputs=block.inputs,
        output_layout=block.outputs,
        params_type=block.params_type,
        rhs=block.flat_rhs,
        output_fn=(
            lambda t, x, u, p: block.outputs.unpack(block.flat_outputs(t, x, u, p))._asdict()
        )
        if len(block.outputs)
        else None,
        description=block.description,
        prepare=block.prepare,
    )


def check_feedthrough(block: Block, t: Any, x: Any, u: Any, p: Any, *, tol: float = 0.0) -> None:
    """Raise if an output depends on an input its ``feedthrough`` declaration leaves out.

    Evaluates ``d outputs / d inputs`` with ``jax.jacfwd`` at the flat point ``(t, x, u)``; an
    entry larger than ``tol`` outside the declared dependencies is reported by name.
    """
    x = jnp.asarray(x, dtype=jnp.float64)
    u = jnp.asarray(u, dtype=jnp.float64)
    if not len(block.outputs) or not len(block.inputs):
        return
    jac = np.asarray(jax.jacfwd(lambda uu: block.flat_outputs(t, x, uu, p))(u))
    deps = block.output_deps()
    for o in block.outputs.names:
        rows = jac[block.outputs.slice(o)]
        for i in block.inputs.names:
            if i in deps[o]:
                continue
            if np.max(np.abs(rows[:, block.inputs.slice(i)]), initial=0.0) > tol:
                raise VehdynError(
                    f"Block {block.name!r}: output {o!r} depends on input {i!r}, which its "
                    "feedthrough declaration leaves out"
                )


# ---------------------------------------------------------------------------------- compose
@dataclasses.dataclass(frozen=True)
class _End:
    """One end of a connection: a block's signal, optionally one row by label."""

    block: str
    signal: str
    rows: tuple[int, ...] | None  # flat entries within the signal, None = all
    shape: tuple[int, ...]
    unit: str


def _parse_end(
    text: str, blocks: Mapping[str, Block], kind: str, own: Callable[[Block], SignalLayout]
) -> _End:
    base, labels = parse_channel(text)
    head, dot, rest = base.partition(".")
    if dot and head in blocks:  # "car.vehicle.x": signal "vehicle.x" of a nested composition
        bname, sname = head, rest
    else:
        bname, dot, sname = base.rpartition(".")
    if not dot or bname not in blocks:
        raise VehdynError(
            f"connection {kind} {text!r}: expected 'block.signal' with a block among "
            f"{', '.join(blocks)}"
        )
    layout = own(blocks[bname])
    if sname not in layout.names:
        what = "output" if kind == "source" else "input"
        raise VehdynError(
            f"connection {kind} {text!r}: block {bname!r} has no {what} {sname!r}; its {what}s: "
            f"{', '.join(layout.names) or 'none'}"
        )
    sig = layout.signal(sname)
    if not labels:
        return _End(bname, sname, None, sig.shape, sig.unit)
    idx = sig.label_index(labels)
    sub = np.arange(sig.size).reshape(sig.shape)[idx]
    return _End(bname, sname, tuple(int(i) for i in np.ravel(sub)), tuple(np.shape(sub)), sig.unit)


def _prefixed(layout: SignalLayout, prefix: str) -> list[Signal]:
    return [dataclasses.replace(s, name=f"{prefix}.{s.name}") for s in layout.signals]


class Composite(Model):
    """A model composed of blocks (made by :func:`compose`)."""

    blocks: Mapping[str, Block]

    def join_states(self, parts: Mapping[str, Any]) -> Any:
        """Flat state vector from one entry per block (vector or mapping of its state names)."""
        missing = [b for b, blk in self.blocks.items() if len(blk.states) and b not in parts]
        extra = [b for b in parts if b not in self.blocks]
        if missing or extra:
            raise VehdynError(
                f"{self.name}.join_states: missing blocks {missing or 'none'}, unknown "
                f"{extra or 'none'}"
            )
        vecs = []
        for b, blk in self.blocks.items():
            if not len(blk.states):
                continue
            part = parts[b]
            v = blk.states.pack(part) if isinstance(part, Mapping) else jnp.asarray(part, float)
            if v.shape[-1] != len(blk.states):
                raise VehdynError(
                    f"{self.name}.join_states: block {b!r} has {len(blk.states)} state entries, "
                    f"got {v.shape[-1]}"
                )
            vecs.append(v)
        return np.asarray(jnp.concatenate(vecs, axis=-1)) if vecs else np.zeros((0,))

    def split_states(self, x: Any) -> dict[str, Any]:
        """Per-block flat state vectors of a composition state ``x`` (leading axes kept)."""
        out = {}
        for b in self.blocks:
            sl = self._state_slices[b]  # type: ignore[attr-defined]
            out[b] = x[..., sl]
        return out

    def as_block(self) -> Block:
        """This composition as a block of a larger one (its namespaced names, flat functions)."""
        return _from_model(self, self._feedthrough_decl)  # type: ignore[attr-defined]


def compose(
    name: str,
    *,
    blocks: Mapping[str, Block | Model],
    connections: Sequence[tuple[str, str]] = (),
    inputs: Mapping[str, Sequence[str]] | None = None,
    description: str = "",
) -> Composite:
    """Connect ``blocks`` into one model (see the module docstring).

    Parameters
    ----------
    name
        Name of the composition (model registry, messages).
    blocks
        Block name (a Python identifier) -> :class:`Block` (or a :class:`~vehdyn.Model`).
    connections
        ``(source, destination)`` pairs, ``"block.output[label]"`` -> ``"block.input[label]"``.
    inputs
        External input name -> the block inputs it feeds.
    description
        One line for ``vehdyn list``.
    """
    blk = {b: (Block.from_model(m) if isinstance(m, Model) else m) for b, m in blocks.items()}
    for b, v in blk.items():
        if not isinstance(v, Block):
            raise VehdynError(f"compose {name!r}: block {b!r} is {type(v).__name__}, not a Block")
        if not b.isidentifier():
            raise VehdynError(f"compose {name!r}: block name {b!r} is not a Python identifier")
    key_inputs = tuple(sorted((k, tuple(v)) for k, v in (inputs or {}).items()))
    conns = tuple((str(c[0]), str(c[1])) if len(c) == 2 else tuple(c) for c in connections)
    model = _compose(name, tuple(blk.items()), conns, key_inputs, description)  # type: ignore[arg-type]
    other = _REGISTRY.get(name)
    if other is not None and other is not model:
        raise VehdynError(
            f"compose: a different composition is already named {name!r}; choose another name"
        )
    _REGISTRY[name] = model
    return model


@functools.lru_cache(maxsize=256)
def _compose(
    name: str,
    blocks_t: tuple[tuple[str, Block], ...],
    connections: tuple[tuple[str, str], ...],
    inputs_t: tuple[tuple[str, tuple[str, ...]], ...],
    description: str,
) -> Composite:
    blocks = dict(blocks_t)

    # ---- connections
    feeds: dict[tuple[str, str], list[tuple[_End, _End]]] = {}
    for conn in connections:
        if len(conn) != 2:
            raise VehdynError(
                f"compose {name!r}: connection {conn!r}: expected (source, destination)"
            )
        src = _parse_end(conn[0], blocks, "source", lambda b: b.outputs)
        dst = _parse_end(conn[1], blocks, "destination", lambda b: b.inputs)
        if src.shape != dst.shape:
            raise VehdynError(
                f"compose {name!r}: {conn[0]!r} has shape {src.shape}, {conn[1]!r} has shape "
                f"{dst.shape}"
            )
        if src.unit != dst.unit:
            raise VehdynError(
                f"compose {name!r}: {conn[0]!r} is in [{src.unit}], {conn[1]!r} in [{dst.unit}]"
            )
        feeds.setdefault((dst.block, dst.signal), []).append((src, dst))

    # ---- external inputs
    ext_signals: list[Signal] = []
    ext_feeds: dict[tuple[str, str], str] = {}
    named = dict(inputs_t)
    for ext, targets in named.items():
        if not all(p.isidentifier() for p in ext.split(".")):
            raise VehdynError(f"compose {name!r}: input name {ext!r} is not an identifier")
        sig0: Signal | None = None
        for target in targets:
            end = _parse_end(target, blocks, "destination", lambda b: b.inputs)
            if end.rows is not None:
                raise VehdynError(
                    f"compose {name!r}: input {ext!r} -> {target!r}: rows not allowed"
                )
            if (end.block, end.signal) in feeds:
                raise VehdynError(
                    f"compose {name!r}: {target!r} is connected and also input {ext!r}"
                )
            sig = blocks[end.block].inputs.signal(end.signal)
            if sig0 is not None and (sig.shape, sig.unit) != (sig0.shape, sig0.unit):
                raise VehdynError(
                    f"compose {name!r}: input {ext!r} feeds {target!r} [{sig.unit}] {sig.shape} "
                    f"and a signal [{sig0.unit}] {sig0.shape}"
                )
            sig0 = sig0 or sig
            ext_feeds[(end.block, end.signal)] = ext
        if sig0 is None:
            raise VehdynError(f"compose {name!r}: input {ext!r} feeds nothing")
        ext_signals.append(dataclasses.replace(sig0, name=ext))
    for b, bl in blocks.items():
        for s in bl.inputs.signals:
            if (b, s.name) not in feeds and (b, s.name) not in ext_feeds:
                ext_feeds[(b, s.name)] = f"{b}.{s.name}"
                ext_signals.append(dataclasses.replace(s, name=f"{b}.{s.name}"))

    states = SignalLayout(
        tuple(s for b, bl in blocks.items() for s in _prefixed(bl.states, b)),
        _typename(name, "States"),
    )
    outputs = SignalLayout(
        tuple(s for b, bl in blocks.items() for s in _prefixed(bl.outputs, b)),
        _typename(name, "Outputs"),
    )
    ext_layout = SignalLayout(tuple(ext_signals), _typename(name, "Inputs"))

    # ---- evaluation schedule (signal-level dependencies)
    deps = {b: bl.output_deps() for b, bl in blocks.items()}

    def sources_of(b: str, i: str) -> list[str]:
        """Output signals (``block.out``) that input ``b.i`` reads."""
        return [f"{s.block}.{s.signal}" for s, _ in feeds.get((b, i), [])]

    known: set[str] = set()
    schedule: list[tuple[str, tuple[str, ...]]] = []
    pending = {b: list(bl.outputs.names) for b, bl in blocks.items()}

    def ready(b: str, o: str) -> bool:
        return all(all(src in known for src in sources_of(b, i)) for i in deps[b][o])

    while any(pending.values()):
        progress = False
        for b in blocks:  # whole blocks first (one output evaluation per block)
            if pending[b] and all(ready(b, o) for o in pending[b]):
                schedule.append((b, tuple(pending[b])))
                known.update(f"{b}.{o}" for o in pending[b])
                pending[b] = []
                progress = True
        if progress:
            continue
        # partial evaluation of a block breaks the deadlock: the block with the fewest states
        # first (a small sub-system, e.g. a seat's state-only rail force, rather than the
        # vehicle, whose outputs then come in one evaluation)
        for b in sorted(blocks, key=lambda name: len(blocks[name].states)):
            now = [o for o in pending[b] if ready(b, o)]
            if now:
                schedule.append((b, tuple(now)))
                known.update(f"{b}.{o}" for o in now)
                pending[b] = [o for o in pending[b] if o not in now]
                progress = True
                break
        if not progress:
            raise VehdynError(
                f"compose {name!r}: algebraic loop: {_find_loop(blocks, deps, feeds, pending)}"
            )

    # ---- slices
    state_sl, off = {}, 0
    for b, bl in blocks.items():
        state_sl[b] = slice(off, off + len(bl.states))
        off += len(bl.states)

    # external input rows per block input
    def block_input(b: str, u_ext: Any, y: Mapping[str, Any]) -> Any:
        bl = blocks[b]
        parts = []
        for s in bl.inputs.signals:
            key = (b, s.name)
            if key in ext_feeds and key not in feeds:
                parts.append(u_ext[..., ext_layout.slice(ext_feeds[key])])
                continue
            val = jnp.zeros((s.size,))
            for src, dst in feeds.get(key, []):
                yv = y.get(f"{src.block}.{src.signal}")
                if yv is None:  # not evaluated yet: not a direct dependency (by declaration)
                    continue
                val = _put(val, dst.rows, _take(yv, src.rows))
            parts.append(val)
        return jnp.concatenate(parts) if parts else jnp.zeros((0,))

    def evaluate(t: Any, x: Any, u: Any, p: Any) -> tuple[dict[str, Any], dict[str, Any]]:
        y: dict[str, Any] = {}
        for b, outs in schedule:
            bl = blocks[b]
            yb = bl.flat_outputs(t, x[state_sl[b]], block_input(b, u, y), getattr(p, b))
            for o in outs:
                y[f"{b}.{o}"] = yb[bl.outputs.slice(o)]
        uin = {b: block_input(b, u, y) for b in blocks}
        return y, uin

    def rhs(t: Any, x: Any, u: Any, p: Any) -> Any:
        _y, uin = evaluate(t, x, u, p)
        parts = [
            blocks[b].flat_rhs(t, x[state_sl[b]], uin[b], getattr(p, b))
            for b in blocks
            if len(blocks[b].states)
        ]
        return jnp.concatenate(parts) if parts else jnp.zeros((0,))

    def output_fn(t: Any, x: Any, u: Any, p: Any) -> dict[str, Any]:
        y, _ = evaluate(t, x, u, p)
        return {s.name: y[s.name].reshape(s.shape) for s in outputs.signals}

    params_type = _params_class(name, blocks_t)

    # feed-through of the whole composition: output -> external inputs it reaches
    ext_of: dict[str, set[str]] = {}

    def reach(b: str, o: str) -> set[str]:
        key = f"{b}.{o}"
        if key in ext_of:
            return ext_of[key]
        acc: set[str] = set()
        for i in deps[b][o]:
            if (b, i) in ext_feeds and (b, i) not in feeds:
                acc.add(ext_feeds[(b, i)])
            for src, _ in feeds.get((b, i), []):
                acc |= reach(src.block, src.signal)
        ext_of[key] = acc
        return acc

    ft_decl = {
        f"{b}.{o}": tuple(sorted(reach(b, o))) for b, bl in blocks.items() for o in bl.outputs.names
    }

    model = Composite(
        name=name,
        states=states,
        inputs=ext_layout,
        output_layout=outputs,
        params_type=params_type,
        rhs=rhs,
        output_fn=output_fn if len(outputs) else None,
        description=description or f"composition of {', '.join(blocks)}",
        prepare=prepare_blocks(blocks),
    )
    object.__setattr__(model, "blocks", dict(blocks))
    object.__setattr__(model, "_state_slices", state_sl)
    object.__setattr__(model, "_feedthrough_decl", tuple(sorted(ft_decl.items())))
    object.__setattr__(model, "schedule", tuple(schedule))
    return model


def _take(vec: Any, rows: tuple[int, ...] | None) -> Any:
    if rows is None:
        return vec
    r0 = rows[0]
    if rows == tuple(range(r0, r0 + len(rows))):  # a row of a C-ordered signal is contiguous
        return vec[r0 : r0 + len(rows)]
    return vec[jnp.asarray(rows)]


def _put(val: Any, rows: tuple[int, ...] | None, part: Any) -> Any:
    if rows is None:
        return val + part
    r0 = rows[0]
    if rows == tuple(range(r0, r0 + len(rows))):
        return val.at[r0 : r0 + len(rows)].add(part)
    return val.at[jnp.asarray(rows)].add(part)


def _find_loop(
    blocks: Mapping[str, Block],
    deps: Mapping[str, Mapping[str, tuple[str, ...]]],
    feeds: Mapping[tuple[str, str], list[tuple[_End, _End]]],
    pending: Mapping[str, list[str]],
) -> str:
    """Spell out one cycle among the outputs that could not be evaluated."""
    graph: dict[str, list[tuple[str, str]]] = {}
    for b, outs in pending.items():
        for o in outs:
            nxt = []
            for i in deps[b][o]:
                for src, _ in feeds.get((b, i), []):
                    nxt.append((f"{src.block}.{src.signal}", f"{b}.{i}"))
            graph[f"{b}.{o}"] = nxt
    node = next(iter(graph))
    order: list[str] = []
    via: dict[str, str] = {}
    while node not in order:
        order.append(node)
        succ, inp = next(s for s in graph[node] if s[0] in graph)
        via[node] = inp
        node = succ
    cyc = order[order.index(node) :]
    steps = [f"{o} depends on {via[o]}, fed by" for o in cyc]
    return " ".join(steps) + f" {cyc[0]}"


def _typename(name: str, suffix: str) -> str:
    base = "".join(part.capitalize() for part in name.replace(".", "_").split("_") if part)
    ident = base if base.isidentifier() else "Composite"
    return ident + suffix


@functools.lru_cache(maxsize=256)
def _params_class(name: str, blocks_t: tuple[tuple[str, Block], ...]) -> type:
    cls_name = _typename(name, "Params")
    ns: dict[str, Any] = {
        "__annotations__": {b: bl.params_type for b, bl in blocks_t},
        "__module__": __name__,
        "__qualname__": cls_name,
        "__doc__": f"Parameters of the composition {name!r}, one field per block.",
    }
    for b, bl in blocks_t:
        ns[b] = param("", f"block {b!r} ({bl.params_type.__name__})")
    types = dict(blocks_t)

    def _validate(self: Any) -> None:
        for b, bl in types.items():
            v = getattr(self, b)
            if not isinstance(v, bl.params_type):
                raise VehdynError(
                    f"{cls_name}.{b}: expected {bl.params_type.__name__}, got {type(v).__name__}"
                )

    ns["_validate"] = _validate
    return parameters(type(cls_name, (), ns))
