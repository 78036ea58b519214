"""The dynamic model of an optimised wing (aselib.aircraft.hale.mdo_flight, slide 76): two independent structural models of the
same wing agree, and the two controllers are what they claim to be."""
import numpy as np
import pytest

from aselib.aircraft.hale import norm_design as hd
from aselib.aircraft.hale import mdo
from aselib.aircraft.hale import mdo_flight as md
from aselib.control import norm_lmi
from aselib.aircraft.hale.model import build_hale_model
from aselib.control.generalized_plant import GeneralizedPlant


@pytest.fixture(scope="module")
def cfg():
    return mdo.MDOConfig.from_file()


@pytest.fixture(scope="module")
def tapered_state(cfg):
    """The baseline planform with a tapering wall and twist (not a constant: exercises the element mapping)."""
    design = mdo.WingDesign(cfg.span0 * 1.05, 0.95, np.array([-3.0, -1.0, 0.5, 0.0]),
                            np.array([0.01, 0.02, 0.035, 0.05]))
    return mdo.analyse(cfg, design)


def test_wing_of_the_dynamic_model_is_the_optimisation_s_wing(cfg, tapered_state):
    """Span, area and the wing mass, computed independently by OpenAeroStruct (tube elements) and by notebook 02's
    beam (its own tube sections and non-structural masses), agree; the walls are those of the elements."""
    st = tapered_state
    ac = md.design_aircraft(st, cfg, n_modes=4)
    assert ac.data["geometry.wing_span"] == pytest.approx(st.design.span)
    assert ac.wing.area == pytest.approx(st.S_planform, rel=1e-9)
    assert ac.wing_mass == pytest.approx(st.wing_mass, rel=1e-3)
    assert ac.mass == pytest.approx(cfg.fixed_mass + st.wing_mass, rel=1e-9)
    half = st.design.span / 2
    mid = 0.5 * (ac.wing.y_edges[:-1] + ac.wing.y_edges[1:])
    centres = 0.5 * (st.y_nodes[:-1] + st.y_nodes[1:]) / half
    # the wall: OpenAeroStruct's element walls at its element centres, linear in between, constant outside
    np.testing.assert_allclose(ac.wall, np.interp(np.abs(mid) / half, centres, st.thickness))
    right = (mid / half > centres[0]) & (mid / half < centres[-1])          # one half wing, between the centres
    assert np.all(np.abs(np.diff(ac.wall[right][np.argsort(mid[right])])) > 1e-6)   # no flat steps
    root_strip = np.argmin(np.abs(mid))
    tip_strip = np.argmax(np.abs(mid))
    assert ac.wing.incidence[tip_strip] - ac.wing.incidence[root_strip] < np.radians(-1.0)   # washed out


def test_off_law_is_the_h2_optimum_and_on_law_trades_tracking_for_stress(cfg, tapered_state):
    """OFF is the tracking channel's H2 optimum, so the ON law's tracking H2 norm (computed from its closed loop)
    cannot be lower; both loops are stable; the ON law lowers the stress channel's energy-to-peak norm."""
    import control as ct

    ac = md.design_aircraft(tapered_state, cfg, n_modes=4)
    weights = hd.HaleDesignWeights.from_file()
    model = build_hale_model(80.0, 2000.0, 4, "unified", aircraft=ac, aero="quasi_steady", gust_delay=False)
    ctl = md.design_controllers(model, weights)
    P: GeneralizedPlant = ctl.plant

    def closed(K, channel):
        Bw, Cz, Dzw, Dzu = P.channel(channel)
        return ct.ss(P.A + P.B_u @ K, Bw, Cz + Dzu @ K, Dzw)

    norms = {}
    for name, K in ctl.gains.items():
        tracking = closed(K, "tracking")
        assert np.max(np.linalg.eigvals(tracking.A).real) < 0
        norms[name] = ct.norm(tracking, 2)       # python-control, independent of the synthesis
        norms[name, "hg"] = norm_lmi.hg_norm(closed(K, "stress"))
    off, on = md.LOAD_ALLEVIATION_OFF, md.LOAD_ALLEVIATION_ON
    assert norms[off] == pytest.approx(ctl.levels[off], rel=1e-6)
    assert norms[on] >= norms[off] * (1 - 1e-9)
    assert norms[on, "hg"] < norms[off, "hg"]


