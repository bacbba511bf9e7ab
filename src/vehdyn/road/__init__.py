"""Roads: the surface every tire touches (height, normal, friction) and 1-D track profiles.

The protocol lives in :mod:`vehdyn.road.base`; concrete roads are ``@parameters`` pytrees, so a
road can be a field of a model's parameter set, batched and differentiated like any parameter.
"""

from vehdyn.road.base import FlatRoad, RoadSurface, Track, TrackView

__all__ = ["FlatRoad", "RoadSurface", "Track", "TrackView"]
