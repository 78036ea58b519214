"""The DAQP workspace survives a copy to another process (pickling), as a sweep of MPC runs needs."""
import pickle

import cloudpickle
import numpy as np
import pytest

from aselib.control.qp import DaqpQp, solve_qp_cvxpy


def box_and_rate_qp(seed=3, n=6):
    rng = np.random.default_rng(seed)
    M = rng.normal(size=(n, n))
    P = M @ M.T + n * np.eye(n)
    D = np.eye(n) - np.eye(n, k=-1)                     # rate rows u_k - u_{k-1}
    A = np.vstack([np.eye(n), D])
    l = np.concatenate([-0.3 * np.ones(n), -0.1 * np.ones(n)])
    return P, A, l, -l, rng


@pytest.mark.parametrize("dumps", [pickle.dumps, cloudpickle.dumps])
def test_a_pickled_daqp_qp_solves_like_the_original_and_like_cvxpy(dumps):
    P, A, l, u, rng = box_and_rate_qp()
    qp = DaqpQp(P, A, l, u, settings={"primal_tol": 1e-9})
    q_first = rng.normal(size=P.shape[0]) * 5
    qp.solve(q_first)                                   # an active set to warm-start from in the original
    copy = pickle.loads(dumps(qp))
    assert copy.settings["primal_tol"] == pytest.approx(1e-9)
    for _ in range(3):
        q = rng.normal(size=P.shape[0]) * 5
        a, b = qp.solve(q), copy.solve(q)
        ref = solve_qp_cvxpy(P, q, A, l, u)
        np.testing.assert_allclose(b.x, a.x, atol=1e-10)
        np.testing.assert_allclose(b.x, ref.x, atol=1e-6)
        assert np.any(np.isclose(np.abs(A @ a.x), np.abs(u))), "the test QP should have active constraints"
    # new bounds reach the copy's workspace too
    l2, u2 = 0.5 * l, 0.5 * u
    np.testing.assert_allclose(copy.solve(q, l2, u2).x, solve_qp_cvxpy(P, q, A, l2, u2).x, atol=1e-6)
