"""``handopt study``: run studies, their Pareto fronts, trial tables, parameter importance, journal
repair; ``export-urdf`` (also ``handopt study export-urdf``): a trial's design as URDF."""
from __future__ import annotations

import sys
import time
from pathlib import Path

from handopt.cli._args import STORAGE_HELP, CLIError, manifold, study_storage
from handopt.cli._output import emit
from handopt.lazy import lazy

importance = lazy("handopt.study.importance")
journal = lazy("handopt.study.journal")
objectives = lazy("handopt.study.objectives")
pd = lazy("pandas")
reference = lazy("handopt.hands.reference")
results = lazy("handopt.study.results")
study_export = lazy("handopt.study.export")
study_plots = lazy("handopt.reports.study_plots")   # plot_pareto (its home; no longer from handopt.study)
studylib = lazy("handopt.study")


def cmd_study_run(args):
    """Run or top up a study from its YAML config; its front and what this run did."""
    cfg = studylib.load_config(args.config)
    t0 = time.perf_counter()
    c0 = time.process_time()
    asked = args.study or cfg.name
    study = studylib.run_study(cfg, n_trials=args.n_trials, storage=study_storage(args), study_name=args.study,
                               workers=args.workers, manifold=manifold(args), threads=args.threads,
                               allow_new_manifold=args.allow_new_manifold)
    if study.study_name != asked:
        print(f"study {asked!r} was scored on another manifold; this run uses the new study {study.study_name!r}",
              file=sys.stderr)
    wall = time.perf_counter() - t0
    trials = studylib.completed(study)
    n_fail = sum(t.state.name == "FAIL" and "fail_reason" in t.user_attrs for t in study.get_trials(deepcopy=False))
    front = [{"number": t.number, "ai": round(t.user_attrs["ai"], 4), "ai_faithful": t.user_attrs.get("ai_faithful"),
              "n_actuators": t.user_attrs["n_actuators"],
              "n_joints": t.user_attrs["n_joints"]}
             for t in studylib.front_ai_actuators(trials, studylib.ai_key(study))]
    # other processes' trials: finished and running read at once, within the budget (a trial asked
    # beyond it, failed by its owner an instant later, is not one of them)
    finished, running = studylib.finished_and_running(study, args.n_trials if args.n_trials is not None
                                                      else cfg.n_trials)
    res = {"study": study.study_name, "storage": study_storage(args), "finished": finished,
           "running": running, "complete": len(trials), "failed": n_fail, "seconds": round(wall, 1),
           "cpu_seconds_main": round(time.process_time() - c0, 1), "front": front}

    def text():
        still = f", {running} still running elsewhere" if running else ""
        yield (f"study {res['study']} ({res['storage']}): {res['finished']} finished trials{still}, "
               f"{res['complete']} designs, {n_fail} invalid; this run {wall:.1f} s")
        for f in front:
            yield (f"  front: {f['n_actuators']} actuators, {f['n_joints']} joints, AI {f['ai']:.3f} %  "
                   f"(trial {f['number']})")
    emit(args, res, text)


def cmd_study_pareto(args):
    """Pareto fronts of studies side by side with the reference hands: PNG and CSV."""
    studies = [studylib.load_study(n, study_storage(args)) for n in args.names]
    fm = manifold(args)
    physics = getattr(args, "physics", False)
    # grasps reached, capability AI, grasps held (seed 0) of the front designs, recorded with each study
    # (every study: no short cut)
    for asked, record in ((args.grasps, results.record_front_grasps),
                          (args.capability, results.record_front_capability), (physics, results.record_front_held)):
        if asked and sum([record(s, fm) for s in studies]):   # recorded: read the studies again
            studies = [studylib.load_study(n, study_storage(args)) for n in args.names]
    refs = [] if args.no_refs else studylib.reference_points(fm, n_samples=args.ref_samples, seed=args.ref_seed,
                                                             held=physics)
    if args.capability:
        for r in refs:
            r["ai_capability"] = objectives.capability_scores(reference.get_hand(r["hand"]), fm)["ai_capability"]
    if args.grasps:
        for r in refs:
            if r["hand"] != "human":
                r["grasps_reached"] = objectives.reach_scores(reference.get_hand(r["hand"]), fm)["grasps_reached"]
    levels = None if args.no_refs else objectives.human_levels(fm, n_samples=args.ref_samples, seed=args.ref_seed)
    out = study_plots.plot_pareto(studies, args.output, refs, title=f"manifold {fm.content_hash[:12]}",
                                  sample_note=f"{args.ref_samples} random samples, seed {args.ref_seed}",
                                  levels=levels)
    table = studylib.front_summary(studies, refs, fm, n_samples=args.ref_samples, seed=args.ref_seed,
                                   rescore=not args.no_refs, grasps=args.grasps)
    csv = Path(args.output).with_suffix(".csv")
    table.to_csv(csv, index=False)
    emit(args, text=lambda: [f"wrote {out} and {csv}", table.drop(columns=["joints_per_digit"], errors="ignore")
                             .to_string(index=False, float_format=lambda v: f"{v:.3f}")])


