"""``handopt bench``: performance figures, each measured against a reference in the same run.

Parts (each runs in its own subprocess, ``python -m handopt.reports.bench.MODULE PART [ARG] [--quick]``,
so its peak memory is its own; the modules of this package measure them):

projection
    Poses/s of the frozen back-constraint map on several pose sets (human test set, a
    reference hand, a human-like design, random hands): the fast clustered projector
    (:mod:`handopt.manifold.fastproject`) against the plain dense float64 torch projection
    (``BCGPLVM.project``), a plain dense float32 torch projection, and GPy's kernel mapping
    (``GPy.mappings.Kernel.f``, the back constraint of ``GPy.models.BCGPLVM``) holding the same
    trained weights.  Max deviation of each from the dense float64 result.
evaluation
    Full design evaluation (actuator sampling -> joints -> FK -> encoding -> projection -> AI):
    designs/min at 20 000 samples over random designs of the study design spaces, and samples/s
    of 1 000 000-sample evaluations, fast path against the reference path (pytorch-kinematics
    FK + dense projection; at 1e6 samples the reference is timed on a subset and scaled,
    as stated in the output).  The AI of both paths is compared.
soft
    Soft AI (:func:`handopt.core.metric.soft_ai`, temperature 0.25) forward + backward on 2 000,
    20 000 and 200 000 latent points of a human-like design, each size in its own process (peak
    memory), against a plain torch autograd implementation over every (point, cell) pair (same
    formula, no neighbourhood cut, no chunking) where that fits in memory; values and gradients
    of both are compared.
build
    ``handopt manifold build`` from a file of about ``BUILD_POSES`` recorded poses in the
    training set (``--quick``: 10 000): the generated dataset at ~600 samples per trial (100 Hz
    motion) in the user-data format (joint angles in degrees), then the timed steps: reading,
    checking and encoding the file (``load_user_dataset``) and the default fit (sparse GP, 200
    inducing points, back constraint on 300 centres, 200 L-BFGS iterations, grid, confidence,
    faithful threshold), with the peak RSS of the process.  Target: <= 5 min on 2 cores.
memory
    Peak memory (``ru_maxrss``) of the scoring ``handopt score michelangelo --samples N`` runs (the
    streaming scoring, faithful AI included) at 1e6 and 1e7 samples, each in its own process, and their
    ratio (``--quick``: 1e5 and 1e6).
fit
    Exact GP-LVM fit on a subset of the training poses: time to a stated NLL for handopt's
    ``BCGPLVM(method="exact")`` and GPy's ``BCGPLVM`` (RBF + bias kernel, Gaussian noise,
    RBF kernel mapping with gamma_bc fixed) from the same PCA initialisation (``A0`` and
    hyperparameters); both initial NLLs are reported to show the objectives agree.

Timings are the best of several repeats (stated); the load average at start and end, the CPU's
instruction sets (``isa``), the kernel switches set in the environment (``HANDOPT_KERNEL``,
``HANDOPT_AMX``, ``HANDOPT_AVX512``, ``HANDOPT_NATIVE``), the projector (``FastProjector`` or
``DenseProjector``) and its kernel are recorded.  ``--quick`` shortens every part.
capability
    Capability AI (:mod:`handopt.measures.capability`) of every hand of ``default_hand_set``: full human
    test set (4 950 poses) value and wall time, the value with the search doubled, and the subset
    estimate (sample stride ``BENCH_STRIDE``) with its time and error against the full value.

No figure here is asserted by a test.
"""
from __future__ import annotations

import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

from handopt.reports.bench.common import ISA_FLAGS, MEMORY_SIZES, MEMORY_SIZES_QUICK, SOFT_SIZES, machine_info
from handopt.reports.bench.summary import summary

PARTS = ("projection", "evaluation", "soft", "fit", "physics", "build", "memory", "capability")
# the processes a run starts: part name -> the module of this package that measures it
PART_MODULES = {"projection": "projection", "designs": "evaluation", "million": "evaluation", "soft": "soft",
                "fit": "fit", "build": "fit", "physics": "physics", "memory": "memory", "capability": "capability"}


