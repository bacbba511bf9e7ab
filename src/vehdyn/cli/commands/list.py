"""``vehdyn list``: built-in models, presets, scenarios, chapters and demos."""

from __future__ import annotations

import argparse

from vehdyn.demos import demo_modules
from vehdyn.io.config import list_presets
from vehdyn.io.scenario import builtin_scenarios
from vehdyn.models.registry import all_models
from vehdyn.textbook import chapters

NAME = "list"
HELP = "list built-in models, presets, scenarios, reproduced chapters and demos"


def configure(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "what", nargs="?", choices=["models", "presets", "scenarios", "chapters", "demos"]
    )


def run(args: argparse.Namespace) -> int:
    show = args.what
    if show in (None, "models"):
        print("models:")
        for name, m in all_models().items():
            print(f"  {name:24s} {m.n_states:3d} states  {m.description}")
    if show in (None, "presets"):
        print("presets:")
        for group, names in list_presets().items():
            print(f"  {group:24s} {', '.join(names)}")
    if show in (None, "scenarios"):
        print("scenarios:")
        for name, desc in builtin_scenarios().items():
            print(f"  {name:24s} {desc}")
    if show in (None, "chapters"):
        print("chapters (vehdyn figures --chapter N):")
        for ch, titles in chapters().items():
            print(f"  {ch:<3d} {'; '.join(titles)}")
    if show in (None, "demos"):
        print("demos (vehdyn demo):")
        for mod in demo_modules():
            print(f"  {mod.__name__.rsplit('.', 1)[-1]:24s} {mod.TITLE}")
    return 0
