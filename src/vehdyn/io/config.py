"""YAML parameter and scenario files, validated by pydantic.

Parameter file (also the format of the built-in presets in ``vehdyn/data/presets/<group>/``)::

    type: SingleTrackLagParams     # the parameter class (checked)
    provenance: where the numbers come from
    params:
      m: 1500.0                   # SI units, as documented by the class's fields
      ...

Rules: a strict ``yaml.SafeLoader`` only (:func:`load_yaml`: UTF-8 text, duplicate keys refused,
integers only in decimal notation -- ``0x5DC``, ``0o17``, ``1_500`` and ``1:30`` are refused --,
aliases limited to :data:`MAX_YAML_NODES` expanded nodes); every field of the class is required;
unknown keys are rejected with the list of allowed ones; booleans and strings are not numbers;
a field annotated ``float`` holds one number (lists only where the class declares an array);
errors name the file, the field path, the value and the constraint, on one line.  Nested
parameter classes are nested mappings.
"""

from __future__ import annotations

import contextlib
import dataclasses
import re
import types
import typing
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import yaml

from vehdyn.core.errors import ConfigError, ParameterError
from vehdyn.core.params import is_parameters
from vehdyn.io.catalog import list_presets, presets_root
from vehdyn.io.paths import printable, read_text

__all__ = [
    "MAX_YAML_NODES",
    "check_preset_name",
    "deep_merge",
    "list_presets",
    "load_params",
    "load_preset",
    "load_yaml",
    "params_from_mapping",
    "parse_yaml",
    "preset_mapping",
    "preset_path",
]


#: Most YAML nodes a file may expand to (aliases counted at every use): 2 million, about 100 times
#: the largest built-in file; a 1 kB "billion laughs" file expands to 9^9 and is refused.
MAX_YAML_NODES = 2_000_000


class _StrictLoader(yaml.SafeLoader):
    """SafeLoader that refuses duplicate keys and non-decimal integers, and bounds aliases."""


def _construct_mapping(loader: _StrictLoader, node: yaml.MappingNode, deep: bool = False) -> Any:
    # duplicates among the keys written in this mapping; keys merged in with ``<<: *anchor`` may
    # be overridden by an explicit key (the YAML merge-key rule), so they are checked before the
    # merge is flattened in
    seen: dict[Any, Any] = {}
    own = [(k, v) for k, v in node.value if k.tag != "tag:yaml.org,2002:merge"]
    for key_node, _ in own:
        key = loader.construct_object(key_node, deep=deep)
        try:
            hash(key)
        except TypeError:
            raise yaml.constructor.ConstructorError(
                None, None, "a mapping key must be a plain value", key_node.start_mark
            ) from None
        if key in seen:
            raise yaml.constructor.ConstructorError(
                None,
                None,
                f"duplicate key {printable(repr(key), 60)} (first at line {seen[key].line + 1})",
                key_node.start_mark,
            )
        seen[key] = key_node.start_mark
    loader.flatten_mapping(node)
    return loader.construct_mapping(node, deep=deep)


def _construct_int(loader: _StrictLoader, node: yaml.ScalarNode) -> int:
    text = str(loader.construct_scalar(node))
    body = text.lstrip("+-")
    if not body.isdigit() or (len(body) > 1 and body.startswith("0")):
        raise yaml.constructor.ConstructorError(
            None,
            None,
            f"integer {printable(text, 40)} in a non-decimal notation (write it in decimal)",
            node.start_mark,
        )
    return int(text)


# YAML 1.2 floats as well (``1e5``, ``1.5e3``: PyYAML's YAML 1.1 rules read them as strings)
_StrictLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)[eE][-+]?[0-9]+$"),
    list("-+0123456789."),
)
_StrictLoader.add_constructor("tag:yaml.org,2002:map", _construct_mapping)
_StrictLoader.add_constructor("tag:yaml.org,2002:int", _construct_int)


