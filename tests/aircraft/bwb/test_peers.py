"""The BWB against its peers (aselib.aircraft.bwb.peers): reading the peers' tables and AeroBeams.jl's section."""
import numpy as np
import pytest
from scipy import linalg

from aselib.aero.strip import StripAerodynamics
from aselib.aircraft.bwb import flight as ff
from aselib.aircraft.bwb.peers import FlowNormalStrips, build_variant, crossing_bracket, implied_stiffness_damping
from aselib.aircraft.bwb.variants import ModelSettings
from aselib.pipeline.outputs import DATA_DIR
from aselib.structures.strain_beam import StrainBeam

STIFF = dict(EA=1e10, GJ=1e10, EI_flat=1e10, EI_edge=1e10, mass_per_length=1.0, i_xx=0.1)
RHO, U, CHORD, REF = 1.2, 50.0, 1.2, 0.4


def _beam(sweep_deg):
    L, s = 8.0, np.radians(sweep_deg)
    return StrainBeam.from_dict({"sections": {"s": STIFF}, "members": [
        {"name": "w", "section": "s", "n_elements": 4, "start": [0.0, 0.0, 0.0],
         "end": [L * np.cos(s), -L * np.sin(s), 0.0], "leading_edge": [0.0, 1.0, 0.0]}]})


def _surface(**extra):
    return [dict(member="w", chord=CHORD, chord_direction="streamwise", ref_axis=REF, cm0=0.05, cd0=0.01,
                 flap=dict(span=[0.0, 1.0], cl_delta=3.0, cm_delta=-0.4, cd_delta=0.01), **extra)]


def test_crossing_is_interpolated_and_bracketed_by_the_samples():
    """A straight growth curve crosses where the line does; the bracket is the two samples around it."""
    speeds = np.array([100.0, 105.0, 110.0, 115.0])
    c = crossing_bracket(speeds, 0.2 * (speeds - 108.0))
    assert c.speed == pytest.approx(108.0, abs=1e-12)
    assert (c.low, c.high) == (105.0, 110.0)
    assert np.isnan(crossing_bracket(speeds, -np.ones(4)).speed)
    # a curve that comes back down counts its first upward crossing only
    assert crossing_bracket(speeds, [-1.0, 1.0, -1.0, 1.0]).high == 105.0
    with pytest.raises(ValueError):
        crossing_bracket([100.0, 90.0], [0.0, 1.0])


def test_implied_damping_recovers_a_stiffness_proportional_damping_exactly():
    """Eigenvalues of M q'' + c K q' + K q = 0 (a random 4-DOF system, damping ratios up to ~0.3): every mode's
    real part and damped frequency give back c."""
    rng = np.random.default_rng(3)
    A = rng.normal(size=(4, 4))
    M = A @ A.T + 4 * np.eye(4)
    B = rng.normal(size=(4, 4))
    K = 1e3 * (B @ B.T + 4 * np.eye(4))
    c = 1.5e-2
    S = np.block([[np.zeros((4, 4)), np.eye(4)], [-linalg.solve(M, K), -c * linalg.solve(M, K)]])
    roots = linalg.eigvals(S)
    roots = roots[roots.imag > 0]
    assert np.max(-roots.real / np.abs(roots)) > 0.05        # not a vanishing-damping check
    np.testing.assert_allclose(implied_stiffness_damping(roots.imag / (2 * np.pi), roots.real), c, rtol=1e-9)


@pytest.mark.parametrize("sweep", [30.0, -20.0])
def test_flow_normal_axis_slope_is_the_tangent_of_the_sweep(sweep):
    strips = FlowNormalStrips(_beam(sweep), _surface(), n_inflow=2)
    np.testing.assert_allclose(strips.pitch_axis_slope, np.tan(np.radians(sweep)), rtol=1e-12)
    base = StripAerodynamics(_beam(sweep), _surface(), n_inflow=2)
    c = np.cos(np.radians(sweep))
    np.testing.assert_allclose(strips.cl_d, base.cl_d / c, rtol=1e-12)
    np.testing.assert_allclose(strips.cm0, base.cm0 / c, rtol=1e-12)


def test_unswept_flow_normal_strips_are_the_strips():
    """Without sweep the flow-normal axis is the beam axis: the same loads, apparent mass and inflow forcing."""
    rng = np.random.default_rng(1)
    a, b = FlowNormalStrips(_beam(0.0), _surface(), n_inflow=3), StripAerodynamics(_beam(0.0), _surface(), n_inflow=3)
    u, w, lam = rng.normal(size=(4, 3)) + [0, U, 0], rng.normal(size=(4, 3)), rng.normal(size=(4, 3))
    delta = rng.normal(size=4) * 0.05
    np.testing.assert_allclose(a.strip_wrench(RHO, u, w, lam, delta), b.strip_wrench(RHO, u, w, lam, delta), rtol=1e-13)
    np.testing.assert_allclose(a.apparent_mass(RHO), b.apparent_mass(RHO), rtol=1e-13)
    np.testing.assert_allclose(a.inflow_forcing(u, w, w[:, 0], w[:, 1]), b.inflow_forcing(u, w, w[:, 0], w[:, 1]))


