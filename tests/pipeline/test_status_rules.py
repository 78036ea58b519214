"""The shared status rules: each word follows from the tolerance, the sweep and the bound as README defines them."""
import math

import pytest

from aselib.pipeline.provenance import SourceValue, Tolerance
from aselib.pipeline.status_rules import axis_limit_verdict, sweep_status


def entry(value, tol=Tolerance(abs=0.01), bound=None, ident="x.critical_mu"):
    return SourceValue(ident, value, "-", "talk", "slide 85", "result", tol, "", "06_x", bound)


def test_within_tolerance_is_reproduced_or_calibrated_whatever_the_sweep():
    src = entry(0.158)
    assert sweep_status(src, 0.165, [0.5, 0.6]) == "reproduced"
    assert sweep_status(src, 0.150, [], calibrated=True) == "calibrated"


def test_outside_tolerance_a_sweep_must_span_the_number_strictly():
    src = entry(0.158)
    assert sweep_status(src, 0.3, [0.1, 0.2, 0.4]) == "bracketed"
    assert sweep_status(src, 0.3, [0.158, 0.4]) == "differs"           # touching is not spanning
    assert sweep_status(src, 0.3, [0.2, 0.4]) == "differs"
    assert sweep_status(src, 0.3, [math.nan, 0.2, math.nan, 0.3]) == "differs"
    assert sweep_status(src, 0.3, [math.nan, 0.1, math.nan, 0.5]) == "bracketed"  # NaN cases ignored
    assert sweep_status(src, 0.3, [math.nan]) == "differs"


def test_axis_limit_inside_outside_and_at_the_initial_value():
    top = entry(2.0, Tolerance(abs=0.0), "upper", "x.sim.pitch.axis_max")
    inside = axis_limit_verdict(top, 1.5, "note.")
    assert inside.status is None and inside.note == "note. Within the slide's axes." and inside.from_input is None
    outside = axis_limit_verdict(top, 2.5, "note.")
    assert outside.status == "differs" and outside.note.endswith("Outside the slide's axes.")
    start = axis_limit_verdict(top, 1.5, "note.", at_start=True)
    assert start.status == "coincident" and start.from_input == "the initial disturbance"
    assert start.note == ("note. Within the slide's axes, but the extreme is our assumed initial disturbance "
                          "itself: no evidence.")
    # outside the axes the start does not matter: the curve leaves the slide's plot
    assert axis_limit_verdict(top, 2.5, "n", at_start=True).status == "differs"
    bottom = entry(-1.0, Tolerance(abs=0.0), "lower", "x.sim.pitch.axis_min")
    assert axis_limit_verdict(bottom, -1.2, "n").status == "differs"
    assert axis_limit_verdict(bottom, -0.8, "n").status is None


def test_a_claim_that_does_not_hold_is_contradicted():
    from aselib.pipeline.provenance import parse_form
    from aselib.pipeline.status_rules import claim_status

    order = parse_form({"ordering": ["mpc_pe", "lqr", "mpc"]})       # the first reduces most
    assert claim_status(order, values={"mpc_pe": 30.0, "lqr": 20.0, "mpc": 19.0}) is None
    assert claim_status(order, values={"mpc_pe": 30.0, "lqr": 18.0, "mpc": 19.0}) == "contradicted"
    holds = parse_form({"holds": True})
    assert claim_status(holds, observed=True) is None and claim_status(holds, observed=False) == "contradicted"
