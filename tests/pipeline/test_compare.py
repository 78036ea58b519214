"""The comparison of regenerated outputs catches the changes it is meant to catch, and no others."""
from __future__ import annotations

import json
import shutil

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from aselib.pipeline.compare import compare_folder  # noqa: E402
from aselib.pipeline.outputs import NotebookOutputs  # noqa: E402


def make(folder, scale=1.0, colour="C0", value=1.0, cell=0.5):
    import os

    os.environ["ASELIB_OUTPUT_DIR"] = str(folder)
    try:
        out = NotebookOutputs("01_demo")
        x = np.linspace(0, 1, 200)
        fig, ax = plt.subplots(figsize=(4, 4))
        ax.plot(x, scale * np.sin(6 * x), color=colour)
        ax.set_ylim(-1.5, 1.5)
        out.figure(fig, "curve", x=x, y=scale * np.sin(6 * x))
        plt.close(fig)
        out.table("numbers", ["name", "value"], [["a", cell]])
        out.result("demo.value", value, "-")
        out.finish()
    finally:
        del os.environ["ASELIB_OUTPUT_DIR"]


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """The outputs every test compares against: made once, only read (a test that edits copies it first)."""
    folder = tmp_path_factory.mktemp("reference") / "ref"
    make(folder)
    return folder


def test_identical_outputs_compare_equal(tmp_path, reference):
    make(tmp_path / "new")
    result = compare_folder(tmp_path / "new", reference)
    assert result.ok and result.checked == 5  # curve.png, curve.npz, numbers.csv, comparison.csv, results.json


def test_one_percent_data_change_is_caught_in_arrays_and_pixels_when_strict(tmp_path, reference):
    make(tmp_path / "new", scale=1.01)
    problems = compare_folder(tmp_path / "new", reference, strict=True).problems
    assert any("curve.npz[y]" in p for p in problems)
    assert any("curve.png: pixel RMS" in p for p in problems)


def test_portable_comparison_admits_cross_machine_noise_and_catches_real_changes(tmp_path, reference):
    # 1 % moves the data less than the 2 % of scale that two machine types were measured to differ by: admitted,
    # and its pixels (which follow the data) are not compared
    make(tmp_path / "small", scale=1.01)
    assert compare_folder(tmp_path / "small", reference).ok
    # 5 % is a change of result: caught
    make(tmp_path / "big", scale=1.05)
    assert any("curve.npz[y]" in p for p in compare_folder(tmp_path / "big", reference).problems)


@pytest.mark.parametrize("strict", [True, False])
def test_colour_change_is_caught_in_pixels_only(tmp_path, reference, strict):
    make(tmp_path / "new", colour="C3")
    problems = compare_folder(tmp_path / "new", reference, strict=strict).problems
    assert problems and all("curve.png" in p for p in problems)


@pytest.mark.parametrize("strict, change", [(True, 1.001), (False, 1.01)])
def test_result_and_table_changes_are_caught(tmp_path, reference, strict, change):
    make(tmp_path / "new", value=change, cell=0.5 * change)
    problems = compare_folder(tmp_path / "new", reference, strict=strict).problems
    assert any("results.json demo.value" in p for p in problems)
    assert any("numbers.csv" in p for p in problems)


def test_portable_numbers_admit_a_few_parts_in_ten_thousand(tmp_path, reference):
    make(tmp_path / "new", value=1.0002, cell=0.5 * 1.0002)
    assert compare_folder(tmp_path / "new", reference).ok
    assert not compare_folder(tmp_path / "new", reference, strict=True).ok


def test_missing_file_is_caught(tmp_path, reference):
    shutil.copytree(reference, tmp_path / "new")
    (tmp_path / "new" / "curve.npz").unlink()
    assert any("not regenerated" in p for p in compare_folder(tmp_path / "new", reference).problems)


def test_status_change_is_caught(tmp_path, reference):
    shutil.copytree(reference, tmp_path / "new")
    path = tmp_path / "new" / "results.json"
    payload = json.loads(path.read_text())
    payload["results"]["demo.value"]["status"] = "differs"
    path.write_text(json.dumps(payload))
    assert any("status" in p for p in compare_folder(tmp_path / "new", reference).problems)


def test_notes_quoting_numbers_compare_by_their_numbers(tmp_path, reference):
    from aselib.pipeline.compare import _cells_match

    assert _cells_match("peak 224 MPa, range [27.78, 224]", "peak 226.9 MPa, range [27.75, 226.9]", rtol=0.15)
    assert not _cells_match("peak 224 MPa", "peak 226.9 MPa", rtol=1e-3)
    assert not _cells_match("limit met", "limit not met", rtol=0.5)          # the words must be the same


