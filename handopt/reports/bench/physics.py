"""Bench part ``physics``: wall time of the grasp test (:mod:`handopt.physics.grasp`) of one hand in a
fresh process."""
from __future__ import annotations

import sys
import time

import torch

from handopt.physics.grasp import QUICK_TRIALS, grasp_test
from handopt.reports.bench.common import part_main

WORKERS = 2   # the grasp types shared by two processes: the two cores the target names


def bench_physics(quick: bool = False) -> dict:
    """Wall time of the grasp test of one hand, every grasp type and object (quick: the first 8
    types), ``TRIALS`` trials each, on ``WORKERS`` processes, in a fresh process: loading and
    MuJoCo runs; and the study trials' subset (``QUICK_TRIALS``) of the same types.  The human model
    (23 joints, 20 capsules) and Michelangelo (6 joints, 2 drives)."""
    grasps = list(range(1, 9)) if quick else None
    out = {}
    for hand in ("human", "michelangelo"):
        t = time.perf_counter()
        r = grasp_test(hand, grasps=grasps, workers=WORKERS)
        full = time.perf_counter() - t
        t = time.perf_counter()
        q = grasp_test(hand, grasps=grasps, workers=WORKERS, trials=QUICK_TRIALS)
        out[hand] = {"seconds": full, "grasps_held": r.n_held, "timings": r.timings, "repeats": r.settings["trials"],
                     "quick_seconds": time.perf_counter() - t, "quick_grasps_held": q.n_held,
                     "quick_trials": QUICK_TRIALS, "workers": WORKERS}
    return {"hands": out, "n_grasps": 8 if quick else 33, "torch_threads": torch.get_num_threads()}


if __name__ == "__main__":
    sys.exit(part_main("physics", {"physics": lambda hand, quick: bench_physics(quick)}))
