"""Nonlinear simulation of the free-flying BWB (aselib.aircraft.bwb.simulation): equilibrium, agreement with the linear
model for a small gust, batch independence, second-order convergence, divergence handling, bad input."""
import re
from pathlib import Path

import numpy as np
import pytest

from aselib.aircraft.bwb import flight as ff
from aselib.aircraft.bwb.simulation import GustCase, SimulationDiverged, round_off_twins, simulate
from aselib.datafile import DATA_DIR

MODEL = DATA_DIR / "09_bwb_lqr_model.yaml"


@pytest.fixture(scope="module")
def bwb():
    return ff.SymmetricFlexibleAircraft.from_yaml(MODEL, 6096.0, n_inflow=3, stiffness_damping=1e-4)


@pytest.fixture(scope="module")
def lin110(bwb):
    return bwb.linearize(bwb.trim(110.0))


@pytest.fixture(scope="module")
def lqr110(lin110):
    return ff.strain_lqr(lin110, 0.01, 0.1, np.radians(10.0))


def gust(bwb, lin, t, amplitude):
    return ff.discrete_gust_inputs(bwb, lin.trim, t, amplitude, 25.0, 18.0)


def test_trim_is_an_equilibrium_of_the_nonlinear_simulation(bwb, lin110, lqr110):
    t = np.arange(0.0, 0.5 + 1e-9, 0.005)
    res = simulate(bwb, [GustCase(lin110), GustCase(lin110, lqr110)], t)
    for r in res:
        assert r.diverged is None and r.jacobian_refreshes == 0
        for k, y in r.y.items():
            assert np.max(np.abs(y)) < 1e-6, k
        assert np.max(np.abs(r.control)) < 1e-8


def test_small_gust_response_agrees_with_the_linear_model(bwb, lin110, lqr110):
    """Two independent routes: the nonlinear model stepped by ROS2, the linear model discretised exactly. For a
    gust 100 times weaker than the thesis's the responses must coincide to the integration error (h = 1.25 ms;
    the linear response is exact for its zero-order-hold gust)."""
    t = np.arange(0.0, 1.0 + 1e-9, 0.00125)
    wg, wgd = gust(bwb, lin110, t, 0.036)
    res = simulate(bwb, [GustCase(lin110, None, wg, wgd), GustCase(lin110, lqr110, wg, wgd)], t)
    for r, lqr in zip(res, (None, lqr110)):
        lin = ff.linear_response(bwb, lin110, lqr, t, wg, wgd, actuator_time=0.02)
        for k in ("pitch", "tip_displacement", "root_moment"):
            scale = np.max(np.abs(lin.y[k]))
            assert scale > 0
            assert np.max(np.abs(r.y[k] - lin.y[k])) < 0.03 * scale, k
        if lqr is not None:
            np.testing.assert_allclose(r.control, lin.control, atol=0.03 * np.max(np.abs(lin.control)))


def test_batch_members_do_not_interact(bwb, lin110, lqr110):
    t = np.arange(0.0, 0.3 + 1e-9, 0.005)
    wg, wgd = gust(bwb, lin110, t, 3.6)
    both = simulate(bwb, [GustCase(lin110, None, wg, wgd), GustCase(lin110, lqr110, wg, wgd)], t)
    alone = simulate(bwb, [GustCase(lin110, lqr110, wg, wgd)], t)
    # equal to round-off (amplified to ~1e-8 by the finite difference of the convective term; B = 1 takes a
    # symmetric solver path): coupling between members would show at the size of the response itself
    np.testing.assert_allclose(both[1].x, alone[0].x, rtol=1e-6, atol=1e-9)
    assert np.max(np.abs(both[0].x - both[1].x)) > 1e-4            # and the two cases really differ


def test_full_size_gust_converges_at_second_order(bwb, lin110):
    """The thesis's gust (3.6 m/s), open loop: pitch and root moment at 0.6 s from h, h/2, h/4; successive
    differences fall by ~4 (second order)."""
    vals = []
    for h in (0.01, 0.005, 0.0025):
        t = np.arange(0.0, 0.6 + 1e-9, h)
        wg, wgd = gust(bwb, lin110, t, 3.6)
        r = simulate(bwb, [GustCase(lin110, None, wg, wgd)], t)[0]
        vals.append([r.y["pitch"][-1], r.y["root_moment"][-1]])
    vals = np.array(vals)
    ratio = np.abs(vals[0] - vals[1]) / np.abs(vals[1] - vals[2])
    assert np.all((ratio > 2.5) & (ratio < 6.0)), (vals, ratio)


