"""Derivative estimation: handbook formulas against their analytic limits, the VLM with the Goethert rule against
DATCOM, and the JSBSim table reader against constants in the file."""
import math

import pytest

from aselib.aircraft.transport import geometry as geo
from aselib.aircraft.transport import derivatives as de
from aselib.aircraft.transport.jsbsim_models import load_jsbsim_derivatives
from aselib.pipeline.outputs import REPO_ROOT

DATA = geo.load_aircraft(REPO_ROOT / "data" / "08_crj200_aircraft.yaml")


def test_datcom_lift_slope_limits():
    # very high aspect ratio, unswept, incompressible: 2 pi kappa
    assert de.datcom_lift_slope(1e5, 0.0, 0.0, 1.0) == pytest.approx(2 * math.pi, rel=1e-3)
    # and then Prandtl-Glauert exactly: 1 / beta
    r = de.datcom_lift_slope(1e5, 0.0, 0.6, 1.0) / de.datcom_lift_slope(1e5, 0.0, 0.0, 1.0)
    assert r == pytest.approx(1 / math.sqrt(1 - 0.36), rel=1e-3)
    # slender-wing limit: pi A / 2
    assert de.datcom_lift_slope(0.01, 0.0, 0.0, 1.0) == pytest.approx(math.pi * 0.01 / 2, rel=1e-2)
    with pytest.raises(ValueError, match="subsonic"):
        de.datcom_lift_slope(8.0, 0.0, 1.1)


def test_flap_effectiveness_thin_airfoil():
    assert de.flap_effectiveness(0.999999) == pytest.approx(1.0, abs=1e-3)   # all-moving surface
    assert de.flap_effectiveness(0.3) == pytest.approx(0.661, abs=1e-3)      # thin-airfoil theory value
    assert de.flap_effectiveness(0.3, 0.85) == pytest.approx(0.85 * 0.661, abs=1e-3)
    with pytest.raises(ValueError):
        de.flap_effectiveness(1.2)


def test_drag_polar():
    p = de.drag_polar(DATA)
    assert p.CD0 == pytest.approx(0.0026 * 6.2 * 1.10)
    A = geo.wing(DATA).aspect_ratio
    assert p.K == pytest.approx(1 / (math.pi * A * (1.78 * (1 - 0.045 * A**0.68) - 0.64)))
    mc = p.mach_critical(0.4)
    assert p.wave(mc - 0.01, 0.4) == 0.0
    assert p.wave(mc + 0.1, 0.4) == pytest.approx(20 * 0.1**4)


@pytest.fixture(scope="module")
def vlm():
    CL = de.cruise_lift_coefficient(DATA, 20000.0, 10058.4, 0.74)
    return de.vlm_derivatives(DATA, 0.74, CL_trim=CL, resolution=(8, 4)), CL


def test_vlm_goethert_matches_datcom_compressibility(vlm):
    est, _ = vlm
    w = geo.wing(DATA)
    k = DATA.aerodynamics.airfoil_lift_slope_ratio
    datcom = de.datcom_lift_slope(w.aspect_ratio, w.sweep(0.5), 0.74, k)
    assert est.wing_alone_CL_alpha == pytest.approx(datcom, rel=0.10)
    low = de.vlm_derivatives(DATA, 0.2, CL_trim=0.4, resolution=(8, 4))
    ratio_vlm = est.wing_alone_CL_alpha / low.wing_alone_CL_alpha
    ratio_datcom = datcom / de.datcom_lift_slope(w.aspect_ratio, w.sweep(0.5), 0.2, k)
    assert ratio_vlm == pytest.approx(ratio_datcom, rel=0.03)


def test_vlm_and_handbook_agree_on_main_derivatives(vlm):
    est, CL = vlm
    hb = de.handbook_derivatives(DATA, 0.74, CL_trim=CL)
    d = est.derivatives
    for name, rel in (("CL_alpha", 0.1), ("Cm_de", 0.2), ("Cl_p", 0.25), ("Cl_da", 0.05), ("Cn_dr", 0.25),
                      ("Cm_q", 0.4)):   # Cm_q: the VLM adds the swept wing's own damping; about the CG (not nose)
        assert getattr(d, name) == pytest.approx(getattr(hb, name), rel=rel), name
    # stability signs
    assert d.Cm_alpha < 0 and d.Cn_beta > 0 and d.Cl_beta < 0 and d.Cm_de < 0 and d.CY_dr > 0 and d.Cn_dr < 0
    assert 0.05 < d.static_margin < 0.5


def test_jsbsim_reader_against_file_constants():
    f = load_jsbsim_derivatives("fokker100", mach=0.74)
    assert f.name == "fokker100"        # the aircraft's name, not the last axis coefficient differentiated
    assert f.skipped == ()
    assert f.derivatives["Cl_beta"] == pytest.approx(-0.1)
    assert f.derivatives["Cl_p"] == pytest.approx(-0.4)
    # lift table at flap 0: (0.00, 0.217) -> (0.17, 1.109)
    assert f.derivatives["CL_alpha"] == pytest.approx((1.109 - 0.217) / 0.17, rel=1e-6)
    assert f.wing_area == pytest.approx(1006.53 * 0.09290304)
