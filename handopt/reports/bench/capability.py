"""Bench part ``capability``: the capability AI (:mod:`handopt.measures.capability`) of every hand of
``default_hand_set``: full human test set (4 950 poses) value and wall time, the value with the
search doubled, the subset estimate (sample stride ``BENCH_STRIDE``) and the study-trial estimate
(``ESTIMATE``: at most 1 s a hand on 2 cores) with their times and errors against the full values,
for the capability AI and the capability AUC."""
from __future__ import annotations

import os
import sys

from handopt.hands.resolve import resolve
from handopt.manifold.frozen import load_default
import torch

from handopt.measures.capability import BENCH_STRIDE, DEFAULTS, ESTIMATE, capability
from handopt.reports.bench.common import part_main
from handopt.reports.capability import default_hand_set

def bench_capability(quick: bool = False) -> dict:
    """Per hand (reference hands, the human model, the shipped designs): the capability AI over the
    full human test set (4 950 poses) and its wall time; the value with samples, gradient steps and
    starts doubled (convergence); the subset estimate (every ``BENCH_STRIDE``-th sample) with its
    time and error against the full value."""
    fm = load_default()
    hands = default_hand_set()
    if quick:
        hands = [h for h in hands if h in ("michelangelo", "human", "results/robot_hand_best_2act.urdf")]
    double = {"n_samples": 2 * DEFAULTS["n_samples"], "steps": 2 * DEFAULTS["steps"],
              "n_starts": 2 * DEFAULTS["n_starts"]}
    warm = resolve("michelangelo")
    capability(warm.model, warm.actuation, warm.hand_length, fm)   # warm-up: the human side is cached
    rows = {}
    for h in hands:
        loaded = resolve(h)
        model, act, hl, name, drives = (loaded.model, loaded.actuation, loaded.hand_length, loaded.name,
                                        loaded.n_actuators)
        full = capability(model, act, hl, fm, name=name)
        sub = capability(model, act, hl, fm, name=name, stride=BENCH_STRIDE)
        est = capability(model, act, hl, fm, name=name, **ESTIMATE)
        row = {"drives": drives, "joints": int(model.n_joints), "ai_capability": full.ai_capability,
               "capability_auc": full.capability_auc,
               "seconds": round(full.seconds, 2), "subset_ai": sub.ai_capability,
               "subset_seconds": round(sub.seconds, 2), "subset_error": sub.ai_capability - full.ai_capability,
               "estimate_ai": est.ai_capability, "estimate_auc": est.capability_auc,
               "estimate_seconds": round(est.seconds, 3), "estimate_error": est.ai_capability - full.ai_capability,
               "estimate_auc_error": est.capability_auc - full.capability_auc}
        if not quick:
            dbl = capability(model, act, hl, fm, name=name, **double)
            row.update({"doubled_ai": dbl.ai_capability, "doubled_seconds": round(dbl.seconds, 2),
                        "doubled_change": dbl.ai_capability - full.ai_capability})
        rows[name] = row
        print(name, row, file=sys.stderr, flush=True)
    return {"hands": rows, "search": dict(DEFAULTS), "doubled": double, "subset_stride": BENCH_STRIDE,
            "poses": 4950, "ai_human_test": full.ai_human, "load_average": list(os.getloadavg()),
            "max_seconds": max(r["seconds"] for r in rows.values()),
            "max_abs_subset_error": max(abs(r["subset_error"]) for r in rows.values()),
            "max_abs_doubled_change": max((abs(r.get("doubled_change", 0.0)) for r in rows.values()), default=0.0),
            "estimate": dict(ESTIMATE), "threads": int(torch.get_num_threads()),
            "omp_wait_policy": os.environ.get("OMP_WAIT_POLICY") or "unset (the OpenMP runtime's default)",
            "max_estimate_seconds": max(r["estimate_seconds"] for r in rows.values()),
            "max_abs_estimate_error": max(abs(r["estimate_error"]) for r in rows.values()),
            "max_abs_estimate_auc_error": max(abs(r["estimate_auc_error"]) for r in rows.values())}


if __name__ == "__main__":
    sys.exit(part_main("capability", {"capability": lambda hand, quick: bench_capability(quick)}))
