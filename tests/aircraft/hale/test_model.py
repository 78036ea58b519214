"""The flexible HALE aircraft (notebook 02's plant): inertia integrals, trim, linear model, and bad input."""
import math

import numpy as np
import pytest
import yaml

from aselib.aircraft.hale import model as fa
from aselib.dynamics.atmosphere import G0, isa
from aselib.structures.beams import hermite_shape_functions, modal_analysis, rigid_body_modes


@pytest.fixture(scope="module")
def ac():
    return fa.make_hale_aircraft(n_modes=6)


@pytest.fixture(scope="module")
def trim(ac):
    return fa.trim_aircraft(ac, 80.0, 2000.0)


def _gauss(n=5):
    x, w = np.polynomial.legendre.leggauss(n)
    return 0.5 * (x + 1), 0.5 * w


def direct_mass_properties(ac, xi):
    """Mass, first moment and inertia tensor about O integrated directly from the mass distribution: line mass
    and polar inertia of each element at Gauss points (displacements by the element shape functions), the point
    masses through their rigid links, and the rigid fuselage group. Independent of the FE mass matrix."""
    disp = ac.deformation(xi).ravel()
    s_pts, weights = _gauss()
    mass, first, J = 0.0, np.zeros(3), np.zeros((3, 3))
    for index, (n1, n2, section, _) in enumerate(ac.beam.elements):
        T, L = ac.beam.element_transform(index)
        lam = T[:3, :3]
        ul = T @ disp[ac.beam.element_dofs(index)]
        p1, p2 = ac.beam.nodes[n1], ac.beam.nodes[n2]
        for s, wgt in zip(s_pts, weights):
            N = hermite_shape_functions(s, L)
            local = np.array([(1 - s) * ul[0] + s * ul[6],
                              N @ ul[[1, 5, 7, 11]],
                              N @ (ul[[2, 4, 8, 10]] * [1, -1, 1, -1])])
            r = p1 + s * (p2 - p1) + lam.T @ local
            dm = section.mass_per_length * L * wgt
            mass += dm
            first += dm * r
            J += dm * (r @ r * np.eye(3) - np.outer(r, r))
        J += section.polar_inertia_per_length * L * np.outer(lam[0], lam[0])
    d = disp.reshape(-1, 6)
    for pm in ac.beam.point_masses:
        r = ac.beam.nodes[pm.node] + d[pm.node, :3] + np.array(pm.offset) + np.cross(d[pm.node, 3:], pm.offset)
        mass += pm.mass
        first += pm.mass * r
        J += pm.mass * (r @ r * np.eye(3) - np.outer(r, r)) + np.asarray(pm.inertia)
    for _, m, r, own in ac.rigid_points:
        mass += m
        first += m * r
        J += own + m * (r @ r * np.eye(3) - np.outer(r, r))
    return mass, first, J


def test_mass_and_centre_of_mass(ac):
    mass, first, _ = direct_mass_properties(ac, np.zeros(ac.n_modes))
    integ = ac.inertia_integrals()
    np.testing.assert_allclose(mass, ac.data["mass.design_mass"], rtol=1e-12)
    np.testing.assert_allclose(integ.mass_matrix()[:3, :3], mass * np.eye(3), rtol=1e-12)
    # O is the centre of mass of the undeformed aircraft
    assert np.linalg.norm(first) < 1e-9 * mass
    np.testing.assert_allclose(integ.X1, 0.0, atol=1e-12)


def test_S1_and_X1_give_the_deformed_centre_of_mass(ac, trim):
    xi = trim.xi
    mass, first, _ = direct_mass_properties(ac, xi)
    integ = ac.inertia_integrals(xi)
    np.testing.assert_allclose(integ.S1 @ xi, first, rtol=1e-9, atol=1e-9 * mass)
    np.testing.assert_allclose(integ.X1 @ np.array([0.3, -1.1, 0.7]), np.cross(first, [0.3, -1.1, 0.7]),
                               rtol=1e-9, atol=1e-9 * mass)        # X1 = (int rho Phi xi)~
    # the wing bends up in cruise: the centre of mass rises (z down)
    assert first[2] / mass < -0.01
    # symmetric modes: no lateral first moment
    np.testing.assert_allclose(integ.S1[1], 0.0, atol=1e-9 * np.abs(integ.S1).max())


