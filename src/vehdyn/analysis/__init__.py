"""Studies on models: equilibria, steady states, limits, linear analysis."""
