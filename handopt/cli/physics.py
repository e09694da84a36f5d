"""Physics commands (MuJoCo): ``export-mjcf`` (a hand as an MJCF model) and ``grasp-test`` (the grasps
a hand holds)."""
from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

import numpy as np

from handopt.cli._args import (STORAGE_HELP, CLIError, add_frame_args, frame_options, hand_length_m,
                               study_storage, tips_si)
from handopt.cli._output import emit
from handopt.lazy import lazy

grasp = lazy("handopt.physics.grasp")   # imports mujoco on first use: the backend is chosen then (MUJOCO_GL)
grasp_report = lazy("handopt.physics.report")
physics_model = lazy("handopt.physics.model")
study_export = lazy("handopt.study.export")
studylib = lazy("handopt.study")


def _physics_hand(args):
    """(hand, load options) of export-mjcf / grasp-test: HAND (as score) or --study/--trial (a design)."""
    if (args.hand is None) == (args.study is None):
        raise CLIError(f"{args.command}: give either a hand (reference name, hands/*.yaml or URDF/MJCF file) or "
                       "--study NAME")
    if args.study:
        return study_export.trial_spec(study_export.select_trial(studylib.load_study(args.study, study_storage(args)),
                                                                 args.trial)), {}
    kw = {"tips": tips_si(args.tip), "palm": args.palm, "actuation": args.actuation,
          "hand_length": hand_length_m(args)}
    kw.update({k: v for k, v in frame_options(args).items() if v is not None})
    return args.hand, kw


def _drive_flags(args) -> dict:
    """``--joint-torque`` (N m), ``--squeeze`` (degrees), ``--no-self-collision`` as the library takes them."""
    for flag, v in (("--joint-torque", args.joint_torque), ("--squeeze", args.squeeze)):
        if v is not None and not (np.isfinite(v) and v > 0):
            raise CLIError(f"{flag}: expected a positive number, got {v:g}")
    return {"joint_torque": args.joint_torque, "squeeze_deg": args.squeeze,
            "self_collision": getattr(args, "self_collision", True)}


def cmd_export_mjcf(args):
    """Any hand (or a study trial's design) as a MuJoCo MJCF model."""
    hand, kw = _physics_hand(args)
    hm = physics_model.hand_mjcf(hand, **kw, **_drive_flags(args))
    out = Path(args.output)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(hm.xml())
    res = {"mjcf": str(out), "hand": hm.name, "joints": len(hm.joints), "actuators": hm.actuators,
           "geoms": len(hm.geoms), "hand_length_mm": hm.hand_length * 1000,
           "joint_torque_nm": hm.settings.joint_torque, "squeeze_deg": hm.settings.squeeze_deg,
           "collision": hm.collision}
    emit(args, res, lambda: f"wrote {out}: {res['joints']} joints, {len(hm.actuators)} position actuators, "
                            f"{res['geoms']} collision geoms ({hm.collision}), {hm.settings.joint_torque:g} N m per "
                            "driven joint")