def test_simulate_cases_names_an_unknown_case_kind():
    with pytest.raises(ValueError, match="case kind must be 'maneuver' or 'gust', got 'climb'"):
        hd.simulate_cases(lambda V: None, {}, None, None, {}, None, [("climb", 80.0, 1.0, 0.1)],
                          altitude_command=1.0, gust_amplitude=1.0, gust_length=1.0, gust_start=0.0)


def test_fly_design_returns_the_two_laws_and_the_fixed_controls(cfg, tapered_state):
    flight = md.fly_design(tapered_state, cfg, hd.HaleDesignWeights.from_file(), n_synthesis_modes=2,
                           n_simulation_modes=3, speed=80.0, altitude=2000.0,
                           cases=[("maneuver", 80.0, 2.0, 0.05), ("gust", 80.0, 2.0, 0.01)], altitude_command=10.0,
                           gust_amplitude=1.0, gust_length=30.0, gust_start=0.2)
    laws = (md.LOAD_ALLEVIATION_OFF, md.LOAD_ALLEVIATION_ON, md.CONTROLS_FIXED)
    assert set(flight.responses) == {(kind, 80.0, law) for kind in ("maneuver", "gust") for law in laws}
    fixed = flight.responses[("gust", 80.0, md.CONTROLS_FIXED)]
    assert np.all(fixed["elevator"] == 0) and np.abs(fixed["load_factor"]).max() > 0
    climb = flight.responses[("maneuver", 80.0, md.LOAD_ALLEVIATION_OFF)]["altitude"]
    assert 0.5 < climb[-1] < 10.0                       # after 2 s the tracking law is on its way to 10 m
    assert all(np.max(p.real) < 1e-3 for p in flight.poles.values())


def test_maneuver_load_reduction_is_the_removed_fraction_of_the_increment():
    """ON = trim + 0.6 (OFF - trim) at every station removes 40 % of the increment above trim, whatever the trim."""
    y = np.linspace(0, 1, 9)
    trim = 1e8 * (1 - y) ** 2
    off = trim + 2e8 * (1 - y)
    responses = {("maneuver", 80.0, md.LOAD_ALLEVIATION_OFF): {"max_stress": off},
                 ("maneuver", 80.0, md.LOAD_ALLEVIATION_ON): {"max_stress": trim + 0.6 * (off - trim)},
                 ("maneuver", 80.0, md.CONTROLS_FIXED): {"max_stress": trim}}
    assert md.maneuver_load_reduction(responses, 80.0) == pytest.approx(0.4, rel=1e-12)
    responses[("maneuver", 80.0, md.LOAD_ALLEVIATION_ON)] = {"max_stress": off}
    assert md.maneuver_load_reduction(responses, 80.0) == pytest.approx(0.0, abs=1e-12)
    with pytest.raises(KeyError):
        md.maneuver_load_reduction(responses, 70.0)


def test_fixed_point_step_substitutes_first_then_solves_a_linear_map_exactly():
    """For R(r) = a + b r (per channel) the secant through two iterates is the line itself: the third iterate is the
    fixed point a / (1 - b) exactly; a channel that did not move takes the substitution r = R(r)."""
    a, b = np.array([0.2, 0.5]), np.array([0.3, -0.4])
    R = lambda r: a + b * r                                    # noqa: E731
    r0 = np.array([0.31, 0.31])
    r1 = md.fixed_point_step([r0], [R(r0)])
    np.testing.assert_allclose(r1, R(r0))
    r2 = md.fixed_point_step([r0, r1], [R(r0), R(r1)])
    np.testing.assert_allclose(r2, a / (1 - b), rtol=1e-12)
    np.testing.assert_allclose(R(r2), r2, rtol=1e-12)
    still = md.fixed_point_step([[0.3, 0.1], [0.3, 0.2]], [[0.4, 0.15], [0.4, 0.25]])
    assert still[0] == pytest.approx(0.4)                      # channel 0 did not move: substitution
    assert md.fixed_point_step([[0.5]], [[1.5]])[0] == pytest.approx(0.95)   # clipped
    with pytest.raises(ValueError, match="one shape"):
        md.fixed_point_step([[0.1, 0.2]], [[0.1]])