def test_J_matches_the_inertia_tensor_of_the_mass_distribution(ac, trim):
    _, _, J_direct = direct_mass_properties(ac, np.zeros(ac.n_modes))
    np.testing.assert_allclose(ac.inertia_integrals().J, J_direct, rtol=1e-10, atol=1e-8 * J_direct.max())
    _, _, J_def = direct_mass_properties(ac, trim.xi)
    # deformed: agreement to first order in the deformation (the FE form keeps nodal rotations rigid)
    np.testing.assert_allclose(ac.inertia_integrals(trim.xi).J, J_def, rtol=2e-3, atol=2e-3 * J_def.max())
    assert abs(J_def[0, 0] - J_direct[0, 0]) > 1e-3 * J_direct[0, 0]   # the deformation matters at all


def test_free_free_aircraft_has_six_rigid_modes_and_matches_the_unified_mass_matrix(ac):
    ff = fa.free_free_model(ac)
    modes = modal_analysis(ff, 20)
    assert np.all(modes.omega[:6] < 1e-4)
    assert modes.omega[6] > 5.0
    # symmetric free-free modes: invariant under the reflection y -> -y (nodes i <-> n-1-i; DOF signs below)
    n = ff.n_nodes
    signs = np.tile([1, -1, 1, -1, 1, -1], n)
    mirror = np.concatenate([np.arange(6 * (n - 1 - i), 6 * (n - i)) for i in range(n)])
    sym = [w for w, phi in zip(modes.omega[6:], modes.shapes[:, 6:].T)
           if np.allclose(signs * phi[mirror], phi, atol=1e-6 * abs(phi).max())]
    unified = fa.in_vacuo_frequencies(ac)
    assert np.all(unified[:6] < 1e-6)
    # fixed-interface modes + rigid body = Craig-Bampton: the lowest coupled frequencies converge from above
    np.testing.assert_allclose(unified[6:10], sym[:4], rtol=2e-3)
    assert np.all(unified[6:10] >= np.array(sym[:4]) * (1 - 1e-9))
    # and they differ from the clamped frequencies: the fuselage moves
    assert unified[6] > 1.02 * ac.modes.omega[0]


def test_trim_residuals_are_zero_and_lift_balances_weight(ac, trim):
    W = ac.mass * G0
    assert np.max(np.abs(trim.residual)) < 1e-6 * W
    q = 0.5 * isa(2000.0).density * 80.0**2
    np.testing.assert_allclose(trim.CL * q * ac.data["geometry.wing_area"], W, rtol=2e-3)
    assert 0 < trim.alpha < math.radians(8) and abs(trim.elevator) < math.radians(10)
    assert trim.tip_deflection > 0 and trim.root_bending_moment > 0
    # thrust equals drag of the parabolic polar at the trim lift coefficient
    d = ac.data
    k = 1 / (math.pi * d["aerodynamics.oswald_efficiency"] * d["geometry.wing_span"] ** 2 / d["geometry.wing_area"])
    drag = q * d["geometry.wing_area"] * (d["aerodynamics.zero_lift_drag_coefficient"] + k * trim.CL**2)
    np.testing.assert_allclose(trim.thrust, drag, rtol=5e-3)


def test_static_deflection_agrees_with_a_direct_finite_element_solution(ac, trim):
    """Modal static deflection vs the full FE solve K u = f under the same trim loads (aero + wing gravity)."""
    cond = fa.FlightCondition(80.0, 2000.0, trim.density)
    L = fa.aircraft_loads(ac, cond, trim.u, trim.w, 0.0, trim.alpha, trim.xi, np.zeros(ac.n_modes), trim.elevator, 0.0,
                  0.0, 0.0, trim.thrust)
    g_b = G0 * np.array([-math.sin(trim.alpha), 0.0, math.cos(trim.alpha)])
    f = L["nodal_loads"].ravel() + ac.M @ (rigid_body_modes(ac.beam.nodes)[:, :3] @ g_b)
    free = np.setdiff1d(np.arange(ac.beam.n_dof), np.r_[6 * ac.root_node:6 * ac.root_node + 6])
    u = np.zeros(ac.beam.n_dof)
    u[free] = np.linalg.solve(ac.K[np.ix_(free, free)], f[free])
    np.testing.assert_allclose(-u[6 * ac.tip_node + 2], trim.tip_deflection, rtol=0.02)


