"""Tabulated ISO 2631-1:1997 weighting factors (Table 3: Wk, Wd, Wf; Table 4: Wc, We, Wj).

``ISO2631_TABLES[name] = (f [Hz], factor [-])`` at the one-third-octave centre frequencies.
Used to check the Annex A filters of :mod:`vehdyn.analysis.comfort` (tests and the chapter-5
reproduction).
"""

from __future__ import annotations

__all__ = ["ISO2631_TABLES"]

# ISO 2631-1:1997 Table 3 (Wk, Wd, Wf) and Table 4 (Wc, We, Wj): weighting factor x 1000 at the
# one-third-octave centre frequencies, as transcribed in a public ISO 2631 analysis script and
# matching the printed standard for Wk.  Two transcription entries are corrected, both where
# the transcribed value breaks the smooth course of its neighbours: Wd at 10 Hz reads 212 there
# (the 1/f slope above 4 Hz runs 323, 253, 202, 161) and Wj at 4 Hz reads 528 (the rise
# 524 -> 793 passes 628).
_F = (0.1, 0.125, 0.16, 0.2, 0.25, 0.315, 0.4, 0.5, 0.63, 0.8, 1.0, 1.25, 1.6, 2.0, 2.5, 3.15,
      4.0, 5.0, 6.3, 8.0, 10.0, 12.5, 16.0, 20.0, 25.0, 31.5, 40.0, 50.0, 63.0, 80.0)  # fmt: skip
TABLE = {
    "Wk": (31.2, 48.6, 79.0, 121, 182, 263, 352, 418, 459, 477, 482, 484, 494, 531, 631, 804, 967,
           1039, 1054, 1036, 988, 902, 768, 636, 513, 405, 314, 246, 186, 132),
    "Wd": (62.4, 97.3, 158, 243, 365, 530, 713, 853, 944, 992, 1011, 1008, 968, 890, 776, 642, 512,
           409, 323, 253, 202, 161, 125, 100, 80.0, 63.2, 49.4, 38.8, 29.5, 21.1),
    "Wc": (62.4, 97.2, 158, 243, 364, 527, 708, 843, 929, 972, 991, 1000, 1007, 1012, 1017, 1022,
           1024, 1013, 974, 891, 776, 647, 512, 409, 325, 256, 199, 156, 118, 84.4),
    "We": (62.5, 97.5, 159, 245, 368, 536, 723, 862, 939, 941, 880, 772, 632, 512, 409, 323, 253,
           202, 160, 125, 100, 80.1, 62.5, 50.0, 39.9, 31.6, 24.7, 19.4, 14.8, 10.5),
    "Wj": (31.0, 48.3, 78.5, 120, 181, 262, 351, 417, 458, 478, 484, 485, 483, 482, 489, 524, 628,
           793, 946, 1017, 1030, 1026, 1018, 1012, 1007, 1001, 991, 972, 931, 843),
}  # fmt: skip
_F_WF = (0.02, 0.025, 0.0315, 0.04, 0.05, 0.063, 0.08, 0.1, 0.125, 0.16, 0.2, 0.25, 0.315, 0.4,
         0.5, 0.63, 0.8, 1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0)  # fmt: skip
TABLE_WF = (24.2, 37.7, 59.7, 97.1, 157, 267, 461, 695, 895, 1006, 992, 854, 619, 384, 224, 116,
            53.0, 23.5, 9.98, 3.77, 1.55, 0.64, 0.25, 0.097)  # fmt: skip


def _tables() -> dict[str, tuple[tuple[float, ...], tuple[float, ...]]]:
    out: dict[str, tuple[tuple[float, ...], tuple[float, ...]]] = {
        n: (_F, tuple(v / 1000.0 for v in vals)) for n, vals in TABLE.items()
    }
    out["Wf"] = (_F_WF, tuple(v / 1000.0 for v in TABLE_WF))
    return dict(sorted(out.items()))


ISO2631_TABLES = _tables()
