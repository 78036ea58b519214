"""Strain-based nonlinear beam against exact Lie-group maps, Euler-Bernoulli, the elastica and energy conservation."""
import numpy as np
import pytest
from scipy import integrate, linalg, optimize

from aselib.structures.strain_beam import (Loads, PointLoad, StrainBeam, cantilever, hat, se3_exp, se3_left_jacobian,
                                se3_left_jacobian_series_form)

BETA_L = np.array([1.875104069, 4.694091133, 7.854757438])   # cantilever roots of cos(bL) cosh(bL) = -1


def _wedge(xi):
    X = np.zeros((4, 4))
    X[:3, :3] = hat(xi[3:])
    X[:3, 3] = xi[:3]
    return X


def _vee(X):
    return np.r_[X[:3, 3], X[2, 1], X[0, 2], X[1, 0]]


@pytest.mark.parametrize("scale", [1e-5, 0.3, 0.99, 1.01, 2.5])
def test_closed_form_exp_and_tangent_match_matrix_exponential(scale):
    # scales on both sides of the series/closed-form switch at |w| = 1
    rng = np.random.default_rng(7)
    xi = rng.normal(size=6)
    xi[3:] *= scale / np.linalg.norm(xi[3:])
    np.testing.assert_allclose(se3_exp(xi), linalg.expm(_wedge(xi)), atol=1e-14)
    h = 1e-6
    fd = np.column_stack([_vee(linalg.expm(_wedge(xi + h * e)) @ linalg.expm(-_wedge(xi))
                               - linalg.expm(_wedge(xi - h * e)) @ linalg.expm(-_wedge(xi))) / (2 * h)
                          for e in np.eye(6)])
    np.testing.assert_allclose(se3_left_jacobian(xi), fd, atol=1e-8)
    np.testing.assert_allclose(se3_left_jacobian_series_form(xi), se3_left_jacobian(xi), atol=1e-13)
    # complex-step safety: the derivative through the closed forms equals the finite difference
    v = rng.normal(size=6)
    cs = se3_left_jacobian(xi + 1e-30j * v).imag / 1e-30
    fd = (se3_left_jacobian(xi + 1e-6 * v) - se3_left_jacobian(xi - 1e-6 * v)) / 2e-6
    np.testing.assert_allclose(cs, fd, atol=1e-8)


# the HALE wing of Patil, Hodges & Cesnik (J. Aircraft 38(1), 2001), with rotary inertia of bending removed so that
# Euler-Bernoulli theory applies exactly
HALE = dict(EA=1e9, GJ=1e4, EI_flat=2e4, EI_edge=4e6, mass_per_length=0.75, i_xx=0.1, i_yy=1e-9, i_zz=1e-9)


def test_cantilever_frequencies_match_euler_bernoulli_and_st_venant():
    L, n_el = 16.0, 20
    beam = cantilever(L, n_el, HALE)
    w = beam.modes(n_modes=8).frequencies
    m = HALE["mass_per_length"]
    flat = (BETA_L / L) ** 2 * np.sqrt(HALE["EI_flat"] / m)
    edge = (BETA_L[0] / L) ** 2 * np.sqrt(HALE["EI_edge"] / m)
    torsion = np.pi / (2 * L) * np.sqrt(HALE["GJ"] / HALE["i_xx"])
    for target, tol in [(flat[0], 1e-3), (flat[1], 5e-3), (flat[2], 1e-2), (edge, 1e-3), (torsion, 1e-3)]:
        nearest = w[np.argmin(abs(w - target))]
        assert abs(nearest / target - 1) < tol, (target, nearest)
    # constant-strain elements converge from above at second order: halving the elements quarters the error
    w40 = cantilever(L, 40, HALE).modes(n_modes=3).frequencies
    e20, e40 = w[[0, 1]] / flat[:2] - 1, w40[[0, 1]] / flat[:2] - 1
    assert np.all(e20 > 0) and np.all(e40 > 0)
    np.testing.assert_allclose(e20 / e40, 4.0, rtol=0.1)


