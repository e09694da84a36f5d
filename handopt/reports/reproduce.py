"""Reproduce the paper's results table (Sections VI-VII) and its projection figures."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
from scipy.stats import kendalltau

from handopt.core.chain import HandModel
from handopt.errors import HandoptError
from handopt.hands.frh4 import FRH4_RANDOM_SEEDS, frh4_random
from handopt.hands.random_dh import random_hand
from handopt.hands.reference import get_hand
from handopt.manifold.sweep import RANDOM_SEEDS, random_hand_poses
from handopt.measures.capability import capability_spec
from handopt.measures.evaluate import score_spec, sweep_hand_length
from handopt.physics.grasp import REPORT_WORKERS, grasp_test
from handopt.progress import resolve as resolve_progress
from handopt.reports.plots import plot_projection

# The paper's AI values (percent).  Random hands: "close to zero" (Section VI-A, no number given).
PAPER_AI = {
    "random": 0.0,
    "sensorhand": 0.25,
    "sensorhand-5dof": 0.4,
    "michelangelo": 2.8,
    "michelangelo-5dof": 7.9,
    "frh4": 5.2,
    "frh4-random": 9.2,
    "human-test": 67.0,
}
FIGURES = {
    "sensorhand": ("fig10_sensorhand.png", "Fig. 10"),
    "sensorhand-5dof": ("fig11_sensorhand_5dof.png", "Fig. 11"),
    "michelangelo": ("fig13_michelangelo.png", "Fig. 13"),
    "michelangelo-5dof": ("fig14_michelangelo_5dof.png", "Fig. 14"),
    "frh4": ("fig16_frh4.png", "Fig. 16"),
}
FRH4_RANDOM_SETS = 5


def kendall_tau(a, b) -> float:
    """Kendall's tau of two rankings (``scipy.stats.kendalltau``, tau-b: tau-a when there are no
    ties, as between the paper's and these AI values)."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    if a.shape != b.shape or a.ndim != 1 or len(a) < 2:
        raise HandoptError(f"kendall_tau: expected two rankings of the same length >= 2, got {a.shape} and {b.shape}")
    return float(kendalltau(a, b).statistic)


def score_human(fm, which):
    """AI of the human 'train' or 'test' set stored with the manifold."""
    Y, _ = fm.human_set(which)
    ai, ai_faithful, _ = fm.faithful_scores(Y)
    return {"hand": f"human-{which}", "ai": ai, "ai_faithful": ai_faithful, "n_samples": int(len(Y))}


def score_random(fm, seed, n):
    """Mean, max and per-hand AI of the 20 random DH hands (seeds offset by ``seed``)."""
    seeds = tuple(s + seed for s in RANDOM_SEEDS)
    both = [fm.faithful_scores(Y)[:2] for Y in random_hand_poses(fm, seeds, n)]
    ais = [b[0] for b in both]
    faithful = [b[1] for b in both]
    return {"hand": "random", "ai": float(np.mean(ais)), "ai_mean": float(np.mean(ais)), "ai_max": float(np.max(ais)),
            "ai_per_hand": ais, "ai_faithful": float(np.mean(faithful)), "ai_faithful_per_hand": faithful,
            "n_hands": len(ais), "n_samples": n}


def score_frh4_random(manifold=None, seeds=FRH4_RANDOM_SEEDS):
    """AI of the five random FRH-4 sample sets: (mean, std, [Score per seed])."""
    spec = frh4_random()
    model = HandModel.from_spec(spec)
    scores = [score_spec(spec, manifold, seed=s, model=model) for s in seeds]
    ai = np.array([s.ai for s in scores])
    return float(ai.mean()), float(ai.std(ddof=1) if len(ai) > 1 else 0.0), scores


RANDOM_CAPABILITY_HANDS = 5   # the random row's capability AI: the first 5 of the random DH hands (each
#                               reaches almost nothing, so it is searched to the last step: 15-45 s a hand
#                               on 2 cores; the paper AI of that row averages all 20)


def held_of(fm, name: str, rows=()) -> tuple[float, float]:
    """Grasps held in physics (:func:`handopt.physics.grasp.grasp_test`, seed 0) of a row of the
    table and its held rates summed over the types (``rate_sum``): NaN for the random hands and the
    human test set; ``frh4-random`` is FRH-4 (the same hand sampled otherwise), taken from ``rows``."""
    if name in ("random", "human-test"):
        return float("nan"), float("nan")
    if name == "frh4-random":
        return next((r["grasps_held"], r["held_rate_sum"]) for r in rows if r["hand"] == "frh4")
    r = grasp_test(name, manifold=fm, seed=0, workers=REPORT_WORKERS)
    return float(r.n_held), round(r.rate_sum, 4)


