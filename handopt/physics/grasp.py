"""The grasp test: per grasp type, does a hand hold the taxonomy's real object with a grasp of its own?

For one hand and every grasp type of :mod:`handopt.physics.objects` (real objects at real sizes,
not scaled to the hand), ``trials`` trials, each from its own seed ``(seed, grasp, trial)``
(the trials alternate between the type's objects):

1. **Synthesis** (:mod:`handopt.physics.synthesis`): ``candidates`` seeded candidates (a pre-shape
   of the hand's own drives and the object pose it implies), each started clear of the object (a
   candidate whose open hand touches it is rejected; nothing ever passes through the object),
   closed kinematically drive by drive until contact, and ranked by the Ferrari-Canny epsilon of
   its contacts, those showing the type's opposition first.
2. **Closing in physics.**  The best ``simulate_best`` candidates are closed in MuJoCo with the
   object held rigidly in place (its pose and velocity reset after every step: a stiff hold), the
   position actuators' controls ramping from the start to the kinematically closed posture over
   ``CLOSE_S``, then each drive a contact stopped by the squeeze angle further in its closing
   direction over ``SQUEEZE_S`` (``handopt.physics.model``: the force limit is reached where the
   contact stalls it; a drive that closed in free space stays where it stopped) and held
   ``SETTLE_S``.  In a power grasp (``STALL_KINDS``) a drive a contact stopped is driven instead
   toward the end of its closing range, so that it presses at its force limit, as a hand clamps a
   tool or a handle with its full grip (the power/precision distinction of Napier 1956 and
   Cutkosky 1989: power grasps clamp, precision grasps moderate the fingertip force); precision
   and intermediate grasps keep the squeeze angle's force.  The hand's digits collide with each other
   (``self_collision``, :func:`handopt.physics.model.build_hand`).  The candidate whose closed
   contacts still show the type's opposition, with the higher epsilon, is the trial's grasp;
   none: the trial fails (``no_grasp``).  The object is then released gently: for ``RELEASE_S``
   it hangs on a critically damped spring to its held pose whose stiffness (per unit mass and
   inertia, rate ``RELEASE_RATE``) falls linearly to zero, so that the hand's forces, not in
   balance while the object was held, move it quasi-statically into the nearest balance instead
   of flinging it; then ``RELEASE_S`` with no support and no load (how far it moved from the held
   pose: ``settle_mm``).  That state is the closed grasp.
3. **Hold test.**  For each of the six palm-frame directions ``+-x, +-y, +-z`` (a hook grasp, load
   ``hook``: ``+x`` only, the pull of a carried handle toward the fingertips), from a fresh copy of
   the closed state (``mj_copyData``), the object is released and its weight ``LOAD_FACTOR x m x
   g`` pushes it along the direction for ``HOLD_S``.  **Held** when in every direction the object's
   centre moves at most ``MAX_SHIFT`` and it turns at most ``MAX_TURN_DEG`` (a sphere's turn does
   not count, nor a cylinder's or disc's about its own axis) from its pose at release.  A run whose
   simulation diverged (MuJoCo's bad-acceleration, -velocity or -position warnings) is not held and
   counted in ``unstable_runs``.
4. **Per grasp type**: the held trials' rate with its Wilson score interval (``WILSON_Z``: 95 %); the
   type is **held** when the interval's lower bound is at least ``HELD_LEVEL`` = 0.3: with 95 %
   confidence the hand's own synthesis finds a grasp that holds in at least 30 % of seeded
   attempts.  Why not 0.5: a trial's grasp is the best of a few seeded candidates, not a planner's
   optimum.  The level was set where the former protocol's rates had a gap (types a hand could do
   50-70 %, types it could not 0-10 %); under this one a hand's rates spread over the whole range
   (docs/concepts/grasps-held.md, ten seeds), so 0.3 is a documented convention, not a gap in the
   data.  ``grasps_held`` counts the held types; ``held_rate_sum`` (:attr:`GraspTestResult.rate_sum`)
   sums the rates, the types one attempt holds on average, which no threshold splits.
5. **Sequential trials** (the standard test, ``trials=None``): ``TRIALS`` (10) trials a type, then,
   while the interval still contains the level (``ci_low < HELD_LEVEL <= ci_high``: 1 to 5 held of
   10) another ``TRIALS``, up to ``MAX_TRIALS`` (30).  A type that holds in 0 or 6-10 of its first
   10 is decided there (0/10: upper bound 0.28; 6/10: lower bound 0.31); a type near the level gets
   the trials that decide it, so that its verdict no longer turns on one trial of ten (the seed
   spread of ``grasps_held``).  Trial ``t`` has the seed ``(seed, grasp, t)`` whatever the stage, so
   the first 10 trials are those of a fixed 10-trial test.  Three looks at the same interval make
   the 95 % level nominal; the held level, not the confidence, is what the verdict is read against.
   An explicit ``trials=n`` runs exactly ``n`` (``max_trials`` to extend it).

The cheaper subset for study trials is ``trials=QUICK_TRIALS`` (4, fixed; held when 3 or 4 hold: the
lower bounds of 3/4 and 2/4 are 0.30 and 0.15); its error against the full test is measured in the
README.  ``workers``: that many forked processes take the grasp types one at a time, each the next
type when it is free (the hand is built once, before the fork).  The same hand, seed and settings
give the same table on any number of workers (MuJoCo is deterministic, every trial has its own
seed, a scene is reset at every candidate).
"""
from __future__ import annotations

