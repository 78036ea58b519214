"""The slide 46/49 comparison rules on hand-made statistics: ratios by hand, and each status where its rule says."""
import numpy as np
import pytest

from aselib.aircraft.hale import gla_ledger as gl
from aselib.aircraft.hale.gust_alleviation import SIGNALS, DrydenStatistics
from aselib.pipeline.provenance import SourceValue, Tolerance

LABEL = {"no_gla": "no GLA", "lqr": "LQR", "mpc_pe": "MPC with PE", "mpc_pe_bias": "MPC with PE (bias)"}


def stats_of(rms_rows, ref_rows):
    rms = np.array(rms_rows, float)
    ratio = np.full_like(rms, np.nan)
    for s in gl.RATIO_SIGNALS:
        i = SIGNALS.index(s)
        ratio[:, i] = rms[:, i] / np.array(ref_rows, float)[:, i]
    return DrydenStatistics(rms, 2.0 * rms, ratio)


def source(ident, value, rel=0.1, note=""):
    return SourceValue(ident, value, "-", "talk", "slide 46", "result", Tolerance(rel=rel), note, "03_x")


@pytest.fixture
def stats():
    ref = [[0.10, 4.0, 0.0, 0.0], [0.20, 6.0, 0.0, 0.0]]
    return {"no_gla": stats_of(ref, ref),
            "lqr": stats_of([[0.11, 4.4, 1.0, 2.0], [0.22, 6.6, 1.0, 2.0]], ref),        # 1.1 x no GLA
            "mpc_pe_bias": stats_of([[0.05, 2.0, 1.0, 2.0], [0.10, 3.0, 1.0, 2.0]], ref)}  # 0.5 x


def test_ratio_of_the_averages_and_its_spread_by_hand(stats):
    assert gl.rms_ratio(stats, "lqr", "load_factor") == pytest.approx(0.33 / 0.30)
    arrays = gl.ratio_arrays(stats, ["lqr", "mpc_pe_bias"], "mpc.dryden",
                             {"mpc.dryden.lqr.root_stress.rms_ratio_to_no_gla": source("x", 1.05)})
    np.testing.assert_allclose(arrays["root_stress_ours"], [1.1, 0.5])
    np.testing.assert_allclose(arrays["root_stress_std"], [0.0, 0.0], atol=1e-15)   # same ratio in both gusts
    assert arrays["root_stress_source"][0] == 1.05 and np.isnan(arrays["root_stress_source"][1])


def test_ratio_rows_statuses(stats):
    paper = {"mpc.dryden.lqr.load_factor.rms_ratio_to_no_gla": source("mpc.dryden.lqr.load_factor.rms_ratio_to_no_gla", 1.05),
             "mpc.dryden.lqr.root_stress.rms_ratio_to_no_gla": source("mpc.dryden.lqr.root_stress.rms_ratio_to_no_gla", 1.5),
             "mpc.dryden.mpc_pe.root_stress.rms_ratio_to_no_gla": source("y", 0.55)}
    rows = gl.ratio_rows(stats, ["lqr", "mpc_pe_bias"], "mpc.dryden", paper, LABEL)
    lf, rs, bias_lf, bias_rs = rows
    assert lf.entry.status is None and lf.fixed_status is None             # 1.1 within 10 % of 1.05
    assert rs.entry.status == "differs" and "ours below the source's" in rs.entry.note
    assert "raise the RMS stress above no GLA, ours do:" in rs.entry.note
    assert bias_rs.fixed_status == "(variant)" and bias_rs.cells[2] == 0.55 and "MPC with PE: 0.550" in bias_rs.entry.note
    assert bias_lf.cells[2] is None
    # crippled: within tolerance is a coincidence (a different physical case)
    crip = {"mpc.crippled.lqr.load_factor.rms_ratio_to_no_gla": source("c", 1.1)}
    row = gl.ratio_rows(stats, ["lqr"], "mpc.crippled", crip, LABEL)[0]
    assert row.entry.status == "coincident"


def test_dryden_rows_levels_are_coincident_or_differ(stats):
    paper = {"mpc.dryden.lqr.load_factor.rms": source("mpc.dryden.lqr.load_factor.rms", 0.17),
             "mpc.dryden.lqr.root_stress.rms": source("mpc.dryden.lqr.root_stress.rms", 9.9, note="printed '9.9'")}
    rows = gl.dryden_rows(stats, ["lqr"], "mpc.dryden", paper, LABEL)
    assert len(rows) == 2 * len(SIGNALS)
    by_id = {r.entry.id: r for r in rows if r.entry}
    assert by_id["mpc.dryden.lqr.load_factor.rms"].entry.status == "coincident"        # 0.165 vs 0.17
    assert by_id["mpc.dryden.lqr.load_factor.rms"].cells[4] == pytest.approx(0.165)
    assert by_id["mpc.dryden.lqr.root_stress.rms"].entry.status == "differs"
    assert "garbled by extraction" in by_id["mpc.dryden.lqr.root_stress.rms"].entry.note
    assert sum(r.fixed_status == "(not printed)" for r in rows) == 2 * len(SIGNALS) - 2


def test_ratio_reason_for_the_crippled_aircraft():
    text = gl.ratio_reason("lqr", "root_stress", 1.0, 1.88, "LQR", "mpc.crippled")
    assert "crippled LQR is 1.88 times" in text and text.startswith("ours below")
