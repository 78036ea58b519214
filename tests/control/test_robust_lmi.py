"""Tests of aselib.control.robust_lmi on textbook cases with closed-form answers, two conic solvers, and bad input."""
import math

import numpy as np
import pytest
import scipy.linalg

from aselib.control import robust_lmi as rl
from aselib.aircraft.transport.linear_model import DamagedFamily
from aselib.control.lmi import LmiInfeasible
from aselib.datafile import DATA_DIR

SOLVERS = ["CLARABEL", "SCS"]


def scalar_family(a=0.2, d=1.0, b=1.0):
    """x' = (a + mu d) x + b u: A = a, dA = -d (A - mu dA)."""
    return DamagedFamily(np.array([[a]]), np.array([[b]]), np.array([[-d]]), np.zeros((1, 1)))


# -- LQR ------------------------------------------------------------------------------------------------------
def test_lqr_gain_matches_scipy_care():
    rng = np.random.default_rng(1)
    A = rng.normal(size=(4, 4))
    B = rng.normal(size=(4, 2))
    Q, R = np.diag([1.0, 2.0, 3.0, 4.0]), np.diag([0.5, 2.0])
    P = scipy.linalg.solve_continuous_are(A, B, Q, R)
    design = rl.lqr(A, B, Q, R)
    np.testing.assert_allclose(design.K, -np.linalg.solve(R, B.T @ P), rtol=1e-8, atol=1e-10)
    np.testing.assert_allclose(design.P, P, rtol=1e-8, atol=1e-10)


def test_lqr_lyapunov_limit_closed_form_equals_bisection():
    fam = DamagedFamily(np.array([[0.0, 1.0], [-1.0, -0.5]]), np.array([[0.0], [1.0]]),
                        np.array([[0.0, 0.0], [0.8, 0.9]]), np.zeros((2, 1)))
    cd = rl.critical_damage(fam, "lqr", Qw=np.eye(2), Rw=np.eye(1), tol=1e-5)
    closed = rl.lqr_lyapunov_limit(fam, cd.design)
    assert cd.mu == pytest.approx(min(closed, 1.0), abs=2e-5)
    eig = rl.critical_damage(fam, "lqr", Qw=np.eye(2), Rw=np.eye(1), lqr_criterion="eigenvalue", tol=1e-5)
    assert eig.mu >= cd.mu - 1e-9          # a Lyapunov certificate implies stability


# -- quadratic stabilisation --------------------------------------------------------------------------------
@pytest.mark.parametrize("solver", SOLVERS)
def test_scalar_qs_limit_closed_form(solver):
    # scalar: K < -(a + mu d)/b and |K| |x0| <= rho  =>  mu* = (b rho/|x0| - a) / d   (slide 82, eqs. 45-46)
    a, d, b, x0, rho = 0.2, 1.0, 1.0, np.array([2.0]), 1.4
    cd = rl.critical_damage(scalar_family(a, d, b), "qs", x0=x0, rho=rho, tol=1e-4, solver=solver)
    assert cd.mu == pytest.approx((b * rho / 2.0 - a) / d, abs=2e-3)
    assert cd.verification.ok and cd.verification.max_input_norm <= rho * (1 + 1e-3)


def test_qs_without_limits_stabilises_any_stabilisable_polytope():
    A1 = np.array([[0.0, 1.0], [2.0, -1.0]])
    A2 = np.array([[0.0, 1.0], [-1.0, 3.0]])
    B = np.array([[0.0], [1.0]])
    design = rl.quadratic_stabilization([(A1, B), (A2, B)])
    for A in (A1, A2, 0.5 * (A1 + A2)):
        assert np.max(np.linalg.eigvals(A + B @ design.K).real) < 0


