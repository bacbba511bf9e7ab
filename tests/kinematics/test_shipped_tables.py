"""The axle tables shipped with vehdyn are those of today's hardpoints and kinematics code.

A table's file name carries a hash of every input (:func:`vehdyn.io.kinematics.axle_table_key`:
the preset, its hardpoint and steering files, the grid and the kinematics code).  A stale file
is never read -- the table is rebuilt from the hardpoints in every fresh process instead (tens
of seconds per table, e.g. in each ``vehdyn figures --chapter 6``).  After a change of
hardpoints or of ``vehdyn/kinematics/{axle_table,solver,suspensions}.py`` run
``python -m vehdyn.io.kinematics``.
"""

from __future__ import annotations

from vehdyn.io.kinematics import axle_table_key, tables_dir, vehicle_table_refs


def test_every_vehicle_preset_table_is_shipped_under_its_current_key() -> None:
    refs = vehicle_table_refs()
    assert any(r["axle_table"] == "sedan_rear_single_wishbone" for r in refs)
    missing = []
    for ref in refs:
        lo, hi = (float(t) for t in ref.get("travel", (-0.08, 0.08)))
        stem = axle_table_key(
            ref["axle_table"], travel=(lo, hi), n_s=int(ref.get("n_s", 33)),
            n_u=int(ref.get("n_u", 15)),
        )  # fmt: skip
        if not (tables_dir() / f"{stem}.npz").is_file():
            missing.append(stem)
    assert missing == [], "stale shipped tables: run python -m vehdyn.io.kinematics"
