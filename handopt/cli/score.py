"""``handopt score``: the AI of a hand, of the human sets, of random poses, or of recorded poses."""
from __future__ import annotations

import sys

from handopt.cli._args import (CLIError, add_frame_args, frame_options, hand_length_m, manifold, progress,
                               sweep_lengths_m, tips_si)
from handopt.cli._output import emit, warn
from handopt.lazy import lazy

api = lazy("handopt.api")
compare = lazy("handopt.reports.manifold_compare")     # score_poses; planned home: handopt.reports.manifold_compare
dataset = lazy("handopt.human.dataset")
reach = lazy("handopt.measures.reach")
reproduce = lazy("handopt.reports.reproduce")

HUMAN_SETS = ("human-test", "human-train")
NOT_HANDS = (*HUMAN_SETS, "random")   # `score` names that are no hand (the human sets, random poses)
HAND_ONLY = (("--grasps", ("grasps", "grasps_plot")), ("--capability", ("capability",)), ("--physics", ("physics",)))


def _check_hand_only_flags(args, name: str) -> None:
    """``--grasps``, ``--capability``, ``--physics`` need a hand."""
    if name not in NOT_HANDS:
        return
    for flag, dests in HAND_ONLY:
        if any(getattr(args, d) for d in dests):
            raise CLIError(f"score {flag}: {name!r} is no hand; give a reference hand or a URDF/MJCF file")


def _score_text(res: dict, r) -> list[str]:
    extra = f" (max {res['ai_max']:.3f} %)" if "ai_max" in res else ""
    faithful = f", faithful AI = {res['ai_faithful']:.3f} %" if res.get("ai_faithful") is not None else ""
    at = f" at hand length {res['hand_length_mm']:.1f} mm" if "hand_length_mm" in res else ""
    lines = [f"{res['hand']}: AI = {res['ai']:.3f} %{extra}{faithful} over {res['n_samples']} samples{at}"]
    if "capability" in res:
        c = res["capability"]
        lines.append(f"capability AI = {c['ai_capability']:.3f} % (human test set {c['ai_human_test']:.3f} %): "
                     f"{c['reproduced']} of {c['poses']} human test poses reproduced")
        lines.append(f"capability AUC = {c['capability_auc']:.3f} % (graded capability: its mean over tolerances "
                     f"0-{c['tolerance_max']:g} in the 60-D encoding; human test set {c['ai_human_test']:.3f} %)")
    if "grasp_reach" in res:
        lines.append(reach.format_table(r.grasp_reach))
    if "grasp_test" in res:
        t = res["grasp_test"]
        cls = ", ".join(f"{k} {v['held']}/{v['of']}" for k, v in sorted(t["by_class"].items()))
        lines.append(f"grasps held in physics: {t['grasps_held']} of {t['n_grasps']} ({cls}; "
                     f"{t['grasps_marginal']} marginal; rates sum {t['held_rate_sum']:.2f}), seed {t['seed']} "
                     "(the table: handopt grasp-test)")
    return lines


def cmd_score(args):
    """The AI of a hand (reference name, hands/*.yaml, URDF/MJCF), the human sets or random poses."""
    name = args.hand
    if name == "poses":
        return cmd_score_poses(args)
    if args.file:
        raise CLIError(f"score {name}: FILE is only for `handopt score poses FILE`")
    _check_hand_only_flags(args, name)
    fm = manifold(args)
    r = None
    if name in HUMAN_SETS:
        res = reproduce.score_human(fm, name.split("-")[1])
        res["manifold_hash"] = fm.content_hash
    elif name == "random":
        res = reproduce.score_random(fm, args.seed, args.samples or 20000)
        res["manifold_hash"] = fm.content_hash
    else:
        sweep = sweep_lengths_m(args.sweep_length)
        r = api.score(name, tips=tips_si(args.tip), palm=args.palm, actuation=args.actuation,
                      hand_length=hand_length_m(args), samples=args.samples, seed=args.seed, manifold=fm,
                      sweep_length=sweep, progress=progress, grasps=bool(args.grasps or args.grasps_plot),
                      capability=bool(args.capability), physics=bool(args.physics), **frame_options(args))
        res = r.as_dict()
        if isinstance(res.get("frames"), dict) and "tips_found" in res["frames"]:
            res["tips_found"] = res["frames"]["tips_found"]   # the fingertips found from the file's geometry
        if r.grasp_reach is not None and args.grasps_plot:
            res["grasp_reach"]["figure"] = str(reach.plot_reach(r.grasp_reach, args.grasps_plot))
    emit(args, res, lambda: _score_text(res, r) + _tips_found_text(res))
    warn(res.get("warnings", ()))