import contextlib
import math
import multiprocessing
import os
import time
from collections import Counter
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field

import numpy as np
from scipy.spatial.transform import Rotation

from handopt.core.spec import SpecError
from handopt.lazy import lazy
from handopt.physics.model import TIMESTEP, build_hand, drive_settings, own_collision, physics_hand
from handopt.physics.objects import grasp_types
from handopt.physics.synthesis import Scene, candidates, opposition_ok

mujoco = lazy("mujoco", extra="physics")
pd = lazy("pandas")

CLOSE_S, SQUEEZE_S, SETTLE_S = 0.3, 0.1, 0.1    # s: closing ramp, squeeze, settle before release
RELEASE_S = 0.2                                  # s: released without load, before the hold test
RELEASE_RATE = 300.0                             # rad/s: the release spring's starting rate (module docstring)
STALL_KINDS = ("power",)                         # these grasp classes close at the drives' force limit
HOLD_S = 1.0                                     # s: the weight along each direction
GRAVITY = 9.81                                   # m/s^2
LOAD_FACTOR = 1.0                                # the load: this many times the object's weight
DIRECTIONS = ((1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1))   # palm frame
HOOK_DIRECTIONS = ((1, 0, 0),)                   # a hook: toward the fingertips
MAX_SHIFT = 0.02                                 # m: held when the centre moves at most 2 cm ...
MAX_TURN_DEG = 20.0                              # ... and the object turns at most 20 deg
CHECK_EVERY = 5                                  # steps between pose checks
TRIALS, QUICK_TRIALS = 10, 4                     # trials a type: a stage of the standard test; study trials
MAX_TRIALS = 30                                  # the standard test's most trials a type (step 5)
WORKERS = 1                                      # processes (grasp_test(workers=...))
REPORT_WORKERS = min(2, os.cpu_count() or 1)     # the reports' grasp tests (reproduce, gallery): the same tables
CANDIDATES = 40                                  # synthesis candidates per trial
SIMULATE_BEST = 4                                # of them closed in physics
WILSON_Z = 1.96                                  # 95 % score interval
HELD_LEVEL = 0.3                                 # a type is held when the interval's lower bound reaches this
# the test's version, recorded with every study record of grasps held: a record another version made
# (other contacts, placement or trials) is not read back as this one's (handopt.study.results.recorded)
PROTOCOL = 2


def wilson(k: int, n: int, z: float = WILSON_Z) -> tuple[float, float]:
    """Wilson score interval of ``k`` successes in ``n`` trials (E. B. Wilson 1927, JASA 22:209)."""
    if n <= 0:
        return 0.0, 1.0
    p = k / n
    den = 1 + z * z / n
    c = (p + z * z / (2 * n)) / den
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / den
    return max(0.0, c - h), min(1.0, c + h)


