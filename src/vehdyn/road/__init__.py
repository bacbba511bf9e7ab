"""Roads: the surface every tire touches (height, normal, friction) and 1-D track profiles.

The protocol lives in :mod:`vehdyn.road.base`; concrete roads are ``@parameters`` pytrees, so a
road can be a field of a model's parameter set, batched and differentiated like any parameter.

* :mod:`vehdyn.road.analytic` -- inclined plane, sine waves, obstacles, friction patches;
* :mod:`vehdyn.road.grid` -- sampled profiles, two parallel tracks, height maps, files;
* :mod:`vehdyn.road.psd` -- Eq. (6.9), ISO 8608 classes, PSD estimates and fits;
* :mod:`vehdyn.road.random` -- random profiles, parallel tracks and isotropic surfaces;
* :mod:`vehdyn.road.crg` -- OpenCRG files;
* :mod:`vehdyn.road.obstacle_track` -- the random single-obstacle track of section 5.3.2;
* :mod:`vehdyn.road.contact` -- track points and the three-point track plane (Eqs. (2.13), (2.23)).
"""

from vehdyn.road.analytic import (
    Bump,
    Cleat,
    InclinedPlane,
    MuFunction,
    MuSplit,
    MuZone,
    Pothole,
    Ramp,
    SineRoad,
    Step,
)
from vehdyn.road.base import FlatRoad, RoadSurface, Track, TrackView
from vehdyn.road.contact import track_plane_normal, track_point
from vehdyn.road.crg import CRGData, read_crg, write_crg
from vehdyn.road.grid import (
    HeightMap,
    ProfileTrack,
    TwoTrackRoad,
    load_height_map,
    load_profile,
    save_height_map,
    save_profile,
)
from vehdyn.road.obstacle_track import ObstacleTrack, notes_track, random_obstacle_track
from vehdyn.road.psd import (
    ISO_CLASSES,
    RoughnessPSD,
    band_mean_square,
    estimate_psd,
    fit_psd,
    fit_psd_line,
    gd0_to_s0,
    iso_class_gd0,
    iso_class_of,
    s0_to_gd0,
)
from vehdyn.road.random import (
    default_band,
    isotropic_coherence,
    random_parallel_tracks,
    random_profile,
    random_surface,
)

__all__ = [
    "ISO_CLASSES",
    "Bump",
    "CRGData",
    "Cleat",
    "FlatRoad",
    "HeightMap",
    "InclinedPlane",
    "MuFunction",
    "MuSplit",
    "MuZone",
    "ObstacleTrack",
    "Pothole",
    "ProfileTrack",
    "Ramp",
    "RoadSurface",
    "RoughnessPSD",
    "SineRoad",
    "Step",
    "Track",
    "TrackView",
    "TwoTrackRoad",
    "band_mean_square",
    "default_band",
    "estimate_psd",
    "fit_psd",
    "fit_psd_line",
    "gd0_to_s0",
    "iso_class_gd0",
    "iso_class_of",
    "isotropic_coherence",
    "load_height_map",
    "load_profile",
    "notes_track",
    "random_obstacle_track",
    "random_parallel_tracks",
    "random_profile",
    "random_surface",
    "read_crg",
    "s0_to_gd0",
    "save_height_map",
    "save_profile",
    "track_plane_normal",
    "track_point",
    "write_crg",
]