def test_stiff_aircraft_flight_modes_tend_to_the_rigid_aircraft():
    stiff = fa.make_hale_aircraft(n_modes=4, stiffness_scale=300.0)
    unified = fa.build_hale_model(80.0, n_modes=4, aircraft=stiff, aero="quasi_steady").flight_modes()
    rigid = fa.build_hale_model(80.0, n_modes=4, variant="rigid_deformed", aircraft=stiff,
                                aero="quasi_steady").flight_modes()
    assert len(unified) == len(rigid) == 4                      # short period and phugoid pairs
    np.testing.assert_allclose(np.sort_complex(unified), np.sort_complex(rigid), rtol=5e-3)
    soft = fa.make_hale_aircraft(n_modes=4)
    u_soft = fa.build_hale_model(80.0, n_modes=4, aircraft=soft, aero="quasi_steady").flight_modes()
    r_soft = fa.build_hale_model(80.0, n_modes=4, variant="rigid_deformed", aircraft=soft,
                                 aero="quasi_steady").flight_modes()
    assert abs(u_soft[0] - r_soft[0]) > 0.03 * abs(r_soft[0])   # the flexible short period differs


def test_heave_derivative_matches_the_lift_curve_slope(ac):
    m = fa.build_hale_model(80.0, n_modes=6, variant="rigid_deformed", aircraft=ac, aero="quasi_steady",
                            gust_delay=False)
    d = ac.data
    S, AR = d["geometry.wing_area"], d["geometry.wing_span"] ** 2 / d["geometry.wing_area"]
    wing, tail = ac.wing, ac.tail
    cla_w = np.sum(wing.chord * wing.width * wing.Q.sum(axis=1)) / S
    deps = d["aerodynamics.downwash_factor"] * 2 * cla_w / (math.pi * d["aerodynamics.oswald_efficiency"] * AR)
    cla_t = np.sum(tail.chord * tail.width * tail.Q.sum(axis=1)) / S * (1 - deps)
    expected = -0.5 * m.trim.density * 80.0 * S * (cla_w + cla_t) / ac.mass
    a_ww = m.sys.A[m.state_names.index("w"), m.state_names.index("w")]
    np.testing.assert_allclose(a_ww, expected, rtol=0.05)


def test_jones_lags_leave_the_steady_response_unchanged(ac):
    w = np.array([1e-3, 20.0])
    jones = fa.build_hale_model(80.0, n_modes=6, aircraft=ac, aero="jones")
    qs = fa.build_hale_model(80.0, n_modes=6, aircraft=ac, aero="quasi_steady")
    hj = jones.frequency_response("root_bending_moment", "gust", w)
    hq = qs.frequency_response("root_bending_moment", "gust", w)
    np.testing.assert_allclose(abs(hj[0]), abs(hq[0]), rtol=1e-2)
    assert abs(abs(hj[1]) - abs(hq[1])) > 0.05 * abs(hq[1])     # but not the unsteady one


def test_model_object_names_and_variants(ac):
    models = fa.build_hale_variants(80.0, n_modes=6, aircraft=ac)
    assert set(models) == set(fa.VARIANTS)
    u = models["unified"]
    assert u.input_names == ["elevator", "aileron", "gust"]
    assert {"load_factor", "pitch", "altitude", "root_bending_moment", "root_stress", "tip_deflection"} <= \
        set(u.output_names)
    assert "xi_1" in u.state_names and "eta_6" in u.state_names
    assert "root_stress" not in models["rigid_deformed"].output_names
    sub = u.select(["load_factor"], ["gust"])
    assert sub.noutputs == 1 and sub.ninputs == 1
    # inertial coupling: the unified mass matrix has rigid-elastic blocks, the augmented one does not
    assert np.abs(u.mass_matrix[:3, 3:]).max() > 1.0
    assert np.abs(models["deformed_elastic"].mass_matrix[:3, 3:]).max() == 0.0
    # the same trim for all three
    for m in models.values():
        np.testing.assert_allclose(m.trim.alpha, u.trim.alpha)
    # stress output = bending moment / section modulus
    i, j = u.output_index("root_stress"), u.output_index("root_bending_moment")
    np.testing.assert_allclose(u.sys.C[i], u.sys.C[j] / ac.root_section_modulus)