def _turn(qa, qb, shape: str) -> float:
    if shape == "sphere":
        return 0.0
    a, b = np.zeros(9), np.zeros(9)
    mujoco.mju_quat2Mat(a, np.asarray(qa, float))
    mujoco.mju_quat2Mat(b, np.asarray(qb, float))
    A, B = a.reshape(3, 3), b.reshape(3, 3)
    if shape in ("cylinder", "disc"):
        c = float(A[:, 2] @ B[:, 2])
        return math.degrees(math.acos(max(-1.0, min(1.0, c))))
    c = (np.trace(A.T @ B) - 1) / 2
    return math.degrees(math.acos(max(-1.0, min(1.0, c))))


@contextlib.contextmanager
def counted_warnings():
    """MuJoCo's warnings unprinted while the test runs: a diverged run (bad acceleration, velocity or
    position) is read from the data's warning counters, which MuJoCo keeps whatever the handler, and
    counted in ``unstable_runs``; its default handler would also print every such message to stderr
    and append it to ``MUJOCO_LOG.TXT`` in the working directory.  The former handler comes back
    after (forked workers inherit this one)."""
    before = mujoco.get_mju_user_warning()
    mujoco.set_mju_user_warning(lambda message: None)
    try:
        yield
    finally:
        mujoco.set_mju_user_warning(before)


def _warnings(d) -> int:
    W = mujoco.mjtWarning
    return sum(int(d.warning[w].number) for w in (W.mjWARN_BADQACC, W.mjWARN_BADQVEL, W.mjWARN_BADQPOS))


def close_dynamic(scene: Scene, cand, gt, frames=None) -> dict:
    """Step 2 for one candidate: the closed state (a copy of MjData), its contacts, quality, whether
    they show the type's opposition, the penetration at the start (m) and whether it diverged."""
    m, d, hm = scene.m, scene.d, scene.hm
    mujoco.mj_resetData(m, d)
    m.opt.gravity[:] = 0.0
    scene.set_hand(cand.u_start)
    scene.set_object(cand.pos, cand.R)
    mujoco.mj_forward(m, d)
    pen = scene.penetration()
    if frames:
        frames(m, d, "start")
    c0 = hm.ctrl(scene.act, cand.u_start)
    c1 = hm.ctrl(scene.act, cand.u_closed)
    sq = np.array([hm.settings.squeeze_for(hm.slide[k], hm.hand_length) for k in range(len(c0))])
    squeeze = np.array([bool(cand.touched[c]) for c in hm.drive_columns], bool)
    squeeze &= np.abs(c1 - c0) > 1e-9   # a drive that did not move has no closing direction
    c2 = c1 + np.where(squeeze, np.sign(c1 - c0), 0.0) * sq
    if gt.kind in STALL_KINDS:   # to the end of the closing range: the force limit stalls the drive
        lo_c, hi_c = m.actuator_ctrlrange[:, 0], m.actuator_ctrlrange[:, 1]
        c2 = np.where(squeeze, np.where(c1 >= c0, hi_c, lo_c), c2)
    dt = m.opt.timestep
    pose = d.qpos[scene.qadr:scene.qadr + 7].copy()

    mass = scene.obj.mass
    inertia = m.body_inertia[scene.body].copy()

    def run(seconds, a, b, hold=True, release=0.0):
        n = max(1, int(round(seconds / dt)))
        for i in range(n):
            if len(a):
                d.ctrl[:] = a + (i + 1) / n * (b - a)
            if release:   # a critically damped spring to the held pose, its stiffness falling to zero
                w2 = release * release * (1 - i / n)
                c = 2 * math.sqrt(w2)
                dx = pose[:3] - d.qpos[scene.qadr:scene.qadr + 3]
                d.xfrc_applied[scene.body, :3] = mass * (w2 * dx - c * d.qvel[scene.vadr:scene.vadr + 3])
                qe = np.zeros(3)
                mujoco.mju_subQuat(qe, pose[3:], d.qpos[scene.qadr + 3:scene.qadr + 7])
                R = d.xmat[scene.body].reshape(3, 3)
                d.xfrc_applied[scene.body, 3:] = R @ (inertia * (w2 * qe - c * d.qvel[scene.vadr + 3:scene.vadr + 6]))
            mujoco.mj_step(m, d)
            if hold:
                d.qpos[scene.qadr:scene.qadr + 7] = pose
                d.qvel[scene.vadr:scene.vadr + 6] = 0.0
        d.xfrc_applied[:] = 0.0

    run(CLOSE_S, c0, c1)
    run(SQUEEZE_S, c1, c2)
    run(SETTLE_S, c2, c2)
    run(RELEASE_S, c2, c2, hold=False, release=RELEASE_RATE)
    run(RELEASE_S, c2, c2, hold=False)   # released, no load: the object settles in the closed hand
    mujoco.mj_forward(m, d)
    settle = float(np.linalg.norm(d.qpos[scene.qadr:scene.qadr + 3] - pose[:3]))
    saved = mujoco.MjData(m)
    mujoco.mj_copyData(saved, m, d)
    if frames:
        frames(m, d, "closed")
    contacts = scene.contacts(0.0)
    scene.rank(cand, gt, contacts)
    return {"state": saved, "contacts": contacts, "quality": cand.quality, "type_ok": opposition_ok(gt, contacts),
            "penetration": pen, "unstable": _warnings(d) > 0, "settle": settle}


