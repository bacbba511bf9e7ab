"""Edge layer: matplotlib figures.  Always imported lazily; uses the Agg backend when headless."""
