"""Named changes of the BWB model (aselib.aircraft.bwb.variants): each does what its name says, on copies."""
import copy

import numpy as np
import pytest

from aselib.aircraft.bwb.flight import G0
from aselib.aircraft.bwb.flight import load_model_data
from aselib.aircraft.bwb.variants import CHANGES, ModelSettings
from aselib.pipeline.outputs import DATA_DIR

DATA = load_model_data(DATA_DIR / "09_bwb_lqr_model.yaml")


def test_unknown_change_is_refused_with_the_known_names():
    with pytest.raises(ValueError, match="unknown model change.*known"):
        ModelSettings(6096.0, changes=("chord x cos(sweep)",))


def test_changes_act_on_copies_and_as_named():
    before = copy.deepcopy(DATA)
    d, s = ModelSettings(6096.0, changes=("outer_elevon", "chord_normal", "cm0_zero", "no_damping", "inflow_6",
                                          "half_gravity")).resolved(DATA)
    assert DATA == before                                           # the file's data untouched
    wing = {a["member"]: a for a in d["aero"]}["wing"]
    assert wing["flap"]["span"] == [0.25, 1.0]
    assert all(a["chord_direction"] == "normal" and a["cm0"] == 0.0 for a in d["aero"])
    assert (s.stiffness_damping, s.n_inflow, s.gravity, s.altitude) == (0.0, 6, G0 / 2, 6096.0)


def test_mass_and_discretisation_changes_keep_the_aircraft():
    base = ModelSettings(6096.0).build(DATA)
    light = ModelSettings(6096.0, changes=("no_wing_point_masses",)).build(DATA)
    fine = ModelSettings(6096.0, changes=("wing_elements_16",)).build(DATA)
    # nine 2 kg masses per wing, two wings
    assert base.total_mass() - light.total_mass() == pytest.approx(36.0, rel=1e-12)
    # the refined wing carries the same masses at the same places: same total mass; its constant-strain field
    # contains the coarse one, so (Rayleigh-Ritz) no frequency rises, and the first three move by less than 2 %
    assert fine.total_mass() == pytest.approx(base.total_mass(), rel=1e-12)
    f0 = base.free_free_modes(6).frequencies[3:]
    f1 = fine.free_free_modes(6).frequencies[3:]
    assert np.all(f1 <= f0 * (1 + 1e-9))
    np.testing.assert_allclose(f1, f0, rtol=2e-2)


def test_sea_level_and_chord_reading_reach_the_model():
    sea = ModelSettings(6096.0, changes=("sea_level", "chord_normal")).build(DATA)
    assert sea.rho == pytest.approx(1.225, rel=1e-3)
    stream = ModelSettings(0.0).build(DATA)                         # the file reads the chord streamwise
    np.testing.assert_allclose(2 * sea.aero.b, 2 * stream.aero.b / stream.aero.cos_sweep, rtol=1e-12)
    assert ModelSettings(0.0, changes=("chord_normal", "outer_elevon")).describe().count(";") == 1
    assert set(CHANGES) >= {"sea_level", "prandtl_glauert", "chord_normal", "chord_streamwise"}


@pytest.mark.parametrize("changes, peer", [((), 132.5), (("beam_normal", "chord_normal"), 118.1)])
def test_sea_level_instability_agrees_with_aeroBeams_under_the_same_chord_reading(changes, peer):
    """Published benchmark from an independent code with the same data: AeroBeams.jl's BWB flutter example at sea
    level, 132.5 m/s with the chord read streamwise and its flow-normal section (its documentation,
    docs/src/literate/BWBflutter.md; the data file's default), and 118.1 m/s with the chord read normal to the beam
    (its later example, test/examples/eigenAeroelastic/BWBflutter.jl), met by our beam-normal section with that
    reading. Ours within 3 % of each."""
    from aselib.aircraft.bwb.flight import instability_speed_search

    model = ModelSettings(0.0, changes=changes).build(DATA)
    speed, freq = instability_speed_search(model, [100.0, 125.0, 150.0], xtol=0.2)
    assert speed == pytest.approx(peer, rel=0.03)
    assert freq == pytest.approx(47.9, rel=0.05)                   # the ~7.6 Hz symmetric mode in both codes


def test_section_changes_reach_the_strips():
    """The data file's default is the peers' flow-normal section; "beam_normal" gives the section normal to the
    reference line, the same model as building those strips directly (the same right-hand side), and
    "flow_normal" gives the default back."""
    from aselib.aero.strip import FlowNormalStrips, StripAerodynamics
    from aselib.aircraft.bwb.peers import build_variant

    settings = ModelSettings(0.0, n_inflow=2)
    default, beam = settings.build(DATA), settings.with_changes("beam_normal").build(DATA)
    assert type(default.aero) is FlowNormalStrips and type(beam.aero) is StripAerodynamics
    assert type(settings.with_changes("beam_normal", "flow_normal").build(DATA).aero) is FlowNormalStrips
    direct = build_variant(settings, DATA, strips=StripAerodynamics)
    trim = beam.trim(100.0)
    np.testing.assert_allclose(beam.rhs(trim.x, trim.u), direct.rhs(trim.x, trim.u), rtol=0, atol=1e-12)
    assert np.max(np.abs(default.rhs(trim.x, trim.u))) > 1e-3     # the default's strips load the swept wing otherwise
