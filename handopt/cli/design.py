"""Design commands beside the studies: ``refine`` (gradient refinement through the soft AI),
``surrogate`` (soft against hard AI), ``coupling`` (coupling fit to human postures)."""
from __future__ import annotations

from pathlib import Path

import yaml

from handopt.cli._args import STORAGE_HELP, CLIError, manifold, study_storage
from handopt.cli._output import emit
from handopt.lazy import lazy

coupling = lazy("handopt.design.coupling")
evaluate = lazy("handopt.measures.evaluate")
pd = lazy("pandas")
refine = lazy("handopt.study.refine")
study_export = lazy("handopt.study.export")
studylib = lazy("handopt.study")


def cmd_refine(args):
    """Refine study designs along the soft AI's gradient; improved designs become new trials."""
    cfg = studylib.load_config(args.config)
    name = args.study or cfg.name
    studylib.load_study(name, study_storage(args))         # a clear error when the study does not exist
    study = studylib.open_study(cfg, study_storage(args), name)  # ... and when it was made by another config
    kinds = tuple(k.strip() for k in args.kinds.split(",")) if args.kinds else refine.ALL_KINDS
    try:
        rows = refine.refine_trials(study, cfg, manifold(args), args.trials, add=not args.no_add, steps=args.steps,
                                    lr=args.lr, temperature=args.temperature, soft_samples=args.soft_samples,
                                    check_every=args.check_every, kinds=kinds,
                                    **({"objective": args.objective} if args.objective else {}),
                                    **({"gate_band": args.gate_band} if args.gate_band is not None else {}))
    except refine.RefineError as e:
        raise CLIError(str(e)) from None
    df = pd.DataFrame(rows)
    if args.output:
        Path(args.output).parent.mkdir(parents=True, exist_ok=True)
        df.to_csv(args.output, index=False)
    if args.plot and rows:
        Path(args.plot).parent.mkdir(parents=True, exist_ok=True)
        what = {"ai_faithful": "faithful AI", "ai_capability": "capability AI (estimate's targets)",
                "capability_auc": "capability AUC (estimate's targets)"}.get(rows[0].get("objective"), "AI")
        refine.plot_refinements(rows, args.plot, title=f"refinement of study {name} ({args.trials})",
                                ylabel=f"hard {what} [%] (study sampling)")

    def text():
        yield df.drop(columns=["history"], errors="ignore").to_string(index=False, float_format=lambda v: f"{v:.3f}")
        up = int(df["improved"].sum()) if len(df) else 0
        yield f"{up} of {len(df)} designs improved" + ("" if args.no_add else "; improved designs added to the "
                                                       f"study {name!r} (user attribute refined_from)")
    emit(args, lambda: df.to_json(orient="records"), text)


def cmd_surrogate(args):
    """Soft against hard AI over random designs of a study's space: Spearman rho and a scatter plot."""
    cfg = studylib.load_config(args.config)
    fm = manifold(args)
    df, rho = refine.soft_hard_table(cfg.space(), fm, n_designs=args.designs, n_samples=args.samples,
                                     temperatures=tuple(args.temperatures), seed=args.seed,
                                     population=args.population)
    out = Path(args.output)
    out.parent.mkdir(parents=True, exist_ok=True)
    refine.plot_soft_hard(df, rho, out, title=f"{cfg.name}: {len(df)} random designs"
                          f"{' near the template' if args.population == 'template' else ''}, {args.samples} "
                          "samples each")
    df.to_csv(out.with_suffix(".csv"), index=False)
    rho_f = df.attrs.get("rho_faithful", {})

    def data():
        return {"spearman": {f"{t:g}": r for t, r in rho.items()},
                "spearman_faithful": {f"{t:g}": r for t, r in rho_f.items()},
                "spearman_faithful_nonzero": {f"{t:g}": r for t, r in df.attrs.get("rho_faithful_nonzero", {}).items()},
                "n_faithful_zero": df.attrs.get("n_faithful_zero"),
                "n_faithful_zero_soft": {f"{t:g}": n for t, n in df.attrs.get("n_faithful_zero_soft", {}).items()},
                "population": args.population, "n_designs": len(df)}

    def text():
        for t, r in rho.items():
            yield (f"temperature {t:g}: Spearman rho (soft vs hard AI) = {r:.4f}; "
                   f"faithful AI: {rho_f.get(t, float('nan')):.4f} (over the "
                   f"{len(df) - df.attrs.get('n_faithful_zero', 0)} designs with faithful AI > 0: "
                   f"{df.attrs.get('rho_faithful_nonzero', {}).get(t, float('nan')):.4f}; of the "
                   f"{df.attrs.get('n_faithful_zero', 0)} at 0, {df.attrs.get('n_faithful_zero_soft', {}).get(t, 0)} "
                   f"are exactly 0 in the soft one too)")
        yield f"wrote {out} and {out.with_suffix('.csv')}"
    emit(args, data, text)