def hold_test(scene: Scene, saved, directions, frames=None) -> dict:
    """Step 3: from a fresh copy of the closed state per direction, the released object under its
    weight along the direction; held when it stays within ``MAX_SHIFT`` and ``MAX_TURN_DEG``."""
    m, d, obj = scene.m, scene.d, scene.obj
    n = max(1, int(round(HOLD_S / m.opt.timestep)))
    shift = turn = 0.0
    failed, unstable = None, False
    for k, g in enumerate(directions):
        mujoco.mj_copyData(d, m, saved)
        w0 = _warnings(d)
        p0, q0 = d.xpos[scene.body].copy(), d.xquat[scene.body].copy()
        d.xfrc_applied[:] = 0.0
        d.xfrc_applied[scene.body, :3] = LOAD_FACTOR * obj.mass * GRAVITY * np.asarray(g, float)
        for i in range(n):
            mujoco.mj_step(m, d)
            if i % CHECK_EVERY == 0 or i == n - 1:
                s = float(np.linalg.norm(d.xpos[scene.body] - p0))
                t = _turn(d.xquat[scene.body], q0, obj.shape)
                shift, turn = max(shift, s), max(turn, t)
                if s > MAX_SHIFT or t > MAX_TURN_DEG:
                    failed = "".join(f"{'+' if v > 0 else '-'}{a}" for a, v in zip("xyz", g) if v)
                    break
        if _warnings(d) > w0:
            unstable = True
        if frames and k == 0:
            frames(m, d, "loaded")
        d.xfrc_applied[:] = 0.0
        if failed or unstable:
            break
    return {"held": failed is None and not unstable, "shift_mm": 1000 * shift, "turn_deg": turn,
            "failed_direction": failed, "unstable": unstable}


def palm_pose(pos, R) -> dict:
    """The palm's pose in the object's frame (the inverse of the object's pose in the palm frame):
    position (mm) and rotation vector (deg)."""
    Rt = np.asarray(R).T
    return {"xyz_mm": [round(float(v), 2) for v in -1000 * Rt @ np.asarray(pos)],
            "rotvec_deg": [round(float(v), 2) for v in np.degrees(Rotation.from_matrix(Rt).as_rotvec())]}