def test_builds_at_other_speeds_and_altitudes(ac):
    for speed, altitude in ((68.0, 2000.0), (96.0, 2000.0), (80.0, 4000.0)):
        m = fa.build_hale_model(speed, altitude, n_modes=6, aircraft=ac)
        assert np.max(np.abs(m.trim.residual)) < 1e-6 * ac.mass * G0
        assert m.trim.speed == speed


# ---- bad input ---------------------------------------------------------------------------------------------
def test_speed_and_altitude_outside_the_range(ac):
    with pytest.raises(ValueError, match="outside the model's range"):
        fa.build_hale_model(200.0, aircraft=ac)
    with pytest.raises(ValueError, match="outside the model's range"):
        fa.build_hale_model(80.0, altitude=-500.0, aircraft=ac)
    with pytest.raises(ValueError, match="maximum lift"):
        fa.build_hale_model(66.0, altitude=7000.0, aircraft=ac)


def test_unknown_names_and_arguments(ac):
    m = fa.build_hale_model(80.0, aircraft=ac, aero="quasi_steady")
    with pytest.raises(KeyError, match="unknown output 'wing_twist'"):
        m.output_index("wing_twist")
    with pytest.raises(KeyError, match="unknown output"):
        m.select(["load_factor", "nope"])
    with pytest.raises(KeyError, match="unknown input"):
        m.frequency_response("load_factor", "rudder", [1.0])
    with pytest.raises(TypeError, match="unknown keyword"):
        fa.build_hale_model(80.0, aircraft=ac, mach=0.2)
    with pytest.raises(ValueError, match="variant"):
        fa.build_hale_model(80.0, aircraft=ac, variant="rigid")
    with pytest.raises(ValueError, match="n_modes"):
        fa.make_hale_aircraft(n_modes=0)


def _write(tmp_path, raw):
    path = tmp_path / "aircraft.yaml"
    path.write_text(yaml.safe_dump(raw), encoding="utf-8")
    return path


def test_data_file_missing_property_or_provenance(tmp_path):
    raw = yaml.safe_load(fa.DEFAULT_DATA_FILE.read_text(encoding="utf-8"))
    del raw["mass"]["static_margin"]
    with pytest.raises(fa.HaleDataError, match=r"mass\.static_margin is missing"):
        fa.load_aircraft_data(_write(tmp_path, raw))
    raw = yaml.safe_load(fa.DEFAULT_DATA_FILE.read_text(encoding="utf-8"))
    raw["geometry"]["wing_span"]["assumption"] = "both"
    with pytest.raises(fa.HaleDataError, match="exactly one non-empty 'source' or 'assumption'"):
        fa.load_aircraft_data(_write(tmp_path, raw))
    raw = yaml.safe_load(fa.DEFAULT_DATA_FILE.read_text(encoding="utf-8"))
    raw["material"]["youngs_modulus"]["value"] = "71.7e9"
    with pytest.raises(fa.HaleDataError, match="finite number"):
        fa.load_aircraft_data(_write(tmp_path, raw))
    raw = yaml.safe_load(fa.DEFAULT_DATA_FILE.read_text(encoding="utf-8"))
    del raw["flight"]
    with pytest.raises(fa.HaleDataError, match="section 'flight' is missing"):
        fa.load_aircraft_data(_write(tmp_path, raw))
    with pytest.raises(fa.HaleDataError, match="does not exist"):
        fa.load_aircraft_data(tmp_path / "nope.yaml")


def test_data_file_values_and_units():
    data = fa.load_aircraft_data()
    assert data["geometry.wing_span"] == 58.6 and data["geometry.wing_area"] == 196.0
    np.testing.assert_allclose(data["geometry.wing_incidence"], math.radians(2.0))   # degrees -> radians
    for key, prov in data.provenance.items():
        assert ("source" in prov) != ("assumption" in prov), key


def test_vortex_lattice_lift_slope_against_helmbold():
    """Elliptic wings: Weissinger lift slope vs Helmbold's formula 2 pi A / (2 + sqrt(A^2 + 4)), within 2.5 %."""
    for aspect in (6.0, 10.0, 20.0):
        n, b = 40, 10.0
        S = b * b / aspect
        y = b / 2 * np.cos(np.linspace(np.pi, 0, n + 1))
        ym = 0.5 * (y[1:] + y[:-1])
        c = 4 * S / (np.pi * b) * np.sqrt(1 - (2 * ym / b) ** 2)
        Q = fa.vortex_lattice_influence(y, c, np.zeros(n))
        cla = np.sum(c * np.diff(y) * Q.sum(axis=1)) / S
        np.testing.assert_allclose(cla, 2 * np.pi * aspect / (2 + math.sqrt(aspect**2 + 4)), rtol=0.025)


