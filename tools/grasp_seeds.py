"""Grasps held in physics over several seeds: results/grasps_held_seeds.json and .png.

    python tools/grasp_seeds.py --hands human michelangelo frh4 --seeds 0 1 2 3 4

The seed varies the synthesis (handopt.physics.grasp: every trial's pre-shapes and object poses);
the figure shows the count of grasps held per hand and seed (the standard test: 10 trials a type,
10 more while undecided, up to 30), the power grasps among them, the types still undecided after
the trials (marginal) and the largest change between two seeds.
"""
from __future__ import annotations

import argparse
import json
from pathlib import Path


def main(argv=None) -> int:
    p = argparse.ArgumentParser()
    p.add_argument("--hands", nargs="+", default=["michelangelo", "sensorhand", "frh4"])
    p.add_argument("--seeds", nargs="+", type=int, default=list(range(10)))
    p.add_argument("-o", "--output", default="results/grasps_held_seeds.png", help="PNG (the JSON goes beside it)")
    p.add_argument("--from-json", help="plot these recorded runs instead of running")
    a = p.parse_args(argv)
    if a.from_json:
        runs = json.loads(Path(a.from_json).read_text())
    else:
        from handopt.physics.grasp import REPORT_WORKERS, grasp_test

        runs = {}
        for h in a.hands:
            for s in a.seeds:
                r = grasp_test(h, seed=s, workers=REPORT_WORKERS)
                runs.setdefault(h, []).append({"seed": s, "held": r.n_held, "marginal": r.n_marginal,
                                               "by_class": r.by_class(),
                                               "held_ids": [int(g) for g in r.table.grasp[r.table.held]],
                                               "held_trials": {int(g): int(n)
                                                               for g, n in zip(r.table.grasp, r.table.held_trials)},
                                               "trials": {int(g): int(n)
                                                          for g, n in zip(r.table.grasp, r.table.trials)},
                                               "repeats": r.settings["repeats"], "max_trials": r.settings["max_trials"],
                                               "seconds": r.seconds})
                print(h, s, r.n_held, r.n_marginal, r.by_class(), flush=True)
    out = Path(a.output)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.with_suffix(".json").write_text(json.dumps(runs, indent=1) + "\n")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.5, 4.4))
    for i, (h, rs) in enumerate(runs.items()):
        seeds = [r["seed"] for r in rs]
        held = [r["held"] for r in rs]
        power = [r["by_class"].get("power", {}).get("held", 0) for r in rs]
        ax.plot(seeds, held, "o-", color=f"C{i}", label=f"{h}: all (spread {max(held) - min(held)})")
        ax.plot(seeds, power, "s:", color=f"C{i}", mfc="none", label=f"{h}: power (spread {max(power) - min(power)})")
        if all("marginal" in r for r in rs):
            ax.plot(seeds, [r["marginal"] for r in rs], "x", color=f"C{i}", ms=5, label=f"{h}: marginal")
    ax.set_xlabel("seed (of the synthesis: pre-shapes, object poses; 10-30 trials a type)")
    ax.set_ylabel("grasps held (of 33; power of 15)")
    ax.grid(alpha=0.3)
    ax.set_xticks(sorted({r["seed"] for rs in runs.values() for r in rs}))
    ax.set_ylim(-0.5, 33.5)
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=3)   # below: clear of the points
    ax.set_title("Grasps held in physics across seeds", fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(f"wrote {out} and {out.with_suffix('.json')}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