def cmd_coupling(args):
    """Fit coupling ratios and start angles of a design structure to human postures; score, enqueue, write."""
    cfg = studylib.load_config(args.config)
    space = cfg.space()
    if args.trial is not None:
        parent = study_export.select_trial(studylib.load_study(args.study or cfg.name, study_storage(args)),
                                           args.trial)
        values, origin = dict(parent.params), f"trial {parent.number}"
    else:
        values, origin = space.template(args.actuators), f"template with {args.actuators} actuators"
    Q, _ = coupling.human_postures(args.dataset)
    fit = coupling.fit_coupling(space, values, Q)
    res = {"structure": origin, "postures": int(len(Q)), "iterations": fit.iterations, "rms_deg": round(fit.rms_deg, 3),
           "values": {k: fit.values[k] for k in fit.values if k.endswith(("_ratio", "_start_deg", "_sign"))}}
    if not args.no_score:
        fm = manifold(args)
        sampling = cfg.sampling.sampling()
        n = cfg.sampling.n if cfg.sampling.scheme == "random" else None
        for key, v in (("ai_fitted", fit.values), ("ai_given", values),
                       ("ai_equal_ratios", coupling.equal_ratios(space, values))):
            res[key] = evaluate.score_spec(space.build(v, sampling).spec, fm, seed=cfg.seed, n_samples=n).ai
    if args.enqueue:
        study = studylib.open_study(cfg, study_storage(args), args.study)
        sampled = {p.name for p in space.sampled}
        study.enqueue_trial({k: v for k, v in fit.values.items() if k in sampled},
                            user_attrs={"seed_design": "coupling-fit", "coupling_rms_deg": fit.rms_deg})
        res["enqueued_in"] = study.study_name
    if args.output:
        Path(args.output).parent.mkdir(parents=True, exist_ok=True)
        Path(args.output).write_text(yaml.safe_dump(res, sort_keys=False))

    def text():
        yield (f"coupling fit of the {origin} to {res['postures']} human postures: RMS joint error "
               f"{fit.rms_deg:.2f} deg after {fit.iterations} alternations")
        if "ai_fitted" in res:
            yield (f"AI: fitted {res['ai_fitted']:.3f} %, as given {res['ai_given']:.3f} %, equal ratios "
                   f"{res['ai_equal_ratios']:.3f} %")
        for j in fit.joints:
            yield f"  {j:10s} ratio {fit.values[j + '_ratio']:.3f}  start {fit.values[j + '_start_deg']:7.2f} deg"
        if args.enqueue:
            yield f"enqueued in study {res['enqueued_in']!r}: the next `handopt study run` evaluates it first"
    emit(args, res, text)