def test_declared_cross_machine_tolerance_loosens_only_that_notebook(tmp_path, reference):
    import os

    ref = tmp_path / "declared"
    os.environ["ASELIB_OUTPUT_DIR"] = str(ref)
    try:
        out = NotebookOutputs("01_demo")
        with pytest.raises(ValueError, match="reason"):
            out.cross_machine_tolerance(0.1, "")
        out.cross_machine_tolerance(0.1, "measured: solver path differs")
        out.result("demo.value", 1.0, "-")
        out.finish()
    finally:
        del os.environ["ASELIB_OUTPUT_DIR"]
    new = tmp_path / "new"
    new.mkdir()
    payload = json.loads((ref / "results.json").read_text())
    payload["results"]["demo.value"]["value"] = 1.05
    (new / "results.json").write_text(json.dumps(payload))
    for name in ("comparison.csv", "comparison.md"):
        shutil.copy(ref / name, new / name)
    assert compare_folder(new, ref).ok                        # within the declared 10 %
    assert not compare_folder(new, ref, strict=True).ok
    # the same 5 % change against a folder that declares nothing: the portable default (1e-3) catches it
    undeclared = json.loads((ref / "results.json").read_text())
    del undeclared["cross_machine_tolerance"]
    (ref / "results.json").write_text(json.dumps(undeclared))
    assert any("demo.value" in p for p in compare_folder(new, ref).problems)


def _make_with_chaos(folder, chaos, steady=1.0, label="ok", shape=50, hole=False,
                     declare=("chaos", "runs", "demo.chaos")):
    """A notebook with a round-off-sensitive figure, table and result beside a steady figure and result."""
    import os

    os.environ["ASELIB_OUTPUT_DIR"] = str(folder)
    try:
        out = NotebookOutputs("01_demo")
        wild = chaos * np.ones(shape)
        if hole:
            wild[3] = np.nan
        for name, y in (("chaos", wild), ("steady", steady * np.ones(10))):
            fig, ax = plt.subplots(figsize=(2, 2))
            ax.plot(y)
            out.figure(fig, name, y=y)
            plt.close(fig)
        out.table("runs", ["run", "clipped (%)", "note"], [["dryden", 10 * chaos, label]])
        out.result("demo.chaos", chaos, "-")
        out.result("demo.value", steady, "-")
        out.round_off_sensitive(declare, "measured: twin runs part after a saturation burst")
        out.finish()
    finally:
        del os.environ["ASELIB_OUTPUT_DIR"]


def test_round_off_sensitive_outputs_are_compared_by_structure_only(tmp_path):
    ref, new = tmp_path / "ref", tmp_path / "new"
    _make_with_chaos(ref, chaos=1.0)
    _make_with_chaos(new, chaos=3.0)                          # every declared value moved by 200 %
    assert compare_folder(new, ref).ok
    strict = compare_folder(new, ref, strict=True).problems   # the same machine type still checks the values
    assert any("chaos.npz" in p for p in strict) and any("runs.csv" in p for p in strict)
    assert any("demo.chaos" in p for p in strict)
    # what stays checked: undeclared outputs, shapes, non-finite entries, the words of a table
    for kwargs, where in ((dict(steady=1.1), "steady.npz"), (dict(steady=1.1), "demo.value"),
                          (dict(shape=60), "chaos.npz[y]: shape"), (dict(hole=True), "non-finite"),
                          (dict(label="stopped"), "runs.csv")):
        other = tmp_path / f"other_{len(list(tmp_path.iterdir()))}"
        _make_with_chaos(other, **{"chaos": 3.0, **kwargs})
        assert any(where in p for p in compare_folder(other, ref).problems), (kwargs, where)


def test_round_off_sensitive_names_must_exist_and_carry_a_reason(tmp_path):
    with pytest.raises(ValueError, match=r"\['nothing'\] are not figures, tables or results"):
        _make_with_chaos(tmp_path / "a", chaos=1.0, declare=("chaos", "nothing"))
    out_dir = tmp_path / "b"
    import os

    os.environ["ASELIB_OUTPUT_DIR"] = str(out_dir)
    try:
        with pytest.raises(ValueError, match="reason"):
            NotebookOutputs("01_demo").round_off_sensitive("chaos", "")
    finally:
        del os.environ["ASELIB_OUTPUT_DIR"]