def test_only_x0_over_rho_matters():
    fam = DamagedFamily(np.array([[-0.1, 1.0], [-1.0, -0.2]]), np.array([[0.0], [1.0]]),
                        np.array([[0.0, 0.0], [-0.5, -0.6]]), np.zeros((2, 1)))
    x0 = np.array([1.0, 0.5])
    a = rl.critical_damage(fam, "qs", x0=x0, rho=0.3, tol=1e-3).mu
    b = rl.critical_damage(fam, "qs", x0=10 * x0, rho=3.0, tol=1e-3).mu
    assert a == pytest.approx(b, abs=1e-9)  # same trial points, same decisions


# -- guaranteed cost --------------------------------------------------------------------------------------------
@pytest.mark.parametrize("solver", SOLVERS)
def test_scalar_guaranteed_cost_equals_riccati(solver):
    # one vertex: the guaranteed-cost bound is the LQR cost P x0^2, P = r (a + sqrt(a^2 + b^2 q/r)) / b^2
    a, b, q, r, x0 = 0.5, 2.0, 3.0, 0.7, 1.5
    P = r * (a + math.sqrt(a * a + b * b * q / r)) / (b * b)
    design = rl.guaranteed_cost([(np.array([[a]]), np.array([[b]]))], [[q]], [[r]], x0=[x0], solver=solver,
                                **({"eps_abs": 1e-8, "eps_rel": 1e-8} if solver == "SCS" else {}))
    assert design.cost_bound == pytest.approx(P * x0**2, rel=1e-3)
    assert design.K[0, 0] == pytest.approx(-b * P / r, rel=2e-3)


def test_two_state_guaranteed_cost_equals_lqr_cost_on_both_solvers():
    A = np.array([[0.0, 1.0], [-2.0, 0.3]])
    B = np.array([[0.0], [1.0]])
    Q, R, x0 = np.diag([1.0, 0.5]), np.array([[0.2]]), np.array([1.0, -0.5])
    P = scipy.linalg.solve_continuous_are(A, B, Q, R)
    bounds = [rl.guaranteed_cost([(A, B)], Q, R, x0=x0, solver=s,
                                 **({"eps_abs": 1e-8, "eps_rel": 1e-8} if s == "SCS" else {})).cost_bound
              for s in SOLVERS]
    assert bounds[0] == pytest.approx(x0 @ P @ x0, rel=1e-4)
    assert bounds[1] == pytest.approx(bounds[0], rel=1e-3)


def test_guaranteed_cost_bound_holds_at_every_vertex():
    A1 = np.array([[0.0, 1.0], [-1.0, 0.2]])
    A2 = np.array([[0.0, 1.0], [-2.0, -0.1]])
    B = np.array([[0.0], [1.0]])
    Q, R, x0 = np.eye(2), np.eye(1), np.array([1.0, 0.0])
    design = rl.guaranteed_cost([(A1, B), (A2, B)], Q, R, x0=x0)
    for A in (A1, A2):
        Acl = A + B @ design.K
        # exact cost of this gain on this plant: x0' L x0 with Acl' L + L Acl + Q + K'RK = 0
        L = scipy.linalg.solve_continuous_lyapunov(Acl.T, -(Q + design.K.T @ R @ design.K))
        assert x0 @ L @ x0 <= design.cost_bound * (1 + 1e-6)


# -- pole regions (Chilali & Gahinet 1996): the analysis LMI is exact for one matrix -------------------------
A_PAIR = np.array([[-1.0, 2.0], [-2.0, -1.0]])       # eigenvalues -1 +- 2j, damping 1/sqrt(5) = 0.447, |s| = 2.24


@pytest.mark.parametrize("region, inside", [
    (rl.HalfPlane(0.9), True), (rl.HalfPlane(1.1), False),
    (rl.Disk(-1.0, 2.1), True), (rl.Disk(-1.0, 1.9), False),
    (rl.Sector.min_damping(0.40), True), (rl.Sector.min_damping(0.50), False),
])
def test_region_lmi_is_exact_for_one_matrix(region, inside):
    assert region.contains(np.linalg.eigvals(A_PAIR)) == inside
    vertices = [(A_PAIR, np.zeros((2, 1)))]              # no input: pure analysis of A
    if inside:
        rl.pole_placement(vertices, [region])
    else:
        with pytest.raises(LmiInfeasible):
            rl.pole_placement(vertices, [region])