def _expanded_size(root: yaml.Node) -> int:
    """Number of nodes of the document with every alias expanded (cycles refused)."""
    memo: dict[int, int] = {}
    active: set[int] = set()

    def size(node: yaml.Node) -> int:
        key = id(node)
        if key in memo:
            return memo[key]
        if key in active:
            raise yaml.composer.ComposerError(
                None, None, "a recursive alias (a node containing itself)", node.start_mark
            )
        active.add(key)
        if isinstance(node, yaml.MappingNode):
            n = 1 + sum(size(k) + size(v) for k, v in node.value)
        elif isinstance(node, yaml.SequenceNode):
            n = 1 + sum(size(v) for v in node.value)
        else:
            n = 1
        active.discard(key)
        memo[key] = min(n, MAX_YAML_NODES + 1)
        return memo[key]

    return size(root)


def _yaml_error(source: str, exc: yaml.YAMLError) -> ConfigError:
    mark = getattr(exc, "problem_mark", None)
    where = f" (line {mark.line + 1}, column {mark.column + 1})" if mark else ""
    problem = getattr(exc, "problem", None) or str(exc)
    context = getattr(exc, "context", None)
    text = " ".join(f"{context or ''} {problem}".split())  # one line
    return ConfigError(f"{source}: invalid YAML{where}: {printable(text)}")


def parse_yaml(text: str, *, source: str = "<string>") -> Any:
    """Parse YAML text with the strict loader (module docstring); one-line errors."""
    try:
        loader = _StrictLoader(text)
    except yaml.YAMLError as exc:
        raise _yaml_error(source, exc) from None
    try:
        node = loader.get_single_node()
        if node is None:
            return None
        n = _expanded_size(node)
        if n > MAX_YAML_NODES:
            raise ConfigError(
                f"{source}: YAML expands to more than {MAX_YAML_NODES} nodes (aliases of "
                "aliases?); refused"
            )
        return loader.construct_document(node)
    except yaml.YAMLError as exc:
        raise _yaml_error(source, exc) from None
    except RecursionError:
        raise ConfigError(f"{source}: YAML nested too deeply") from None
    finally:
        loader.dispose()


def load_yaml(path: str | Path) -> Any:
    """Read a YAML file strictly (UTF-8, no duplicate keys, bounded aliases); one-line errors."""
    p = Path(path)
    return parse_yaml(read_text(p), source=printable(p))


_PRESET_NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]*$")
_MAX_PRESET_DEPTH = 8


def deep_merge(base: Mapping[str, Any], override: Mapping[str, Any]) -> dict[str, Any]:
    """``base`` with ``override`` merged in: mappings merge key by key, other values replace.

    A nested mapping that names another ``type`` than the base's, or a ``preset``, replaces the
    base's mapping as a whole (it is a different sub-system, not a change of one).
    """
    out = dict(base)
    for k, v in override.items():
        old = out.get(k)
        if (
            isinstance(old, Mapping)
            and isinstance(v, Mapping)
            and "preset" not in v
            and v.get("type", old.get("type")) == old.get("type")
        ):
            out[k] = deep_merge(old, v)
        else:
            out[k] = v
    return out


def check_preset_name(name: Any, *, what: str = "preset") -> str:
    """A preset is a name (``passenger_car_205_55R16``), never a path; files are given as files."""
    if not isinstance(name, str) or not _PRESET_NAME.match(name) or ".." in name:
        raise ConfigError(
            f"{what} = {printable(repr(name), 80)}: expected a preset name (letters, digits, "
            "'_', '-', '.'; no path: give a file as params_file)"
        )
    return name


def _preset_types() -> dict[tuple[str, str], tuple[str, Path]]:
    """(class name, preset name) -> (group, file) for every built-in preset."""
    global _PRESET_TYPES
    if _PRESET_TYPES is None:
        table: dict[tuple[str, str], tuple[str, Path]] = {}
        root = _presets_root()
        for group, names in list_presets().items():
            for name in names:
                path = root / group / f"{name}.yaml"
                raw = load_yaml(path)
                if isinstance(raw, Mapping) and isinstance(raw.get("type"), str):
                    table.setdefault((raw["type"], name), (group, path))
        _PRESET_TYPES = table
    return _PRESET_TYPES


_PRESET_TYPES: dict[tuple[str, str], tuple[str, Path]] | None = None