@pytest.mark.parametrize("sweep", [30.0, -20.0])
def test_pitch_about_the_flow_normal_axis_gives_aerobeams_streamwise_section_load(sweep):
    """A swept strip pitching at rate q about the flow-normal axis in a stream U (no plunge, no inflow): AeroBeams.jl's
    streamwise section (chord c, spar at REF c, loads 1/2 rho U^2 c cos^2(sweep) [c_n, c c_m] per unit beam length)
    has c_n = 2 pi c (3/4 - REF) q / U (3/4-chord upwash) + pi (c/2) q / U (apparent mass, U q at mid-chord), and a
    moment about the flow-normal axis. Our beam-normal strips see only the beam-axis part of q."""
    L = np.radians(sweep)
    q = 0.3
    strips = FlowNormalStrips(_beam(sweep), _surface(), n_inflow=2)
    base = StripAerodynamics(_beam(sweep), _surface(), n_inflow=2)
    n = strips.n_strips
    u = np.tile([-U * np.sin(L), U * np.cos(L), 0.0], (n, 1))         # the stream (0, U, 0) in the section frame
    w = np.tile([q * np.cos(L), q * np.sin(L), 0.0], (n, 1))           # rotation q about the base x axis
    lam, delta = np.zeros((n, 2)), np.zeros(n)
    cn = 2 * np.pi * CHORD * (0.75 - REF) * q / U + np.pi * (CHORD / 2) * q / U
    expected_fz = 0.5 * RHO * U ** 2 * CHORD * np.cos(L) ** 2 * cn * strips.width
    W = strips.strip_wrench(RHO, u, w, lam, delta)
    np.testing.assert_allclose(W[:, 2], expected_fz, rtol=1e-9)
    assert not np.allclose(base.strip_wrench(RHO, u, w, lam, delta)[:, 2], expected_fz, rtol=1e-3)
    # the moment acts about the flow-normal axis: its direction in the section frame is (cos, sin, 0)
    np.testing.assert_allclose(W[:, 4] / W[:, 3], np.tan(L), rtol=1e-12)
    assert W[0, 3] != 0.0


def test_flight_model_with_flow_normal_strips_linearises_exactly_and_only_its_strips_differ():
    """The BWB with FlowNormalStrips: the same structure and state layout; its trim equations hold; an unswept
    check of the inflow-forcing hook: the baseline strips leave the model's right-hand side unchanged."""
    data = ff.load_model_data(DATA_DIR / "09_bwb_lqr_model.yaml")
    settings = ModelSettings(0.0, n_inflow=2)
    base = settings.build(data)
    fn = build_variant(settings, data)
    assert fn.nx == base.nx and np.all(fn.beam.stiffness_matrix == base.beam.stiffness_matrix)
    np.testing.assert_array_equal(base._pitch_axis_slope, 0.0)
    assert np.max(np.abs(fn._pitch_axis_slope)) == pytest.approx(np.tan(np.radians(30.0)), rel=1e-2)
    trim = fn.trim(100.0)
    assert trim.residual_norm < 1e-8
    # complex-step A against central differences of the nonlinear right-hand side
    lin = fn.linearize(trim)
    rng = np.random.default_rng(0)
    dx = rng.normal(size=fn.nx) * 1e-6
    fd = (fn.rhs(trim.x + dx, trim.u) - fn.rhs(trim.x - dx, trim.u)) / 2
    np.testing.assert_allclose(lin.A @ dx, fd, rtol=1e-4, atol=1e-9 * np.abs(fd).max())


def test_peer_data_file_agrees_with_the_numbers_the_peers_state():
    """The transcribed tables give back what the peers' texts state: UM/NAST's 137.7 m/s is the linear
    interpolation of its critical mode between 135 and 140 m/s, and its 13.8 Hz mode's speed-independent real part
    is a stiffness-proportional damping of 5e-4 s (the 7.9 Hz mode at 30 m/s gives the same)."""
    from aselib.aircraft.bwb.peers import load_peer_data

    p = load_peer_data(DATA_DIR / "09_bwb_lqr_peers.yaml")
    c = p.umnast_crossing()
    assert c.speed == pytest.approx(p.umnast_speed, abs=0.05)
    assert (c.low, c.high) == (135.0, 140.0)
    damping = p.umnast_structural_damping()[p.speeds <= 120]
    assert np.ptp(damping) / np.mean(damping) < 0.02
    m = p.modes["critical_7p9hz"]
    assert implied_stiffness_damping(m.frequency_hz[0], m.real_part[0]) == pytest.approx(np.mean(damping), rel=0.02)


def test_every_gap_case_builds_and_names_known_changes():
    from aselib.aircraft.bwb.peers import GAP_CASES

    data = ff.load_model_data(DATA_DIR / "09_bwb_lqr_model.yaml")
    base = ModelSettings(0.0, n_inflow=2)
    for case in GAP_CASES.values():
        m = case.build(base, data)
        assert isinstance(m.aero, FlowNormalStrips) == (case.strips is not None), case.name