def _grasp_numbers(text):
    if text is None:
        return None
    try:
        return [int(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise CLIError(f"--grasps {text!r}: use grasp numbers separated by commas, e.g. 1,2,11") from None


def _strip_arg(text: str) -> tuple[int, str]:
    """``--strip GRASP:PNG``."""
    grasp_no, _, png = text.partition(":")
    try:
        g = int(grasp_no)
    except ValueError:
        raise CLIError(f"--strip {text!r}: use GRASP:PNG, e.g. 3:results/strip.png") from None
    if not png:
        raise CLIError(f"--strip {text!r}: use GRASP:PNG, e.g. 3:results/strip.png")
    return g, png


def cmd_grasp_test(args):
    """Grasps held in physics: per grasp type, does the hand hold the taxonomy's real object with a
    grasp of its own, under its weight along six directions."""
    if args.strip:   # the offscreen OpenGL backend is chosen when mujoco is first imported
        os.environ.setdefault("MUJOCO_GL", "egl")
    hand, kw = _physics_hand(args)
    for flag, v in (("--trials", args.trials), ("--candidates", args.candidates)):
        if v is not None and v < 1:
            raise CLIError(f"{flag}: expected a count >= 1, got {v}")
    if args.timestep is not None and not (0.01 <= args.timestep <= 10):
        raise CLIError(f"--timestep: expected milliseconds in 0.01..10, got {args.timestep:g}")
    trials = args.trials or (grasp.QUICK_TRIALS if args.quick else None)   # None: the standard sequential test
    opts = dict(kw, **_drive_flags(args), seed=args.seed, grasps=_grasp_numbers(args.grasps), trials=trials,
                candidates=args.candidates or grasp.CANDIDATES,
                timestep=None if args.timestep is None else args.timestep / 1000.0, workers=max(1, args.workers))
    res = grasp.grasp_test(hand, **opts)
    d = res.as_dict()
    if not args.runs:
        for row in d["grasps"]:
            row.pop("runs", None)
    if args.plot:
        d["figure"] = str(grasp_report.plot_grasps(res, args.plot))
    if args.strip:
        g, png = _strip_arg(args.strip)
        path, why = grasp_report.frame_strip(hand, g, png, **{k: v for k, v in opts.items() if k != "grasps"})
        d["strip"] = str(path) if path else None
        if why:
            print(f"warning: frame strip skipped: {why}", file=sys.stderr)
    emit(args, d, lambda: [grasp_report.format_table(res)] + [f"wrote {d[k]}" for k in ("figure", "strip") if d.get(k)])


def register(sub) -> None:
    """The ``export-mjcf`` and ``grasp-test`` commands."""
    for name, helptext in (("export-mjcf", "any hand (or a study trial's design) as a MuJoCo MJCF model: capsules, "
                                           "coupling as joint equalities, one position actuator per drive"),
                           ("grasp-test", "grasps held in physics (MuJoCo): per grasp type, does the hand hold the "
                                          "taxonomy's real object with its own grasp, under its weight along six "
                                          "directions")):
        p = sub.add_parser(name, help=helptext)
        p.add_argument("hand", nargs="?", help="reference hand name, hands/NAME.yaml, or a URDF/MJCF file")
        p.add_argument("--tip", action="append", help="URDF/MJCF: LINK or LINK@x,y,z[,r,p,y] (mm, degrees; "
                                                      "5 times, thumb first)")
        p.add_argument("--palm", help="URDF/MJCF: palm link (default: the tips' nearest common ancestor)")
        add_frame_args(p)
        p.add_argument("--actuation", help="URDF/MJCF: actuation YAML (coupling, offsets_deg, ranges_deg)")
        p.add_argument("--hand-length", type=float, help="hand length in mm (sizes capsules and objects)")
        p.add_argument("--study", help="a design from this study instead of HAND")
        p.add_argument("--trial", default="best", help="with --study: 'best' (highest AI) or a trial number")
        p.add_argument("--storage", help=STORAGE_HELP)
        p.add_argument("--joint-torque", type=float, help="drive force limit in N m per driven joint "
                                                          "(default: the hand kind's, handopt.physics.model)")
        p.add_argument("--squeeze", type=float, help="squeeze beyond the reached posture in degrees of each "
                                                     "drive's leader joint (default 15)")
        if name == "export-mjcf":
            p.add_argument("--self-collision", action="store_true",
                           help="the hand's geoms also collide with each other (not where they touch at the open "
                                "posture)")
        else:
            p.add_argument("--no-self-collision", dest="self_collision", action="store_false",
                           help="the digits pass through each other (the test's default: they collide)")
        p.add_argument("--json", action="store_true")
        p.set_defaults(flags={"grasps": "--grasps", "joint_torque": "--joint-torque", "squeeze_deg": "--squeeze",
                              "trials": "--trials", "candidates": "--candidates", "timestep": "--timestep"})
        if name == "export-mjcf":
            p.add_argument("-o", "--output", required=True, help="MJCF file (.xml)")
            p.set_defaults(func=cmd_export_mjcf)
        else:
            p.add_argument("--seed", type=int, default=0, help="seeds every trial's grasp synthesis")
            p.add_argument("--trials", type=int, help="exactly this many trials per grasp type (default: the "
                           "standard test, 10 a type and 10 more while its interval holds the level, up to 30)")
            p.add_argument("--quick", action="store_true", help="the study subset: 4 trials per type (held when 3 or "
                                                                 "4 hold)")
            p.add_argument("--workers", type=int, default=1, help="processes sharing the grasp types")
            p.add_argument("--candidates", type=int, help="synthesis candidates per trial (default 40)")
            p.add_argument("--timestep", type=float, help="simulation time step in ms (default 2)")
            p.add_argument("--grasps", help="grasp numbers to test, comma-separated (default: all 33)")
            p.add_argument("--runs", action="store_true", help="--json: every trial's record too")
            p.add_argument("--plot", metavar="PNG", help="figure: held rate and interval per grasp type")
            p.add_argument("--strip", metavar="GRASP:PNG", help="pictures of one grasp (start, closed, loaded); "
                                                                "needs offscreen OpenGL (MUJOCO_GL=egl), else skipped")
            p.add_argument("--manifold", help=argparse.SUPPRESS)
            p.set_defaults(func=cmd_grasp_test)


__all__ = ["register", "cmd_export_mjcf", "cmd_grasp_test"]