def _tips_found_text(res: dict) -> list[str]:
    """The fingertips found from the file's geometry (no --tip given), for the user to check."""
    found = res.get("tips_found")
    if not found:
        return []
    lines = ["fingertips found from the file's geometry (check them: handopt render FILE --frames; --tip overrides):"]
    for t in found["tips"]:
        at = "" if t["xyz_mm"] is None else "@" + ",".join(f"{v:g}" for v in t["xyz_mm"]) + " mm"
        lines.append(f"  {t['digit']:7s} {t['link']}{at} ({t['point']})")
    if found.get("four_digits"):
        lines.append("  little  a stand-in on the palm (four digits; see the warning)")
    lines.append(f"  as options: {found['options']}")
    return lines


def cmd_score_poses(args):
    """Recorded poses (a dataset file) scored on a manifold."""
    if not args.file:
        raise CLIError("score poses: give FILE, recorded poses in the dataset format (CSV/NPZ)")
    df = dataset.load_user_dataset(args.file, clip=args.clip)
    if args.clip:
        print(dataset.format_clip_report(df.attrs["clipped"]), file=sys.stderr)
    fm = manifold(args)
    res = {"file": str(args.file), **compare.score_poses(fm, df)}

    def text():
        yield (f"{args.file}: {res['n_poses']} poses, AI = {res['ai']:.3f} %, faithful AI = "
               f"{res['ai_faithful']:.3f} %, median reconstruction error {res['median_error']:.3f} "
               f"({100 * res['share_faithful']:.1f} % within the faithful threshold) on manifold "
               f"{fm.content_hash[:12]}")
        for g in res["grasps"]:
            yield (f"  {g['grasp']:24s} {g['n_poses']:6d} poses  AI {g['ai']:7.3f} %  faithful "
                   f"{g['ai_faithful']:7.3f} %  median error {g['median_error']:.3f}")
    emit(args, res, text)


def register(sub) -> None:
    """The ``score`` command."""
    sc = sub.add_parser("score", help="AI of a hand: a reference name, human-test, random, or a URDF/MJCF file")
    sc.add_argument("hand", help="reference hand name, human-test, human-train, random, a URDF/MJCF file, or "
                                 "'poses' (recorded poses: then FILE)")
    sc.add_argument("file", nargs="?", metavar="FILE", help="with 'poses': a dataset file (CSV/NPZ, joint angles in "
                                                            "deg or fingertip poses in mm)")
    sc.add_argument("--clip", action="store_true", help="with 'poses': clip joint angles outside the ranges (deg), "
                                                        "with a per-joint report")
    sc.add_argument("--samples", type=int, help="uniform random actuator samples (default: the hand's scheme)")
    sc.add_argument("--seed", type=int, default=0, help="actuator-sampling seed")
    sc.add_argument("--json", action="store_true")
    sc.add_argument("--tip", action="append",
                    help="LINK, LINK@x,y,z or LINK@x,y,z,r,p,y (mm, degrees; a URDF link, MJCF body or site; "
                         "5 times, thumb first; a missing digit: PALM_LINK@x,y,z)")
    sc.add_argument("--palm", help="palm link (default: the tips' nearest common ancestor)")
    add_frame_args(sc)
    sc.add_argument("--actuation", help="actuation YAML (coupling, offsets_deg, ranges_deg)")
    sc.add_argument("--hand-length", type=float, help="hand length in mm used to normalise positions")
    sc.add_argument("--sweep-length", type=float, nargs=3, metavar=("FROM_MM", "TO_MM", "STEP_MM"),
                    help="find the hand length of maximal AI: lengths FROM..TO in steps of STEP (mm)")
    sc.add_argument("--grasps", action="store_true",
                    help="grasp reach: per grasp type of the manifold's dataset, the distance to the nearest "
                         "reachable pose and whether it is within the human trial-to-trial distance")
    sc.add_argument("--grasps-plot", metavar="PNG", help="with --grasps: the per-grasp figure (implies --grasps)")
    sc.add_argument("--capability", action="store_true",
                    help="capability AI (the AI of the human test poses the hand reproduces) and capability AUC "
                         "(its area over a tolerance range) from one search (a few seconds)")
    sc.add_argument("--physics", action="store_true",
                    help="grasps held: the MuJoCo grasp test of handopt grasp-test, seed --seed (one to five "
                         "minutes a hand on 2 cores)")
    sc.add_argument("--manifold")
    sc.set_defaults(func=cmd_score)


__all__ = ["register", "cmd_score", "cmd_score_poses", "NOT_HANDS"]
