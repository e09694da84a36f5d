"""``handopt manifold``: build, sweep, compare or show the frozen human manifold."""
from __future__ import annotations

import json
import sys
from pathlib import Path

from handopt.cli._args import CLIError, labels, manifold, progress
from handopt.cli._output import emit, warn
from handopt.cli.dataset import generate_dataset
from handopt.lazy import lazy

compare = lazy("handopt.reports.manifold_compare")     # planned home: handopt.reports.manifold_compare
dataset = lazy("handopt.human.dataset")
frozen = lazy("handopt.manifold.frozen")
plots = lazy("handopt.reports.plots")
sweep = lazy("handopt.manifold.sweep")

BUILD_OUT = "results/human_manifold.npz"   # `manifold build` default: under the current directory


def _dataset_for(args):
    """``--dataset`` (own data, ``--clip`` reported on stderr), else the generated dataset."""
    if getattr(args, "dataset", None):
        df = dataset.load_user_dataset(args.dataset, clip=getattr(args, "clip", False))
        if getattr(args, "clip", False):
            print(dataset.format_clip_report(df.attrs["clipped"]), file=sys.stderr)
        return df
    if getattr(args, "clip", False):
        raise CLIError("--clip: only with --dataset (the generated dataset is inside the joint ranges)")
    return generate_dataset(args.seed)


def _split_config(args) -> dict:
    """The split and grid flags of ``manifold build`` / ``sweep`` as ManifoldConfig fields."""
    kw = {}
    if args.test_subjects and args.test_trials:
        raise CLIError("--test-subjects and --test-trials: give one split, by subjects or by trials")
    if args.test_subjects:
        kw["test_subjects"] = labels(args.test_subjects, "--test-subjects")
    if args.test_trials:
        kw["test_trials"] = labels(args.test_trials, "--test-trials")
    if args.cell_size is not None:
        kw["cell_size"] = tuple(args.cell_size)
    if getattr(args, "dataset", None):
        kw["dataset_seed"] = None
    return kw


def _centres(text: str):
    """``--bc-centres`` value: a positive integer, or ``all`` (every training pose, the paper's eq. 4)."""
    if str(text).lower() == "all":
        return None
    try:
        m = int(text)
    except ValueError:
        m = 0
    if m < 1:
        raise CLIError(f"--bc-centres: expected a positive integer or 'all', got {text!r}")
    return m


def _fit_poses_config(args) -> dict:
    """``--max-fit-poses`` as a ManifoldConfig field: {} (the default), None for 'all', or the count."""
    text = getattr(args, "max_fit_poses", None)
    if text is None:
        return {}
    if str(text).lower() == "all":
        return {"max_fit_poses": None}
    try:
        return {"max_fit_poses": int(text)}
    except ValueError:
        raise CLIError(f"--max-fit-poses: expected a positive integer or 'all', got {text!r}") from None


def cmd_manifold_build(args):
    """Fit the frozen manifold (GP-LVM, back constraint, grid) and write its artifact."""
    out = Path(args.out or BUILD_OUT)   # a user path by default, never the packaged artifact
    if out.resolve() == frozen.DEFAULT_PATH.resolve() and not args.replace_packaged:
        raise CLIError(f"--out: {out} is the packaged manifold; add --replace-packaged to overwrite it")
    kw = {} if args.gamma is None else {"gamma_bc": args.gamma}
    if args.bc_centres is not None:
        kw["n_bc_centres"] = _centres(args.bc_centres)
    cfg = frozen.ManifoldConfig(method=args.method, n_inducing=args.inducing, max_iter=args.max_iter,
                                **{"dataset_seed": args.seed, **kw, **_split_config(args), **_fit_poses_config(args)})
    df = _dataset_for(args)
    fm, rep = frozen.fit_manifold(cfg, df, progress=progress)
    out.parent.mkdir(parents=True, exist_ok=True)
    h = fm.save(out)
    rep = {k: (list(v) if isinstance(v, tuple) else v) for k, v in rep.items()}
    rep.update({"path": str(out), "content_hash": h})
    emit(args, rep, json.dumps(rep, indent=2))
    warn(rep["warnings"])