def _memory_part(quick: bool, say) -> dict:
    small, large = MEMORY_SIZES_QUICK if quick else MEMORY_SIZES
    out = {}
    for n in (small, large):
        say(f"memory: score michelangelo, {n:,} samples ...")
        out[str(n)] = run_part(["part", "memory", str(n)])
    a, b = out[str(small)], out[str(large)]
    if "peak_rss_mib" in a and "peak_rss_mib" in b:
        out["peak_ratio"] = b["peak_rss_mib"] / a["peak_rss_mib"]
        out["sizes"] = [small, large]
    return out


def run_part(args: list[str], timeout: float = 600, passive: bool = True) -> dict:
    """Run one part in its own process (``args``: ``["part", NAME, ARG..., "--quick"?]``, NAME one of
    :data:`PART_MODULES`) and return its JSON result with ``wall_seconds``, or ``error`` with the
    last lines of what it wrote.  ``passive``: OpenMP's idle threads sleep (``OMP_WAIT_POLICY=PASSIVE``
    unless the environment sets it) so that a part's threads do not spin against the bench's own
    process; False: the environment as a user's run has it (the capability part: its search is 40
    short autograd steps, whose idle threads PASSIVE puts to sleep between steps, 2.5 times slower,
    a setting no study sets)."""
    env = dict(os.environ)
    if passive:
        env.setdefault("OMP_WAIT_POLICY", "PASSIVE")
    root = str(Path(__file__).resolve().parents[3])   # the folder holding the handopt package
    env["PYTHONPATH"] = root + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
    _, name, *rest = args
    t = time.perf_counter()
    p = subprocess.run([sys.executable, "-m", f"handopt.reports.bench.{PART_MODULES[name]}", name, *rest],
                       capture_output=True, text=True, env=env, timeout=timeout)
    if p.returncode != 0:
        return {"error": (p.stderr or p.stdout).strip().splitlines()[-5:], "wall_seconds": time.perf_counter() - t}
    out = json.loads(p.stdout.strip().splitlines()[-1])
    out["wall_seconds"] = time.perf_counter() - t
    return out


TARGETS = {
    "projection_poses_per_s": 500_000, "projection_max_dev": 1e-4, "million_seconds": 3.0,
    "million_peak_gib": 2.0, "designs_per_min": 200, "fit_speedup_vs_gpy": 3.0,
    "physics_seconds": 120.0,   # every grasp type and object of one hand on 2 cores
    "memory_peak_ratio": 1.5,   # peak RSS of a 10x larger scoring over the smaller one
    # the first set timed, over the median of the others (same projector): 1 when none is measured cold
    "projection_first_set_ratio": 0.8,
    "capability_estimate_seconds": 1.0,   # the study-trial capability estimate of one hand on 2 cores
}


def run(quick: bool = False, parts=PARTS, out: str | Path | None = "results/bench.json", progress=None) -> dict:
    t0 = time.perf_counter()
    res = {"machine": machine_info(), "load_average_start": list(os.getloadavg()), "quick": quick,
           "started": time.strftime("%Y-%m-%d %H:%M:%S")}
    say = progress or (lambda msg: None)
    q = ["--quick"] if quick else []
    if "projection" in parts:
        say("projection ...")
        res["projection"] = run_part(["part", "projection", *q])
    if "evaluation" in parts:
        say("evaluation: designs at 20 000 samples ...")
        ev = {"designs_20k": run_part(["part", "designs", *q])}
        for hand in ("design", "michelangelo", "random_hand"):
            say(f"evaluation: 1 000 000 samples, {hand} ...")
            ev[f"million_{hand}"] = run_part(["part", "million", hand, *q])
        res["evaluation"] = ev
    if "soft" in parts:
        res["soft"] = {}
        for n in SOFT_SIZES:
            say(f"soft AI: {n} points ...")
            res["soft"][str(n)] = run_part(["part", "soft", str(n), *q])
    if "fit" in parts:
        say("fit ...")
        res["fit"] = run_part(["part", "fit", *q])
    if "physics" in parts:
        say("physics: the grasp test of the human model and Michelangelo ...")
        res["physics"] = run_part(["part", "physics", *q])
    if "build" in parts:
        say("build: manifold from recorded poses ...")
        res["build"] = run_part(["part", "build", *q], timeout=3600)
    if "memory" in parts:
        res["memory"] = _memory_part(quick, say)
    if "capability" in parts:
        say("capability AI ...")
        res["capability"] = run_part(["part", "capability", *q], timeout=1800, passive=False)
    res["load_average_end"] = list(os.getloadavg())
    res["total_seconds"] = time.perf_counter() - t0
    res["targets"] = _targets(res)
    if out:
        p = Path(out)
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(json.dumps(res, indent=2, default=float) + "\n")
    return res


