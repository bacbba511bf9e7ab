"""Edge layer: the ``vehdyn`` command line.

Sub-commands are modules in :mod:`vehdyn.cli.commands`, discovered automatically.  Each defines
``NAME``, ``HELP``, ``configure(parser)`` and ``run(args) -> int``.  Bad input exits with status 2
and one line on stderr (``--debug`` shows the traceback); nothing is overwritten without
``--overwrite``.
"""

from vehdyn.cli.main import console_main, main

__all__ = ["console_main", "main"]