def cmd_manifold_sweep(args):
    """Fit a manifold per back-constraint width (and centre count); table, figure and the selected width."""
    gammas = args.gammas or sweep.DEFAULT_GAMMAS
    centres = [_centres(c) for c in args.bc_centres] if args.bc_centres else [frozen.ManifoldConfig().n_bc_centres]
    base = frozen.ManifoldConfig(method=args.method, n_inducing=args.inducing, max_iter=args.max_iter,
                                 n_bc_centres=centres[0], **{"dataset_seed": args.seed, **_split_config(args),
                                                             **_fit_poses_config(args)})
    extra = [{"gamma_bc": g, "n_bc_centres": m} for m in centres[1:] for g in gammas]
    df = _dataset_for(args)
    table = sweep.sweep(df, base, gammas, extra=extra, progress=progress, fit_progress=progress)
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    table.to_csv(out, index=False)
    sweep.plot_sweep(table, out.with_suffix(".png"))
    # the resolution rule: one cell per distinct posture of a subject (grasp types x samples per trial)
    n_samples = int(df.groupby(["grasp", "subject", "trial"]).size().median())
    best = sweep.select(table, min_cells=int(df.grasp.nunique()) * n_samples)
    emit(args, text=[table.to_string(index=False, float_format=lambda v: f"{v:.4g}"),
                     f"selected gamma_bc={best.gamma_bc} (test AI {best.ai_test:.1f} %, random max "
                     f"{best.random_max:.2f} %)"])


def cmd_manifold_compare(args):
    """Scores of one hand set on two manifolds, rank agreement, cross reconstruction."""
    fa = frozen.FrozenManifold.load(args.a)
    fb = frozen.FrozenManifold.load(args.b or frozen.DEFAULT_PATH)
    specs = compare.hand_specs(args.hands)
    with progress(len(specs), "hands") as bar:
        res = compare.compare(fa, fb, specs, n_samples=args.samples, seed=args.seed, progress=bar.update,
                              capability=args.capability)
    if args.output:
        res["figure"] = str(compare.plot_compare(res, args.output))
    if args.json_out:
        Path(args.json_out).parent.mkdir(parents=True, exist_ok=True)
        Path(args.json_out).write_text(json.dumps(res, indent=2))
    emit(args, res, lambda: [compare.format_compare(res)] + ([f"wrote {args.output}"] if args.output else []))


def cmd_manifold_show(args):
    """The manifold's latent space as a figure."""
    fm = manifold(args)
    plots.plot_latent(fm, args.output)
    emit(args, text=f"wrote {args.output}")


FIT_HELP = {
    "build": "fit the frozen human manifold (back-constrained GP-LVM, grid, confidence) and write its .npz artifact",
    "sweep": "the model selection: fit a manifold per back-constraint width (and centre count), write the table "
             "and figure, print the selected width",
}