def test_pole_placement_synthesis_puts_both_vertices_in_the_region():
    A1 = np.array([[0.0, 1.0], [0.0, 0.0]])
    A2 = np.array([[0.0, 1.0], [1.0, 0.5]])
    B = np.array([[0.0], [1.0]])
    regions = [rl.HalfPlane(0.5), rl.Disk(0.0, 6.0), rl.Sector.min_damping(0.5)]
    design = rl.pole_placement([(A1, B), (A2, B)], regions)
    for A in (A1, A2, 0.5 * (A1 + A2)):
        eig = np.linalg.eigvals(A + B @ design.K)
        assert all(region.contains(eig) for region in regions)


# -- the bisection on the damage degree (slide 83) ---------------------------------------------------------------
def test_ordering_gccpp_le_gcc_le_qs_and_solvers_agree():
    fam = DamagedFamily(np.array([[-0.1, 1.0], [-1.0, -0.2]]), np.array([[0.0], [1.0]]),
                        np.array([[0.0, 0.0], [-0.5, -0.6]]), np.zeros((2, 1)))
    x0, rho = np.array([1.0, 0.5]), 0.3
    common = dict(x0=x0, rho=rho, tol=1e-3)
    w = dict(Qw=0.05 * np.eye(2), Rw=0.05 * np.eye(1))
    results = {}
    for solver in SOLVERS:
        qs = rl.critical_damage(fam, "qs", solver=solver, **common).mu
        gcc = rl.critical_damage(fam, "gcc", solver=solver, **common, **w).mu
        pp = rl.critical_damage(fam, "gcc_pp", solver=solver, regions=[rl.HalfPlane(0.05)], **common, **w).mu
        assert pp <= gcc + 1e-9 <= qs + 2e-9
        assert gcc < qs            # the weight bites in this example
        results[solver] = np.array([qs, gcc, pp])
    np.testing.assert_allclose(results["SCS"], results["CLARABEL"], atol=4e-3)


def test_every_accepted_gain_is_verified_on_the_mu_grid():
    fam = scalar_family()
    cd = rl.critical_damage(fam, "qs", x0=[2.0], rho=1.4, tol=1e-3)
    worst, _ = rl.closed_loop_max_real(fam, cd.design.K, np.linspace(0, cd.mu, 201))
    assert worst < 0
    assert all(ok == ("verified" in why) for _, ok, why in cd.bisection.trials)


def test_verify_gain_rejects_a_destabilising_gain():
    v = rl.verify_gain(scalar_family(), np.array([[-0.5]]), 0.8)
    assert not v.ok and "unstable" in v.reason


def test_verify_gain_rejects_an_input_bound_violation():
    v = rl.verify_gain(scalar_family(), np.array([[-5.0]]), 0.5, x0=[2.0], rho=1.0)
    assert not v.ok and "exceeds rho" in v.reason


# -- simulation -------------------------------------------------------------------------------------------------
def test_saturated_simulation_respects_the_limit_and_divergence_raises():
    A, B, K = np.array([[0.5]]), np.array([[1.0]]), np.array([[-2.0]])
    t = np.linspace(0, 5, 101)
    sim = rl.simulate_state_feedback(A, B, K, [1.0], t, u_limit=0.8)
    assert np.max(np.abs(sim.u)) <= 0.8 + 1e-12 and abs(sim.x[-1, 0]) < 1.0
    with pytest.raises(rl.SimulationDiverged, match="diverged"):
        rl.simulate_state_feedback(A, B, K, [2.0], np.linspace(0, 200, 11), u_limit=0.8, divergence_bound=1e6)
    sim = rl.simulate_state_feedback(A, B, K, [2.0], np.linspace(0, 200, 11), u_limit=0.8, divergence_bound=1e6,
                                     allow_divergence=True)
    assert sim.diverged and np.isnan(sim.x[-1, 0])


