"""Bench part ``projection``: poses/s of the frozen back-constraint map on several pose sets (human
test set, a reference hand, a human-like design, random hands): the fast clustered projector
(:mod:`handopt.manifold.fastproject`) against the plain dense float64 torch projection
(``BCGPLVM.project``), a plain dense float32 torch projection, the other projectors the automatic
choice chose from, and GPy's kernel mapping (``GPy.mappings.Kernel.f``, the back constraint of
``GPy.models.BCGPLVM``) holding the same trained weights.  Max deviation of each from the dense
float64 result."""
from __future__ import annotations

import math
import sys
import time

import numpy as np
import torch

from handopt.core.chain import HandModel
from handopt.core.poses import poses_of
from handopt.core.sampling import sample_actuators
from handopt.hands.random_dh import random_hand
from handopt.hands.reference import get_hand
from handopt.io.paths import portable_path
from handopt.manifold.fastproject import CHOICE_FILE, dense_project, projector_candidates
from handopt.manifold.frozen import load_default
from handopt.native.loader import cache_dir
from handopt.reports.bench.common import GPy, best, gpy_version, part_main, rss_mib
from handopt.reports.bench.evaluation import template_design

MAX_CALLS = 200   # timed calls of one projector on one set at most (best() while under min_time)


def _workloads(fm, quick: bool) -> dict:
    n = 10000 if quick else 20000
    out = {"human_test": np.asarray(fm.extras["Y_test"])}
    hands = [("michelangelo", get_hand("michelangelo")), ("design", template_design()),
             ("random_hand", random_hand(1000, n))]
    for name, spec in hands:
        model = HandModel.from_spec(spec)
        u = sample_actuators(spec.actuation, spec.sampling, seed=0, n=n)
        out[name] = poses_of(model, spec.actuation, u, spec.hand_length, fm).numpy()
    return out


def _dense32(Y, Yt32, tn32, A32, mean, gamma, batch=2048):
    Yc = (torch.as_tensor(Y, dtype=torch.float64) - mean).float()
    out = torch.empty(Yc.shape[0], 2)
    for s in range(0, Yc.shape[0], batch):
        y = Yc[s:s + batch]
        d2 = ((y * y).sum(1, keepdim=True) + tn32).addmm_(y, Yt32.T, alpha=-2.0).clamp_min_(0.0)
        out[s:s + batch] = d2.mul_(-0.5 * gamma).exp_() @ A32
    return out.double()


