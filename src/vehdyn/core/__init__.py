"""Layer 1 core: model contract, parameter pytrees, fixed-step integrators, results.

Nothing in here imports plotting, file formats or the command line.
"""