def _targets(res: dict) -> dict:
    t = {}
    pr = res.get("projection", {})
    if "sets" in pr:
        target = TARGETS["projection_poses_per_s"]
        t["projection_poses_per_s"] = {name: {"value": e["fast_poses_per_s"], "target": target,
                                              "met": e["fast_poses_per_s"] >= target}
                                       for name, e in pr["sets"].items()}
        rates = [e["fast_poses_per_s"] for e in pr["sets"].values()]
        if len(rates) > 1:
            ratio = rates[0] / statistics.median(rates[1:])
            t["projection_first_set_ratio"] = {"set": next(iter(pr["sets"])), "value": ratio,
                                               "target": TARGETS["projection_first_set_ratio"],
                                               "met": ratio >= TARGETS["projection_first_set_ratio"]}
        dev = pr["all_sets"]["fast_max_dev"]
        t["projection_max_dev"] = {"value": dev, "target": TARGETS["projection_max_dev"],
                                   "met": dev <= TARGETS["projection_max_dev"]}
    ev = res.get("evaluation", {})
    for k, e in ev.items():
        if k.startswith("million_") and "fast_seconds" in e:
            t[k] = {"seconds": e["fast_seconds"], "peak_gib": e["peak_rss_mib"] / 1024,
                    "met": (e["fast_seconds"] <= TARGETS["million_seconds"]
                            and e["peak_rss_mib"] / 1024 < TARGETS["million_peak_gib"])}
    d = ev.get("designs_20k", {})
    if "fast_designs_per_min" in d:
        t["designs_per_min"] = {"value": d["fast_designs_per_min"], "target": TARGETS["designs_per_min"],
                                "met": d["fast_designs_per_min"] >= TARGETS["designs_per_min"]}
    mem = res.get("memory", {})
    if "peak_ratio" in mem:
        t["memory_peak_ratio"] = {"value": mem["peak_ratio"], "target": TARGETS["memory_peak_ratio"],
                                  "met": mem["peak_ratio"] <= TARGETS["memory_peak_ratio"]}
    f = res.get("fit", {})
    if "speedup_vs_gpy" in f or "speedup_vs_gpy_lower_bound" in f:
        v = f.get("speedup_vs_gpy", f.get("speedup_vs_gpy_lower_bound"))
        t["fit_speedup_vs_gpy"] = {"value": v, "target": TARGETS["fit_speedup_vs_gpy"],
                                   "met": v >= TARGETS["fit_speedup_vs_gpy"],
                                   "lower_bound": "speedup_vs_gpy" not in f}
    c = res.get("capability", {})
    if "max_estimate_seconds" in c:
        t["capability_estimate_seconds"] = {"value": c["max_estimate_seconds"],
                                            "target": TARGETS["capability_estimate_seconds"],
                                            "met": c["max_estimate_seconds"] <= TARGETS["capability_estimate_seconds"]}
    ph = res.get("physics", {})
    if "hands" in ph:
        t["physics_seconds"] = {"value": max(h["seconds"] for h in ph["hands"].values()),
                                "target": TARGETS["physics_seconds"], "per": f"{ph['n_grasps']} grasps of one hand",
                                "met": all(h["seconds"] <= TARGETS["physics_seconds"] for h in ph["hands"].values())}
    return t


__all__ = ["PARTS", "PART_MODULES", "TARGETS", "run", "run_part", "summary", "machine_info", "ISA_FLAGS"]