def preset_mapping(cls: type, name: str, *, where: str = "preset") -> dict[str, Any]:
    """Raw ``params`` mapping of the built-in preset ``name`` of class ``cls`` (any group)."""
    check_preset_name(name, what=where)
    hit = _preset_types().get((cls.__name__, name))
    if hit is None:
        known = sorted(n for (t, n) in _preset_types() if t == cls.__name__)
        raise ConfigError(
            f"{where} = {name!r}: no {cls.__name__} preset of that name; "
            f"known: {', '.join(known) or 'none'}"
        )
    raw = load_yaml(hit[1])
    params = raw.get("params") if isinstance(raw, Mapping) else None
    if not isinstance(params, Mapping):
        raise ConfigError(f"{hit[1]}: expected a 'params' mapping")
    return dict(params)


def _snake(name: str) -> str:
    return re.sub(r"(?<!^)(?=[A-Z])", "_", name).lower()


def _concrete_types(base: type) -> list[type]:
    from vehdyn.core.params import registered_parameter_classes

    return [c for c in registered_parameter_classes() if issubclass(c, base) and c is not base]


def _resolve_type(base: type | None, name: Any, where: str) -> type:
    """The parameter class a ``type:`` entry names (class name, snake_case, or its first word)."""
    from vehdyn.core.params import registered_parameter_classes

    pool = _concrete_types(base) if base is not None else registered_parameter_classes()
    if not isinstance(name, str):
        raise ConfigError(f"{where}.type = {printable(repr(name), 60)}: expected a type name")
    exact = [c for c in pool if name in (c.__name__, _snake(c.__name__))]
    short = [c for c in pool if _snake(c.__name__).split("_")[0] == name]
    hits = exact or (short if len(short) == 1 else [])
    if len(hits) != 1:
        names = ", ".join(sorted(c.__name__ for c in pool))
        why = "ambiguous" if len(short) > 1 else "unknown"
        raise ConfigError(
            f"{where}.type = {printable(repr(name), 60)}: {why}; expected one of {names}"
        )
    return hits[0]


def _is_float_hint(hint: Any) -> bool:
    return hint is float or hint is int


def _describe_value(v: Any) -> str:
    if isinstance(v, bool):
        return "a boolean"
    if isinstance(v, str):
        return "a string"
    if v is None:
        return "nothing (null)"
    if isinstance(v, list):
        return "a list" if v else "an empty list"
    if isinstance(v, Mapping):
        return "a mapping"
    return type(v).__name__


def _check_number(v: Any, hint: Any, where: str) -> Any:
    """A number (int/float, not bool) for a ``float`` field; numbers or lists for array fields."""
    if isinstance(v, int | float) and not isinstance(v, bool):
        return v
    if not _is_float_hint(hint) and isinstance(v, list):
        return v  # element types are checked by the parameter class
    expected = "a number" if _is_float_hint(hint) else "a number or a list of numbers"
    raise ConfigError(
        f"{where} = {printable(repr(v), 60)}: expected {expected}, got {_describe_value(v)}"
    )


def _check_static(v: Any, hint: Any, where: str) -> Any:
    ok = {str: str, bool: bool, int: int}.get(hint)
    if ok is None:
        return v
    if ok is int and isinstance(v, bool):
        ok = None
    if ok is None or not isinstance(v, ok) or (ok is int and isinstance(v, bool)):
        raise ConfigError(
            f"{where} = {printable(repr(v), 60)}: expected {hint.__name__}, got {_describe_value(v)}"
        )
    return v


def _expand_presets(
    cls: type, data: Mapping[str, Any], where: str, depth: int = 0
) -> dict[str, Any]:
    if "preset" not in data:
        return dict(data)
    if depth >= _MAX_PRESET_DEPTH:
        raise ConfigError(f"{where}.preset: presets nested deeper than {_MAX_PRESET_DEPTH}")
    rest = {k: v for k, v in data.items() if k != "preset"}
    base = preset_mapping(cls, data["preset"], where=f"{where}.preset" if where else "preset")
    base = _expand_presets(cls, base, where, depth + 1)
    return deep_merge(base, rest)


#: References to built-in data sets that are not parameter presets, by key: a field value
#: ``{axle_table: NAME, travel: [lo, hi], n_s: N, n_u: N}`` is the axle-table preset ``NAME`` of
#: ``vehdyn/data/kinematics/axle_tables.yaml`` (built from its hardpoints, cached), accepted by a
#: field whose annotation names :class:`~vehdyn.kinematics.axle_table.AxleTable`.
REFERENCES: dict[str, str] = {"axle_table": "vehdyn.io.kinematics:axle_table_reference"}


