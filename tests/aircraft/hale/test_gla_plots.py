"""The gust-alleviation figures plot exactly the quantities they return, and the span-station stress of a run is the
modal stress row applied to its modal coordinates (at the root: the root moment over the section modulus)."""
import matplotlib

matplotlib.use("Agg")
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from aselib.aircraft.hale import gla_plots  # noqa: E402
from aselib.aircraft.hale.gust_alleviation import GlaRun  # noqa: E402
from aselib.aircraft.hale.model import make_hale_aircraft  # noqa: E402

OUTPUTS = ["load_factor", "root_stress", "pitch", "pitch_rate", "angle_of_attack", "altitude", "airspeed"]


@pytest.fixture(scope="module")
def aircraft():
    return make_hale_aircraft(n_modes=4)


def fake_run(seed, n_modes=4, n=50):
    rng = np.random.default_rng(seed)
    states = [f"xi_{k + 1}" for k in range(n_modes)] + ["u", "w"]
    return GlaRun(np.arange(n) * 0.02, rng.normal(size=n), 0.1 * rng.normal(size=(n, 2)), rng.normal(size=(n, 7)),
                  rng.normal(size=(n, len(states))), OUTPUTS, states, np.zeros(n), np.zeros(n, int))


def test_stress_at_the_root_is_the_root_moment_over_the_section_modulus(aircraft):
    run = fake_run(0)
    y, stress = gla_plots.stress_along_span(run, aircraft, 0.0)
    assert y == 0.0
    np.testing.assert_allclose(stress, run.x[:, :4] @ (aircraft.root_moment_modal / aircraft.root_section_modulus),
                               rtol=1e-12)


def test_response_figures_return_what_they_draw(aircraft):
    runs = {(name, 0.25): fake_run(i) for i, name in enumerate(("no_gla", "mpc_pe"))}
    styles = gla_plots.Styles({"no_gla": "no GLA", "mpc_pe": "MPC with PE"}, {"no_gla": "0.45", "mpc_pe": "C3"},
                              {"no_gla": ":", "mpc_pe": "-"})
    figs = gla_plots.response_figures(runs, ["no_gla", "mpc_pe"], 0.25, aircraft, [0.17, 0.17], "T", styles,
                                      ["a", "b", "c", "d"])
    assert [stem for stem, _, _ in figs] == ["rigid_body", "structure", "surfaces"]
    (_, rigid, a1), (_, struct, a2), (_, surf, a3) = figs
    r = runs[("mpc_pe", 0.25)]
    np.testing.assert_array_equal(a1["mpc_pe_pitch"], np.degrees(r.out("pitch")))
    np.testing.assert_array_equal(rigid.axes[1].lines[1].get_ydata(), a1["mpc_pe_pitch"])
    _, mid = gla_plots.stress_along_span(r, aircraft, 0.5)
    np.testing.assert_allclose(a2["mpc_pe_mid_stress"], mid / 1e6)
    np.testing.assert_allclose(a2["no_gla_root_stress"], runs[("no_gla", 0.25)].out("root_stress") / 1e6)
    assert "no_gla_elevator" not in a3 and np.array_equal(a3["mpc_pe_aileron"], np.degrees(r.aileron))
    bars = gla_plots.ratio_figure({"load_factor_ours": np.array([0.9]), "load_factor_std": np.array([0.1]),
                                   "load_factor_source": np.array([1.0]), "root_stress_ours": np.array([1.1]),
                                   "root_stress_std": np.array([0.1]), "root_stress_source": np.array([np.nan])},
                                  ["mpc_pe"], "t", styles)
    assert bars.axes[1].patches[0].get_height() == pytest.approx(1.1)
