"""``handopt dataset``: generate the human reference dataset, report its realism, import a raw table."""
from __future__ import annotations

import sys
from pathlib import Path

from handopt.cli._args import CLIError, progress
from handopt.cli._output import emit
from handopt.errors import HandoptError
from handopt.human.presets import PRESETS
from handopt.lazy import lazy

dataset = lazy("handopt.human.dataset")
grasps = lazy("handopt.human.grasps")
importer = lazy("handopt.human.importer")
realism = lazy("handopt.human.realism")

RESULTS = Path("results")
N_SUBJECTS = 5   # subjects of the generated dataset


def generate_dataset(seed: int):
    """The generated human dataset of ``seed``, with a progress bar."""
    with progress(len(grasps.GRASPS) * N_SUBJECTS, "human dataset") as bar:
        return dataset.generate(seed=seed, progress=bar.update)


def cmd_dataset(args):
    """Generate the human reference dataset (``check`` and ``import`` go to their handlers)."""
    if args.which == "check":
        return cmd_dataset_check(args)
    if args.which == "import":
        return cmd_dataset_import(args)
    if args.raw or args.mapping or args.preset:
        raise CLIError("RAW, --mapping and --preset: only for `handopt dataset import`")
    if args.dataset:
        raise CLIError("--dataset: only for `handopt dataset check`")
    df = generate_dataset(args.seed)
    try:
        out = dataset.save(df, args.out or "results/human_dataset.npz")
    except HandoptError:
        raise
    except ValueError as e:  # e.g. an --out name that is neither .csv nor .npz
        raise CLIError(str(e)) from None
    n_train = int((df.trial == 2).sum())
    n_test = int((df.trial == 1).sum())
    emit(args, text=f"wrote {out}: {len(df)} rows x {df.shape[1]} columns; training (trial 2) {n_train} x 60, "
                    f"test (trial 1) {n_test} x 60; {df.grasp.nunique()} grasps, {df.subject.nunique()} subjects")


def cmd_dataset_import(args):
    """A raw glove / motion-capture table, or a public dataset's file -> the dataset format, through a
    mapping file or a shipped preset."""
    if not args.raw or not args.out or bool(args.mapping) == bool(args.preset):
        raise CLIError("dataset import: give RAW (the table or dataset file), one of --mapping MAP.yaml or "
                       f"--preset {{{','.join(PRESETS)}}}, and -o DATASET (.csv or .npz)")
    df = importer.import_table(args.raw, args.mapping, clip=args.clip, preset=args.preset)
    out = dataset.write_dataset(df, args.out)   # the dataset format already: degrees and mm
    if args.clip:
        print(dataset.format_clip_report(df.attrs["clipped"]), file=sys.stderr)
    emit(args, text=f"wrote {out}: {importer.import_summary(df)}")


def cmd_dataset_check(args):
    """Realism report of the generated (or a given) human dataset: JSON + figure."""
    if args.dataset:
        df = realism.load_for_report(args.dataset, clip=args.clip)
        if args.clip:
            print(dataset.format_clip_report(df.attrs.get("clipped", {})), file=sys.stderr)
    else:
        df = generate_dataset(args.seed)
    rep, ap = realism.realism_report(df)
    out = realism.write_report(rep, args.out or RESULTS / "human_realism.json")
    fig = realism.plot_realism(df, rep, ap, args.figure)
    emit(args, text=[realism.format_report(rep), f"wrote {out} and {fig}"])


def register(sub) -> None:
    """The ``dataset`` command."""
    d = sub.add_parser("dataset", help="generate the human reference dataset (human), report its realism (check), "
                                       "or import a raw glove/mocap table through a mapping file (import)")
    d.add_argument("which", choices=["human", "check", "import"])
    d.add_argument("raw", nargs="?", help="import: the raw table (CSV/NPZ)")
    d.add_argument("--mapping", help="import: mapping YAML (columns -> joints in deg/rad, trials, onset and final "
                                     "rules; schema in handopt.human.importer)")
    d.add_argument("--preset", choices=list(PRESETS),
                   help="import: the shipped mapping of a public glove dataset instead of --mapping (kinmus-uji: "
                        "KIN_MUS_UJI.mat; ninapro-db9: an S<n>_E<k>_A1.mat; README: Bring your own human data)")
    d.add_argument("--clip", action="store_true",
                   help="import, check: clip joint angles outside the model's ranges (deg), with a per-joint report")
    d.add_argument("-o", "--out", help="human: .npz or .csv (default results/human_dataset.npz); "
                                       "import: the dataset (.csv or .npz); "
                                       "check: JSON report (default results/human_realism.json)")
    d.add_argument("--dataset", help="check: a dataset file (from `dataset human`, or own data in the "
                                     "handopt.human.dataset format) instead of generating one")
    d.add_argument("--figure", default="results/human_realism.png", help="check: figure path")
    d.add_argument("--seed", type=int, default=2013,
                   help="seed of the generated human dataset (human, and check without --dataset)")
    d.set_defaults(func=cmd_dataset)


__all__ = ["register", "generate_dataset", "cmd_dataset", "cmd_dataset_import", "cmd_dataset_check"]
