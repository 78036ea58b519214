"""Speed-range checks of the mixed-norm designs: the cut of an unstable response, the neutral-pole rule, the route's
outcome when the LMIs fail, and the worst pole against the poles of the closed loops computed one by one."""
import numpy as np
import pytest

from aselib.aircraft.hale import speed_range as sr
from aselib.control.lmi import LmiInfeasible


def response(t, scale, growth=0.0):
    y = scale * np.sin(t) * np.exp(growth * t)
    return {"t": t, "load_factor": y, "altitude": 2 * y, "root_bending_moment": 10 * y}


def test_cut_where_the_unstable_curve_leaves_three_times_the_stable_range():
    t = np.linspace(0.0, 20.0, 2001)
    stable = [response(t, 1.0), response(t, 0.5)]
    unstable = response(t, 0.1, growth=0.3)
    k = sr.cut_index(unstable, stable)
    assert np.all(np.abs(unstable["load_factor"][:k]) <= 3.0)
    assert abs(unstable["load_factor"][k]) > 3.0 or abs(unstable["altitude"][k]) > 6.0
    assert sr.cut_index(response(t, 0.1), stable) == len(t)          # never leaves: all kept
    assert sr.cut_index(unstable, []) == len(t)                       # nothing to compare with
    assert sr.cut_index(unstable, stable, factor=1e9) == len(t)


def test_the_neutral_speed_mode_is_named_not_signed():
    assert sr.describe_worst_pole(2.9e-4) == sr.describe_worst_pole(-2.9e-4)
    assert "neutral speed mode" in sr.describe_worst_pole(0.0)
    assert sr.describe_worst_pole(-0.05) == "max Re(pole) = -0.05 1/s"
    assert sr.describe_worst_pole(3.1e-4) == "max Re(pole) = 0.00031 1/s"


def test_an_infeasible_polytope_route_reports_the_certificate():
    class Family:
        def polygon_plants(self, V_min, V_max, tangents):
            raise LmiInfeasible(f"no common X over {V_min}-{V_max} m/s ({tangents} tangents)")

    route = sr.polytope_route(Family(), 66.0, 96.0, 3, [], lambda K, speeds: 0.0, solver="CLARABEL")
    assert route.design is None and route.message == "no common X over 66.0-96.0 m/s (3 tangents)"


def test_worst_pole_is_the_slowest_pole_over_the_grid(monkeypatch):
    # the closed loop at speed V has poles -1 + (V - 80)/10 +- i: the worst is at the largest speed
    class Plant:
        def __init__(self, V):
            self.V = V

    def poles(K, design, target, feedback):
        assert design.V == 80.0 and feedback == "state"
        return np.array([-1 + (target.V - 80) / 10 + 1j, -1 + (target.V - 80) / 10 - 1j, -5.0])

    monkeypatch.setattr(sr, "closed_loop_poles", poles)
    assert sr.worst_pole(None, Plant, 80.0, [66.0, 80.0, 96.0]) == pytest.approx(0.6)
    assert sr.worst_pole(None, Plant, 80.0, [66.0, 70.0]) == pytest.approx(-2.0)


def test_envelope_of_the_plotted_quantities():
    t = np.linspace(0, 1, 5)
    a = {"load_factor": 0.2 * t, "altitude": -t, "root_bending_moment": 3 * t, "max_stress": 2e6 + 0 * t}
    b = {"load_factor": -0.1 * t, "altitude": 2 * t, "root_bending_moment": -t, "max_stress": 5e6 + 0 * t}
    assert sr.envelope([a, b], "load_factor") == (pytest.approx(0.9), pytest.approx(1.2))      # 1 + dn
    assert sr.envelope([a, b], "max_stress") == (2.0, 5.0)                                      # MPa
    assert sr.envelope([a], "altitude") == (-1.0, 0.0)
    with pytest.raises(ValueError, match="unknown plotted quantity"):
        sr.plotted_quantity(a, "pitch")
    with pytest.raises(ValueError, match="at least one"):
        sr.envelope([], "altitude")


def test_a_neutral_slowest_pole_is_saved_as_zero_and_said_so():
    assert sr.saved_slowest_pole([-0.2, 2.9e-4, -1.0]) == (0.0, sr.saved_slowest_pole([-2.9e-4])[1])
    assert "neutral, saved as 0" in sr.saved_slowest_pole([1e-5])[1]
    assert sr.saved_slowest_pole([-0.2, -0.05]) == (-0.05, "")
    assert sr.saved_slowest_pole([3.1e-4, -1.0]) == (3.1e-4, "")