# -- bad input --------------------------------------------------------------------------------------------------
def test_unknown_method_named():
    with pytest.raises(ValueError, match="unknown method 'hinf'"):
        rl.critical_damage(scalar_family(), "hinf", x0=[1.0], rho=1.0)


def test_unknown_lqr_criterion_named():
    with pytest.raises(ValueError, match="unknown LQR criterion"):
        rl.critical_damage(scalar_family(), "lqr", Qw=np.eye(1), Rw=np.eye(1), lqr_criterion="poles")


@pytest.mark.parametrize("mu", [-0.5, 1.2, float("nan")])
def test_mu_outside_unit_interval_rejected_by_the_lmi(mu):
    lmis = rl.DamageFamilyLmi(scalar_family(), "qs", x0=[1.0], rho=1.0)
    with pytest.raises(ValueError, match="damage degree mu"):
        lmis.solve(mu)


def test_non_finite_family_rejected():
    fam = DamagedFamily(np.array([[np.nan]]), np.ones((1, 1)), np.ones((1, 1)), np.zeros((1, 1)))
    with pytest.raises(ValueError, match="non-finite"):
        rl.critical_damage(fam, "qs", x0=[1.0], rho=1.0)


def test_bad_x0_rho_weights_named():
    fam = scalar_family()
    with pytest.raises(ValueError, match="rho"):
        rl.critical_damage(fam, "qs", x0=[1.0], rho=-1.0)
    with pytest.raises(ValueError, match="x0"):
        rl.critical_damage(fam, "qs", x0=[np.inf], rho=1.0)
    with pytest.raises(ValueError, match="needs the initial state"):
        rl.critical_damage(fam, "qs", rho=1.0)
    with pytest.raises(ValueError, match="weights"):
        rl.critical_damage(fam, "gcc", x0=[1.0], rho=1.0, Qw=-np.eye(1), Rw=np.eye(1))
    with pytest.raises(ValueError, match="pole region"):
        rl.critical_damage(fam, "gcc_pp", x0=[1.0], rho=1.0, Qw=np.eye(1), Rw=np.eye(1))


def test_infeasible_problem_raises_with_reason():
    # limit too small to stabilise even the healthy plant: b rho/|x0| = 0.1 < a = 0.2
    with pytest.raises(LmiInfeasible, match="lower end 0.0 is not feasible"):
        rl.critical_damage(scalar_family(), "qs", x0=[1.0], rho=0.1)


# -- the B747 LMIs on both solvers ------------------------------------------------------------------------------
def test_b747_single_vertex_guaranteed_cost_is_the_lqr_cost_on_both_solvers():
    from pathlib import Path
    from aselib.aircraft.transport import linear_model as la

    ac = la.load_aircraft(DATA_DIR / "06_b747_tail_loss_aircraft.yaml")
    fam = la.damaged_family(ac).scaled(la.StateScaling.by_speed(ac.u0))
    A, B = fam.at(0.1)
    Q, R = np.eye(8), 10.0 * np.eye(4)
    x0 = np.array([0.015, 0.0015, 0, 0, 0.0045, 0, 0, 0.01])
    lqr_cost = x0 @ scipy.linalg.solve_continuous_are(A, B, Q, R) @ x0
    for solver, opts in (("CLARABEL", {}), ("SCS", {"eps_abs": 1e-6, "eps_rel": 1e-6, "max_iters": 100000})):
        bound = rl.guaranteed_cost([(A, B)], Q, R, x0=x0, solver=solver, **opts).cost_bound
        assert bound == pytest.approx(lqr_cost, rel=2e-3), solver


