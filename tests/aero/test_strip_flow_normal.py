"""The peers' section of a swept member (aselib.aero.strip.FlowNormalStrips, AeroBeams.jl's basis W) and its
choice in a model file (model_from_dict, key strip_section)."""
import copy

import numpy as np
import pytest

from aselib.aero.strip import FlowNormalStrips, StripAerodynamics, model_from_dict
from aselib.structures.strain_beam import StrainBeam

STIFF = dict(EA=1e10, GJ=1e10, EI_flat=1e10, EI_edge=1e10, mass_per_length=1.0, i_xx=0.1)
RHO, U, CHORD, REF = 1.2, 50.0, 1.2, 0.4


def _data(sweep_deg):
    L, s = 8.0, np.radians(sweep_deg)
    return {"sections": {"s": STIFF}, "members": [
        {"name": "w", "section": "s", "n_elements": 4, "start": [0.0, 0.0, 0.0],
         "end": [L * np.cos(s), -L * np.sin(s), 0.0], "leading_edge": [0.0, 1.0, 0.0]}], "aero": _surface()}


def _beam(sweep_deg):
    return StrainBeam.from_dict({k: v for k, v in _data(sweep_deg).items() if k != "aero"})


def _surface(**extra):
    return [dict(member="w", chord=CHORD, chord_direction="streamwise", ref_axis=REF, cm0=0.05, cd0=0.01,
                 flap=dict(span=[0.0, 1.0], cl_delta=3.0, cm_delta=-0.4, cd_delta=0.01), **extra)]


@pytest.mark.parametrize("sweep", [30.0, -20.0])
def test_flow_normal_axis_slope_is_the_tangent_of_the_sweep(sweep):
    strips = FlowNormalStrips(_beam(sweep), _surface(), n_inflow=2)
    np.testing.assert_allclose(strips.pitch_axis_slope, np.tan(np.radians(sweep)), rtol=1e-12)
    base = StripAerodynamics(_beam(sweep), _surface(), n_inflow=2)
    c = np.cos(np.radians(sweep))
    np.testing.assert_allclose(strips.cl_d, base.cl_d / c, rtol=1e-12)
    np.testing.assert_allclose(strips.cm0, base.cm0 / c, rtol=1e-12)


def test_unswept_flow_normal_strips_are_the_strips():
    """Without sweep the flow-normal axis is the beam axis: the same loads, apparent mass and inflow forcing."""
    rng = np.random.default_rng(1)
    a, b = FlowNormalStrips(_beam(0.0), _surface(), n_inflow=3), StripAerodynamics(_beam(0.0), _surface(), n_inflow=3)
    u, w, lam = rng.normal(size=(4, 3)) + [0, U, 0], rng.normal(size=(4, 3)), rng.normal(size=(4, 3))
    delta = rng.normal(size=4) * 0.05
    np.testing.assert_allclose(a.strip_wrench(RHO, u, w, lam, delta), b.strip_wrench(RHO, u, w, lam, delta), rtol=1e-13)
    np.testing.assert_allclose(a.apparent_mass(RHO), b.apparent_mass(RHO), rtol=1e-13)
    np.testing.assert_allclose(a.inflow_forcing(u, w, w[:, 0], w[:, 1]), b.inflow_forcing(u, w, w[:, 0], w[:, 1]))


@pytest.mark.parametrize("sweep", [30.0, -20.0])
def test_pitch_about_the_flow_normal_axis_gives_aerobeams_streamwise_section_load(sweep):
    """A swept strip pitching at rate q about the flow-normal axis in a stream U (no plunge, no inflow): AeroBeams.jl's
    streamwise section (chord c, spar at REF c, loads 1/2 rho U^2 c cos^2(sweep) [c_n, c c_m] per unit beam length)
    has c_n = 2 pi c (3/4 - REF) q / U (3/4-chord upwash) + pi (c/2) q / U (apparent mass, U q at mid-chord), and a
    moment about the flow-normal axis. Our beam-normal strips see only the beam-axis part of q."""
    L = np.radians(sweep)
    q = 0.3
    strips = FlowNormalStrips(_beam(sweep), _surface(), n_inflow=2)
    base = StripAerodynamics(_beam(sweep), _surface(), n_inflow=2)
    n = strips.n_strips
    u = np.tile([-U * np.sin(L), U * np.cos(L), 0.0], (n, 1))         # the stream (0, U, 0) in the section frame
    w = np.tile([q * np.cos(L), q * np.sin(L), 0.0], (n, 1))           # rotation q about the base x axis
    lam, delta = np.zeros((n, 2)), np.zeros(n)
    cn = 2 * np.pi * CHORD * (0.75 - REF) * q / U + np.pi * (CHORD / 2) * q / U
    expected_fz = 0.5 * RHO * U ** 2 * CHORD * np.cos(L) ** 2 * cn * strips.width
    W = strips.strip_wrench(RHO, u, w, lam, delta)
    np.testing.assert_allclose(W[:, 2], expected_fz, rtol=1e-9)
    assert not np.allclose(base.strip_wrench(RHO, u, w, lam, delta)[:, 2], expected_fz, rtol=1e-3)
    # the moment acts about the flow-normal axis: its direction in the section frame is (cos, sin, 0)
    np.testing.assert_allclose(W[:, 4] / W[:, 3], np.tan(L), rtol=1e-12)
    assert W[0, 3] != 0.0


def _loads(strips, seed=3):
    rng = np.random.default_rng(seed)
    n = strips.n_strips
    u, w, lam = rng.normal(size=(n, 3)) + [0, U, 0], rng.normal(size=(n, 3)), rng.normal(size=(n, 2))
    return strips.strip_wrench(RHO, u, w, lam, rng.normal(size=n) * 0.05)


@pytest.mark.parametrize("entry", ["flow_normal", {"value": "flow_normal", "source": "a citation"}])
def test_model_file_chooses_the_flow_normal_section(entry):
    """strip_section "flow_normal" in a model file gives the strips FlowNormalStrips builds on the same beam (the
    same loads at random states, so the file's key reaches every part of the formulation); "beam_normal" and no
    key give StripAerodynamics, whose loads on the swept member differ; the data are not modified."""
    data = _data(30.0) | {"strip_section": entry}
    before = copy.deepcopy(data)
    beam, strips = model_from_dict(data, n_inflow=2)
    assert data == before
    assert type(strips) is FlowNormalStrips
    np.testing.assert_allclose(_loads(strips), _loads(FlowNormalStrips(beam, _surface(), n_inflow=2)), rtol=1e-14)
    for other in (_data(30.0), _data(30.0) | {"strip_section": "beam_normal"}):
        beam_n, plain = model_from_dict(other, n_inflow=2)
        assert type(plain) is StripAerodynamics
        assert not np.allclose(_loads(plain), _loads(strips), rtol=1e-3)


def test_unknown_strip_section_is_refused_with_the_known_ones():
    with pytest.raises(ValueError, match="strip_section must be one of.*flow_normal"):
        model_from_dict(_data(30.0) | {"strip_section": "streamwise"}, n_inflow=2)
