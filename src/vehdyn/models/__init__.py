"""Layer 3: vehicle models built on the core contract (:class:`vehdyn.Model`).

Every module here that defines ``MODEL`` (a :class:`~vehdyn.Model`) or ``MODELS`` (a list) is
listed by :func:`vehdyn.models.registry.all_models` and reachable from the CLI and scenario files.
"""
