"""Edge layer: the reproduction of the notes behind ``vehdyn figures --chapter N``.

Each chapter's content lives in modules ``vehdyn/textbook/ch<N>_<topic>.py`` (several per chapter
are allowed, e.g. ``ch3_limits.py`` and ``ch3_pitch.py``).  Each such module defines::

    CHAPTER = 3
    TITLE = "Longitudinal dynamics: limits"

    def reproduce(rep: Reproduction) -> None:
        rep.add("max acceleration RWD, a2/a = 0.4", computed=0.77, unit="g",
                source="Eq. (3.20)", reference=0.77)
        fig = ...; rep.save_figure(fig, "fig3_4_acceleration_limits")

They are discovered automatically (no central list to edit).
"""

from vehdyn.textbook.registry import Reproduction, chapter_modules, chapters, run_chapter

__all__ = ["Reproduction", "chapter_modules", "chapters", "run_chapter"]