def cmd_study_importance(args):
    """What drives AI: parameter importance, gradient sensitivities, 1-D sweeps (CSV, JSON, figures)."""
    study = studylib.load_study(args.name, study_storage(args))
    try:
        res = importance.analyse(study, manifold(args), args.output, evaluators=args.evaluators, seed=args.seed,
                                 top=args.top, points=args.points, n_samples=args.samples,
                                 gradients=not args.no_gradients)
    except importance.ImportanceError as e:
        raise CLIError(str(e)) from None
    sm = res["summary"]

    def text():
        for key, order in sm["ranking"].items():
            yield f"{key}: " + ", ".join(order[:8]) + (" ..." if len(order) > 8 else "")
        for p, v in sm["sweep_spread"].items():
            tag = " (least important continuous parameter)" if p == sm["bottom"] else ""
            yield f"sweep {p}: AI spread {v:.3f} points{tag}"
        if sm.get("gradient_ranking"):
            yield "largest soft-AI sensitivities at the front: " + ", ".join(sm["gradient_ranking"][:8])
        yield f"wrote {args.output}/{sm['study']}_*.csv, .json, .png"
    emit(args, sm, text)


def cmd_study_table(args):
    """The trials of studies as CSV (a file, or stdout)."""
    df = pd.concat([studylib.trials_table(studylib.load_study(n, study_storage(args))) for n in args.names],
                   ignore_index=True)
    if args.output:
        Path(args.output).parent.mkdir(parents=True, exist_ok=True)
        df.to_csv(args.output, index=False)
        emit(args, text=f"wrote {args.output}: {len(df)} trials")
    else:
        emit(args, text=lambda: df.to_csv(index=False).removesuffix("\n"))


def cmd_export_urdf(args):
    """A study trial's design as URDF and actuation YAML, with the command that re-scores it."""
    study = studylib.load_study(args.study, study_storage(args))
    trial = study_export.select_trial(study, args.trial, args.max_actuators)
    res = study_export.export_trial(study, trial, args.output)
    emit(args, res, lambda: f"wrote {res['urdf']} and {res['actuation']}: trial {res['trial']}, "
                            f"{res['n_actuators']} actuators, {res['n_joints']} joints, AI {res['ai']:.3f} %\n"
                            f"re-score: {res['score_command']}")


def cmd_study_repair(args):
    """Recover every intact record of a damaged journal file into a new journal at its path."""
    url = study_storage(args)
    path = url.removeprefix("journal://")
    if not (url.startswith("journal://") or url.endswith((".log", ".journal"))):
        raise CLIError(f"--storage: study repair reads journal files (FILE.journal, journal:///FILE), got {url!r}")
    res = journal.repair_journal(path)

    def text():
        lost = len(res["torn_lines"]) + len(res["damaged_lines"]) - len(res["stand_ins"])
        yield (f"recovered {res['records']} records of {res['lines']} lines into {res['storage']} (the original is "
               f"{res['backup']}); dropped {lost}: torn lines {res['torn_lines'] or 'none'}, damaged lines "
               f"{res['damaged_lines'] or 'none'}" + (f" (trial or study creations stood in for: {res['stand_ins']})"
                                                      if res["stand_ins"] else ""))
        for name, n in res["studies"].items():
            yield f"  study {name}: {n} trials"
    emit(args, res, text)


def _add_export_args(e):
    e.add_argument("--study", required=True, help="study name")
    e.add_argument("--trial", default="best", help="'best' (highest AI) or a trial number")
    e.add_argument("--max-actuators", type=int, help="with --trial best: among designs with at most K actuators")
    e.add_argument("-o", "--output", required=True, help="URDF file (the actuation YAML goes next to it)")
    e.add_argument("--storage", help=STORAGE_HELP)
    e.add_argument("--json", action="store_true")
    e.set_defaults(func=cmd_export_urdf)