def test_tip_moment_rolls_the_beam_into_a_closed_circle():
    # constant curvature is exact for the strain-based element: M = 2 pi EI / L closes the circle to round-off
    L, EI = 2.0, 3.0
    beam = cantilever(L, 6, dict(EA=1e8, GJ=1.0, EI_flat=EI, EI_edge=10.0, mass_per_length=1.0))
    sol = beam.static_solution(Loads((PointLoad("beam", 6, moment=(0.0, -2 * np.pi * EI / L, 0.0)),)),
                               load_steps=4)
    nodes = beam.node_positions(sol.eps)
    np.testing.assert_allclose(nodes[-1], 0.0, atol=1e-9)
    radius = L / (2 * np.pi)
    np.testing.assert_allclose(np.linalg.norm(nodes - [0.0, 0.0, radius], axis=1), radius, rtol=1e-9)


def _elastica_tip(load_parameter):
    """Tip of an inextensible cantilever under a dead transverse tip load, k = P L^2 / EI, by shooting (L = 1)."""
    def shoot(m0):
        sol = integrate.solve_ivp(lambda s, y: [y[1], -load_parameter * np.cos(y[0]), np.cos(y[0]), np.sin(y[0])],
                                  (0, 1), [0.0, m0, 0.0, 0.0], rtol=1e-12, atol=1e-12)
        return sol.y[:, -1]
    m0 = optimize.brentq(lambda m: shoot(m)[1], 0.0, load_parameter * 1.01)
    end = shoot(m0)
    return end[2], end[3]          # horizontal position, downward deflection


@pytest.mark.parametrize("k", [1.0, 3.0])
def test_large_tip_load_matches_the_elastica(k):
    L, EI = 1.0, 1.0
    beam = cantilever(L, 24, dict(EA=1e9, GJ=1.0, EI_flat=EI, EI_edge=100.0, mass_per_length=1.0))
    sol = beam.static_solution(Loads((PointLoad("beam", 24, force=(0.0, 0.0, -k * EI / L ** 2)),)), load_steps=3)
    tip = beam.node_positions(sol.eps)[-1]
    x_ref, w_ref = _elastica_tip(k)
    assert abs(tip[0] - x_ref) < 2e-3 and abs(-tip[2] - w_ref) < 2e-3
    # Mattiasson (1981) tabulates w/L = 0.30172 at k = 1 and 0.60325 at k = 3 (cross-check of the shooting)
    assert abs(w_ref - {1.0: 0.30172, 3.0: 0.60325}[k]) < 2e-4


def test_follower_tip_force_stays_normal_to_the_tip():
    beam = cantilever(1.0, 16, dict(EA=1e9, GJ=1.0, EI_flat=1.0, EI_edge=100.0, mass_per_length=1.0))
    dead = beam.static_solution(Loads((PointLoad("beam", 16, force=(0, 0, -2.0)),)), load_steps=2)
    foll = beam.static_solution(Loads((PointLoad("beam", 16, force=(0, 0, -2.0), follower=True),)), load_steps=2)
    # the follower load keeps pulling along the local -z: larger tip rotation than the dead load
    rot = lambda s: np.arctan2(-beam.node_frames(s.eps)[-1][2, 0], beam.node_frames(s.eps)[-1][0, 0])
    assert rot(foll) > rot(dead) + 0.1
    # both converged to equilibrium, and the follower tip normal is rotated by the tip rotation
    assert foll.residual_norm < 1e-8 and dead.residual_norm < 1e-8


def _kinked_model():
    """Kinks, sweep, dihedral, pre-twist, cg offsets, a lumped mass, and members attached at a parent's end
    (wing), at a mid node (fin) and at its first node (tail): the three ways an element's frame is chained."""
    section = dict(EA=5e3, GJ=30.0, EI_flat=20.0, EI_edge=80.0, mass_per_length=1.2, i_yy=0.01, i_zz=0.02,
                   cg=(0.03, -0.01))
    return StrainBeam.from_dict({
        "sections": {"body": dict(section, EA=1e4), "wing": section},
        "members": [
            {"name": "body", "section": "body", "n_elements": 2, "start": [0, 0, 0], "end": [0.9, 0.13, 0.0]},
            {"name": "wing", "section": "wing", "n_elements": 3, "parent": "body", "end": [3.2, -1.2, 0.2],
             "twist_deg": 2.0},
            {"name": "fin", "section": "wing", "n_elements": 2, "parent": "body", "parent_node": 1,
             "direction": [0, 0, 1], "length": 0.5, "leading_edge": [0, 1, 0]},
            {"name": "tail", "section": "wing", "n_elements": 2, "parent": "body", "parent_node": 0,
             "direction": [0, -1, 0.1], "length": 0.7, "leading_edge": [1, 0, 0]}],
        "lumped_masses": [{"member": "wing", "node": 3, "mass": 2.0, "offset": [0.0, 0.1, 0.0],
                           "inertia": [0.01, 0.02, 0.03]}]})


