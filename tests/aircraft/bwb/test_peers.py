"""The BWB against its peers (aselib.aircraft.bwb.peers): reading the peers' tables, the gap cases, and the BWB
with the peers' section (the strips themselves: tests/aero/test_strip_flow_normal.py)."""
import numpy as np
import pytest
from scipy import linalg

from aselib.aircraft.bwb import flight as ff
from aselib.aircraft.bwb.peers import FlowNormalStrips, build_variant, crossing_bracket, implied_stiffness_damping
from aselib.aircraft.bwb.variants import ModelSettings
from aselib.pipeline.outputs import DATA_DIR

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


def test_flight_model_with_flow_normal_strips_linearises_exactly_and_only_its_strips_differ():
    """The BWB with FlowNormalStrips: the same structure and state layout; its trim equations hold; an unswept
    check of the inflow-forcing hook: the baseline strips leave the model's right-hand side unchanged."""
    data = ff.load_model_data(DATA_DIR / "09_bwb_lqr_model.yaml")
    settings = ModelSettings(0.0, n_inflow=2, changes=("beam_normal",))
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
    base = ModelSettings(0.0, n_inflow=2, changes=("beam_normal",))       # the gap study's base
    for case in GAP_CASES.values():
        m = case.build(base, data)
        assert isinstance(m.aero, FlowNormalStrips) == (case.strips is not None), case.name


def test_default_section_trims_as_umnast_and_the_beam_normal_section_does_not():
    """Published benchmark: UM/NAST's sea-level trim of this aircraft (root angle of attack and elevon, its trim
    tables shipped with AeroBeams.jl) at 130 m/s. The data file's default section (the peers' flow-normal one)
    trims within 0.05 deg and 0.3 deg of it; the beam-normal section is more than 0.1 deg and 0.7 deg off (what
    tells the two formulations apart in UM/NAST's numbers)."""
    from aselib.aircraft.bwb.peers import load_peer_data

    data = ff.load_model_data(DATA_DIR / "09_bwb_lqr_model.yaml")
    p = load_peer_data(DATA_DIR / "09_bwb_lqr_peers.yaml")
    aoa, elevon = (float(np.interp(130.0, p.speeds, v)) for v in (p.trim_aoa_deg, p.trim_elevon_deg))
    off = {}
    for name, changes in (("default", ()), ("beam_normal", ("beam_normal",))):
        tr = ModelSettings(0.0, changes=changes).build(data).trim(130.0)
        off[name] = abs(np.degrees(tr.theta) - aoa), abs(np.degrees(tr.controls[0]) - elevon)
    assert off["default"][0] < 0.05 and off["default"][1] < 0.3
    assert off["beam_normal"][0] > 0.1 and off["beam_normal"][1] > 0.7


def test_a_gap_job_with_an_evaluator_runs_its_search_and_trim_through_it():
    """The optional seventh entry of a gap job: the search and the reference trim go through it (the compiled
    residual there finds the numpy reference's speed and trim to round-off); an eighth entry is refused."""
    from aselib.aircraft.bwb.compiled import CompiledResidual
    from aselib.aircraft.bwb.peers import gap_case_instability

    data = ff.load_model_data(DATA_DIR / "09_bwb_lqr_model.yaml")
    base = ModelSettings(0.0, n_inflow=2, stiffness_damping=1e-4, changes=("beam_normal",))
    made = []

    class Counting(CompiledResidual):
        def __init__(self, model):
            super().__init__(model)
            self.calls = 0
            made.append(self)

        def evaluate(self, x, u, wg=None, wgd=None):
            self.calls += 1
            return super().evaluate(x, u, wg, wgd)

    job = ("baseline", base, data, [100.0, 125.0, 150.0], 0.5, 130.0)
    plain = gap_case_instability(job)
    compiled = gap_case_instability(job + (Counting,))
    assert len(made) == 2 and all(e.calls > 0 for e in made)     # one for the search, one for the trim
    assert np.isfinite(plain.speed) and compiled.speed == pytest.approx(plain.speed, abs=1e-6)
    assert compiled.trim_aoa_deg == pytest.approx(plain.trim_aoa_deg, abs=1e-9)
    assert compiled.trim_elevon_deg == pytest.approx(plain.trim_elevon_deg, abs=1e-9)
    with pytest.raises(ValueError, match="six or seven"):
        gap_case_instability(job + (Counting, None))
