"""Shared test set-up: vehdyn (float64) imported first; figures headless."""

import os

os.environ.setdefault("MPLBACKEND", "Agg")

import vehdyn  # noqa: F401
