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


def test_controller_loop_feeds_the_computed_reduction_back(cfg):
    """Small wing problem, two outer iterations: the second optimisation uses R of the first; each optimum's
    manoeuvre point flies at the load factor its r gives; R is recomputed from that optimum's own synthesis."""
    from aselib.datafile import load_parameters

    design04 = load_parameters(hd.DESIGN_FILE)
    fly = dict(weights=hd.HaleDesignWeights.from_file(), n_synthesis_modes=int(design04.si("synthesis_model.n_modes")),
               n_simulation_modes=int(design04.si("simulation_model.n_modes")), speed=80.0, altitude=2000.0,
               cases=[("maneuver", 80.0, 20.0, 0.02)], altitude_command=100.0, gust_amplitude=1.0,
               gust_length=100.0, gust_start=1.0, stress_weight_factor=100.0)
    settings = dict(num_y=7, n_twist_cp=2, n_thickness_cp=2, load_alleviation_reduction=0.3)
    loop = md.controller_in_the_loop(settings, None, fly, 0.3, tol=1e-9, max_iter=2)
    assert loop.reductions.size == 2 and not loop.converged
    assert loop.reductions[1] == pytest.approx(np.clip(loop.computed[0], 0, 0.95))
    for r, R, res in zip(loop.reductions, loop.computed, loop.results):
        assert res.state.point("maneuver").load_factor == pytest.approx(mdo.alleviated_load_factor(2.5, r))
        assert res.state.point("gust").load_factor == pytest.approx(
            mdo.alleviated_load_factor(res.state.n_gust, 0.3))
    c_last = mdo.MDOConfig.from_file(**settings, maneuver_alleviation_reduction=float(loop.reductions[-1]))
    again = md.fly_design(loop.final.state, c_last, **fly)
    assert md.maneuver_load_reduction(again.responses, 80.0) == pytest.approx(loop.computed[-1], rel=1e-9)
    with pytest.raises(ValueError, match="maneuver_alleviation_reduction"):
        md.controller_in_the_loop({**settings, "maneuver_alleviation_reduction": 0.2}, None, fly, 0.3)