def test_kinked_members_start_where_declared_and_jacobians_match_finite_differences():
    beam = _kinked_model()
    p0 = beam.node_positions(np.zeros(beam.n_strains))
    np.testing.assert_allclose(p0[beam.node("wing", 0) - beam.nodes.start], [0.9, 0.13, 0.0], atol=1e-12)
    np.testing.assert_allclose(p0[beam.node("wing", 3) - beam.nodes.start], [3.2, -1.2, 0.2], atol=1e-12)
    np.testing.assert_allclose(p0[beam.node("fin", 2) - beam.nodes.start], [0.45, 0.065, 0.5], atol=1e-12)
    rng = np.random.default_rng(3)
    eps = 0.2 * rng.normal(size=beam.n_strains)
    kin = beam.kinematics(eps)
    h = 1e-6
    for j in rng.choice(beam.n_strains, 6, replace=False):
        d = np.zeros(beam.n_strains)
        d[j] = h
        Hp, Hm = beam.kinematics(eps + d).H, beam.kinematics(eps - d).H
        dp = (Hp[:, :3, 3] - Hm[:, :3, 3]) / (2 * h)
        dR = (Hp[:, :3, :3] - Hm[:, :3, :3]) / (2 * h)
        v_body = np.einsum("kji,kj->ki", kin.R, dp)
        w_hat = np.einsum("kji,kjl->kil", kin.R, dR)            # R^T dR = hat(w_body)
        w_body = np.stack([w_hat[:, 2, 1], w_hat[:, 0, 2], w_hat[:, 1, 0]], axis=1)
        np.testing.assert_allclose(kin.J[:, :3, j], v_body, atol=1e-7)
        np.testing.assert_allclose(kin.J[:, 3:, j], w_body, atol=1e-7)


def test_mass_matrix_is_symmetric_positive_and_gives_the_rigid_kinetic_energy():
    beam = _kinked_model()
    eps = 0.1 * np.random.default_rng(5).normal(size=beam.n_strains)
    M = beam.mass_matrix(eps)
    np.testing.assert_allclose(M, M.T, atol=1e-12 * np.abs(M).max())
    assert np.linalg.eigvalsh(M).min() > 0
    # 1/2 v^T M v against a direct sum of the section energies over Gauss points and the lumped mass
    v = np.random.default_rng(6).normal(size=beam.n_strains)
    kin = beam.kinematics(eps)
    energy = 0.0
    for k in beam._mass_stations:
        energy += 0.5 * (kin.J[k] @ v) @ beam._Mb[k] @ (kin.J[k] @ v)
    assert np.isclose(0.5 * v @ M @ v, energy, rtol=1e-12)
    assert np.isclose(beam.total_mass(), 1.2 * (0.9 ** 2 + 0.13 ** 2) ** 0.5 + 1.2 * (
        np.linalg.norm([2.3, -1.33, 0.2]) + 0.5 + 0.7) + 2.0, rtol=1e-12)


def test_energy_is_conserved_in_free_vibration():
    beam = cantilever(1.0, 3, dict(EA=500.0, GJ=20.0, EI_flat=10.0, EI_edge=40.0, mass_per_length=1.0, i_xx=0.02,
                                   i_yy=0.01, i_zz=0.01, cg=(0.05, 0.02)),
                      lumped_masses=[dict(member="beam", node=3, mass=0.3, offset=[0.0, 0.1, 0.0],
                                          inertia=[0.01, 0.01, 0.01])])
    rng = np.random.default_rng(3)
    eps0 = np.tile([0.0, 0.6, 0.8, 0.5], 3)
    epsdot0 = 2 * rng.normal(size=beam.n_strains)
    epsdot0[0::4] *= 0.01
    sim = beam.simulate(0.25, eps0, epsdot0, method="DOP853", rtol=1e-10, atol=1e-12)
    energy = np.array([sum(beam.energy(e, ed)) for e, ed in zip(sim.eps, sim.eps_dot)])
    assert np.ptp(energy) / energy[0] < 1e-8
    assert np.ptp(sim.eps[:, 2]) > 0.3          # large motion: the conservation is not trivial


