"""``handopt gallery``: score and draw the third-party hands of ``hands/third_party/``."""
from __future__ import annotations

import sys

from handopt.cli._output import emit
from handopt.lazy import lazy

gallery_report = lazy("handopt.reports.gallery")   # run_gallery; planned home: handopt.reports.gallery


def cmd_gallery(args):
    """The gallery table (paper AI, faithful AI, grasps reached) and the renders with their frames."""
    df = gallery_report.run_gallery(samples=args.samples, seed=args.seed, output=args.output or None,
                                    render_dir=None if args.no_render else args.render_dir, grasps=not args.no_grasps,
                                    manifold=args.manifold, names=args.hand or None,
                                    progress=lambda m: print(m, file=sys.stderr), physics=args.physics)
    emit(args, text=lambda: [df.drop(columns=["length_source", "warnings"]).to_string(index=False)]
         + ([f"wrote {args.output}" + ("" if args.no_render else f" and renders under {args.render_dir}/")]
            if args.output else []))


def register(sub) -> None:
    """The ``gallery`` command."""
    g = sub.add_parser("gallery", help="score the third-party hands of hands/third_party/ (paper AI, faithful AI, "
                                       "grasps reached) and draw them with their frames")
    g.add_argument("--hand", action="append", help="only this gallery hand (repeatable; default: all)")
    g.add_argument("--samples", type=int, default=20000, help="uniform random actuator samples per hand")
    g.add_argument("--seed", type=int, default=0, help="actuator-sampling seed (and the grasp test's)")
    g.add_argument("-o", "--output", default="results/gallery.csv", help="CSV file ('' to skip writing)")
    g.add_argument("--render-dir", default="results/gallery", help="folder of the <hand>.png renders")
    g.add_argument("--no-render", action="store_true", help="skip the renders")
    g.add_argument("--no-grasps", action="store_true", help="skip grasp reach (faster)")
    g.add_argument("--physics", action="store_true",
                   help="also grasps held in physics (MuJoCo grasp test; one to five minutes a hand): columns "
                        "grasps_held and held_rate_sum")
    g.add_argument("--manifold")
    g.set_defaults(func=cmd_gallery)


__all__ = ["register", "cmd_gallery"]