def bench_projection(quick: bool = False) -> dict:
    fm = load_default()
    gp = fm.gp
    sd = gp.state_dict(include_factor=False)
    t = time.perf_counter()
    fp = fm.fast_projector()
    build_s = time.perf_counter() - t
    if fp is None:
        raise RuntimeError("the fast projector failed its accuracy check on this manifold")
    mean = torch.as_tensor(sd["y_mean"])
    centres = gp.bc_centres.numpy()  # the back-constraint centres (all training poses unless n_bc_centres)
    Yt = torch.as_tensor(centres) - mean
    Yt32, A32 = Yt.float(), torch.as_tensor(sd["A"]).float()
    tn32 = (Yt32 * Yt32).sum(1)
    gamma = float(sd["gamma_bc"])
    gpy_map = _gpy_mapping(Yt.numpy(), sd["A"], gamma)
    loads = _workloads(fm, quick)
    rep = 3 if quick else 5
    # and more repeats while a projector's timed calls total under min_time s (up to MAX_CALLS), so a
    # small set (the human test set: 4 950 poses, about 5 ms a call: some 100 calls) is not timed in
    # one slow phase of a shared machine
    min_time = 0.5
    res = {"n_centres": int(Yt.shape[0]), "dim": int(Yt.shape[1]), "gamma_bc": gamma,
           "projector": type(fp).__name__, "projection_kernel": fp.kernel,
           "fast_build_seconds": build_s, "fast_check_deviation": fp.check_deviation,
           "n_clusters": fp.n_clusters, "tol": fp.tol,
           "repeats": f"best of {rep} (more while under {min_time} s, at most {MAX_CALLS})", "sets": {}}
    # the automatic choice (fastproject.build_checked) against the projectors it chose from
    choice = portable_choice(fp.choice or {})
    alts = {n: a for n, a in projector_candidates(gp).items() if n != choice.get("projector")}
    res["projector_choice"] = {**choice, "chosen_kernel": fp.kernel,
                               "alternatives": {n: a.kernel for n, a in alts.items()}}
    tot = {"fast": 0.0, "dense64": 0.0, "dense32": 0.0, "gpy": 0.0, "n": 0, **{f"alt_{n}": 0.0 for n in alts}}
    for name, Y in loads.items():
        Yt_ = torch.as_tensor(Y)
        # every projector runs the whole set once untimed first: its reference tables, buffers and
        # thread pool warm, so the first set is not measured cold
        fp.project(Yt_, return_bound=True)
        gp.project(Yt_)
        _dense32(Yt_, Yt32, tn32, A32, mean, gamma)
        t_fast, (X, skipped) = best(lambda: fp.project(Yt_, return_bound=True), rep, min_time, MAX_CALLS)
        stats = dict(fp.stats)
        t64, X64 = best(lambda: gp.project(Yt_), rep, min_time, MAX_CALLS)
        t32, X32 = best(lambda: _dense32(Yt_, Yt32, tn32, A32, mean, gamma), rep, min_time, MAX_CALLS)
        Xd = dense_project(Yt_, centres, sd["y_mean"], sd["A"], gamma)
        entry = {"n": int(len(Y)), "fast_poses_per_s": len(Y) / t_fast, "dense64_poses_per_s": len(Y) / t64,
                 "dense32_poses_per_s": len(Y) / t32,
                 "fast_max_dev": float((X - X64).abs().max()), "dense32_max_dev": float((X32 - X64).abs().max()),
                 "fast_skipped_bound": float(skipped.max()), "near_fraction": stats["n_near"] / max(1, stats["n"]),
                 "pairs_per_pose": stats["pairs_per_pose"], "pairs_dense": int(Yt.shape[0]),
                 "check_dense_project_vs_gp_project": float((Xd - X64).abs().max())}
        entry["speedup_vs_dense64"] = entry["fast_poses_per_s"] / entry["dense64_poses_per_s"]
        entry["speedup_vs_dense32"] = entry["fast_poses_per_s"] / entry["dense32_poses_per_s"]
        entry["alternatives"] = {}
        for n, a in alts.items():
            a.project(Yt_)   # warm, untimed (as above)
            ta, Xa = best(lambda a=a, Y_=Yt_: a.project(Y_), rep, min_time, MAX_CALLS)
            entry["alternatives"][n] = {"kernel": a.kernel, "poses_per_s": len(Y) / ta, "vs_chosen": t_fast / ta,
                                        "max_dev": float((Xa - X64).abs().max())}
            tot[f"alt_{n}"] += ta
        tot["fast"] += t_fast
        tot["dense64"] += t64
        tot["dense32"] += t32
        tot["n"] += len(Y)
        if gpy_map is not None:
            Yg = Yt_.numpy() - sd["y_mean"]
            tg, Xg = best(lambda: np.concatenate([gpy_map.f(Yg[s:s + 2048]) for s in range(0, len(Yg), 2048)]),
                           1 if quick else 2)
            entry["gpy_poses_per_s"] = len(Y) / tg
            entry["gpy_max_dev"] = float(np.abs(Xg - X64.numpy()).max())
            entry["speedup_vs_gpy"] = entry["fast_poses_per_s"] / entry["gpy_poses_per_s"]
            tot["gpy"] += tg
        res["sets"][name] = entry
    res["all_sets"] = {"n": tot["n"], "fast_poses_per_s": tot["n"] / tot["fast"],
                       "dense64_poses_per_s": tot["n"] / tot["dense64"],
                       "dense32_poses_per_s": tot["n"] / tot["dense32"],
                       "speedup_vs_dense64": tot["dense64"] / tot["fast"],
                       "speedup_vs_dense32": tot["dense32"] / tot["fast"],
                       "fast_max_dev": max(e["fast_max_dev"] for e in res["sets"].values()),
                       "alternatives": {n: {"kernel": a.kernel, "poses_per_s": tot["n"] / tot[f"alt_{n}"],
                                            "vs_chosen": tot["fast"] / tot[f"alt_{n}"]} for n, a in alts.items()}}
    if gpy_map is not None:
        res["all_sets"]["gpy_poses_per_s"] = tot["n"] / tot["gpy"]
        res["all_sets"]["speedup_vs_gpy"] = tot["gpy"] / tot["fast"]
    res["peak_rss_mib"] = rss_mib()
    return res


def portable_choice(choice: dict) -> dict:
    """The projector choice as the bench records it: the cache file it names written as on any
    machine (:func:`handopt.io.paths.portable_path`), not by this machine's absolute path."""
    out = dict(choice)
    if isinstance(out.get("why"), str):
        cache = cache_dir() / CHOICE_FILE
        out["why"] = out["why"].replace(str(cache), portable_path(cache, "in the kernel cache"))
    return out


def _gpy_mapping(Yc_train: np.ndarray, A: np.ndarray, gamma: float):
    """GPy's kernel mapping (the BCGPLVM back constraint) with the trained weights, or None."""
    if gpy_version() is None:
        return None
    kern = GPy.kern.RBF(Yc_train.shape[1], variance=1.0, lengthscale=1.0 / math.sqrt(gamma))
    m = GPy.mappings.Kernel(Yc_train.shape[1], A.shape[1], Yc_train, kern)
    m.A[:] = A
    return m


if __name__ == "__main__":
    sys.exit(part_main("projection", {"projection": lambda hand, quick: bench_projection(quick)}))