def test_linearisation_does_not_depend_on_the_finite_difference_step(ac):
    a = fa.build_hale_model(80.0, n_modes=6, aircraft=ac, aero="quasi_steady").sys
    b = fa.build_hale_model(80.0, n_modes=6, aircraft=ac, aero="quasi_steady", fd_scale=0.1).sys
    np.testing.assert_allclose(b.A, a.A, rtol=1e-4, atol=1e-6 * np.abs(a.A).max())
    np.testing.assert_allclose(b.B, a.B, rtol=1e-4, atol=1e-6 * np.abs(a.B).max())


def test_control_and_gust_signs(ac):
    m = fa.build_hale_model(80.0, n_modes=6, aircraft=ac, aero="quasi_steady", gust_delay=False)
    B, names = m.sys.B, m.state_names
    q, w = names.index("q"), names.index("w")
    assert B[q, m.input_index("elevator")] < 0          # trailing edge down: nose down
    assert B[w, m.input_index("gust")] < 0              # an upward gust lifts the aircraft
    # both ailerons down: more lift, the rigid aircraft accelerates up (z down). In the unified model the load
    # lands on the flexible wing first, so the fuselage's initial acceleration need not have that sign.
    rigid = fa.build_hale_model(80.0, n_modes=6, aircraft=ac, variant="rigid_deformed", aero="quasi_steady")
    assert rigid.sys.B[rigid.state_names.index("w"), rigid.input_index("aileron")] < 0
    n = m.output_index("load_factor")
    assert m.sys.D[n, m.input_index("gust")] > 0        # and raises the load factor at once (quasi-steady)
    with pytest.raises(ValueError, match="not both"):
        fa.build_hale_model(80.0, aircraft=ac, stiffness_scale=2.0)


def test_a_given_spar_wall_and_twist_rebuild_the_sized_aircraft_exactly(ac):
    """The hooks for a wing designed elsewhere (notebook 05): handing back the sized wall as `spar_wall` gives the
    same aircraft (masses, modes), and a uniform `wing_twist` is the same as that change of the wing incidence."""
    half = ac.data["geometry.wing_span"] / 2
    mid = 0.5 * (ac.wing.y_edges[:-1] + ac.wing.y_edges[1:])
    right = mid > 0
    eta_right, wall_right = np.abs(mid[right]) / half, ac.wall[right]

    def wall(eta):
        return np.interp(eta, eta_right, wall_right)

    again = fa.make_hale_aircraft(n_modes=ac.n_modes, spar_wall=wall)
    np.testing.assert_allclose(again.wall, ac.wall, rtol=1e-12)
    assert again.wing_mass == pytest.approx(ac.wing_mass, rel=1e-12) and again.mass == pytest.approx(ac.mass, rel=1e-12)
    np.testing.assert_allclose(again.modes.omega, ac.modes.omega, rtol=1e-9)   # eigh round-off
    twist = math.radians(1.5)
    twisted = fa.make_hale_aircraft(n_modes=ac.n_modes, wing_twist=lambda eta: np.full_like(eta, twist))
    data = ac.data.replace(**{"geometry.wing_incidence": ac.data["geometry.wing_incidence"] + twist})
    reference = fa.make_hale_aircraft(data, n_modes=ac.n_modes)
    t1, t2 = fa.trim_aircraft(twisted, 80.0, 2000.0), fa.trim_aircraft(reference, 80.0, 2000.0)
    assert t1.alpha == pytest.approx(t2.alpha, abs=1e-12) and t1.alpha != pytest.approx(
        fa.trim_aircraft(ac, 80.0, 2000.0).alpha, abs=1e-4)
    with pytest.raises(ValueError, match="spar_wall .* outside"):
        fa.make_hale_aircraft(n_modes=2, spar_wall=lambda eta: np.full_like(eta, 5.0))
    with pytest.raises(ValueError, match="wing_twist must return"):
        fa.make_hale_aircraft(n_modes=2, wing_twist=lambda eta: 0.0)


