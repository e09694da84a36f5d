"""``handopt gallery``: every hand of the gallery (:mod:`handopt.hands.gallery`) scored like any design,
written to ``results/gallery.csv`` (:data:`COLUMNS`), with one render per hand drawn with its frames."""
from __future__ import annotations

from pathlib import Path

from handopt.core.spec import SpecError
from handopt.hands.gallery import documented_length, entries
from handopt.hands.resolve import frame_warning, resolve
from handopt.io.paths import portable_path
from handopt.lazy import lazy
from handopt.manifold.frozen import FrozenManifold, load_default
from handopt.measures.capability import capability
from handopt.measures.evaluate import score_model
from handopt.measures.reach import grasp_reach
from handopt.physics.grasp import REPORT_WORKERS, grasp_test
from handopt.reports.render import render_hand

pd = lazy("pandas")

COLUMNS = ["hand", "actuators", "joints", "paper_ai", "faithful_ai", "capability_ai", "capability_auc",
           "grasps_reached", "n_grasps", "grasps_held", "held_rate_sum", "hand_length_mm", "documented_length_mm",
           "length_source", "warnings"]


def run_gallery(samples: int = 20000, seed: int = 0, output: str | Path = "results/gallery.csv",
                render_dir: str | Path | None = "results/gallery", grasps: bool = True, manifold=None,
                names=None, progress=None, physics: bool = False):
    """Score every gallery hand (paper AI, faithful AI, capability AI, grasps reached: what
    ``handopt.score(..., grasps=grasps, capability=True)`` gives) and write ``output`` (CSV,
    :data:`COLUMNS`) and, with ``render_dir``, ``<hand>.png`` drawn with its frames.  ``physics``:
    also ``grasps_held``, the grasp test in MuJoCo (:mod:`handopt.physics.grasp`, seed ``seed``), and its
    ``held_rate_sum`` (the held rates summed over the types);
    a hand the MJCF model cannot be built for gets none and the reason among its warnings."""
    fm = manifold if isinstance(manifold, FrozenManifold) else load_default(None if manifold is None else str(manifold))
    rows = []
    for e in entries():
        if names and e["name"] not in names:
            continue
        h = resolve(e["file"], list(e["tips"]), samples=samples)
        m, act, hl = h.model, h.actuation, h.hand_length
        s = score_model(m, act, h.sampling, hl, fm, seed=seed, n_samples=samples, faithful=True)
        reach = grasp_reach(m, act, hl, fm, name=m.name, n_samples=samples or 20000, seed=seed) if grasps else None
        cap = capability(m, act, hl, fm, name=m.name)
        doc = documented_length(e, h)
        notes = list(h.warnings)
        if s.n_samples and (w := frame_warning(s.top_cell_share)):
            notes.append(w)
        held = rate_sum = None
        if physics:
            try:
                gt = grasp_test(e["file"], tips=list(e["tips"]), manifold=fm, seed=seed, workers=REPORT_WORKERS)
                held, rate_sum = gt.n_held, round(gt.rate_sum, 4)
            except SpecError as err:   # e.g. a joint moved by several drives: no MJCF model
                # the file named relative to the checkout (or package), as any machine writes it
                notes.append(f"grasps_held: none, {str(err).replace(e['file'], portable_path(e['file']))}")
        rows.append({"hand": e["name"], "actuators": int(act.n_actuators), "joints": int(m.n_joints),
                     "paper_ai": round(float(s.ai), 3),
                     "faithful_ai": round(s.ai_faithful, 3) if s.ai_faithful is not None else None,
                     "capability_ai": round(cap.ai_capability, 3), "capability_auc": round(cap.capability_auc, 3),
                     "grasps_reached": reach.n_reached if reach is not None else None,
                     "n_grasps": reach.n_grasps if reach is not None else None, "grasps_held": held,
                     "held_rate_sum": rate_sum,
                     "hand_length_mm": round(float(hl) * 1000, 1), "documented_length_mm": round(doc * 1000, 1),
                     "length_source": e.get("length_source", ""), "warnings": " | ".join(notes)})
        if render_dir:
            Path(render_dir).mkdir(parents=True, exist_ok=True)
            render_hand(m, Path(render_dir) / f"{e['name']}.png", frames=True, actuation=act, hand_length=hl,
                        name=e["name"], notes=h.warnings)
        if progress:
            progress(f"{e['name']}: AI {s.ai:.2f} %")
    df = pd.DataFrame(rows, columns=COLUMNS)
    if output:
        Path(output).parent.mkdir(parents=True, exist_ok=True)
        df.to_csv(output, index=False)
    return df


__all__ = ["COLUMNS", "run_gallery"]