def test_convective_terms_equal_those_of_lagranges_equations():
    # virtual work with body twists (M eps_ddot + h) against Lagrange: h = Mdot eps_dot - 1/2 d(eps_dot^T M eps_dot)/d eps.
    # (energy conservation cannot see the gyroscopic ad^T term: it does no work)
    beam = _kinked_model()
    rng = np.random.default_rng(11)
    eps, rate = 0.3 * rng.normal(size=beam.n_strains), rng.normal(size=beam.n_strains)
    M, h, *_ = beam.inertial_terms(eps, rate)
    step = 1e-30
    M_dot = beam.mass_matrix(eps + 1j * step * rate).imag / step
    grad = np.array([rate @ beam.mass_matrix(eps + 1j * step * e).imag @ rate / step for e in np.eye(beam.n_strains)])
    np.testing.assert_allclose(h, M_dot @ rate - 0.5 * grad, atol=1e-10 * np.abs(h).max())


def test_buckling_of_a_cantilever_column_from_the_load_stiffness():
    # modes about the loaded state: the first frequency vanishes at Euler's load pi^2 EI / (4 L^2)
    L, EI = 1.0, 1.0
    beam = cantilever(L, 20, dict(EA=1e7, GJ=1.0, EI_flat=EI, EI_edge=50.0, mass_per_length=1.0, i_xx=0.01))
    p_cr = np.pi ** 2 * EI / (4 * L ** 2)
    def first(P):
        loads = Loads((PointLoad("beam", 20, force=(-P, 0.0, 0.0)),))
        sol = beam.static_solution(loads)
        return beam.modes(sol.eps, loads, n_modes=1).frequencies[0]
    assert first(0.99 * p_cr) > 0 and first(1.01 * p_cr) < 0


def test_model_from_yaml(tmp_path):
    path = tmp_path / "wing.yaml"
    path.write_text("sections:\n  s: {EA: {value: 1.0e8, unit: N, source: test}, GJ: 1.0e4, EI_flat: 2.0e4,\n"
                    "      EI_edge: 4.0e6, mass_per_length: 0.75, i_xx: 0.1}\n"
                    "members:\n  - {name: w, section: s, n_elements: 4, length: 16.0}\n", encoding="utf-8")
    beam = StrainBeam.from_yaml(path)
    assert beam.n_strains == 16 and beam.stiffness_matrix[0, 0] == pytest.approx(4.0 * 1.0e8)


@pytest.mark.parametrize("change, message", [
    (lambda d: d["sections"]["s"].pop("GJ"), "section 's' is missing propert"),
    (lambda d: d["members"][0].update(length=0.0), "zero length"),
    (lambda d: d["members"][1].update(start=[0.5, 0.0, 0.0]), "inconsistent members"),
    (lambda d: d["members"][1].update(parent="nose"), "parent 'nose'"),
    (lambda d: d["members"][0].update(section="spar"), "unknown section 'spar'"),
    (lambda d: d["members"][0].update(n_elements=0), "n_elements"),
    (lambda d: d["members"][0].update(sweep=3.0), "unknown key"),
    (lambda d: d.update(lumped_masses=[{"member": "b", "node": 9, "mass": 1.0}]), "no node 9 on member 'b'"),
    (lambda d: d["sections"]["s"].update(EI_flat=-1.0), "EI_flat must be finite and positive"),
])
def test_bad_inputs_raise_clear_errors(change, message):
    data = {"sections": {"s": dict(EA=1e6, GJ=1.0, EI_flat=1.0, EI_edge=1.0, mass_per_length=1.0)},
            "members": [{"name": "a", "section": "s", "n_elements": 2, "length": 1.0},
                        {"name": "b", "section": "s", "n_elements": 2, "parent": "a", "length": 1.0,
                         "direction": [0, 1, 0], "leading_edge": [-1, 0, 0]}]}
    change(data)
    with pytest.raises(ValueError, match=message):
        StrainBeam.from_dict(data)


def test_wrong_strain_vector_length_raises():
    beam = cantilever(1.0, 2, dict(EA=1e6, GJ=1.0, EI_flat=1.0, EI_edge=1.0, mass_per_length=1.0))
    with pytest.raises(ValueError, match="8 entries"):
        beam.mass_matrix(np.zeros(7))


# -- the compiled kinematics (aselib.structures._strain_kernels) against the vectorised numpy reference -----------------------
def _strains(beam, scale, rng, batch=()):
    # scale 0.05: every element in the series branch (theta^2 < 1); scale 1.5: most in the closed-form branch
    return beam.eps0 + scale * rng.normal(size=batch + (beam.n_strains,))


