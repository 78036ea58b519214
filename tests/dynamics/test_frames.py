"""Tests of aselib.dynamics.frames against independent references: scipy's Rotation, finite differences, closed forms."""
import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from aselib.dynamics import frames as fr
from aselib.datafile import DATA_DIR

RNG = np.random.default_rng(20140805)
TOL = 1e-13


def random_angles(n=25):
    """(phi, theta, psi) triples away from theta = +-90 deg."""
    return [(RNG.uniform(-np.pi, np.pi), RNG.uniform(-1.4, 1.4), RNG.uniform(-np.pi, np.pi)) for _ in range(n)]


def passive_321(psi, theta, phi):
    # scipy builds active rotations; the frame rotation F_E -> F_B is its transpose.
    return Rotation.from_euler("ZYX", [psi, theta, phi]).as_matrix().T


@pytest.mark.parametrize("fn, axis", [(fr.C1, "x"), (fr.C2, "y"), (fr.C3, "z")])
def test_elementary_rotations_are_scipy_passive(fn, axis):
    for a in RNG.uniform(-4, 4, 10):
        np.testing.assert_allclose(fn(a), Rotation.from_euler(axis, a).as_matrix().T, atol=TOL)


def test_C_BE_matches_scipy_first_row_and_is_a_rotation():
    for phi, th, psi in random_angles():
        C = fr.C_BE(phi, th, psi)
        np.testing.assert_allclose(C, passive_321(psi, th, phi), atol=TOL)
        np.testing.assert_allclose(C[0], [math.cos(th) * math.cos(psi), math.cos(th) * math.sin(psi), -math.sin(th)],
                                   atol=TOL)  # slide 17, eq. 2
        np.testing.assert_allclose(C @ C.T, np.eye(3), atol=TOL)
        assert np.linalg.det(C) == pytest.approx(1.0, abs=TOL)
        np.testing.assert_allclose(fr.C_EB(phi, th, psi), C.T, atol=0)


def test_C_WE_C_EW_match_scipy_and_slide_19_with_gamma():
    for mu, gam, chi in random_angles():
        C = fr.C_WE(mu, gam, chi)
        np.testing.assert_allclose(C, passive_321(chi, gam, mu), atol=TOL)
        np.testing.assert_allclose(fr.C_EW(mu, gam, chi) @ C, np.eye(3), atol=TOL)
        # Slide 19, eq. 7 as printed but with theta read as gamma, i.e. the corrected matrix (see the typo list).
        cg, sg, cm, sm, cc, sc = (math.cos(gam), math.sin(gam), math.cos(mu), math.sin(mu), math.cos(chi),
                                  math.sin(chi))
        printed = np.array([[cg * cc, sm * sg * cc - cm * sc, cm * sg * cc + sm * sc],
                            [cg * sc, sm * sg * sc + cm * cc, cm * sg * sc - sm * cc],
                            [-sg, sm * cg, cm * cg]])
        np.testing.assert_allclose(fr.C_EW(mu, gam, chi), printed, atol=TOL)


def test_C_BW_matches_scipy_and_gives_eq_26_to_28():
    for _ in range(20):
        a, b, V = RNG.uniform(-np.pi, np.pi), RNG.uniform(-1.5, 1.5), RNG.uniform(1, 300)
        C = fr.C_BW(a, b)
        # C_BW = C1(0) C2(alpha) C3(-beta): a 3-2-1 sequence (psi, theta, phi) = (-beta, alpha, 0), eq. 29-30.
        np.testing.assert_allclose(C, passive_321(-b, a, 0.0), atol=TOL)
        np.testing.assert_allclose(fr.C_WB(a, b), C.T, atol=0)
        expected = V * np.array([math.cos(b) * math.cos(a), math.sin(b), math.cos(b) * math.sin(a)])
        np.testing.assert_allclose(C @ [V, 0, 0], expected, rtol=1e-13, atol=1e-12)
        np.testing.assert_allclose(fr.body_velocity(V, a, b), expected, rtol=1e-13, atol=1e-12)
        # C_WB = C3(beta) C2(-alpha) maps the body velocity back onto x_W.
        np.testing.assert_allclose(fr.C3(b) @ fr.C2(-a), fr.C_WB(a, b), atol=TOL)
        np.testing.assert_allclose(fr.C_WB(a, b) @ expected, [V, 0, 0], rtol=1e-13, atol=1e-11)