def capability_of(fm, name: str, hand_length: float | None = None) -> tuple[float, float]:
    """(capability AI, capability AUC) (:mod:`handopt.measures.capability`, one search) of a row of
    the table: a reference hand at the
    table's hand length; ``random``: the mean over the first :data:`RANDOM_CAPABILITY_HANDS`
    random DH hands; ``human-test``: the test set's own AI for both (it reproduces itself at distance
    0, so its graded capability is the test set's AI at every tolerance).  It depends on
    the hand's reachable set only, so ``frh4-random`` (FRH-4 under random sampling) has the value
    of ``frh4`` (:func:`reproduce` computes it once)."""
    if name == "human-test":
        Y, _ = fm.human_set("test")
        return float(fm.ai(Y)), float(fm.ai(Y))
    if name == "random":
        rs = [capability_spec(random_hand(s), fm) for s in RANDOM_SEEDS[:RANDOM_CAPABILITY_HANDS]]
        return float(np.mean([r.ai_capability for r in rs])), float(np.mean([r.capability_auc for r in rs]))
    spec = get_hand(name)
    if hand_length is not None:
        spec.hand_length = float(hand_length)
    r = capability_spec(spec, fm)
    return r.ai_capability, r.capability_auc


def reproduce(fm, results: Path = Path("results"), progress=None, physics: bool = False) -> pd.DataFrame:
    """The paper's table (``results/paper_table.csv``) and projection figures; ``physics``: also a
    ``grasps_held`` column and its ``held_rate_sum`` (the held rates summed over the types), the
    MuJoCo grasp test (seed 0) of every row that is a hand, at the
    hand's own length (FRH-4's encoding length is the paper's scoring device, not its size; the
    random row and the human test set are no hand: empty)."""
    results.mkdir(parents=True, exist_ok=True)
    rows = []
    names = ["random", "sensorhand", "sensorhand-5dof", "michelangelo", "michelangelo-5dof", "frh4", "frh4-random",
             "human-test"]
    progress = resolve_progress(progress)  # True, False or a factory progress(total, desc): handopt.progress
    bar = progress(len(names), "reproduce") if progress else None
    # FRH-4: like the paper, the encoding hand length is the one of maximal overlap (grid sampling)
    frh4_length, _, frh4_curve = sweep_hand_length(get_hand("frh4"), fm, progress=progress)
    pd.DataFrame(frh4_curve, columns=["hand_length_m", "ai"]).to_csv(results / "frh4_length_sweep.csv", index=False)
    for name in names:
        if bar is not None:
            if hasattr(bar, "set_postfix"):
                bar.set_postfix(hand=name)
        sd = np.nan
        n = None
        if name == "random":
            r = score_random(fm, 0, 20000)
            ai, n = r["ai"], r["n_samples"]
        elif name == "human-test":
            r = score_human(fm, "test")
            ai, n = r["ai"], r["n_samples"]
        elif name == "frh4-random":
            spec = get_hand(name)
            ais = [score_spec(spec, fm, seed=s, hand_length=frh4_length).ai for s in range(FRH4_RANDOM_SETS)]
            ai, sd, n = float(np.mean(ais)), float(np.std(ais, ddof=1)), spec.sampling.n
        else:
            spec = get_hand(name)
            sc = score_spec(spec, fm, seed=0, hand_length=frh4_length if name == "frh4" else None)
            ai, n = sc.ai, sc.n_samples
            if name in FIGURES:
                fname, fig = FIGURES[name]
                groups = labels = None
                if spec.sampling.scheme == "waypoints":
                    groups = np.repeat(np.arange(len(spec.sampling.segments)), spec.sampling.per_segment)
                    labels = [f"{a} -> {b}" for a, b in spec.sampling.segments]
                plot_projection(fm, sc.latent, f"{spec.name} ({fig}): AI = {ai:.2f} %", results / fname, groups, labels)
        hl = frh4_length if name.startswith("frh4") else (get_hand(name).hand_length if name in FIGURES else np.nan)
        if name == "frh4-random":   # the same reachable set as frh4: the same capability AI
            cap = next((r["ai_capability"], r["capability_auc"]) for r in rows if r["hand"] == "frh4")
        else:
            cap = capability_of(fm, name, hl if name.startswith("frh4") else None)
        row = {"hand": name, "ai": ai, "ai_sd": sd, "paper_ai": PAPER_AI[name], "n_samples": n,
               "hand_length_mm": hl * 1000, "ai_capability": cap[0], "capability_auc": cap[1]}
        if physics:
            row["grasps_held"], row["held_rate_sum"] = held_of(fm, name, rows)
        rows.append(row)
        if bar is not None:
            bar.update(1)
    if bar is not None:
        bar.close()
    table = pd.DataFrame(rows)
    table.attrs["kendall_tau"] = kendall_tau(table.ai, table.paper_ai)
    table.to_csv(results / "paper_table.csv", index=False)
    return table
