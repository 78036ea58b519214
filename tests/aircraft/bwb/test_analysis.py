"""Eigenvalue matching and the strain-feedback study of the BWB (aselib.aircraft.bwb.analysis)."""
import numpy as np
import pytest

from aselib.aircraft.bwb.analysis import closed_loop_study, locus_point, match_eigenvalues, slow_roots, sorted_roots
from aselib.aircraft.bwb.flight import load_model_data
from aselib.aircraft.bwb.variants import ModelSettings
from aselib.pipeline.outputs import DATA_DIR


def test_match_eigenvalues_finds_the_subset_and_what_the_superset_adds():
    sub = np.array([-1.0, -0.5 + 3j, -0.5 - 3j])
    sup = np.r_[sub * (1 + 1e-10), 0.2 + 1j, 0.2 - 1j, 0.0]
    m = match_eigenvalues(sub, sup)
    assert m.mismatch < 1e-9
    np.testing.assert_array_equal(m.matched, [True, True, True, False, False, False])
    np.testing.assert_allclose(m.extra, [0.2 + 1j, 0.2 - 1j, 0.0])
    # a subset value that is missing from the superset shows up as a mismatch of its own size
    assert match_eigenvalues(np.r_[sub, -7.0], sup).mismatch == pytest.approx(6.0 / 7.0, rel=1e-6)
    roots, neutral = slow_roots(m.extra)
    assert neutral == 1 and roots.tolist() == [0.2 + 1j]
    with pytest.raises(ValueError):
        match_eigenvalues([], sup)


@pytest.fixture(scope="module")
def study_110():
    data = load_model_data(DATA_DIR / "09_bwb_lqr_model.yaml")
    model = ModelSettings(6096.0, flat_bending_factor=3.0).build(data)
    lin = model.linearize(model.trim(110.0))
    return lin, closed_loop_study(lin, 0.01, 0.1, np.radians(10.0), actuator_time=0.02)


def test_strain_only_gain_destabilises_through_the_free_body(study_110):
    """The thesis's design on strains and strain rates (structural subsystem, root clamped) destabilises the
    free-flying aircraft while the full-state gain of the same weights stabilises it; the unstable root's motion is
    mostly the body's (plunge and pitch) and the inflow's, and holding the rigid body removes most of its growth."""
    lin, st = study_110
    assert st.open_loop < 0 and st.lqr < 0 and st.lqr_servo < 0
    assert st.strain_only > 1.0
    d = st.diagnosis
    assert d.root.real == pytest.approx(st.strain_only, rel=1e-9)
    assert sum(d.shares.values()) == pytest.approx(1.0, rel=1e-9)
    assert d.shares["rigid body"] + d.shares["inflow"] > 0.5
    assert d.max_real_rigid_body_held < 0.25 * st.strain_only


def test_output_feedback_on_strains_is_stable_and_costs_at_least_the_state_feedback(study_110):
    lin, st = study_110
    nf = lin.index["q"].stop
    assert st.output_feedback is not None and st.output_feedback < 0
    assert st.output_feedback_cost_ratio >= 1.0 - 1e-9
    assert np.all(st.output_feedback_gain[:, 2 * nf:] == 0)          # strains and strain rates only
    assert st.lqg is not None and st.lqg < 0



def test_closed_loop_study_reuses_its_full_state_design_in_the_output_feedback(study_110):
    """The study hands its full-state design to the output-feedback design instead of solving the same Riccati
    equation again: the output feedback equals the one designed from scratch to the last bit, and a design with
    other weights handed in gives another gain (so the one handed in is the one used)."""
    from aselib.aircraft.bwb.analysis import output_feedback_design
    from aselib.aircraft.bwb.flight import strain_lqr

    lin, st = study_110
    _, alone = output_feedback_design(lin, 0.01, 0.1, np.radians(10.0))
    np.testing.assert_array_equal(st.output_feedback_gain, alone)
    other = strain_lqr(lin, 0.01, 0.1, np.radians(5.0))
    _, moved = output_feedback_design(lin, 0.01, 0.1, np.radians(10.0), full=other)
    assert not np.allclose(moved, alone)

def test_sorted_roots_do_not_depend_on_the_order_given():
    rng = np.random.default_rng(3)
    r = np.concatenate([[-0.1 + 2j, -0.1 - 2j, -3.0, 0.0, -0.01 + 0.1j, -0.01 - 0.1j], rng.normal(size=6) * (1 + 1j)])
    ref = sorted_roots(r)
    for _ in range(5):
        np.testing.assert_array_equal(sorted_roots(rng.permutation(r)), ref)
    assert sorted(ref.tolist(), key=lambda z: (z.real, z.imag)) == sorted(r.tolist(), key=lambda z: (z.real, z.imag))
    assert np.all(np.diff(np.round(ref.imag, 6)) >= 0)                    # by imaginary part first


def test_locus_point_reads_the_phugoid_and_the_least_damped_oscillatory_root():
    phugoid = [-0.004 + 0.1j, -0.004 - 0.1j]
    roots = np.array(phugoid + [0.0, -0.5 + 20j, -0.5 - 20j, -0.1 + 49j, -0.1 - 49j, 0.3 + 80j, 0.3 - 80j, -2.0])
    p = locus_point(110.0, roots, max_frequency=60.0)
    assert (p.speed, p.slow_max_real, p.slow_max_imag) == (110.0, -0.004, 0.1)      # the zero root left out
    assert (p.oscillatory_max_real, p.oscillatory_frequency) == (-0.1, 49.0)        # 80 rad/s is above the band
    q = locus_point(110.0, roots)
    assert (q.oscillatory_max_real, q.oscillatory_frequency) == (0.3, 80.0)
    split = locus_point(110.0, np.array([0.02, -0.03, -0.1 + 49j, -0.1 - 49j]))     # phugoid split into two reals
    assert (split.slow_max_real, split.slow_max_imag) == (0.02, 0.0)
    with pytest.raises(ValueError, match="no oscillatory root"):
        locus_point(110.0, np.array(phugoid))
