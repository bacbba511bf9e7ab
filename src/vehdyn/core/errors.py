"""Exception types.  Every message is one line naming the field, the value and the expectation."""


class VehdynError(Exception):
    """Base class of all errors vehdyn raises on bad input or failed computations."""


class ParameterError(VehdynError, ValueError):
    """A parameter value violates its documented constraint."""


class ConfigError(VehdynError, ValueError):
    """A configuration file is missing, unreadable or invalid."""


class SimulationError(VehdynError, RuntimeError):
    """A simulation diverged (non-finite states) or was set up inconsistently."""
