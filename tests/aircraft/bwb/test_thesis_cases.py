"""Reading the thesis's claims from responses (aselib.aircraft.bwb.thesis_cases), on synthetic runs whose answers
are known."""
from dataclasses import dataclass, field

import numpy as np
import pytest

from aselib.aircraft.bwb.thesis_cases import departure_time, quantitative_claims

T = np.linspace(0.0, 10.0, 2001)


@dataclass
class Run:
    pitch: np.ndarray
    moment_amplitude: float = 100.0
    elevon_deg: float = 0.0
    diverged: str = ""
    t: np.ndarray = field(default_factory=lambda: T.copy())

    def __post_init__(self):
        self.y = {"pitch": self.pitch, "root_moment": self.moment_amplitude * np.sin(3 * T),
                  "tip_displacement": 0.01 * np.sin(3 * T), "plunge": 0 * T}
        self.control = np.radians(self.elevon_deg) * np.sin(2 * np.pi * 5 * T)[:, None]


def sine(periods_in_4s, amp_deg=1.0):
    return np.radians(amp_deg) * np.sin(2 * np.pi * periods_in_4s / 4.0 * T + 0.1)


@dataclass
class Trim:
    theta: float = 0.0


def test_departure_time_is_the_first_pass_of_the_pitch_limit_or_the_stop():
    ramp = Run(np.radians(-10.0) * T)                   # -10 deg/s: passes 60 deg at 6 s
    assert departure_time(ramp, 60.0) == pytest.approx(6.0, abs=0.01)
    assert departure_time(Run(sine(3)), 60.0) is None
    assert departure_time(Run(sine(3), diverged="state beyond limit"), 60.0) == pytest.approx(10.0)


def test_quantitative_readings_recover_the_synthetic_answers():
    responses = {("discrete", 90.0): (Run(sine(7, 2.5), 300.0), Run(sine(3, 0.8), 200.0, elevon_deg=4.0)),
                 ("discrete", 110.0): (Run(sine(11)), Run(sine(5), elevon_deg=4.0)),
                 ("discrete", 120.0): (Run(np.radians(-15.0) * T), Run(sine(2), 10.0, elevon_deg=4.0)),
                 ("dryden", 120.0): (Run(sine(2), 500.0), Run(sine(2), 50.0, elevon_deg=8.0))}
    sims = {("nogust", 120, "ol"): Run(sine(1)), ("nogust", 120, "cl"): Run(sine(1), 10.0)}
    got = {r.key: r for r in quantitative_claims(responses, sims, {120.0: Trim()}, 4.0, 60.0, {}, 112.0)}
    assert got["discrete.speed_90.pitch_periods.open_loop"].value == 7
    assert got["discrete.speed_90.pitch_periods.closed_loop"].value == 3
    assert got["discrete.speed_110.pitch_periods.open_loop"].value == 11
    assert got["discrete.speed_90.frequency_ratio"].value == pytest.approx(3 / 7)
    assert got["discrete.speed_90.pitch_amplitude.open_loop"].value == pytest.approx(2.5, rel=1e-3)
    assert got["discrete.speed_90.root_moment_reduction"].value == pytest.approx(100.0, rel=1e-3)
    assert got["discrete.speed_120.root_moment_reduction_factor"].value == pytest.approx(10.0, rel=1e-3)
    assert got["dryden.speed_120.root_moment_reduction_factor"].value == pytest.approx(10.0, rel=1e-3)
    assert got["elevator_jump.max"].value == pytest.approx(8.0, rel=1e-3)
    assert got["discrete.speed_90.elevator_max"].value == pytest.approx(4.0, rel=1e-3)
    # the 1-cos open loop at 120 m/s passes 60 deg at 4 s; the no-gust one never does
    assert got["discrete.speed_120.open_loop.unflyable_time"].value == pytest.approx(4.0, abs=0.01)
    assert "first in the 1-cos gust" in got["discrete.speed_120.open_loop.unflyable_time"].note


