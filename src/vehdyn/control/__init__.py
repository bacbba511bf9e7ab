"""Controllers: ABS, drivers."""