def test_the_named_steps_of_the_model_build_compose_to_the_model():
    """make_hale_aircraft and build_hale_model are compositions of named steps; each step's contract holds."""
    from aselib.aircraft.hale import structure as hs
    ac = fa.make_hale_aircraft()
    wall, r_out = hs.size_spar(ac.data, hs.hale_surfaces(ac.data)[0])
    np.testing.assert_array_equal(wall, ac.wall)
    np.testing.assert_array_equal(r_out, ac.outer_radius)
    model = fa.build_hale_model(aircraft=ac)
    integ = ac.inertia_integrals(model.trim.xi)
    unified = fa.longitudinal_mass_matrix(integ, ac.n_modes, "unified")
    np.testing.assert_allclose(unified, unified.T, atol=1e-9 * np.abs(unified).max())
    assert np.linalg.eigvalsh(unified).min() > 0
    decoupled = fa.longitudinal_mass_matrix(integ, ac.n_modes, "deformed_elastic")
    assert not decoupled[:3, 3:].any() and np.array_equal(decoupled[3:, 3:], unified[3:, 3:])
    np.testing.assert_array_equal(fa.longitudinal_mass_matrix(integ, ac.n_modes, "rigid_deformed"), unified[:3, :3])
    jac = fa.force_jacobians(ac, model.trim, integ)
    assert jac.n_elastic == ac.n_modes and jac.wing.shape[0] == 2 + ac.n_modes and jac.tail.shape[0] == 2


def _same_model(a, b):
    """Every number of two HaleModels equal (StateSpace, trim, integrals, mass matrix, metadata, aircraft arrays)."""
    for name in ("A", "B", "C", "D"):
        assert np.array_equal(getattr(a.sys, name), getattr(b.sys, name)), name
    assert a.state_names == b.state_names and a.input_names == b.input_names and a.output_names == b.output_names
    for name, value in vars(a.trim).items():
        assert np.array_equal(value, getattr(b.trim, name)), name
    for name, value in vars(a.integrals).items():
        assert np.array_equal(value, getattr(b.integrals, name)), name
    assert np.array_equal(a.mass_matrix, b.mass_matrix)
    assert a.metadata.keys() == b.metadata.keys()
    for key, value in a.metadata.items():
        assert np.array_equal(value, b.metadata[key]) if not isinstance(value, dict) else value == b.metadata[key]
    assert (a.variant, a.aero) == (b.variant, b.aero)
    assert np.array_equal(a.aircraft.K, b.aircraft.K) and np.array_equal(a.aircraft.modes.shapes,
                                                                         b.aircraft.modes.shapes)


def test_memoised_builds_equal_fresh_builds_and_share_nothing(ac):
    builds = fa.HaleModelBuilds(ac, 2000.0, aero="quasi_steady", gust_delay=False)
    first = builds(np.float64(75.0))
    _same_model(first, fa.build_hale_model(75.0, 2000.0, 6, aircraft=ac, aero="quasi_steady", gust_delay=False))
    again = builds(75.0)
    assert builds.builds == 1                      # the same speed is built once ...
    assert again is not first and again.sys is not first.sys and again.aircraft is not first.aircraft
    _same_model(again, first)                      # ... and each call gets an equal, independent copy
    # mutating one returned model (its matrices, trim, metadata, aircraft) reaches neither the memo nor a copy
    first.sys.A[:] = 0.0
    first.trim.xi[:] = 1.0
    first.metadata["speed"] = -1.0
    first.aircraft.K[:] = 0.0
    third = builds(75.0)
    _same_model(third, again)
    assert builds.builds == 1
    # nor does a later change of the caller's aircraft (the builder copied it when made)
    mutated = fa.make_hale_aircraft(n_modes=6)
    later = fa.HaleModelBuilds(mutated, 2000.0, aero="quasi_steady", gust_delay=False)
    mutated.K[:] *= 2.0
    _same_model(later(75.0), again)
    other = builds(85.0)
    assert builds.builds == 2
    _same_model(other, fa.build_hale_model(85.0, 2000.0, 6, aircraft=ac, aero="quasi_steady", gust_delay=False))
    with pytest.raises(TypeError, match="HaleAircraft"):
        fa.HaleModelBuilds(object())
    with pytest.raises(ValueError, match="aero"):
        fa.HaleModelBuilds(ac, aero="vlm")