def register(sub) -> None:
    """The ``study`` command and its actions, and ``export-urdf``."""
    st = sub.add_parser("study", help="design studies: run, Pareto fronts, trial tables, URDF export")
    ssub = st.add_subparsers(dest="action", required=True)
    r = ssub.add_parser("run", help="run or top up a study from its YAML config")
    r.add_argument("config", help="study YAML (studies/NAME.yaml)")
    r.add_argument("--n-trials", type=int, help="the study's total number of trials (default: the config's)")
    r.add_argument("--workers", type=int, default=1, help="worker processes (>1: not reproducible)")
    r.add_argument("--threads", type=int, default=1,
                   help="torch threads per worker (default 1: on a busy 2-core machine two threads per process "
                        "made a 20 000-sample trial 4-8x slower; try 2 with one worker on an idle machine)")
    r.add_argument("--storage", help=STORAGE_HELP)
    r.add_argument("--study", help="study name (default: the config's name)")
    r.add_argument("--manifold", help="manifold .npz every trial is scored on (default: the packaged one); "
                                      "a study keeps the manifold it was started with")
    r.add_argument("--allow-new-manifold", action="store_true",
                   help="when the study was scored on another manifold, run the study NAME-m<hash12> instead "
                        "of refusing")
    r.add_argument("--json", action="store_true")
    r.set_defaults(func=cmd_study_run)
    pa = ssub.add_parser("pareto", help="Pareto fronts of studies side by side, with the reference hands "
                                        "(PNG, and the fronts as CSV next to it)")
    pa.add_argument("names", nargs="+", metavar="STUDY")
    pa.add_argument("-o", "--output", default="results/pareto.png")
    pa.add_argument("--storage", help=STORAGE_HELP)
    pa.add_argument("--no-refs", action="store_true", help="leave out the reference hands")
    pa.add_argument("--ref-samples", type=int, default=20000, help="random actuator samples per reference hand")
    pa.add_argument("--ref-seed", type=int, default=0)
    pa.add_argument("--grasps", action="store_true",
                    help="grasps reached of every front design (recorded on its trial) and of the reference hands: "
                         "plot labels and CSV")
    pa.add_argument("--capability", action="store_true",
                    help="capability AI of every front design (recorded with the study) and of the reference hands: "
                         "plot marks and CSV column")
    pa.add_argument("--physics", action="store_true",
                    help="grasps held in physics (MuJoCo grasp test, one to five minutes a hand) of every front design "
                         "(recorded with the study, unless recorded on the trial: objective or record_held) and of "
                         "the reference hands")
    pa.add_argument("--manifold")
    pa.set_defaults(func=cmd_study_pareto)
    t = ssub.add_parser("table", help="the trials of studies as CSV")
    t.add_argument("names", nargs="+", metavar="STUDY")
    t.add_argument("-o", "--output", help="CSV file (default: stdout)")
    t.add_argument("--storage", help=STORAGE_HELP)
    t.set_defaults(func=cmd_study_table)
    im = ssub.add_parser("importance", help="what drives AI: parameter importance (fANOVA, PED-ANOVA), gradient "
                                            "sensitivities at the front designs, 1-D sweeps around the best design")
    im.add_argument("name", metavar="STUDY")
    im.add_argument("--storage", help=STORAGE_HELP)
    im.add_argument("-o", "--output", default="results/importance", help="folder for the CSV, JSON and figures")
    im.add_argument("--seed", type=int, default=0, help="evaluator seed (same seed, same ranking)")
    im.add_argument("--evaluators", nargs="+", default=["fanova", "ped_anova"],
                    choices=["fanova", "ped_anova", "mean_decrease_impurity"])
    im.add_argument("--top", type=int, default=3, help="parameters swept (plus the least important one)")
    im.add_argument("--points", type=int, default=9, help="sweep points per continuous parameter")
    im.add_argument("--samples", type=int, help="random actuator samples per sweep point (default: the study's)")
    im.add_argument("--no-gradients", action="store_true", help="skip the soft-AI sensitivities")
    im.add_argument("--manifold")
    im.add_argument("--json", action="store_true")
    im.set_defaults(func=cmd_study_importance)
    rp = ssub.add_parser("repair", help="recover every intact record of a damaged journal file into a new "
                                        "journal at the same path (the original kept as FILE.bak)")
    rp.add_argument("--storage", help="the journal file (FILE.journal or journal:///FILE; default: "
                                      "results/studies.journal); stop every run on it first")
    rp.add_argument("--json", action="store_true")
    rp.set_defaults(func=cmd_study_repair)
    _add_export_args(ssub.add_parser("export-urdf", help="a trial's design as URDF + actuation YAML"))
    _add_export_args(sub.add_parser("export-urdf", help="a study trial's design as URDF + actuation YAML"))


__all__ = ["register", "cmd_study_run", "cmd_study_pareto", "cmd_study_importance", "cmd_study_table",
           "cmd_export_urdf", "cmd_study_repair"]