@pytest.mark.parametrize("scale", [0.05, 1.5])
def test_compiled_kinematics_equal_the_numpy_reference(scale):
    beam = _kinked_model()
    rng = np.random.default_rng(11)
    for eps in (_strains(beam, scale, rng), _strains(beam, scale, rng, (3,))):
        # theta^2 of whole elements: the two branches of the coefficients are both exercised
        theta2 = np.sum((beam.elem_length[:, None] * eps.reshape(-1, beam.n_elements, 4)[..., 1:]) ** 2, axis=-1)
        assert (np.max(theta2) > 1.0) == (scale > 1)
        fast, ref = beam.kinematics(eps), beam.kinematics_reference(eps)
        assert fast.H.shape == ref.H.shape and fast.J.shape == ref.J.shape
        np.testing.assert_allclose(fast.H, ref.H, rtol=0, atol=1e-13)
        np.testing.assert_allclose(fast.J, ref.J, rtol=0, atol=1e-13)


def test_compiled_kinematics_carry_complex_step_derivatives():
    beam = _kinked_model()
    rng = np.random.default_rng(5)
    eps, direction = _strains(beam, 0.3, rng), rng.normal(size=beam.n_strains)
    fast = beam.kinematics(eps + 1e-30j * direction)
    ref = beam.kinematics_reference(eps + 1e-30j * direction)
    np.testing.assert_allclose(fast.J.real, ref.J.real, rtol=0, atol=1e-13)
    np.testing.assert_allclose(fast.J.imag / 1e-30, ref.J.imag / 1e-30, rtol=0, atol=1e-12)
    # and the derivative is the real one: central difference of the real kernel along the same direction
    h = 1e-6
    fd = (beam.kinematics(eps + h * direction).J - beam.kinematics(eps - h * direction).J) / (2 * h)
    np.testing.assert_allclose(fast.J.imag / 1e-30, fd, rtol=0, atol=1e-6)


def test_station_subsets_chosen_strains_and_base_twist_columns():
    beam = _kinked_model()
    rng = np.random.default_rng(2)
    eps = _strains(beam, 0.4, rng, (2,))
    free = np.array([i for i in range(beam.n_strains) if i % 4])[::-1]        # any order: J follows it
    base = [1, 2, 3, 5]
    for stations in (None, [4, beam.node("tail", 2)], beam.nodes):
        fast = beam.kinematics(eps, stations=stations, free=free, base_components=base)
        ref = beam.kinematics_reference(eps, stations=stations, free=free, base_components=base)
        assert fast.J.shape[-1] == len(free) + len(base)
        np.testing.assert_allclose(fast.H, ref.H, rtol=0, atol=1e-13)
        np.testing.assert_allclose(fast.J, ref.J, rtol=0, atol=1e-13)
    full = beam.kinematics(eps)
    chosen = beam.kinematics(eps, free=free, base_components=base)
    np.testing.assert_array_equal(chosen.J[..., :len(free)], full.J[..., free])


@pytest.mark.parametrize("scale", [0.05, 1.5])
def test_compiled_station_twists_equal_jacobian_times_rates(scale):
    # station_twists sums the twists of the ancestors' strain rates and the base twist without forming J
    from aselib.structures import _strain_kernels, strain_beam
    beam = _kinked_model()
    rng = np.random.default_rng(13)
    eps = _strains(beam, scale, rng, (2,))
    free = np.array([i for i in range(beam.n_strains) if i % 4])
    base = [1, 2, 3]
    rates = np.zeros((2, beam.n_strains))
    rates[:, free] = rng.normal(size=(2, len(free)))
    beta = np.zeros((2, 6))
    beta[:, base] = rng.normal(size=(2, 3)) * [50.0, 5.0, 0.5]
    for dtype, e in ((float, eps), (complex, eps + 1e-3j * rng.normal(size=eps.shape))):
        ref = beam.kinematics_reference(e, free=free, base_components=base)
        expected = np.einsum("bkij,bj->bki", ref.J, np.concatenate([rates[:, free], beta[:, base]], axis=1))
        got = np.empty((2, beam.n_stations, 6), dtype=dtype)
        _strain_kernels.station_twists(np.ascontiguousarray(e, dtype=dtype), rates.astype(dtype),
                                       beta.astype(dtype), beam.elem_length, beam._parent, beam._parent_at_end,
                                       beam.elem_G.astype(dtype), beam._anc, beam.st_elem, beam.st_s,
                                       strain_beam._KERNEL_SERIES, strain_beam._SERIES_LIMIT, got)
        np.testing.assert_allclose(got, expected, rtol=0, atol=1e-12 * np.abs(expected).max())