def run_trial(scene: Scene, gt, rng, n_candidates: int = CANDIDATES, simulate_best: int = SIMULATE_BEST,
              frames=None) -> dict:
    """One trial of grasp type ``gt`` on ``scene``'s object (module docstring, steps 1-3)."""
    cands = [c for c in candidates(scene, gt, rng, n_candidates) if c.type_ok][:simulate_best]
    out = {"object": scene.obj.name, "held": False, "reason": "", "quality": 0.0, "contacts": {},
           "palm_pose": None, "penetration_mm": 0.0, "unstable": False, "shift_mm": float("nan"),
           "turn_deg": float("nan"), "failed_direction": None, "candidates": len(cands)}
    if not cands:
        out["reason"] = "no candidate shows the opposition"
        return out
    best = None
    for c in cands:
        r = close_dynamic(scene, c, gt, frames=frames if best is None else None)
        out["penetration_mm"] = max(out["penetration_mm"], 1000 * r["penetration"])
        out["unstable"] |= r["unstable"]
        if best is None or (r["type_ok"], r["quality"]) > (best[1]["type_ok"], best[1]["quality"]):
            best = (c, r)
    c, r = best
    out.update(quality=r["quality"], contacts=dict(Counter(x.part for x in r["contacts"])),
               palm_pose=palm_pose(c.pos, c.R), settle_mm=1000 * r["settle"])
    if not r["type_ok"]:
        out["reason"] = "closed, the contacts do not show the opposition"
        return out
    h = hold_test(scene, r["state"], HOOK_DIRECTIONS if gt.hook else DIRECTIONS, frames=frames)
    out.update(h)
    out["unstable"] |= h["unstable"]
    out["reason"] = ("held" if h["held"] else "diverged" if h["unstable"] else f"moved along {h['failed_direction']}")
    return out


def _whole_numbers(**values) -> None:
    """Every value a whole number >= 1 (not a bool), else one error naming the field."""
    for nm, v in values.items():
        if not (isinstance(v, (int, np.integer)) and not isinstance(v, bool) and v >= 1):
            raise SpecError(f"{nm}: expected a whole number >= 1, got {v!r}")


def is_held(k: int, n: int) -> bool:
    """The verdict (step 4): the Wilson interval of ``k`` held in ``n`` reaches the held level."""
    return wilson(k, n)[0] >= HELD_LEVEL


def undecided(k: int, n: int) -> bool:
    """Does the Wilson interval of ``k`` held in ``n`` still contain the held level (step 5)?"""
    lo, hi = wilson(k, n)
    return lo < HELD_LEVEL <= hi


def next_stage(k: int, n: int, stage: int, cap: int) -> int | None:
    """The sequential test's stopping rule (step 5): after ``k`` held of ``n`` trials, the number of
    trials to run to (``stage`` more, at most ``cap``), or None when the type is decided or at the cap."""
    if n >= cap or not undecided(k, n):
        return None
    return min(n + stage, cap)


def count_spread(rates, seeds: int = 10, stage: int = TRIALS, cap: int = MAX_TRIALS, repeats: int = 200,
                 rng=None) -> dict:
    """What the sequential test's count of held types does over ``seeds`` seeds for a hand whose
    types hold with the true rates ``rates``: each type's trials drawn as Bernoulli trials and decided
    by :func:`next_stage`, ``repeats`` times.  Returns the mean count, the mean and the distribution
    of its spread (largest minus smallest over the seeds), the share of repeats whose spread is at
    most two, and the mean trials a seed.  A type whose rate lies near the level is held at some
    seeds and not at others however the trials are drawn; this says how much of the measured seed
    spread that explains and what ``cap`` would narrow it (docs/concepts/grasps-held.md)."""
    p = np.asarray(rates, float)
    if p.ndim != 1 or not np.all((p >= 0) & (p <= 1)):
        raise SpecError(f"rates: expected one rate in 0..1 per grasp type, got {rates!r}")
    _whole_numbers(seeds=seeds, stage=stage, cap=cap, repeats=repeats)
    rng = rng if rng is not None else np.random.default_rng(0)
    spreads, counts, trials = [], [], []
    for _ in range(repeats):
        c = []
        for _s in range(seeds):
            held = 0
            for pi in p:
                n, k = stage, int(rng.binomial(stage, pi))
                while (m := next_stage(k, n, stage, max(cap, stage))) is not None:
                    k += int(rng.binomial(m - n, pi))
                    n = m
                held += is_held(k, n)
                trials.append(n)
            c.append(held)
        counts += c
        spreads.append(max(c) - min(c))
    sp = np.asarray(spreads)
    return {"mean_count": float(np.mean(counts)), "mean_spread": float(sp.mean()),
            "spread_at_most_2": float(np.mean(sp <= 2)),
            "spreads": {int(v): int(n) for v, n in zip(*np.unique(sp, return_counts=True))},
            "trials_a_seed": float(np.sum(trials) / (repeats * seeds))}


