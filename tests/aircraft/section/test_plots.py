"""The typical-section figure draws what it is given and returns exactly the arrays it plots."""
import math

import matplotlib

matplotlib.use("Agg")
import numpy as np  # noqa: E402

from aselib.aircraft.section.plots import closed_loop_figure  # noqa: E402
from aselib.aircraft.section.typical_section import Simulation  # noqa: E402


def test_closed_loop_figure_plots_the_runs_in_display_units():
    t = np.linspace(0, 1, 11)
    sims = [Simulation(t, np.column_stack([0.01 * t, k * 0.1 * t]), 0.2 * t, np.full_like(t, 10.0), ("h", "theta"), 0)
            for k in (1, 2)]
    fig, arrays = closed_loop_figure([(sims[0], "a"), (sims[1], "b")], "title", 15.0)
    axes = fig.axes
    assert len(axes) == 3 and axes[0].get_title() == "title"
    np.testing.assert_allclose(axes[0].lines[1].get_ydata(), 100 * sims[1].state("h"))      # cm
    np.testing.assert_allclose(axes[1].lines[0].get_ydata(), np.degrees(sims[0].state("theta")))
    assert {ln.get_ydata()[0] for ln in axes[2].lines[2:]} == {15.0, -15.0}                # the flap limits
    assert sorted(arrays) == sorted(f"{k}_{i}" for i in (0, 1) for k in ("t", "h", "theta", "beta"))
    np.testing.assert_array_equal(arrays["beta_1"], sims[1].beta)
    assert math.isclose(float(arrays["theta_1"][-1]), 0.2)
