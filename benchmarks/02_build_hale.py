"""Benchmark: building the flexible HALE model (notebook 02), which notebooks 03-05 rebuild at many speeds.

Prints the time of one aircraft build (sizing, beam assembly, clamped modes), of one trim + linearisation per
variant with that aircraft reused, and the ratio of a full rebuild to a reused-aircraft build. Budget: a few seconds
for everything; not a timed test. ``--quick``: two repeats, no 12-mode build or speed sweep; the last line prints the
headline ratio. Run: .venv/bin/python benchmarks/02_build_hale.py [--quick]
"""
import argparse
import statistics
import time

from aselib.aircraft.hale import model as fa


def timed(fn, repeat=5):
    samples = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        result = fn()
        samples.append(time.perf_counter() - t0)
    return statistics.median(samples), result


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="two repeats, no 12-mode build or speed sweep")
    args = parser.parse_args()
    repeat = 1 if args.quick else 5
    t_ac, ac = timed(lambda: fa.make_hale_aircraft(n_modes=6), repeat)
    print(f"aircraft build (6 modes)                   {1e3 * t_ac:8.1f} ms")
    times = {}
    for variant in fa.VARIANTS:
        for aero in ("jones", "quasi_steady"):
            t, model = timed(lambda: fa.build_hale_model(80.0, n_modes=6, variant=variant, aircraft=ac, aero=aero),
                             repeat)
            times[variant, aero] = t
            print(f"{variant:>16s} {aero:>12s}  ({model.sys.nstates:2d} states) {1e3 * t:8.1f} ms")
    t_full, _ = timed(lambda: fa.build_hale_model(80.0, n_modes=6), repeat)
    t_three, _ = timed(lambda: fa.build_hale_variants(80.0, n_modes=6), repeat)
    print(f"full rebuild, unified (aircraft + model)   {1e3 * t_full:8.1f} ms")
    print(f"three variants with one aircraft build     {1e3 * t_three:8.1f} ms")
    ratio = t_full / times['unified', 'jones']
    print(f"ratio full rebuild / reused aircraft        {ratio:8.2f}")
    if not args.quick:
        sweep_and_12_modes(ac)
    print(f"HALE model build (unified, Jones aero): {ratio:.1f}x faster with the aircraft reused than rebuilt")


def sweep_and_12_modes(ac):
    speeds = [66.0, 68.0, 72.0, 76.0, 80.0, 84.0, 88.0, 96.0, 104.0, 112.0, 120.0]
    t_sweep, _ = timed(lambda: [fa.build_hale_model(V, n_modes=6, aircraft=ac) for V in speeds], repeat=2)
    print(f"speed sweep, {len(speeds)} speeds, reused aircraft  {1e3 * t_sweep:8.1f} ms")
    t12, ac12 = timed(lambda: fa.make_hale_aircraft(n_modes=12), repeat=2)
    t12m, _ = timed(lambda: fa.build_hale_model(80.0, n_modes=12, aircraft=ac12), repeat=2)
    print(f"12 modes: aircraft {1e3 * t12:.1f} ms, unified model {1e3 * t12m:.1f} ms")


if __name__ == "__main__":
    main()