def test_type(hm, actuation, gt, trials: int = TRIALS, seed: int = 0, timestep=None, scenes=None,
              max_trials: int | None = None, **kw) -> dict:
    """Every trial of grasp type ``gt`` and its rate, Wilson interval and verdict (step 4): ``trials``
    trials, then ``trials`` more while the type is :func:`undecided`, up to ``max_trials`` (default:
    ``trials``, no more; step 5)."""
    scenes = scenes if scenes is not None else {}
    cap = trials if max_trials is None else max(int(max_trials), trials)
    out = []
    n = trials
    while True:
        for t in range(len(out), n):
            obj = gt.objects[t % len(gt.objects)]
            # a scene per object as the type defines it: one name may come in two sizes or axis orders
            # (the gelatin box of types 6 and 30), so the key is the whole object, not its name
            key = (obj.name, obj.shape, tuple(obj.size), float(obj.mass))
            if key not in scenes:
                scenes[key] = Scene(hm, actuation, obj, timestep)
            out.append(run_trial(scenes[key], gt, np.random.default_rng([int(seed), gt.number, t]),
                                 frames=kw.get("frames") if t == 0 else None,
                                 **{k: v for k, v in kw.items() if k != "frames"}))
        n = next_stage(sum(r["held"] for r in out), n, trials, cap)
        if n is None:
            break
    trials = len(out)
    k = sum(r["held"] for r in out)
    lo, hi = wilson(k, trials)
    shown = next((r for r in out if r["held"]), next((r for r in out if r["palm_pose"] is not None), out[0]))
    q = [r["quality"] for r in out if r["palm_pose"] is not None]
    moved = [r["shift_mm"] for r in out if np.isfinite(r["shift_mm"])]
    turned = [r["turn_deg"] for r in out if np.isfinite(r["turn_deg"])]
    return {"grasp": gt.number, "name": gt.name, "kind": gt.kind, "opposition": gt.opposition,
            "load": gt.load,
            "objects": " / ".join(f"{o.name} ({o.dims_mm} mm, {1000 * o.mass:g} g)" for o in gt.objects),
            "trials": trials, "held_trials": int(k), "rate": k / trials, "ci_low": lo, "ci_high": hi,
            "held": is_held(k, trials), "marginal": bool(undecided(k, trials) and k > 0),
            "quality": float(np.median(q)) if q else 0.0, "contacts": shown["contacts"],
            "palm_pose": shown["palm_pose"], "penetration_mm": max(r["penetration_mm"] for r in out),
            "unstable_runs": int(sum(r["unstable"] for r in out)),
            "no_grasp": int(sum(r["palm_pose"] is None or r["reason"].startswith("closed") for r in out)),
            "shift_mm": float(np.median(moved)) if moved else float("nan"),
            "turn_deg": float(np.median(turned)) if turned else float("nan"), "runs": out}