def test_claim_evidence_reads_growth_rates_periods_and_checks():
    from types import SimpleNamespace

    from aselib.aircraft.bwb.thesis_cases import THESIS_CLAIMS, claim_evidence

    speeds = [100.0, 110.0, 120.0, 125.0]
    growth = [-1.0, -0.5, 0.5, 1.0]                     # the oscillatory root crosses between 110 and 120 m/s
    roots = [np.array([g + 30j, g - 30j, -0.01 + 0.05j, -0.01 - 0.05j, -5.0]) for g in growth]
    studies = {U: SimpleNamespace(open_loop=g, lqr=-0.2) for U, g in zip([110.0, 120.0, 125.0], growth[1:])}
    D = {(k, U): (Run(sine(7 if U == 90.0 else 11, 2.0), 300.0), Run(sine(3, 0.5), 100.0, elevon_deg=4.0))
         for k in ("discrete", "dryden") for U in (90.0, 110.0, 120.0)}
    Y = {("nogust", U, loop): Run(sine(1), 50.0 if loop == "cl" else 200.0, elevon_deg=1.0)
         for U in (120, 125) for loop in ("ol", "cl")}
    ev = claim_evidence(speeds, roots, studies, {90.0: -0.1}, D, Y, 115.0, 60.0)
    assert set(ev) == set(THESIS_CLAIMS)
    np.testing.assert_allclose(ev["bending_stable_at_100"].values, growth)
    np.testing.assert_allclose(ev["rigid_modes_stable"].values, -0.01)
    assert ev["discrete_90.lqr_fewer_periods"].values == {"closed": 3, "open": 7}
    assert ev["discrete_90.open_loop_stable"].observed is True
    assert ev["discrete_90.root_moment_reduced"].values["closed"] == pytest.approx(100.0, rel=1e-3)
    np.testing.assert_allclose(ev["controller_fails_125"].values, -0.2)
    # closed loop stable at every speed examined (up to 125 m/s), open-loop instability at 115 m/s: delayed
    assert ev["delays_instability"].values == {"closed": 125.0, "open": 115.0}
    assert ev["rigid_states_no_benefit"].values is None and ev["rigid_states_no_benefit"].observed is None



def test_with_twins_replaces_exactly_the_dryden_closed_loops_and_changes_their_claims():
    from types import SimpleNamespace

    from aselib.aircraft.bwb.thesis_cases import claim_evidence, with_twins

    D = {(k, U): (Run(sine(7, 2.0), 300.0), Run(sine(3, 0.5), 100.0)) for k in ("discrete", "dryden")
         for U in (90.0, 110.0, 120.0)}
    sims = {(k, U, loop): D[(k, U)][loop == "cl"] for (k, U) in D for loop in ("ol", "cl")}
    sims.update({("nogust", U, loop): Run(sine(1)) for U in (120, 125) for loop in ("ol", "cl")})
    twin = Run(sine(3, 0.5), 1000.0)                    # a twin whose closed loop is 10x the open loop's moment
    responses2, sims2 = with_twins(D, sims, {120.0: twin})
    assert responses2[("dryden", 120.0)] == (D[("dryden", 120.0)][0], twin) and sims2[("dryden", 120.0, "cl")] is twin
    assert all(responses2[k] is D[k] for k in D if k != ("dryden", 120.0))
    assert all(sims2[k] is sims[k] for k in sims if k != ("dryden", 120.0, "cl"))
    assert D[("dryden", 120.0)][1] is not twin and sims[("dryden", 120.0, "cl")] is not twin   # inputs untouched
    roots = [np.array([-1.0 + 30j, -1.0 - 30j, -0.01 + 0.05j, -0.01 - 0.05j, -5.0])] * 2
    studies = {U: SimpleNamespace(open_loop=-0.5, lqr=-0.2) for U in (110.0, 120.0, 125.0)}
    read = lambda r, s: claim_evidence([100.0, 125.0], roots, studies, {90.0: -0.1}, r, s, np.nan, 60.0)
    assert read(D, sims)["gust_profile_indifferent"].observed is True
    assert read(responses2, sims2)["gust_profile_indifferent"].observed is False   # the twin's reading differs
    with pytest.raises(KeyError, match="110"):
        with_twins({}, {}, {110.0: twin})

# --- the thesis's runs in parallel batches, their round-off twins, and the figure of one case -------------------
from aselib.aircraft.bwb import flight as ff  # noqa: E402
from aselib.aircraft.bwb.simulation import GustCase, round_off_twins, simulate  # noqa: E402
from aselib.aircraft.bwb.thesis_cases import plot_responses, simulate_parallel, twin_case, twin_gap  # noqa: E402
from aselib.datafile import DATA_DIR  # noqa: E402
from aselib.pipeline.sweep import map_cases  # noqa: E402