def _parameter_union(hint: Any) -> tuple[type, ...]:
    """The parameter classes of a union annotation ``A | B`` (empty for anything else)."""
    if typing.get_origin(hint) not in (typing.Union, types.UnionType):
        return ()
    args = tuple(a for a in typing.get_args(hint) if is_parameters(a))
    return args if len(args) == len(typing.get_args(hint)) else ()


def _resolve_member(members: tuple[type, ...], name: Any, where: str) -> type:
    """The member of a union annotation that a ``type:`` entry names."""
    hits = [c for c in members if name in (c.__name__, _snake(c.__name__))]
    if len(hits) != 1:
        raise ConfigError(
            f"{where}.type = {printable(repr(name), 60)}: expected one of "
            f"{', '.join(c.__name__ for c in members)}"
        )
    return hits[0]


def _reference_key(v: Any) -> str | None:
    if not isinstance(v, Mapping):
        return None
    keys = [k for k in REFERENCES if k in v]
    return keys[0] if keys else None


def _resolve_reference(key: str, v: Mapping[str, Any], allowed: tuple[Any, ...], where: str) -> Any:
    """Load the data set a reference names (:data:`REFERENCES`) and check the field takes it."""
    import importlib

    mod, func = REFERENCES[key].split(":")
    resolver = getattr(importlib.import_module(mod), func)
    value = resolver(v, where=where)
    if not any(isinstance(a, type) and isinstance(value, a) for a in allowed):
        raise ConfigError(
            f"{where}.{key}: this field takes "
            f"{' or '.join(getattr(a, '__name__', str(a)) for a in allowed)}, not a "
            f"{type(value).__name__}"
        )
    return value


def _build_params(cls: type, data: Any, where: str) -> Any:
    hints = typing.get_type_hints(cls)
    label = where or cls.__name__
    if not isinstance(data, Mapping):
        raise ConfigError(
            f"{label}: expected a mapping of {cls.__name__} fields, got {_describe_value(data)}"
        )
    data = _expand_presets(cls, data, where)
    data.pop("type", None) if data.get("type") in (cls.__name__, _snake(cls.__name__)) else None
    names = [f.name for f in dataclasses.fields(cls)]
    prefix = f"{where}." if where else ""
    unknown = [k for k in data if k not in names]
    if unknown:
        key = printable(repr(f"{prefix}{unknown[0]}"), 80)
        more = f" (+{len(unknown) - 1} more)" if len(unknown) > 1 else ""
        raise ConfigError(f"unknown key {key}{more}; allowed keys: {', '.join(names)}")
    missing = [n for n in names if n not in data]
    if missing:
        more = f" (+{len(missing) - 1} more)" if len(missing) > 1 else ""
        raise ConfigError(f"missing required field '{prefix}{missing[0]}'{more}")
    kwargs: dict[str, Any] = {}
    for f in dataclasses.fields(cls):
        v = data[f.name]
        hint = hints.get(f.name, Any)
        at = f"{prefix}{f.name}"
        members = _parameter_union(hint)
        ref = _reference_key(v)
        if ref is not None:
            kwargs[f.name] = _resolve_reference(ref, v, members or (hint,), at)
        elif is_parameters(hint):
            kwargs[f.name] = _build_params(typing.cast(type, hint), v, at)
        elif members and isinstance(v, Mapping):
            sub = members[0] if "type" not in v else _resolve_member(members, v["type"], at)
            kwargs[f.name] = _build_params(sub, {k: x for k, x in v.items() if k != "type"}, at)
        elif isinstance(v, Mapping):
            base = hint if isinstance(hint, type) and hint is not Any else None
            if "type" not in v:
                allowed = (
                    ", ".join(sorted(c.__name__ for c in _concrete_types(base))) if base else ""
                )
                raise ConfigError(
                    f"{at}: a nested parameter set needs 'type: NAME'"
                    + (f" (one of {allowed})" if allowed else "")
                )
            sub = _resolve_type(base, v["type"], at)
            kwargs[f.name] = _build_params(sub, {k: x for k, x in v.items() if k != "type"}, at)
        elif f.metadata.get("static"):
            kwargs[f.name] = _check_static(v, hint, at)
        else:
            kwargs[f.name] = _check_number(v, hint, at)
    try:
        return cls(**kwargs)
    except ParameterError as exc:
        text = str(exc)
        own = f"{cls.__name__}."
        if where and text.startswith(own):  # name the key in the file: params.tire1.cz_N = ...
            text = f"{where}.{text[len(own) :]}"
        elif where:
            text = f"{where}: {text}"
        raise ConfigError(text) from None


