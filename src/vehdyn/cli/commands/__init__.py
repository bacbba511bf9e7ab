"""Sub-command modules of ``vehdyn`` (discovered by :mod:`vehdyn.cli.main`)."""
