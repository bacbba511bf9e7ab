"""Studies layer: closed-form limits, steady states and linear analyses on top of the models."""