# -- knob sweep and calibration ---------------------------------------------------------------------------------
def test_calibration_recovers_the_closed_form_limit():
    # scalar: mu*(rho) = (b rho/|x0| - a)/d; target 0.3 with a = 0.2, d = b = 1, |x0| = 2  ->  rho = 1.0
    fam, x0 = scalar_family(), [2.0]
    make = lambda r: dict(x0=x0, rho=r)  # noqa: E731
    sweep = rl.sweep_critical_damage(fam, "qs", "rho", [0.3, 0.6, 0.9, 1.3, 1.8], make, tol=2e-3)
    assert np.isnan(sweep.mu[0]) and "not feasible" in sweep.reasons[0]      # rho too small even at mu = 0
    cal = rl.calibrate_knob(fam, "qs", "rho", sweep, 0.3, make, tol=1e-3)
    assert cal.value == pytest.approx(1.0, abs=5e-3)
    assert cal.result.mu == pytest.approx(0.3, abs=2e-3)
    with pytest.raises(ValueError, match="does not bracket"):
        rl.calibrate_knob(fam, "qs", "rho", sweep, 0.95, make, tol=1e-3)


def test_knob_sweep_through_a_mapper_matches_the_closed_form_and_the_plain_loop():
    # mu*(rho) = (b rho/|x0| - a)/d on the scalar family; the mapper receives the one-value computation
    from aselib.pipeline.sweep import map_cases

    fam, x0 = scalar_family(), [2.0]
    make = lambda r: dict(x0=x0, rho=r)  # noqa: E731
    seen = []

    def recording_mapper(func, cases):
        seen.extend(cases)
        return map_cases(func, cases, workers=2)

    values = [0.3, 0.9, 1.3]
    mapped = rl.sweep_critical_damage(fam, "qs", "rho", values, make, tol=2e-3, mapper=recording_mapper)
    plain = rl.sweep_critical_damage(fam, "qs", "rho", values, make, tol=2e-3)
    assert seen == values
    np.testing.assert_array_equal(mapped.mu, plain.mu)
    assert mapped.reasons == plain.reasons and np.isnan(mapped.mu[0])
    assert mapped.mu[1:] == pytest.approx([(v / 2.0 - 0.2) for v in values[1:]], abs=3e-3)


def test_closed_loop_growth_rates_are_the_largest_real_part_at_each_damage_degree():
    # A family whose closed loop is diagonal: A(mu) + B(mu) K = diag(-1 + 2 mu, -3), so the rate is max(-1 + 2 mu, -3).
    from types import SimpleNamespace

    family = SimpleNamespace(A=np.diag([-1.0, -3.0]), dA=np.diag([-2.0, 0.0]), B=np.zeros((2, 1)),
                             dB=np.zeros((2, 1)))
    mus = np.array([0.0, 0.25, 0.5, 1.0])
    rates = rl.closed_loop_growth_rates(family, np.zeros((1, 2)), mus)
    assert np.allclose(rates, -1.0 + 2.0 * mus)
    assert rl.closed_loop_max_real(family, np.zeros((1, 2)), mus) == (1.0, 1.0)
    worst, where = rl.closed_loop_max_real(family, np.zeros((1, 2)), [])
    assert worst == -np.inf and math.isnan(where)


def test_closed_loop_growth_rates_equal_the_one_degree_at_a_time_reference_bit_for_bit():
    # The stacked evaluation against the plain loop over mu (eig(A - mu dA + (B - mu dB) K) one matrix at a time)
    # on a random full family and gain: the same numbers to the last bit, as notebook 06's bisections rely on.
    from types import SimpleNamespace

    rng = np.random.default_rng(3)
    family = SimpleNamespace(A=rng.standard_normal((8, 8)), dA=rng.standard_normal((8, 8)),
                             B=rng.standard_normal((8, 4)), dB=rng.standard_normal((8, 4)))
    K = rng.standard_normal((4, 8))
    for mus in (np.linspace(0.0, 0.37, 101), np.array([0.2]), 0.5):
        reference = [float(np.max(np.linalg.eigvals((family.A - mu * family.dA) + (family.B - mu * family.dB) @ K)
                                  .real)) for mu in np.atleast_1d(mus)]
        np.testing.assert_array_equal(rl.closed_loop_growth_rates(family, K, mus), reference)