@pytest.fixture(scope="module")
def small_runs():
    """A model, three different short cases (open loop in a gust, LQR in a gust, LQR after a pitch-rate kick)."""
    model = ff.SymmetricFlexibleAircraft.from_yaml(DATA_DIR / "09_bwb_lqr_model.yaml", 6096.0, n_inflow=3,
                                                   stiffness_damping=1e-4)
    lin = model.linearize(model.trim(110.0))
    lqr = ff.strain_lqr(lin, 0.01, 0.1, np.radians(10.0))
    t = np.arange(0.0, 0.15 + 1e-9, 0.005)
    wg, wgd = ff.discrete_gust_inputs(model, lin.trim, t, 3.6, 25.0, 0.0)
    kick = np.zeros(model.nx)
    kick[model.index["beta"].start + 2] = np.radians(1.0)
    cases = [GustCase(lin, None, wg, wgd, name="gust ol"), GustCase(lin, lqr, wg, wgd, name="gust cl"),
             GustCase(lin, lqr, dx0=kick, name="kick cl")]
    return model, cases, t


def test_parallel_batches_give_each_case_its_own_response_wherever_they_run(small_runs):
    """Split into two batches and run in two worker processes, every case has, to the last bit, the response it
    has alone in this process; the order of the cases is kept."""
    model, cases, t = small_runs
    alone = [simulate(model, [c], t)[0] for c in cases]
    for batches, mapper in ((2, lambda f, xs: map_cases(f, xs, workers=2)), (None, None), (1, None)):
        got = simulate_parallel(model, cases, t, batches, mapper=mapper)
        assert [r.name for r in got] == [c.name for c in cases]
        for r, a in zip(got, alone):
            assert np.array_equal(r.x, a.x) and np.array_equal(r.control, a.control)
    assert np.max(np.abs(alone[0].x - alone[1].x)) > 1e-6          # the cases really differ
    with pytest.raises(ValueError, match="batches"):
        simulate_parallel(model, cases, t, 0)
    with pytest.raises(ValueError, match="no cases"):
        simulate_parallel(model, [], t)


def test_twins_run_with_the_batch_measure_what_round_off_twins_measures(small_runs):
    """The twin of twin_case, simulated with the runs and measured by twin_gap, is simulation.round_off_twins's
    (which simulates the twins itself): the same twin and every field of the gap identical; a 1e-3 nudge shows."""
    model, cases, t = small_runs
    cl = cases[1:]
    for nudge in (1e-12, 1e-3):
        runs = simulate_parallel(model, cl + [twin_case(model, c, nudge) for c in cl], t, 2)
        mine = [twin_gap(model, r, tw) for r, tw in zip(runs[:len(cl)], runs[len(cl):])]
        ref = round_off_twins(model, cl, runs[:len(cl)], t, nudge)
        for a, b in zip(mine, ref):
            assert (a.name, a.parting_time, a.largest_gap, a.peak_gaps, a.saturated) == \
                   (b.name, b.parting_time, b.largest_gap, b.peak_gaps, b.saturated)
            assert a.twin.name == b.twin.name == a.name + " twin" and np.array_equal(a.twin.x, b.twin.x)
        if nudge == 1e-12:
            tiny = max(g.largest_gap for g in mine)
    assert max(g.largest_gap for g in mine) > 1e3 * tiny
    with pytest.raises(ValueError, match="strain_rate"):
        twin_case(model, cases[0], 0.0)


def test_plot_responses_draws_the_runs_it_is_given_and_marks_a_stopped_run():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ol, cl = Run(sine(3, 2.0), 300.0, diverged="x: diverged at t = 9 s (pitch beyond 120 deg)"), \
        Run(sine(5), 100.0, elevon_deg=4.0)
    fig, arrays = plot_responses("1-cos gust, 90 m/s", ol, cl, ref=Run(sine(5), 90.0), t_end=10.0)
    axes = fig.axes
    assert len(axes) == 5 and axes[0].get_title() == "1-cos gust, 90 m/s (nonlinear model)"
    for ax, (key, scale) in zip(axes, (("plunge", 1.0), ("pitch", np.degrees(1.0)), ("tip_displacement", 1.0),
                                       ("root_moment", 1.0))):
        drawn = [line.get_ydata() for line in ax.get_lines()]
        assert len(drawn) == 3                                        # open loop, LQR, linear model
        np.testing.assert_array_equal(drawn[0], scale * ol.y[key])
        np.testing.assert_array_equal(drawn[1], scale * cl.y[key])
        np.testing.assert_array_equal(arrays[f"ol_{key}"], ol.y[key])
    np.testing.assert_allclose(axes[4].get_lines()[0].get_ydata(), np.degrees(cl.control[:, 0]))
    np.testing.assert_array_equal(arrays["cl_elevon"], cl.control[:, 0])
    assert [a.get_text() for a in axes[1].texts] == ["run stopped: pitch beyond 120 deg"]
    plt.close(fig)