def _add_fit_parser(msub, name: str, fn) -> None:
    a = msub.add_parser(name, help=FIT_HELP[name])
    a.add_argument("--dataset", help="own human data (CSV/NPZ, format in handopt.human.dataset)")
    a.add_argument("--seed", type=int, default=2013, help="dataset seed")
    a.add_argument("--method", choices=["exact", "sparse"], default="sparse",
                   help="GP likelihood: exact, or sparse (variational bound with inducing points)")
    a.add_argument("--inducing", type=int, default=200, help="inducing points of the sparse GP")
    a.add_argument("--max-iter", type=int, default=200,
                   help="maximum L-BFGS iterations of the fit (0: keep the PCA start)")
    a.add_argument("--clip", action="store_true",
                   help="with --dataset: clip joint angles outside the model's ranges (deg) and report the "
                        "counts per joint (default: refuse them, all listed)")
    a.add_argument("--test-subjects", metavar="S[,S...]",
                   help="test set: these subjects (integer labels), the others train; the grid is sized by "
                        "between-subject distances of the same grasp (for one recording per subject and grasp)")
    a.add_argument("--test-trials", metavar="T[,T...]",
                   help="test set: these trials (default 1, the paper), every other trial trains")
    a.add_argument("--cell-size", type=float, nargs=2, metavar=("DX", "DY"),
                   help="grid cell widths in latent units (default: from the final postures, see --test-subjects)")
    a.add_argument("--max-fit-poses", default=None, metavar="N|all",
                   help="fit the GP-LVM on at most N training poses (default 5000): above it a stratified "
                        "subsample (every final posture, every trial's share spread over its samples; seeded) "
                        "is fitted and every training pose projected; 'all' fits every pose")
    a.set_defaults(func=fn)
    if name == "build":
        a.add_argument("--gamma", type=float, default=None,
                       help="back-constraint inverse width (unitless: of the kernel on encoded poses, "
                            "which are scale-free)")
        a.add_argument("--out", help=f"artifact path (.npz; default: {BUILD_OUT} under the current directory; "
                                     "the packaged manifold only with --replace-packaged)")
        a.add_argument("--replace-packaged", action="store_true",
                       help="allow --out to be the packaged manifold (handopt/data/human_manifold.npz)")
        a.add_argument("--bc-centres", default=None, metavar="M|all",
                       help="back constraint on M centres (training poses nearest to k-means centroids; "
                            "default 300, the selected model) or 'all' training poses (the paper's eq. 4)")
    else:
        a.add_argument("--gammas", type=float, nargs="+", metavar="GAMMA",
                       help="back-constraint inverse widths to try (unitless; default: 20 values from 0.25 to 16, "
                            "evenly spaced on a log scale)")
        a.add_argument("--bc-centres", nargs="+", default=None, metavar="M|all",
                       help="back-constraint centre counts to try at every gamma (default: 300)")
        a.add_argument("--out", default="results/manifold_sweep.csv",
                       help="sweep table (CSV); the figure is written beside it with the suffix .png")


def register(sub) -> None:
    """The ``manifold`` command and its actions."""
    m = sub.add_parser("manifold", help="build, sweep or show the frozen human manifold")
    msub = m.add_subparsers(dest="action", required=True)
    _add_fit_parser(msub, "build", cmd_manifold_build)
    _add_fit_parser(msub, "sweep", cmd_manifold_sweep)
    c = msub.add_parser("compare", help="how far two manifolds agree: a hand set's AIs on both, Kendall tau and "
                                        "Spearman rho of the rankings, each one reconstructing the other's human "
                                        "test poses")
    c.add_argument("a", metavar="A", help="manifold artifact (.npz)")
    c.add_argument("b", metavar="B", nargs="?", help="manifold artifact (default: the packaged one)")
    c.add_argument("--hands", nargs="+", metavar="NAME",
                   help="reference hands to score (default: every reference hand, each at its own hand length in mm)")
    c.add_argument("--samples", type=int, help="uniform random actuator samples per hand (default: the hand's scheme)")
    c.add_argument("--seed", type=int, default=0, help="actuator-sampling seed (the same on both manifolds)")
    c.add_argument("--capability", action="store_true",
                   help="also each hand's capability AI and capability AUC on both, and their rank agreement "
                        "(2-4 s a hand and manifold)")
    c.add_argument("-o", "--output", help="figure (PNG): AI on A against AI on B, cross reconstruction")
    c.add_argument("--json-out", help="write the JSON report to this file")
    c.add_argument("--json", action="store_true", help="print the JSON report")
    c.set_defaults(func=cmd_manifold_compare)
    s = msub.add_parser("show", help="draw the manifold's latent space as a figure: confidence map, mean grasp "
                                     "trajectories, projected test set")
    s.add_argument("-o", "--output", default="results/latent_space.png", help="figure path (PNG)")
    s.add_argument("--manifold", help="manifold artifact (.npz; default: $HANDOPT_MANIFOLD, else the packaged one)")
    s.set_defaults(func=cmd_manifold_show)


__all__ = ["register", "BUILD_OUT", "cmd_manifold_build", "cmd_manifold_sweep", "cmd_manifold_compare",
           "cmd_manifold_show"]