def _add_refine_parser(sub):
    r = sub.add_parser("refine", help="gradient refinement of study designs through the soft AI "
                                      "(continuous parameters; improved designs become new trials)")
    r.add_argument("config", help="the study's YAML config")
    r.add_argument("--study", help="study name (default: the config's name)")
    r.add_argument("--storage", help=STORAGE_HELP)
    r.add_argument("--trials", default="pareto", help="'pareto' (the AI / actuators front), 'best', or numbers 3,17")
    r.add_argument("--steps", type=int, default=40, help="gradient steps per design")
    r.add_argument("--lr", type=float, default=0.03, help="Adam step, as a fraction of each parameter's range")
    r.add_argument("--temperature", type=float, default=0.25, help="soft AI temperature in cell widths")
    r.add_argument("--objective", choices=["ai", "ai_faithful", "ai_capability", "capability_auc"],
                   help="what to climb and keep: the paper's AI, the faithful AI, the capability AI or the "
                        "capability AUC (soft capability at the converged nearest poses; the full test set "
                        "decides what is kept) (default: the study's first objective)")
    r.add_argument("--gate-band", type=float, default=None,
                   help="faithful objective: the soft gate's half-width as a fraction of the threshold "
                        "(default: refinement's wider band; handopt.study.refine.REFINE_GATE_BAND)")
    r.add_argument("--soft-samples", type=int, default=4000,
                   help="actuator samples in the soft AI (a subset of the study's samples)")
    r.add_argument("--check-every", type=int, default=5, help="hard AI check every N steps (the best is kept)")
    r.add_argument("--kinds", help="comma list of parameter kinds: lengths, axes, base, coupling, shape (default: all)")
    r.add_argument("--no-add", action="store_true", help="report only; do not add refined designs to the study")
    r.add_argument("-o", "--output", help="CSV of the per-design results")
    r.add_argument("--plot", help="PNG: hard AI against step for each refined design")
    r.add_argument("--manifold")
    r.add_argument("--json", action="store_true")
    r.set_defaults(func=cmd_refine, flags={"which": "--trials"})


def _add_surrogate_parser(sub):
    su = sub.add_parser("surrogate", help="soft vs hard AI over random designs of a study's space (Spearman rho, "
                                          "scatter plot)")
    su.add_argument("config", help="study YAML: its design space")
    su.add_argument("--designs", type=int, default=60)
    su.add_argument("--samples", type=int, default=20000, help="random actuator samples per design")
    su.add_argument("--temperatures", type=float, nargs="+", default=[0.1, 0.25, 0.5],
                    help="soft AI temperatures in cell widths")
    su.add_argument("--seed", type=int, default=0, help="seed of the random designs and their samples")
    su.add_argument("--population", choices=["uniform", "template"], default="uniform",
                    help="uniform over the space, or between the human-like template and a uniform design")
    su.add_argument("-o", "--output", default="results/soft_vs_hard.png", help="PNG (the CSV goes next to it)")
    su.add_argument("--manifold")
    su.add_argument("--json", action="store_true")
    su.set_defaults(func=cmd_surrogate)


def _add_coupling_parser(sub):
    c = sub.add_parser("coupling", help="fit coupling ratios and start angles of a design structure to human "
                                        "postures (alternating convex solves); optionally enqueue it in a study")
    c.add_argument("config", help="study YAML: its design space gives the bounds")
    c.add_argument("--actuators", type=int, default=2, help="structure: the human-like template with K actuators")
    c.add_argument("--trial", help="structure: this trial of the study ('best' or a number) instead of the template")
    c.add_argument("--study", help="study name (default: the config's name)")
    c.add_argument("--storage", help=STORAGE_HELP)
    c.add_argument("--dataset", help="human postures: a user dataset with q_<joint> columns in degrees "
                                     "(default: the flat hand and the 33 GRASP final postures)")
    c.add_argument("--enqueue", action="store_true", help="enqueue the fitted design as the study's next trial")
    c.add_argument("--no-score", action="store_true", help="skip the AI of fitted / given / equal-ratio couplings")
    c.add_argument("-o", "--output", help="YAML file of the fitted values and scores")
    c.add_argument("--manifold")
    c.add_argument("--json", action="store_true")
    c.set_defaults(func=cmd_coupling)


def register(sub) -> None:
    """The ``refine``, ``surrogate`` and ``coupling`` commands."""
    _add_refine_parser(sub)
    _add_surrogate_parser(sub)
    _add_coupling_parser(sub)


__all__ = ["register", "cmd_refine", "cmd_surrogate", "cmd_coupling"]