@pytest.fixture(scope="module")
def gla_design():
    from aselib.aircraft.hale import gust_alleviation as gla
    return gla.load_gla_design()


def test_mpc_on_a_candidate_wing_lowers_the_root_stress(cfg, tapered_state, gla_design):
    """Notebook 03's MPC designed on notebook 02's model of a candidate wing lowers the peak incremental root stress
    of a 1-cos gust against the controls held, within its surface limits; the open-loop peak agrees with an
    independent simulation of the same sampled plant (python-control), and a larger gust that saturates the
    surfaces is alleviated less."""
    import control as ct

    small = md.gust_load_reduction(tapered_state, cfg, gla_design, md.GustSpec(5.0, duration=1.0))
    assert 0.05 < small.reduction < 1.0
    assert small.peak_closed < small.peak_open
    assert small.reduction == pytest.approx(1 - small.peak_closed / small.peak_open, rel=1e-12)
    assert np.all(small.peak_surfaces <= gla_design.u_max + 1e-9)
    held = small.runs["no_gla"]
    assert np.all(held.u == 0)
    plant = md_plant(tapered_state, cfg, gla_design)           # inputs [elevator, aileron, gust]
    resp = ct.forced_response(ct.ss(plant.A, plant.B[:, 2:3], plant.C, plant.D[:, 2:3], gla_design.dt),
                              U=held.gust[None, :])
    root = list(plant.output_labels).index("root_stress")
    assert np.max(np.abs(resp.outputs[root])) == pytest.approx(small.peak_open, rel=1e-9)
    big = md.gust_load_reduction(tapered_state, cfg, gla_design, md.GustSpec(20.0, duration=1.0))
    assert big.peak_surfaces.max() == pytest.approx(gla_design.u_max.max(), rel=1e-6)     # saturated
    assert big.reduction < small.reduction
    with pytest.raises(ValueError, match="exactly one of duration"):
        md.GustSpec(5.0)
    with pytest.raises(ValueError, match="controller must be"):
        md.gust_load_reduction(tapered_state, cfg, gla_design, md.GustSpec(5.0, duration=1.0), controller="lqr")


def md_plant(state, cfg, design):
    """The sampled plant of notebook 03's setup on the wing of `state` (built as gust_load_reduction builds it)."""
    from aselib.aircraft.hale import gust_alleviation as gla
    setup = gla.build_setup_from_design(design, md.design_aircraft(state, cfg, n_modes=design.plant_modes),
                                        md.design_aircraft(state, cfg, n_modes=design.model_modes))
    return setup.plant_d


def test_gust_spec_duration_in_mean_chords(tapered_state):
    spec = md.GustSpec(16.8, length_chords=25.0)
    chord = tapered_state.S_planform / tapered_state.design.span
    assert spec.duration_for(tapered_state, 80.0) == pytest.approx(25.0 * chord / 80.0)
    assert md.GustSpec(5.0, duration=1.0).duration_for(tapered_state, 80.0) == 1.0