def test_aero_angles_round_trip_all_quadrants():
    for _ in range(50):
        v = RNG.normal(size=3) * 50.0
        ang = fr.aero_angles(v)
        assert ang.V == pytest.approx(np.linalg.norm(v), rel=1e-14)
        assert -np.pi <= ang.alpha <= np.pi and -np.pi / 2 <= ang.beta <= np.pi / 2
        np.testing.assert_allclose(fr.body_velocity(ang.V, ang.alpha, ang.beta), v, rtol=1e-12, atol=1e-12)
    # Flying backwards and down (u < 0, w < 0): atan2 gives -135 deg where atan(w/u) would give +45 deg.
    assert math.degrees(fr.aero_angles([-1.0, 0.0, -1.0]).alpha) == pytest.approx(-135.0)
    arr = fr.aero_angles(np.array([[50.0, 60.0], [0.0, 5.0], [5.0, -3.0]]))
    np.testing.assert_allclose(arr.alpha, np.arctan2([5.0, -3.0], [50.0, 60.0]), atol=TOL)


def test_flight_path_angles_invert_C_EW():
    for mu, gam, chi in random_angles(10):
        path = fr.flight_path_angles(fr.C_EW(mu, gam, chi) @ [70.0, 0, 0])
        assert (path.V, path.gamma, path.chi) == pytest.approx((70.0, gam, chi), abs=1e-12)


def skew_from_dC(C_fun, angles, rates, h=1e-6):
    """omega from the Poisson equation of a frame rotation, C' = -[omega x] C, by central differences."""
    a = np.asarray(angles)
    dC = (C_fun(*(a + h * rates)) - C_fun(*(a - h * rates))) / (2 * h)
    W = -dC @ C_fun(*a).T
    return np.array([W[2, 1], W[0, 2], W[1, 0]])


def test_S_B_closed_form_and_poisson_equation():
    for phi, th, psi in random_angles(10):
        rates = RNG.normal(size=3)
        np.testing.assert_allclose(fr.S_B(phi, th), [[1, 0, -math.sin(th)],
                                                     [0, math.cos(phi), math.sin(phi) * math.cos(th)],
                                                     [0, -math.sin(phi), math.cos(phi) * math.cos(th)]], atol=TOL)
        np.testing.assert_allclose(fr.S_B(phi, th) @ rates, skew_from_dC(fr.C_BE, (phi, th, psi), rates),
                                   atol=1e-8)
        np.testing.assert_allclose(fr.S_W(phi, th) @ rates, skew_from_dC(fr.C_WE, (phi, th, psi), rates),
                                   atol=1e-8)
        np.testing.assert_allclose(fr.S_B(phi, th) @ fr.S_B_inv(phi, th), np.eye(3), atol=1e-12)
        np.testing.assert_allclose(fr.S_W_inv(phi, th) @ fr.S_W(phi, th), np.eye(3), atol=1e-12)


@pytest.mark.parametrize("theta", [np.pi / 2, -np.pi / 2, np.pi / 2 - 1e-12])
def test_rate_map_inverse_raises_at_singularity(theta):
    with pytest.raises(fr.GimbalLockError, match="theta"):
        fr.S_B_inv(0.3, theta)
    with pytest.raises(fr.GimbalLockError, match="gamma"):
        fr.S_W_inv(0.3, theta)
    assert np.all(np.isfinite(fr.S_B_inv(0.3, np.pi / 2 - 1e-6)))  # outside the default tolerance: still works
    with pytest.raises(fr.GimbalLockError):
        fr.S_B_inv(0.3, np.pi / 2 - 1e-6, tol=1e-3)


def test_quaternion_matches_scipy_and_round_trips():
    for phi, th, psi in random_angles():
        q = fr.quat_from_euler(phi, th, psi)
        x, y, z, w = Rotation.from_euler("ZYX", [psi, th, phi]).as_quat()
        np.testing.assert_allclose(q, fr.quat_normalize([w, x, y, z]), atol=TOL)
        np.testing.assert_allclose(fr.quat_to_C_BE(q), fr.C_BE(phi, th, psi), atol=TOL)
        np.testing.assert_allclose(fr.quat_to_euler(q).as_array(), [phi, th, psi], atol=1e-12)
        np.testing.assert_allclose(fr.quat_to_C_BE(-3.0 * q), fr.C_BE(phi, th, psi), atol=TOL)  # sign, scale free


