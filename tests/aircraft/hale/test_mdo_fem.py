"""The spar FEM with its factors kept per design (aselib.aircraft.hale.mdo_fem) against OpenAeroStruct's own FEM:
the same displacements, residuals and derivatives bit for bit, the factors reused while the stiffness is unchanged
and recomputed when it changes."""
import numpy as np
import openmdao.api as om
import pytest
from openaerostruct.structures.fem import FEM

from aselib.aircraft.hale import mdo
from aselib.aircraft.hale.mdo_fem import CachedFEM, cache_fem_factors


def _surface(num_y=7):
    return mdo._surface(mdo.MDOConfig.from_file(num_y=num_y))


def _element_stiffness(rng, n_el):
    """Symmetric positive-definite 12 x 12 element matrices: an assembled K that is regular and well conditioned."""
    R = rng.standard_normal((n_el, 12, 12))
    return np.einsum("eij,ekj->eik", R, R) + 12.0 * np.eye(12)


def _fem_problem(cls, surface, linear_solver):
    prob = om.Problem(reports=False)
    ny = surface["mesh"].shape[1]
    ivc = prob.model.add_subsystem("ivc", om.IndepVarComp(), promotes=["*"])
    ivc.add_output("local_stiff_transformed", np.zeros((ny - 1, 12, 12)))
    ivc.add_output("forces", np.zeros(6 * ny + 6), units="N")
    prob.model.add_subsystem("fem", cls(surface=surface), promotes=["*"])
    prob.model.linear_solver = linear_solver()
    prob.setup(mode="rev")
    return prob


def _bits(a):
    return np.ascontiguousarray(a).tobytes()


@pytest.mark.parametrize("linear_solver", [om.LinearRunOnce, om.DirectSolver],
                         ids=["solve_linear", "assembled_jacobian"])
def test_cached_fem_is_bitwise_the_upstream_fem(linear_solver):
    # LinearRunOnce reads the LU factors (FEM.solve_linear); DirectSolver the Jacobian, i.e. K's nonzeros (k_data)
    surface = _surface()
    ny = surface["mesh"].shape[1]
    rng = np.random.default_rng(3)
    K1, K2 = _element_stiffness(rng, ny - 1), _element_stiffness(rng, ny - 1)
    forces = [rng.standard_normal(6 * ny + 6) for _ in range(3)]
    # same K for two right-hand sides (reuse), another K (miss), K1 again (miss: one entry kept)
    sequence = [(K1, forces[0]), (K1, forces[1]), (K2, forces[1]), (K1, forces[2])]
    probs = {cls: _fem_problem(cls, surface, linear_solver) for cls in (FEM, CachedFEM)}
    for k_loc, f in sequence:
        out = {}
        for cls, prob in probs.items():
            prob.set_val("local_stiff_transformed", k_loc)
            prob.set_val("forces", f)
            prob.run_model()
            totals = prob.compute_totals(of=["disp_aug"], wrt=["forces", "local_stiff_transformed"])
            prob.model.run_apply_nonlinear()
            out[cls] = (prob.get_val("disp_aug").copy(), {k: v.copy() for k, v in totals.items()},
                        prob.model.fem._residuals.asarray().copy())
        u_ref, tot_ref, res_ref = out[FEM]
        u, tot, res = out[CachedFEM]
        assert _bits(u) == _bits(u_ref)
        assert _bits(res) == _bits(res_ref)
        assert tot.keys() == tot_ref.keys()
        for key in tot_ref:
            assert _bits(tot[key]) == _bits(tot_ref[key]), key
        # and it is the solution: K u = f
        assert np.max(np.abs(res)) < 1e-9 * np.max(np.abs(f))
    fem = probs[CachedFEM].model.fem
    assert (fem.factorizations, fem.reuses) == (3, 1)


def test_factors_follow_the_stiffness_after_a_residual_evaluation_elsewhere():
    # a residual evaluated at another K (upstream apply_nonlinear reassembles and overwrites k_data), then a solve
    # back at the cached K: the Jacobian must be the cached K's, as upstream's fresh assembly gives
    surface = _surface()
    ny = surface["mesh"].shape[1]
    rng = np.random.default_rng(5)
    K1, K2 = _element_stiffness(rng, ny - 1), _element_stiffness(rng, ny - 1)
    f = rng.standard_normal(6 * ny + 6)
    totals = {}
    for cls in (FEM, CachedFEM):
        prob = _fem_problem(cls, surface, om.DirectSolver)
        prob.set_val("forces", f)
        prob.set_val("local_stiff_transformed", K1)
        prob.run_model()
        prob.set_val("local_stiff_transformed", K2)
        prob.model.run_apply_nonlinear()
        prob.set_val("local_stiff_transformed", K1)
        prob.run_model()
        totals[cls] = prob.compute_totals(of=["disp_aug"], wrt=["forces", "local_stiff_transformed"])
    for key in totals[FEM]:
        assert _bits(totals[CachedFEM][key]) == _bits(totals[FEM][key]), key


@pytest.fixture(scope="module")
def small_problems():
    c = mdo.MDOConfig.from_file(num_y=7, n_twist_cp=2, n_thickness_cp=2)
    return {cache: mdo.build_problem(c, driver=True, cache_fem=cache) for cache in (False, True)}


def test_wing_problem_with_cached_factors_is_bitwise_the_upstream_one(small_problems):
    cached = small_problems[True].prob.model
    fems = [s for s in cached.system_iter(recurse=True, typ=FEM)]
    assert len(fems) == len(mdo.POINTS) and all(type(s) is CachedFEM for s in fems)
    assert all(type(s) is FEM for s in small_problems[False].prob.model.system_iter(recurse=True, typ=FEM))
    base = mdo.baseline_design(small_problems[True].cfg)
    thicker = mdo.WingDesign(base.span, base.chord_scale, base.twist_cp, 1.3 * np.asarray(base.thickness_cp))
    for design in (base, thicker):      # the second design changes the stiffness: the factors must be recomputed
        outs = {}
        for cache, wp in small_problems.items():
            wp.set_design(design)
            wp.prob.run_model()
            totals = wp.prob.compute_totals()
            outs[cache] = (wp.prob.model._outputs.asarray().copy(), totals)
        assert _bits(outs[True][0]) == _bits(outs[False][0])
        for key, value in outs[False][1].items():
            assert _bits(outs[True][1][key]) == _bits(value), key
        # the Gauss-Seidel iterations reused the factors (one per point and design)
        assert all(s.reuses > 0 for s in fems)
    assert all(s.factorizations == 2 for s in fems)


def test_a_derived_fem_is_not_replaced():
    class OwnFEM(FEM):
        pass

    prob = om.Problem(reports=False)
    prob.model.add_subsystem("fem", OwnFEM(surface=_surface()))
    prob.setup()
    with pytest.raises(TypeError, match="derives from OpenAeroStruct's FEM"):
        cache_fem_factors(prob.model)
    prob = _fem_problem(FEM, _surface(), om.LinearRunOnce)
    assert cache_fem_factors(prob.model) == 1 and type(prob.model.fem) is CachedFEM
    assert cache_fem_factors(prob.model) == 0
