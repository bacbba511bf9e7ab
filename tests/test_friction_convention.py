"""One friction convention everywhere (docs/conventions.md, issue 11).

Every friction field of every parameter class and every friction signal of every model says
which coefficient it is: a road/tire friction ``mu``/``mu_*`` relative to the tire's reference,
a physical ``mu_peak`` (force over load), or a brake pad's ``mu_pad_*``.  A new field that
does not say so fails here.
"""

from __future__ import annotations

import dataclasses
import importlib
import pkgutil

import pytest

import vehdyn
from vehdyn.core.params import registered_parameter_classes


def _import_all() -> None:
    for m in pkgutil.walk_packages(vehdyn.__path__, "vehdyn."):
        if any(x in m.name for x in (".cli", ".plot", ".demos", ".textbook", ".fmu")):
            continue
        importlib.import_module(m.name)


def _friction_fields() -> list[tuple[str, str, str]]:
    _import_all()
    out = []
    for cls in registered_parameter_classes():
        for f in dataclasses.fields(cls):
            if f.name == "mu" or f.name.startswith("mu_"):
                out.append((cls.__name__, f.name, str(f.metadata.get("doc", ""))))
    return out


FIELDS = _friction_fields()


def test_the_fields_are_found() -> None:
    names = {(c, n) for c, n, _ in FIELDS}
    for key in [("FlatRoad", "mu"), ("PitchPlaneParams", "mu"), ("TireRigParams", "mu"),
                ("StraightLineParams", "mu"), ("EscParams", "mu_peak"),
                ("PlanarSingleTrackParams", "mu")]:  # fmt: skip
        assert key in names, key


@pytest.mark.parametrize(("cls", "name", "doc"), FIELDS, ids=[f"{c}.{n}" for c, n, _ in FIELDS])
def test_every_friction_field_states_its_convention(cls: str, name: str, doc: str) -> None:
    if name.startswith("mu_pad"):
        assert "pad" in doc  # the brake's own coefficient, not a road friction
    elif name == "mu_peak":
        assert "peak" in doc
        assert "force over load" in doc
    elif name == "mu_fn":
        pass  # a function returning the relative friction (documented at the class)
    else:
        assert "relative" in doc, f"{cls}.{name}: {doc!r} does not say 'relative'"


def test_model_friction_signals_are_relative() -> None:
    from vehdyn.models.vehicle import MODEL

    for sig in MODEL.output_layout.signals:
        if sig.name == "mu":
            assert "relative" in sig.doc
