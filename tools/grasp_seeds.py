"""Grasps held in physics over several seeds: results/grasps_held_seeds.json and .png.

    python tools/grasp_seeds.py --hands human michelangelo frh4 --seeds 0 1 2 3 4

The seed varies the synthesis (handopt.physics.grasp: every trial's pre-shapes and object poses);
the figure shows the count of grasps held per hand and seed (the standard test: 10 trials a type,
10 more while undecided, up to 30), the power grasps among them, the types still undecided after
the trials (marginal), the held rates summed over the types (the types one attempt holds on
average) and the largest change between two seeds.

    python tools/grasp_seeds.py --from-json results/grasps_held_seeds.json --simulate 30 60 100 200

also prints, per hand, what the count's spread over ten seeds would be if each type held with its
rate pooled over the recorded seeds, with the sequential test capped at each of those trial counts
(handopt.physics.grasp.count_spread).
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
    p.add_argument("--simulate", nargs="*", type=int, metavar="CAP",
                   help="print the count's spread over the seeds predicted from the pooled rates, per CAP "
                        "(most trials a type, a count; none given: the recorded runs' own)")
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
                                               "rate_sum": round(r.rate_sum, 4),
                                               "repeats": r.settings["repeats"], "max_trials": r.settings["max_trials"],
                                               "seconds": r.seconds})
                print(h, s, r.n_held, r.n_marginal, r.by_class(), flush=True)
    for r in (r for rs in runs.values() for r in rs):   # runs recorded before the rate sum was
        r.setdefault("rate_sum", round(sum(k / r["trials"][g] for g, k in r["held_trials"].items()), 4))
    if a.simulate is not None:
        from handopt.physics.grasp import count_spread

        for h, rs in runs.items():
            rates = [sum(r["held_trials"][g] for r in rs) / sum(r["trials"][g] for r in rs) for g in rs[0]["trials"]]
            for cap in a.simulate or [rs[0]["max_trials"]]:
                c = count_spread(rates, seeds=len(rs), cap=cap)
                print(f"{h}: cap {cap}: spread over {len(rs)} seeds {c['mean_spread']:.2f} on average, at most 2 "
                      f"in {100 * c['spread_at_most_2']:.0f} % of repeats, {c['trials_a_seed']:.0f} trials a seed "
                      f"(measured: spread {max(r['held'] for r in rs) - min(r['held'] for r in rs)}, "
                      f"{sum(sum(r['trials'].values()) for r in rs) / len(rs):.0f} trials a seed)")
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
        rsum = [r["rate_sum"] for r in rs]
        ax.plot(seeds, rsum, "d--", color=f"C{i}", ms=4, lw=0.8,
                label=f"{h}: rates summed (spread {max(rsum) - min(rsum):.1f})")
        if all("marginal" in r for r in rs):
            ax.plot(seeds, [r["marginal"] for r in rs], "x", color=f"C{i}", ms=5, label=f"{h}: marginal")
    ax.set_xlabel("seed (of the synthesis: pre-shapes, object poses; 10-30 trials a type)")
    ax.set_ylabel("types held (of 33; power: of 15)", fontsize=9)
    ax.grid(alpha=0.3)
    ax.set_xticks(sorted({r["seed"] for rs in runs.values() for r in rs}))
    ax.set_ylim(-0.5, 33.5)
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=3)   # below: clear of the points
    ax.set_title("Grasps held in physics across seeds", fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=120, bbox_inches="tight")   # the legend below the axes whole
    print(f"wrote {out} and {out.with_suffix('.json')}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
