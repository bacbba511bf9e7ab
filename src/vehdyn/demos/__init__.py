"""Edge layer: the built-in demo set behind ``vehdyn demo``.

Each module ``vehdyn/demos/<name>.py`` defines ``TITLE``, ``ORDER`` (int, sort key) and
``run(out_dir: pathlib.Path) -> list[str]`` which writes its files into ``out_dir`` (a fresh
sub-folder named after the module) and returns summary lines.  Modules are discovered
automatically; every new model adds one.
"""

from vehdyn.demos.registry import demo_modules, run_demos

__all__ = ["demo_modules", "run_demos"]