@dataclass
class GraspTestResult:
    hand: str
    table: pd.DataFrame      # one row per grasp type (test_type's keys but runs)
    seed: int
    settings: dict
    seconds: float
    timings: dict = field(default_factory=dict)
    runs: dict = field(default_factory=dict)     # grasp -> its trials (run_trial's dicts)

    @property
    def n_held(self) -> int:
        return int(self.table["held"].sum())

    @property
    def n_marginal(self) -> int:
        """Types not held whose interval still reaches the held level."""
        return int(self.table["marginal"].sum())

    @property
    def rate_sum(self) -> float:
        """The held rates summed over the types: how many types one attempt of the hand's synthesis
        holds on average (step 4), the success rate the field's grasp benchmarks report, times the
        number of types.  Unlike :attr:`n_held`, a verdict per type, it has no threshold for a rate
        near the level to fall either side of: over ten seeds it moves by less than two types where
        the count moves by three or four (docs/concepts/grasps-held.md)."""
        return float(self.table["rate"].sum()) if len(self.table) else 0.0

    @property
    def n_unstable(self) -> int:
        return int(self.table["unstable_runs"].sum())

    @property
    def n_grasps(self) -> int:
        return len(self.table)

    @property
    def max_penetration_mm(self) -> float:
        return float(self.table["penetration_mm"].max()) if len(self.table) else 0.0

    def by_class(self) -> dict:
        return {k: {"held": int(p.held.sum()), "marginal": int(p.marginal.sum()), "of": len(p)}
                for k, p in self.table.groupby("kind")}

    def as_dict(self) -> dict:
        rows = []
        for r in self.table.to_dict("records"):
            row = {k: (round(v, 4) if isinstance(v, float) and math.isfinite(v) else v) for k, v in r.items()}
            for k in ("shift_mm", "turn_deg"):
                if not math.isfinite(r[k]):
                    row[k] = None
            row["grasp"] = int(r["grasp"])
            # a run that found no grasp has no shift or turn: None, never NaN (the JSON stays valid)
            row["runs"] = [{k: ((round(v, 4) if math.isfinite(v) else None) if isinstance(v, float) else v)
                            for k, v in x.items()} for x in self.runs.get(int(r["grasp"]), [])]
            rows.append(row)
        return {"hand": self.hand, "grasps_held": self.n_held, "grasps_marginal": self.n_marginal,
                "held_rate_sum": round(self.rate_sum, 4),
                "unstable_runs": self.n_unstable, "max_penetration_mm": self.max_penetration_mm,
                "n_grasps": self.n_grasps, "by_class": self.by_class(), "seed": self.seed, "settings": self.settings,
                "seconds": round(self.seconds, 3), "timings": {k: round(v, 3) for k, v in self.timings.items()},
                "grasps": rows}


# what a forked worker of grasp_test reads: the hand built once in the parent (its MuJoCo model, the
# drives), the types by number and test_type's options; each worker keeps its own scenes
_FORKED: dict = {}


def _one_type(number: int):
    """One grasp type in a forked worker (grasp_test with workers > 1): its table row and runs."""
    f = _FORKED
    r = test_type(f["hm"], f["actuation"], f["types"][number], f["trials"], f["seed"], f["timestep"],
                  f.setdefault("scenes", {}), f["max_trials"], **f["kw"])
    return r, r.pop("runs")