def params_from_mapping(
    cls: type,
    data: Any,
    *,
    source: str = "<mapping>",
    allow_out_of_range: bool = False,
    prefix: str = "",
) -> Any:
    """Validate ``data`` against parameter class ``cls`` and construct it.

    ``data`` may reference a preset (``{preset: NAME, cz_N: 2.1e5}``, at any level: the preset's
    values deep-merged with the given ones), and a field typed with a base class (e.g.
    ``ForceElement``) takes ``{type: progressive, ...}`` naming the concrete class.
    ``allow_out_of_range`` admits values outside the plausible ranges (research); ``prefix``
    is the key path of ``data`` in its file (e.g. ``"params"``), used in messages.
    """
    from vehdyn.core.params import allow_out_of_range as _allow

    if not is_parameters(cls):
        raise ConfigError(f"{source}: {cls!r} is not a parameter class")
    if not isinstance(data, Mapping):
        raise ConfigError(
            f"{source}: expected a mapping of parameters, got {_describe_value(data)}"
        )
    try:
        with _allow(allow_out_of_range) if allow_out_of_range else contextlib.nullcontext():
            return _build_params(cls, data, prefix)
    except ConfigError as exc:
        raise ConfigError(f"{source}: {exc}") from None


_FILE_KEYS = ("type", "provenance", "params")


def load_params(cls: type, path: str | Path, *, allow_out_of_range: bool = False) -> Any:
    """Load a parameter file (module docstring) for parameter class ``cls``."""
    raw = load_yaml(path)
    source = printable(path)
    if not isinstance(raw, Mapping):
        raise ConfigError(
            f"{source}: expected a mapping with keys {', '.join(_FILE_KEYS)}, got "
            f"{_describe_value(raw)}"
        )
    unknown = [k for k in raw if k not in _FILE_KEYS]
    if unknown:
        raise ConfigError(
            f"{source}: unknown key {printable(repr(unknown[0]), 80)}; allowed keys: "
            f"{', '.join(_FILE_KEYS)}"
        )
    for key in _FILE_KEYS:
        if key not in raw:
            raise ConfigError(f"{source}: missing required key {key!r}")
    for key in ("type", "provenance"):
        if not isinstance(raw[key], str):
            raise ConfigError(
                f"{source}: {key} = {printable(repr(raw[key]), 60)}: expected a string, got "
                f"{_describe_value(raw[key])}"
            )
    if raw["type"] != cls.__name__:
        raise ConfigError(
            f"{source}: type = {printable(repr(raw['type']), 60)}, expected {cls.__name__!r}"
        )
    return params_from_mapping(
        cls, raw["params"], source=source, allow_out_of_range=allow_out_of_range, prefix="params"
    )


def _presets_root() -> Path:
    return presets_root()


def preset_path(group: str, name: str) -> Path:
    """File of the built-in preset ``group/name`` (names, never paths)."""
    check_preset_name(group, what="preset group")
    check_preset_name(name)
    p = _presets_root() / group / f"{name}.yaml"
    if not p.is_file():
        known = list_presets().get(group)
        hint = (
            f"; presets of {group!r}: {', '.join(known)}"
            if known
            else f"; groups: {', '.join(list_presets())}"
        )
        raise ConfigError(f"preset {group}/{name} not found{hint}")
    return p


def load_preset(cls: type, group: str, name: str, *, allow_out_of_range: bool = False) -> Any:
    """Load the built-in preset ``data/presets/<group>/<name>.yaml`` as ``cls``."""
    return load_params(cls, preset_path(group, name), allow_out_of_range=allow_out_of_range)
