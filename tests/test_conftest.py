"""The test session's scheduling (tests/conftest.py): the comparison tests wait for the regeneration only, not for
the book built after it; the groups run unit tests first and the book's tests last; the timeline is in order."""
from __future__ import annotations

import sys
from types import SimpleNamespace

from conftest import GROUPS, Regeneration, session_group, timeline

BOOK_WAIT = 20.0        # s, how long the stand-in book build waits to be released before it gives up


class _Scripted(Regeneration):
    """A Regeneration whose runner prints a line and whose book build lasts until the file `release` exists."""

    def __init__(self, folder, release):
        super().__init__(folder)
        self.release = release

    def regeneration_command(self):
        return [sys.executable, "-c", "print('regenerated')"]

    def book_command(self):
        return [sys.executable, "-c", "import os, sys, time\nend = time.monotonic() + %r\n"
                "while not os.path.exists(%r):\n    if time.monotonic() > end: sys.exit(3)\n    time.sleep(0.02)"
                % (BOOK_WAIT, str(self.release))]


def test_the_regeneration_is_waited_for_without_the_book(tmp_path):
    background = _Scripted(tmp_path, tmp_path / "release")
    background.start()
    try:
        background.wait()                   # returns while the book build still waits to be released
        assert background.done.returncode == 0 and background.done.stdout == "regenerated\n"
        assert "regeneration" in background.finished
        assert "book" not in background.finished, "wait() waited for the book build"
        (tmp_path / "release").touch()
        background.wait(book=True)
        assert background.book_error is None, background.book_error
        assert background.finished["regeneration"] <= background.finished["book"]
    finally:
        background.stop()


def test_a_failed_regeneration_builds_no_book(tmp_path):
    class Failing(_Scripted):
        def regeneration_command(self):
            return [sys.executable, "-c", "import sys; sys.exit(2)"]

    background = Failing(tmp_path, tmp_path / "release")
    background.start()
    background.wait(book=True)
    assert background.done.returncode == 2
    assert background.book_error == "the regeneration failed, so the book was not built"
    assert "book" not in background.finished


def test_groups_run_unit_then_regeneration_then_book_tests():
    unit = SimpleNamespace(fixturenames=("tmp_path",))
    compared = SimpleNamespace(fixturenames=("regenerated", "_regeneration", "notebook"))
    browsed = SimpleNamespace(fixturenames=("visited", "book", "book_built", "regenerated", "_regeneration"))
    items = [browsed, compared, unit, browsed, unit]
    assert [GROUPS[session_group(item)] for item in sorted(items, key=session_group)] == \
        ["unit tests"] * 2 + ["regeneration tests", "book tests", "book tests"]


def test_timeline_lists_events_in_order_after_the_start():
    lines = timeline(100.0, {"book finished": 190.0, "regeneration finished": 160.0, "regeneration started": 100.5})
    assert [line.split("min)  ", 1)[1] for line in lines] == ["regeneration started", "regeneration finished",
                                                          "book finished"]
    assert lines[1].split()[0] == "60.0" and "(  1.0 min)" in lines[1]