def grasp_test(hand, *, tips=None, palm=None, actuation=None, hand_length=None, grasps=None, seed: int = 0,
               manifold=None, joint_torque: float | None = None, squeeze_deg: float | None = None,
               trials: int | None = None, max_trials: int | None = None, candidates: int = CANDIDATES,
               simulate_best: int = SIMULATE_BEST,
               timestep: float | None = None, objects_file=None, frames=None, self_collision: bool = True,
               workers: int = WORKERS, n_samples=None, steps=None, **frame_options) -> GraspTestResult:
    """The grasp test (module docstring) of any hand :func:`handopt.hands.resolve.resolve` reads.

    ``grasps``: grasp numbers (default all 33); ``trials`` per type: None, the standard sequential
    test (``TRIALS`` a stage, up to ``MAX_TRIALS``, module docstring step 5), or exactly that many
    (``QUICK_TRIALS`` for study trials), extended up to ``max_trials`` while undecided when that is
    given; ``candidates`` per trial and ``simulate_best`` of them closed in physics;
    ``timestep`` (s, default the model's 2 ms); ``joint_torque`` (N m per driven joint),
    ``squeeze_deg``: the hand kind's drive defaults overridden; ``self_collision``: the digits
    collide with each other (on); ``frames(grasp, model, data, phase)``: called at the start, closed
    and loaded moments of each type's first trial (pictures); ``workers``: processes sharing the
    grasp types (the same table as one process: every trial has its own seed).  ``manifold``, ``n_samples`` and
    ``steps`` are accepted and play no part (the grasp is the hand's own, not the human's posture)."""
    if trials is None:
        trials, max_trials = TRIALS, (MAX_TRIALS if max_trials is None else max_trials)
    _whole_numbers(trials=trials, candidates=candidates, simulate_best=simulate_best, workers=workers,
                   **({"max_trials": max_trials} if max_trials is not None else {}))
    if timestep is not None and not (isinstance(timestep, (int, float)) and 1e-5 <= timestep <= 0.01):
        raise SpecError(f"timestep: expected seconds in 1e-5..0.01, got {timestep!r}")
    t0 = time.perf_counter()
    h, kind = physics_hand(hand, tips, palm, actuation, hand_length, **frame_options)
    settings = drive_settings(kind, joint_torque, squeeze_deg)
    if not isinstance(hand, str) or h.source in ("yaml", "urdf"):
        name = h.model.name if h.source != "spec" else hand.name
    else:
        name = str(hand)
    hm = build_hand(h.model, h.actuation, h.hand_length, kind, settings, name=name, collision=own_collision(hand, h),
                    self_collision=self_collision)
    types = grasp_types(objects_file)
    numbers = [g.number for g in types]
    if grasps is not None:
        bad = [g for g in grasps if g not in numbers]
        if bad:
            raise SpecError(f"grasps: {bad} are not grasp numbers; allowed {min(numbers)}..{max(numbers)}")
        types = [g for g in types if g.number in set(grasps)]
    t1 = time.perf_counter()
    rows, runs = [], {}
    scenes: dict = {}
    with counted_warnings():   # a diverged run is counted, not printed
        if workers > 1 and len(types) > 1 and frames is None:
            # one task a type, handed to whichever worker is free (types differ several-fold in cost); the
            # hand is built once here and reaches the workers by fork.  Every trial has its own seed and a
            # scene is reset at every trial, so the table does not depend on which worker ran a type
            _FORKED.clear()
            _FORKED.update(hm=hm, actuation=h.actuation, types={g.number: g for g in types}, trials=trials, seed=seed,
                           timestep=timestep, max_trials=max_trials,
                           kw=dict(n_candidates=candidates, simulate_best=simulate_best))
            try:
                fork = multiprocessing.get_context("fork")
                with ProcessPoolExecutor(min(workers, len(types)), mp_context=fork) as ex:
                    for row, rr in ex.map(_one_type, [g.number for g in types]):
                        rows.append(row)
                        runs[row["grasp"]] = rr
            finally:
                _FORKED.clear()
            types = []
        for gt in types:
            cb = (lambda m, d, ph, _g=gt.number: frames(_g, m, d, ph)) if frames else None
            r = test_type(hm, h.actuation, gt, trials, seed, timestep, scenes, max_trials, n_candidates=candidates,
                          simulate_best=simulate_best, frames=cb)
            runs[gt.number] = r.pop("runs")
            rows.append(r)
    t2 = time.perf_counter()
    st = {"kind": kind, "joint_torque_nm": settings.joint_torque, "squeeze_deg": settings.squeeze_deg,
          "trials": int(trials), "repeats": int(trials),   # (repeats: the former name, read by the bench)
          "max_trials": int(max(trials, max_trials or trials)),
          "candidates": int(candidates), "simulate_best": int(simulate_best),
          "hold_s": HOLD_S, "max_shift_mm": 1000 * MAX_SHIFT, "max_turn_deg": MAX_TURN_DEG,
          "load_factor": LOAD_FACTOR, "held_level": HELD_LEVEL, "wilson_z": WILSON_Z,
          "timestep_s": float(timestep) if timestep is not None else TIMESTEP,
          "hand_length_mm": h.hand_length * 1000, "collision": hm.collision,
          "self_collision": bool(self_collision)}
    return GraspTestResult(name, pd.DataFrame(rows), int(seed), st, t2 - t0, {"load": t1 - t0, "physics": t2 - t1},
                           runs)
