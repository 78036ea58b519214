"""Benchmark: the pieces of notebook 05's controller loop on the slide-65 wing, and the trim of the three
aerostructural points.

Prints (1) the trim of the cruise, manoeuvre and gust points by their secant iterations taken together (one model
run evaluates all three, ``aselib.aircraft.hale.mdo.trim_alphas``) against the same secant iterations point by point
(a model run per step of each point, the former implementation), with the model runs each needs and their time
ratio; (2) one outer iteration's controller designs besides the optimisation: notebook 04's two laws synthesised and
the manoeuvre flown (``mdo_flight.fly_design``) and notebook 03's MPC designed and flown through the design gust
(``mdo_flight.gust_load_reduction``); and a start trim restored from ``mdo.StartTrims`` against trimming it
again (process CPU time). Not a timed test. ``--quick``: one repeat. Run:
.venv/bin/python benchmarks/05_mdo_loop.py [--quick]
"""
import argparse
import statistics
import time

import numpy as np

from aselib.aircraft.hale import gust_alleviation as gla
from aselib.aircraft.hale import mdo
from aselib.aircraft.hale import mdo_flight as md
from aselib.aircraft.hale import norm_design as hd
from aselib.datafile import load_parameters
from aselib.dynamics.atmosphere import isa


def timed(fn, repeat):
    samples, result = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        result = fn()
        samples.append(time.perf_counter() - t0)
    return statistics.median(samples), result


def counting(wp):
    """Wrap the problem's run_model to count model runs."""
    calls = [0]
    run = wp.prob.run_model

    def counted(*a, **k):
        calls[0] += 1
        return run(*a, **k)

    wp.prob.run_model = counted
    return calls


def trim_point_by_point(wp, tol=1e-10, max_iter=30):
    """The reference: each point's secant iteration alone, a model run per step."""
    p = wp.prob
    for name in mdo.POINTS:
        a0 = float(p.get_val(f"alpha_{name}", units="deg")[0])
        p.run_model()
        r0, a1 = float(p.get_val(f"AS_{name}.L_equals_W")[0]), a0 + 1.0
        for _ in range(max_iter):
            p.set_val(f"alpha_{name}", a1, units="deg")
            p.run_model()
            r1 = float(p.get_val(f"AS_{name}.L_equals_W")[0])
            if abs(r1) < tol:
                break
            a0, a1, r0 = a1, a1 - r1 * (a1 - a0) / (r1 - r0), r1


def fresh(cfg):
    wp = mdo.build_problem(cfg, driver=False)
    wp.set_design(mdo.baseline_design(cfg))
    return wp


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="one repeat")
    repeat = 1 if parser.parse_args().quick else 3
    cfg = mdo.MDOConfig.from_file(load_alleviation_reduction=0.31)
    runs = {}

    def together():
        wp = fresh(cfg)
        runs["together"] = counting(wp)
        t0 = time.perf_counter()
        mdo.trim_alphas(wp)
        return time.perf_counter() - t0

    def alone():
        wp = fresh(cfg)
        runs["alone"] = counting(wp)
        t0 = time.perf_counter()
        trim_point_by_point(wp)
        return time.perf_counter() - t0

    t_together = statistics.median(together() for _ in range(repeat))
    t_alone = statistics.median(alone() for _ in range(repeat))
    print(f"trim, points together   {runs['together'][0]:3d} model runs  {t_together:7.2f} s")
    print(f"trim, point by point    {runs['alone'][0]:3d} model runs  {t_alone:7.2f} s")
    # a start trimmed before under the same model (notebook 05: the slide-65 wing analysed, then starting the OFF
    # and fixed-planform OFF optimisations) restored from mdo.StartTrims instead of trimmed again
    trims = mdo.StartTrims()
    t0 = time.process_time()
    trims.trim(fresh(cfg))
    t_trim = time.process_time() - t0
    t0 = time.process_time()
    trims.trim(fresh(cfg))
    t_restore = time.process_time() - t0
    print(f"start trim memoised (StartTrims): trimmed {t_trim:.2f} s CPU, restored {t_restore:.3f} s CPU (OpenMDAO's "
          f"final set-up, which the trim does too): {t_trim / t_restore:.0f}x; notebook 05 restores 3 of its 16 start "
          "trims")
    state = mdo.analyse(cfg)
    design04 = load_parameters(hd.DESIGN_FILE)
    dyn = load_parameters(mdo.DATA_FILE)
    fly = dict(weights=hd.HaleDesignWeights.from_file(), n_synthesis_modes=int(design04.si("synthesis_model.n_modes")),
               n_simulation_modes=int(design04.si("simulation_model.n_modes")), speed=cfg.speed, altitude=cfg.altitude,
               cases=[("maneuver", cfg.speed, dyn.si("dynamics.maneuver_duration"), dyn.si("dynamics.maneuver_step"))],
               altitude_command=dyn.si("dynamics.maneuver_altitude_command"), gust_amplitude=1.0, gust_length=1.0,
               gust_start=0.5, stress_weight_factor=dyn.si("dynamics.stress_weight_factor_on"))
    t_fly, _ = timed(lambda: md.fly_design(state, cfg, **fly), repeat)
    tas = cfg.gust_velocity / np.sqrt(cfg.atmosphere.density / isa(0.0).density)
    spec = md.GustSpec(tas, length_chords=dyn.si("dynamics.gust_length_chords"))
    t_gla, ga = timed(lambda: md.gust_load_reduction(state, cfg, gla.load_gla_design(), spec), repeat)
    print(f"manoeuvre laws (04) synthesised and flown   {t_fly:7.2f} s")
    print(f"gust MPC (03) designed and flown            {t_gla:7.2f} s  (reduction {ga.reduction:.3f})")
    print(f"trim of the three points: {t_alone / t_together:.1f}x faster together than point by point "
          f"({runs['alone'][0]} -> {runs['together'][0]} model runs); the gust MPC adds "
          f"{100 * t_gla / t_fly:.0f} % to the manoeuvre synthesis of an outer iteration")


if __name__ == "__main__":
    main()
