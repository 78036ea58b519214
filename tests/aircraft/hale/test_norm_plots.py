"""The notebook-04 case figure draws the curves it returns, cut where it is told, with the trim stress added."""
import matplotlib

matplotlib.use("Agg")
import numpy as np  # noqa: E402

from aselib.aircraft.hale.norm_plots import ResponseCurve, case_figure  # noqa: E402


class Span:
    y = np.array([0.0, 5.0, 10.0])

    rows = np.array([[2e6, 2e6], [1e6, 1e6], [0.0, 0.0]])              # Pa per unit xi, per station

    @classmethod
    def stress(cls, xi):
        return cls.rows @ xi


def test_case_figure_arrays_and_cut():
    t = np.linspace(0, 1, 11)
    r = {"t": t, "load_factor": 0.1 * t, "altitude": t, "root_bending_moment": 5 * t, "xi_1": t, "xi_2": -0.5 * t}
    curves = [ResponseCurve("H2", "h2", "C0", r, True, 11), ResponseCurve("Hinf", "hinf", "C1", r, False, 6)]
    fig, arrays = case_figure(curves, Span, np.array([1.0, 0.0]), 10.0, 2, 80.0, "title")
    np.testing.assert_allclose(arrays["h2_load_factor"], 1 + 0.1 * t)
    assert len(arrays["hinf_t"]) == 6
    # |trim + increment| maximum over the kept samples: trim 2 MPa at the root, increment 2 MPa * 0.5 t
    np.testing.assert_allclose(arrays["h2_max_stress_mpa"], [3.0, 1.5, 0.0])
    np.testing.assert_allclose(arrays["hinf_max_stress_mpa"], [2.5, 1.25, 0.0])
    np.testing.assert_allclose(arrays["span_fraction"], [0.0, 0.5, 1.0])
    labels = [text.get_text() for text in fig.legends[0].get_texts()]
    assert labels == ["H2", "Hinf: unstable at 80 m/s, cut at t = 0.5 s (x)"]