def test_closed_loop_refresh_matches_the_matrix_recomputed_every_step(bwb, lin110, lqr110):
    """With the LQR in the loop ROS2 needs its matrix near the current Jacobian. Recomputed after 0.005 1/m of
    strain against the matrix recomputed at every step (a Rosenbrock method proper), full gust, h = 10 ms, first
    0.4 s: within 10 %; the trim matrix kept throughout is measurably worse, the default threshold in between."""
    t = np.arange(0.0, 0.4 + 1e-9, 0.01)
    wg, wgd = gust(bwb, lin110, t, 3.6)
    case = [GustCase(lin110, lqr110, wg, wgd)]
    exact = simulate(bwb, case, t, refresh_pitch=-1.0, refresh_strain_closed_loop=-1.0)[0]
    fine = simulate(bwb, case, t, refresh_strain_closed_loop=0.005)[0]
    default = simulate(bwb, case, t)[0]
    frozen = simulate(bwb, case, t, refresh_pitch=np.inf, refresh_strain_closed_loop=np.inf)[0]
    assert exact.jacobian_refreshes == len(t) - 1 and frozen.jacobian_refreshes == 0
    scale = np.max(np.abs(exact.y["root_moment"]))
    err = {r: np.max(np.abs(r_.y["root_moment"] - exact.y["root_moment"])) / scale
           for r, r_ in (("fine", fine), ("default", default), ("frozen", frozen))}
    assert err["fine"] < 0.1 and err["frozen"] > 2 * err["fine"], err
    assert err["default"] <= err["frozen"] + 1e-12, err


def test_servo_keeps_the_lqr_loop_stable_and_removes_its_fast_pole(lin110, lqr110):
    """Without a servo the LQR loop has an eigenvalue near 3e5 rad/s; a 20 ms servo leaves the slowest decay
    nearly unchanged and brings the fastest eigenvalue back to the structure's (~1.5e4 rad/s)."""
    bare = np.linalg.eigvals(ff.closed_loop_matrix(lin110, lqr110))
    servo = np.linalg.eigvals(ff.closed_loop_matrix(lin110, lqr110, actuator_time=0.02))
    growth = lambda e: e.real[np.abs(e) > 1e-8].max()
    assert growth(bare) < 0 and growth(servo) < 0
    assert abs(growth(servo) - growth(bare)) < 0.05 * abs(growth(bare))
    assert np.abs(bare).max() > 1e5 and np.abs(servo).max() < 2e4


def test_divergence_stops_cleanly_and_names_case_and_time(bwb, lin110):
    t = np.arange(0.0, 0.5 + 1e-9, 0.005)
    wg, wgd = gust(bwb, lin110, t, 3.6)
    case = GustCase(lin110, None, wg, wgd, name="open loop 110")
    with pytest.raises(SimulationDiverged, match=r"open loop 110: diverged at t = 0\.\d+ s \(strain") as info:
        simulate(bwb, [case], t, max_strain=1e-3)
    partial = info.value.response
    # the short reason is the whole of it, parentheses included (not cut at its last "(")
    assert re.fullmatch(r"strain deviation beyond 0\.001 1/m \(free strain \d+\)", info.value.reason), info.value.reason
    assert 0 < info.value.time < 0.5 and len(partial.t) < len(t)
    assert np.all(np.isfinite(partial.x))
    # on_divergence="stop": the other member of the batch runs on to the end
    res = simulate(bwb, [case, GustCase(lin110, name="at trim")], t, max_strain=1e-3, on_divergence="stop")
    assert res[0].diverged and len(res[0].t) < len(t)
    assert res[1].diverged is None and len(res[1].t) == len(t)


def test_bad_input(bwb, lin110):
    t = np.arange(0.0, 0.1, 0.005)
    with pytest.raises(ValueError, match="wg must have shape"):
        simulate(bwb, [GustCase(lin110, None, np.zeros((3, bwb.ns)), None, name="bad")], t)
    with pytest.raises(ValueError, match="uniform"):
        simulate(bwb, [GustCase(lin110)], [0.0, 0.1, 0.3])
    with pytest.raises(ValueError, match="on_divergence"):
        simulate(bwb, [GustCase(lin110)], t, on_divergence="ignore")
    with pytest.raises(ValueError, match="no cases"):
        simulate(bwb, [], t)
    with pytest.raises(ValueError, match="actuator_time"):
        simulate(bwb, [GustCase(lin110)], t, actuator_time=0.0)


def test_round_off_twins_stay_together_in_a_smooth_run_and_measure_a_real_nudge(bwb, lin110, lqr110):
    """Without clipping the closed loop is smooth: a 1e-12 twin stays within round-off of its run, while a
    1e-3 nudge (the same measure) is seen; mismatched inputs are refused."""
    t = np.arange(0.0, 0.5 + 1e-9, 0.005)
    cases = [GustCase(lin110, lqr110, *gust(bwb, lin110, t, 0.36), name="gentle")]
    runs = simulate(bwb, cases, t)
    tiny = round_off_twins(bwb, cases, runs, t, 1e-12)[0]
    assert tiny.parting_time is None and tiny.largest_gap < 1e-6 and max(tiny.peak_gaps.values()) < 1e-8
    assert tiny.twin.name == "gentle twin" and tiny.saturated == (0.0, 0.0)
    nudged = round_off_twins(bwb, cases, runs, t, 1e-3)[0]
    assert nudged.largest_gap > 1e3 * tiny.largest_gap
    with pytest.raises(ValueError, match="1 cases but 0 runs"):
        round_off_twins(bwb, cases, [], t)
    with pytest.raises(ValueError, match="strain_rate"):
        round_off_twins(bwb, cases, runs, t, 0.0)
