"""ISO 3888-2 on the full 3-D mid-size car (``midsize_rwd_3d``), manual: one compile of the 3-D
closed loop with a batch of 14 speeds took 9-19 min on the loaded shared 2-core machine (the
fast representative is the planar car's batched search in ``test_closed_loop.py``)."""

from __future__ import annotations

import numpy as np
import pytest

from vehdyn.manoeuvres import iso3888
from vehdyn.manoeuvres import metrics as mt
from vehdyn.manoeuvres.vehicle import get_vehicle

pytestmark = pytest.mark.manual


def test_iso3888_2_midsize_rwd_3d_speed_series() -> None:
    veh = get_vehicle("midsize_rwd_3d")
    speeds = np.arange(40.0, 72.6, 2.5) / 3.6  # one batch of 14 entry speeds
    r = iso3888.lane_change(veh, part=2, v=speeds)
    course = iso3888.course_for(veh, 2)
    # the course is the standard's (facts: 12 / 13.5 / 11 / 12.5 / 12 m, widths 1.1 W + 0.25,
    # W + 1, 3 m, 1 m between the entry lane's left and the offset lane's right boundary)
    entry, offset, exit_ = course.lanes
    W = veh.width
    assert (entry.width, offset.width, exit_.width) == pytest.approx((1.1 * W + 0.25, W + 1, 3.0))
    assert offset.y_right - entry.y_left == pytest.approx(1.0)
    assert (entry.x_end, offset.x_start, offset.x_end, exit_.x_start, exit_.x_end) == (
        pytest.approx((12.0, 25.5, 36.5, 49.0, 61.0))
    )
    by_kmh = {round(row["v_set_kmh"], 1): row for row in r.table}
    for kmh in (40.0, 42.5, 45.0):
        ch = r.runs[f"{kmh:.1f}kmh"]
        # no cone hit: the body rectangle from the run's CG, yaw and body dimensions against
        # every cone of the course; the rear of the body passed the end
        corners = mt.vehicle_corners(ch["x"], ch["y"], ch["psi"], front=veh.front,
                                     rear=veh.rear, width=W)  # fmt: skip
        hits = mt.cone_hits(corners, course.cones(), x_end=course.x_end)
        assert hits.n_hits == 0, kmh
        assert hits.completed, kmh
        assert by_kmh[kmh]["passed"], kmh
        # entry speed held, throttle released at the entry (coasting)
        assert by_kmh[kmh]["v_entry"] == pytest.approx(kmh / 3.6, rel=0.01)
        assert by_kmh[kmh]["v_exit"] < by_kmh[kmh]["v_entry"]
    # the 60 km/h is not reached: the driver's error on the line grows with the speed
    # (measured with the anticipation 0.015 v: 0.06 / 0.36 / 1.8 m at 40 / 50 / 60 km/h, against
    # the 0.1 m margin of the line), faster than on the planar car (0.04 / 0.18 / 0.59 m): the
    # 3-D car's response lags more (docs/manoeuvres.md)
    e = [row["path_offset_max"] for row in r.table]
    assert e[0] < 0.15
    assert np.all(np.diff(e[:8]) > 0)  # the error grows with the speed up to 57.5 km/h
