"""Float64 everywhere: enabled once, deliberately, when vehdyn is imported.

JAX defaults to float32.  Vehicle dynamics needs float64 (wheel slips of 1e-4 on top of speeds of
30 m/s, stiff tire states), so :mod:`vehdyn` switches JAX into 64-bit mode at import time.
``tests/core/test_precision.py`` fails if any simulation comes out in float32.
"""

import jax

jax.config.update("jax_enable_x64", True)

FLOAT = jax.numpy.float64
"""The floating-point type of every vehdyn array."""
