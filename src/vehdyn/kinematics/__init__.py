"""Suspension and steering kinematics (notes, chapter 1)."""