def test_controller_loop_reaches_the_fixed_point_of_both_reductions(cfg, gla_design):
    """Small wing problem: the loop's second optimisation uses R of the first at both points; each optimum flies
    its manoeuvre and gust points at the load factors its r give; at the end, R recomputed independently on the
    last optimum (a fresh synthesis and MPC design) equals r within the tolerance."""
    from aselib.datafile import load_parameters

    design04 = load_parameters(hd.DESIGN_FILE)
    fly = dict(weights=hd.HaleDesignWeights.from_file(), n_synthesis_modes=int(design04.si("synthesis_model.n_modes")),
               n_simulation_modes=int(design04.si("simulation_model.n_modes")), speed=80.0, altitude=2000.0,
               cases=[("maneuver", 80.0, 20.0, 0.02)], altitude_command=100.0, gust_amplitude=1.0,
               gust_length=100.0, gust_start=1.0, stress_weight_factor=100.0)
    gust = dict(design=gla_design, gust=md.GustSpec(5.0, duration=1.0))
    settings = dict(num_y=7, n_twist_cp=2, n_thickness_cp=2)
    tol = 2e-3
    loop = md.controller_in_the_loop(settings, None, fly, 0.3, gust=gust, tol=tol, max_iter=4)
    assert loop.channels == ("maneuver", "gust") and loop.converged and loop.iterations >= 2
    for ch in loop.channels:
        assert loop.reductions[ch][1] == pytest.approx(np.clip(loop.computed[ch][0], 0, 0.95))
    for k, res in enumerate(loop.results):
        st = res.state
        assert st.point("maneuver").load_factor == pytest.approx(
            mdo.alleviated_load_factor(2.5, loop.reductions["maneuver"][k]))
        assert st.point("gust").load_factor == pytest.approx(
            mdo.alleviated_load_factor(st.n_gust, loop.reductions["gust"][k]))
    r_m, r_g = loop.reductions["maneuver"][-1], loop.reductions["gust"][-1]
    c_last = mdo.MDOConfig.from_file(**settings, maneuver_alleviation_reduction=float(r_m),
                                     load_alleviation_reduction=float(r_g))
    R_m = md.maneuver_load_reduction(md.fly_design(loop.final.state, c_last, **fly).responses, 80.0)
    R_g = md.gust_load_reduction(loop.final.state, c_last, **gust).reduction
    assert R_m == pytest.approx(loop.computed["maneuver"][-1], rel=1e-9)
    assert R_g == pytest.approx(loop.computed["gust"][-1], rel=1e-9)
    assert abs(R_m - r_m) <= tol and abs(R_g - r_g) <= tol and loop.residual() <= tol
    with pytest.raises(ValueError, match="maneuver_alleviation_reduction"):
        md.controller_in_the_loop({**settings, "maneuver_alleviation_reduction": 0.2}, None, fly, 0.3)
    with pytest.raises(ValueError, match="load_alleviation_reduction"):
        md.controller_in_the_loop({**settings, "load_alleviation_reduction": 0.2}, None, fly, 0.3, gust=gust)
    with pytest.raises(ValueError, match="one value per computed reduction"):
        md.controller_in_the_loop(settings, None, fly, (0.3, 0.3, 0.3), gust=gust)


def test_controller_loop_without_the_gust_holds_its_reduction(cfg):
    """Manoeuvre only (the gust's r held): one channel, and the held value is reported."""
    from aselib.datafile import load_parameters

    design04 = load_parameters(hd.DESIGN_FILE)
    fly = dict(weights=hd.HaleDesignWeights.from_file(), n_synthesis_modes=int(design04.si("synthesis_model.n_modes")),
               n_simulation_modes=int(design04.si("simulation_model.n_modes")), speed=80.0, altitude=2000.0,
               cases=[("maneuver", 80.0, 20.0, 0.02)], altitude_command=100.0, gust_amplitude=1.0,
               gust_length=100.0, gust_start=1.0, stress_weight_factor=100.0)
    settings = dict(num_y=7, n_twist_cp=2, n_thickness_cp=2, load_alleviation_reduction=0.3)
    loop = md.controller_in_the_loop(settings, None, fly, 0.3, tol=1e-9, max_iter=1)
    assert loop.channels == ("maneuver",) and loop.gust == [] and not loop.converged
    np.testing.assert_allclose(loop.gust_reduction_used(), [0.3])
    assert loop.final.state.point("gust").load_factor == pytest.approx(
        mdo.alleviated_load_factor(loop.final.state.n_gust, 0.3))
