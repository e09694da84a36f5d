"""What a user sees of the grasp test (:mod:`handopt.physics.grasp`): the table, a figure of the held
rates with their intervals, and a strip of pictures of one grasp."""
from __future__ import annotations

import os

import numpy as np

from handopt.lazy import lazy
from handopt.physics.grasp import HELD_LEVEL, GraspTestResult, grasp_test
from handopt.physics.model import physics_hand

mujoco = lazy("mujoco", extra="physics")
figures = lazy("handopt.figures")   # matplotlib: imported when a figure is drawn


def _parts(contacts: dict) -> str:
    return ", ".join(f"{k} {v}" for k, v in sorted(contacts.items())) if contacts else "-"


def _trials(s: dict) -> str:
    n, top = s["trials"], s.get("max_trials", s["trials"])
    return f"{n} trials" if top <= n else f"{n} trials a type, {n} more while undecided, up to {top}"


def format_table(res: GraspTestResult) -> str:
    """Per grasp type: held trials, rate and Wilson interval, verdict, quality, the contacts by part
    and the palm pose of a held (else the first closed) trial, penetration at start, unstable runs."""
    lines = [f"{'grasp':>5}  {'name':<22} {'opp':<4} {'held':>5} {'rate':>5} {'interval':>11} {'type':>4} "
             f"{'eps':>6} {'pen':>5} {'div':>3}  contacts by part; palm in the object's frame (mm)"]
    for r in res.table.itertuples(index=False):
        pose = r.palm_pose
        where = f"; palm at {pose['xyz_mm']}" if pose else ""
        lines.append(f"{r.grasp:>5}  {str(r.name)[:22]:<22} {r.opposition:<4} {r.held_trials:>2}/{r.trials:<2} "
                     f"{r.rate:>5.2f} [{r.ci_low:.2f},{r.ci_high:.2f}] {'yes' if r.held else 'no':>4} "
                     f"{r.quality:>6.3f} {r.penetration_mm:>5.2f} {r.unstable_runs:>3}  {_parts(r.contacts)}{where}")
    cls = ", ".join(f"{k} {v['held']}/{v['of']}" for k, v in sorted(res.by_class().items()))
    s = res.settings
    lines.append(f"{res.hand}: {res.n_held} of {res.n_grasps} grasp types held ({cls}): held when the 95 % Wilson "
                 f"interval's lower bound reaches {HELD_LEVEL:g} over {_trials(s)}; {res.n_marginal} "
                 f"undecided; the rates sum to {res.rate_sum:.2f} (types one attempt holds on average); "
                 f"{res.n_unstable} runs diverged; largest penetration at start "
                 f"{res.max_penetration_mm:.2f} mm; seed {res.seed}, {res.seconds:.1f} s")
    return "\n".join(lines)


def plot_grasps(res: GraspTestResult, out, title: str | None = None):
    """Per grasp type its held rate with the Wilson interval; green where held."""
    t = res.table
    x = np.arange(len(t))
    fig, ax = figures.subplots(figsize=(max(6.0, 0.28 * len(t) + 2), 4.0))
    rate = t["rate"].to_numpy(float)
    err = np.vstack([rate - t["ci_low"].to_numpy(float), t["ci_high"].to_numpy(float) - rate])
    ax.bar(x, rate, color=["C2" if h else "C3" for h in t["held"]], width=0.7)
    ax.errorbar(x, rate, yerr=err, fmt="none", ecolor="0.2", lw=0.8, capsize=2)
    ax.axhline(HELD_LEVEL, color="0.3", ls="--", lw=0.8, label=f"held: lower bound >= {HELD_LEVEL:g}")
    ax.set_ylim(0, 1.02)
    ax.set_xticks(x)
    ax.set_xticklabels([f"{g} {nm}"[:22] for g, nm in zip(t["grasp"], t["name"])], rotation=75, fontsize=6.5,
                       ha="right")
    ax.set_ylabel("trials held (rate, 95 % interval)", fontsize=8)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3, axis="y")
    ax.set_title(title or f"{res.hand}: {res.n_held} of {res.n_grasps} grasp types held", fontsize=10)
    fig.tight_layout()
    out = figures.save(fig, out, dpi=130)
    return out


def frame_strip(hand, grasp: int, out, width: int = 320, height: int = 320, **kw):
    """Pictures of one grasp type's first trial (start, closed, loaded) side by side in a PNG, rendered
    offscreen by ``mujoco.Renderer`` (needs an OpenGL context: ``MUJOCO_GL=egl`` or ``osmesa``).
    Returns the path, or None with the reason when no offscreen OpenGL is available."""
    os.environ.setdefault("MUJOCO_GL", "egl")
    shots: list = []
    state: dict = {}
    h, _ = physics_hand(hand, kw.get("tips"), kw.get("palm"), kw.get("actuation"), kw.get("hand_length"))

    def grab(g, m, d, phase):
        if "renderer" not in state:
            state["renderer"] = mujoco.Renderer(m, height, width)
        r = state["renderer"]
        cam = mujoco.MjvCamera()
        cam.lookat[:] = d.xpos[m.body("object").id]
        cam.distance, cam.azimuth, cam.elevation = 2.2 * h.hand_length, 150.0, -35.0
        r.update_scene(d, cam)
        shots.append((phase, r.render().copy()))

    try:
        res = grasp_test(hand, grasps=[int(grasp)], frames=grab, trials=1, **kw)
    except Exception as e:  # no offscreen OpenGL context: report, do not fail the table
        if "renderer" in state or "gl" not in f"{type(e).__name__} {e}".lower():
            raise
        return None, f"no offscreen OpenGL ({type(e).__name__}: {e}); set MUJOCO_GL=egl or osmesa"
    fig, axes = figures.subplots(1, max(1, len(shots)), figsize=(3 * max(1, len(shots)), 3.2))
    for ax, (phase, img) in zip(np.atleast_1d(axes), shots):
        ax.imshow(img)
        ax.set_title(phase, fontsize=9)
        ax.axis("off")
    r = res.table.iloc[0]
    fig.suptitle(f"{res.hand}: grasp {r.grasp} {r['name']} ({'held' if r.held_trials else 'not held'})", fontsize=9)
    fig.tight_layout()
    out = figures.save(fig, out, dpi=110)
    return out, ""