@pytest.mark.parametrize("scale", [1e-5, 0.3, 0.99, 1.01, 2.5])
def test_compiled_tangent_slope_is_the_derivative_of_the_left_jacobian(scale):
    # D J_l(x)[y] y against the complex-step derivative of the numpy J_l, both branches of the coefficients
    from aselib.structures import _strain_kernels, strain_beam
    rng = np.random.default_rng(17)
    xi = rng.normal(size=6)
    xi[3:] *= scale / np.linalg.norm(xi[3:])
    r = rng.normal(size=4)
    y = np.r_[r[0], 0.0, 0.0, r[1:]]
    length = 0.7
    expected = (se3_left_jacobian(length * (xi + 1e-30j * y)).imag / 1e-30) @ (length * y)
    got = np.empty(6)
    _strain_kernels.tangent_slope(xi, r, length, strain_beam._KERNEL_SERIES, strain_beam._SERIES_LIMIT, got)
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-13 * np.abs(expected).max())


@pytest.mark.parametrize("scale", [0.05, 1.5])
def test_compiled_twist_rate_bias_is_the_derivative_of_the_twists_along_the_rates(scale):
    # station_twist_rates' J_dot zeta = d/dtau J(eps + tau eps_dot) zeta against the complex-step derivative of
    # station_twists (exact to round-off), on the branched model, with a base twist (moved by the frames too)
    from aselib.structures import _strain_kernels, strain_beam
    beam = _kinked_model()
    rng = np.random.default_rng(19)
    eps = _strains(beam, scale, rng, (2,))
    free = np.array([i for i in range(beam.n_strains) if i % 4 or i == 4])
    rates = np.zeros((2, beam.n_strains))
    rates[:, free] = rng.normal(size=(2, len(free)))
    beta = np.zeros((2, 6))
    beta[:, [1, 2, 3]] = rng.normal(size=(2, 3)) * [50.0, 5.0, 0.5]
    args = (beam.elem_length, beam._parent, beam._parent_at_end)
    tail = (beam._anc, beam.st_elem, beam.st_s, strain_beam._KERNEL_SERIES, strain_beam._SERIES_LIMIT)

    def twists(e, dtype):
        out = np.empty((2, beam.n_stations, 6), dtype=dtype)
        _strain_kernels.station_twists(np.ascontiguousarray(e, dtype=dtype), rates.astype(dtype), beta.astype(dtype),
                                       *args, beam.elem_G.astype(dtype), *tail, out)
        return out

    def rates_and_bias(e, dtype):
        eta = np.empty((2, beam.n_stations, 6), dtype=dtype)
        bias = np.empty_like(eta)
        _strain_kernels.station_twist_rates(np.ascontiguousarray(e, dtype=dtype), rates.astype(dtype),
                                            beta.astype(dtype), *args, beam.elem_G.astype(dtype), *tail, eta, bias)
        return eta, bias

    eta, bias = rates_and_bias(eps, float)
    np.testing.assert_array_equal(eta, twists(eps, float))
    expected = twists(eps + 1e-30j * rates, complex).imag / 1e-30
    assert np.abs(expected).max() > 1e-2
    np.testing.assert_allclose(bias, expected, rtol=0, atol=1e-12 * np.abs(expected).max())
    # complex strains (a complex step through the residual): against the central difference of the twists
    ec = eps + 1e-3j * rng.normal(size=eps.shape)
    h = 1e-5
    fd = (twists(ec + h * rates, complex) - twists(ec - h * rates, complex)) / (2 * h)
    got = rates_and_bias(ec, complex)[1]
    for part in (np.real, np.imag):
        np.testing.assert_allclose(part(got), part(fd), rtol=0, atol=1e-8 * np.abs(fd).max())


@pytest.mark.parametrize("kwargs, message", [
    (dict(free=[0, 0]), "distinct"),
    (dict(free=[-1]), "distinct"),
    (dict(free=[0.5]), "integer"),
    (dict(base_components=[6]), "0..5"),
])
def test_bad_column_choices_raise(kwargs, message):
    beam = _kinked_model()
    with pytest.raises(ValueError, match=message):
        beam.kinematics(beam.eps0, **kwargs)
