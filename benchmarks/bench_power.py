"""What exact stationary power adds to the cost of the exact RMS, over populations of designs.

Run ``python benchmarks/bench_power.py --json``: one JSON line with

``designs_per_s``
    ``rms(car, road, 20)`` of the same six three-element topologies as ``bench_rms`` (batched
    per topology; the state-space assembly inside ``rms`` is timed, the coefficient evaluation
    before it is not): the baseline, measured in this run.
``designs_per_s_with_power``
    The same with ``power=True``: the absorbed power of both axles from the same modal solution,
    as cross-covariances of rows the RMS already holds (no extra output rows:
    :func:`vehicle.analysis.energy.power_cross`).
``ratio``
    ``designs_per_s / designs_per_s_with_power``, the cost of ``rms(..., power=True)`` over the
    plain RMS in the same run (the target is at most 1.2).
``overhead``
    ``ratio - 1``.
``ratio_spread``
    The smallest and largest ratio of the paired repeats (each pair: plain then with power, so
    that load on the machine falls on both alike); the reported ratio is of the best times.
``ratio_cpu``, ``designs_per_cpu_s``, ``designs_per_cpu_s_with_power``
    The same from this process's CPU time (all threads; best of the repeats): less sensitive
    to other load on a shared machine than the wall-clock figures.
``max_rel_diff_power``
    Largest relative difference between ``rms(..., power=True)``'s totals and
    :func:`vehicle.power` computed on its own, on a sample of the designs.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from bench_rms import TOPOLOGIES, _values  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="print one JSON line")
    parser.add_argument("--designs", type=int, default=2000, help="designs per topology")
    parser.add_argument("--repeats", type=int, default=3, help="timed repeats (best taken)")
    parser.add_argument("--check", type=int, default=3, help="designs per topology checked")
    args = parser.parse_args()

    from netsynth import parse_network
    from vehicle import AdmittanceBatch, Road, half_car, power, rms

    road = Road.iso_class("C", convention="literature")
    rng = np.random.default_rng(2026)
    cars = []
    for name, (text, symbols) in TOPOLOGIES.items():
        compiled = parse_network(text, symbols=symbols).compile()
        num, den = compiled.coefficients(_values(compiled.params, args.designs, rng))
        cars.append(half_car(AdmittanceBatch(num, den, label=name)))

    def timed(with_power: bool) -> tuple[float, float, list]:
        best, best_cpu, out = np.inf, np.inf, []
        for _ in range(max(1, args.repeats)):
            t0, c0 = time.perf_counter(), time.process_time()
            out = [rms(car, road, 20.0, power=with_power) for car in cars]
            best = min(best, time.perf_counter() - t0)
            best_cpu = min(best_cpu, time.process_time() - c0)
        return best, best_cpu, out

    timed(True)  # warm-up
    # alternate the two so that load on the machine falls on both alike
    plain_s, power_s, ratios, results = np.inf, np.inf, [], []
    plain_cpu, power_cpu = np.inf, np.inf
    for _ in range(3):
        p, pc, _ = timed(False)
        w, wc, results = timed(True)
        plain_s, power_s = min(plain_s, p), min(power_s, w)
        plain_cpu, power_cpu = min(plain_cpu, pc), min(power_cpu, wc)
        ratios.append(w / p)
    total = sum(car.n_designs for car in cars)
    max_diff = 0.0
    for car, result in zip(cars, results, strict=True):
        for i in rng.choice(car.n_designs, size=min(args.check, car.n_designs), replace=False):
            alone = power(car.design(int(i)), road, 20.0)
            for axle in ("front", "rear"):
                got = float(result.power[axle].total[i])
                max_diff = max(max_diff, abs(got / alone[axle].total - 1.0))
    record = {
        "benchmark": "bench_power",
        "designs": total,
        "designs_per_s": total / plain_s,
        "designs_per_s_with_power": total / power_s,
        "ratio": power_s / plain_s,
        "overhead": power_s / plain_s - 1.0,
        "ratio_spread": [min(ratios), max(ratios)],
        "designs_per_cpu_s": total / plain_cpu,
        "designs_per_cpu_s_with_power": total / power_cpu,
        "ratio_cpu": power_cpu / plain_cpu,
        "max_rel_diff_power": max_diff,
        "load_average_1min": os.getloadavg()[0],
        "cpus": os.cpu_count(),
    }
    if args.json:
        print(json.dumps(record))
    else:
        for k, v in record.items():
            print(f"{k:>28}: {v}")


if __name__ == "__main__":
    main()