def test_quaternion_kinematics_match_euler_rates():
    for phi, th, psi in random_angles(10):
        rates = RNG.normal(size=3)
        h = 1e-6
        a = np.array([phi, th, psi])
        dq = (fr.quat_from_euler(*(a + h * rates)) - fr.quat_from_euler(*(a - h * rates))) / (2 * h)
        omega = fr.S_B(phi, th) @ rates  # eq. 15
        np.testing.assert_allclose(fr.quat_derivative(fr.quat_from_euler(phi, th, psi), omega), dq, atol=1e-8)


def test_euler_from_C_at_gimbal_lock_keeps_the_matrix():
    C = fr.C_BE(0.4, np.pi / 2, 1.1)
    e = fr.euler_from_C(C)
    assert e.theta == pytest.approx(np.pi / 2)
    np.testing.assert_allclose(fr.C_BE(e.phi, e.theta, e.psi), C, atol=1e-12)


def test_bad_inputs_raise_clear_errors():
    with pytest.raises(ValueError, match="phi must be finite"):
        fr.C_BE(float("nan"), 0.0, 0.0)
    with pytest.raises(TypeError, match="alpha"):
        fr.C_BW([0.1, 0.2], 0.0)
    with pytest.raises(ValueError, match="zero airspeed"):
        fr.aero_angles([0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="shape"):
        fr.aero_angles([1.0, 2.0])
    with pytest.raises(ValueError, match="zero quaternion"):
        fr.quat_normalize([0, 0, 0, 0])
    with pytest.raises(ValueError, match=r"shape \(3,\)"):
        fr.quat_derivative([1, 0, 0, 0], [1.0, 2.0])
    with pytest.raises(TypeError):
        fr.S_B_inv(0.0, 0.0, tolerance=1e-3)  # unknown keyword


def test_typo_list_is_well_formed():
    import pathlib

    import yaml

    path = DATA_DIR / "01_flight_dynamics_typos.yaml"
    entries = yaml.safe_load(path.read_text())
    assert isinstance(entries, list) and entries
    for e in entries:
        assert set(e) == {"slide", "equation", "as_printed", "corrected", "evidence"}, e
        assert 12 <= e["slide"] <= 30 and all(isinstance(e[k], str) and e[k] for k in e if k != "slide")


def test_attitude_angle_matches_scipy_relative_rotation():
    for phi, th, psi in random_angles(10):
        d = RNG.normal(size=3) * RNG.choice([1e-9, 1e-4, 0.5])
        Ca, Cb = fr.C_BE(phi, th, psi), fr.C_BE(phi + d[0], th + d[1], psi + d[2])
        expected = (Rotation.from_matrix(Ca.T).inv() * Rotation.from_matrix(Cb.T)).magnitude()
        assert fr.attitude_angle(Ca, Cb) == pytest.approx(expected, rel=1e-6, abs=1e-15)
    assert fr.attitude_angle(np.eye(3), fr.C1(0.3)) == pytest.approx(0.3, rel=1e-14)
    assert fr.attitude_angle(np.eye(3), fr.C3(np.pi)) == pytest.approx(np.pi, rel=1e-14)


def test_slide_19_as_printed_is_C_EW_only_when_theta_equals_gamma():
    for mu, gam, chi in random_angles(10):
        np.testing.assert_allclose(fr.C_EW_slide19_as_printed(mu, gam, chi, gam), fr.C_EW(mu, gam, chi), atol=TOL)
    P = fr.C_EW_slide19_as_printed(*np.radians([30.0, 5.0, 40.0, 9.0]))
    assert np.abs(P.T @ P - np.eye(3)).max() > 0.01  # read with the body pitch it is not a rotation


def test_cross_equals_numpy_cross_with_broadcasting_and_complex_entries():
    # The written-out product against numpy's own, on single vectors, stacks, broadcast stacks and complex entries
    # (the complex-step derivatives of the strip models pass complex vectors).
    rng = np.random.default_rng(7)
    for shape_a, shape_b in (((3,), (3,)), ((5, 3), (5, 3)), ((3,), (5, 3)), ((2, 4, 3), (4, 3))):
        a, b = rng.standard_normal(shape_a), rng.standard_normal(shape_b) + 1j * rng.standard_normal(shape_b)
        for x, y in ((a, b.real), (a, b), (b, a) if shape_a == shape_b else (a, b)):
            result = fr.cross(x, y)
            assert result.shape == np.broadcast_shapes(np.shape(x), np.shape(y))
            assert result.dtype == np.result_type(x, y)
            np.testing.assert_allclose(result, np.cross(x, y), rtol=1e-15, atol=1e-15)
    np.testing.assert_array_equal(fr.cross([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]), [0.0, 0.0, 1.0])
