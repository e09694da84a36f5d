"""handopt's front door: score a hand, run a design study, load a manifold.

::

    import handopt
    r = handopt.score("michelangelo")                 # a reference hand (handopt.hands)
    r = handopt.score("hands/michelangelo.yaml")      # a hand file (URDF + tips + actuation)
    r = handopt.score("my_hand.urdf", tips=["th_tip", "if_tip", "mf_tip", "rf_tip", "lf_tip"])
    r = handopt.score(spec)                           # a HandSpec
    print(r.ai, r.n_samples, r.manifold_hash)

    study = handopt.run_study("studies/prosthesis.yaml", n_trials=50, workers=2)
    fm = handopt.load_manifold("my_manifold.npz")

The command line (``handopt score``, ``handopt study run``, ``handopt export-urdf``,
``handopt render``) goes through these calls.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from .errors import HandoptError

HAND_FILE_SUFFIXES = (".urdf", ".xml", ".mjcf")
YAML_SUFFIXES = (".yaml", ".yml")


@dataclass
class HandScore:
    """The result of :func:`score`.

    ``ai`` in percent of the human manifold's reachable cells; ``hand_length`` in metres (the
    encoding's normalisation; with ``sweep_length`` the best one); ``latent`` (M, 2) the
    projections of the samples; ``frames`` the palm and fingertip frames the poses were taken in.
    ``ai_faithful``: the faithful AI (only samples the human manifold reconstructs as well as
    human poses count; ``recon_median`` their median reconstruction error); ``grasp_reach``: a
    :class:`handopt.reach.ReachResult` (per grasp type: distance, threshold, reached) when asked
    for (``score(..., grasps=True)``), else None.
    ``ai_capability``: with ``score(..., capability=True)``, the capability AI
    (:mod:`handopt.capability`: the paper's AI of the human test poses the hand reproduces);
    ``capability`` the full :class:`handopt.capability.CapabilityResult`.
    """
    hand: str
    ai: float
    n_samples: int
    n_actuators: int
    n_joints: int
    hand_length: float
    manifold_hash: str
    latent: np.ndarray = field(repr=False)
    seconds: float
    source: str = "spec"   # reference | yaml | urdf | mjcf | spec
    seed: int = 0
    joints: list[str] = field(default_factory=list)
    sweep: list[tuple[float, float]] | None = None   # [(hand length m, AI %), ...] with sweep_length
    frames: dict | None = None
    ai_faithful: float | None = None
    grasp_reach: Any = None
    recon_median: float | None = None
    hand_length_estimate: float | None = None   # m, for an imported URDF/MJCF
    warnings: list[str] = field(default_factory=list)
    actuators: list[str] = field(default_factory=list)
    hand_length_rule: str = ""   # how hand_length_estimate was made (imported files)
    ai_capability: float | None = None   # score(..., capability=True): handopt.capability
    capability: Any = None
    grasp_test: Any = None               # score(..., physics=True): handopt.physics.grasp.GraspTestResult

    def as_dict(self) -> dict:
        """A JSON-serialisable summary (no latent points; lengths also in mm)."""
        d = {"hand": self.hand, "ai": float(self.ai), "n_samples": int(self.n_samples),
             "n_actuators": int(self.n_actuators), "n_joints": int(self.n_joints),
             "hand_length_mm": float(self.hand_length * 1000), "manifold_hash": self.manifold_hash,
             "seconds": round(self.seconds, 4), "source": self.source, "seed": self.seed, "joints": list(self.joints)}
        if self.sweep is not None:
            d["sweep"] = [(float(L * 1000), float(a)) for L, a in self.sweep]
        if self.frames is not None:
            d["frames"] = self.frames
            palm = self.frames.get("palm")
            d["palm"] = palm.get("link") if isinstance(palm, dict) else palm
        if self.actuators:
            d["actuators"] = list(self.actuators)
        if self.hand_length_estimate is not None:
            d["hand_length_estimate_mm"] = float(self.hand_length_estimate * 1000)
        if self.hand_length_rule:
            d["hand_length_rule"] = self.hand_length_rule
        if self.frames is not None and isinstance(self.frames.get("stand_in"), dict):
            d["stand_in"] = self.frames["stand_in"]
        d["warnings"] = list(self.warnings)
        for k in ("ai_faithful", "recon_median"):
            v = getattr(self, k)
            if v is not None:
                d[k] = float(v)
        if self.grasp_reach is not None:
            d["grasp_reach"] = self.grasp_reach.as_dict()
        if self.capability is not None:   # capability AI (handopt.capability)
            d["ai_capability"] = float(self.ai_capability)
            d["capability"] = self.capability.as_dict()
        if self.grasp_test is not None:   # grasps held in physics (handopt.physics.grasp)
            d["grasps_held"] = int(self.grasp_test.n_held)
            d["grasp_test"] = self.grasp_test.as_dict()
        return d

    @property
    def grasps_held(self) -> int | None:
        """Grasps held in the physics grasp test (``score(..., physics=True)``), else None."""
        return None if self.grasp_test is None else int(self.grasp_test.n_held)


def load_manifold(path=None):
    """The frozen human manifold: ``path`` (an ``.npz`` from ``handopt manifold build``), else
    ``$HANDOPT_MANIFOLD``, else the one shipped with handopt."""
    from .manifold.frozen import FrozenManifold, load_default

    if isinstance(path, FrozenManifold):
        return path
    return load_default(None if path is None else str(path))


def _is_hand_file(p: Path) -> bool:
    return p.suffix.lower() in HAND_FILE_SUFFIXES


def load_hand_yaml(path, hand_length: float | None = None):
    """A ``hands/<name>.yaml`` (URDF file name, tips, actuation, sampling): returns
    (HandModel, Actuation, Sampling, hand length m)."""
    from .io.hand import load_hand
    from .spec import DIGITS, SpecError, load_yaml

    p = Path(path)
    d = load_yaml(p, "hand file")
    if not isinstance(d, dict) or "urdf" not in d or not isinstance(d.get("tips"), dict):
        raise SpecError(f"hand file {p}: expected a mapping with keys urdf, tips, actuation "
                        "(the layout of hands/*.yaml)")
    missing = [dg for dg in DIGITS if dg not in d["tips"]]
    if missing:
        raise SpecError(f"hand file {p}: tips: missing {missing}; give all of {list(DIGITS)}")
    tips = []
    for dg in DIGITS:
        t = d["tips"][dg]
        if not (isinstance(t, dict) and isinstance(t.get("link"), str)):
            raise SpecError(f"hand file {p}: tips.{dg}: expected a mapping with a link name and optional xyz_mm, "
                            f"rpy_deg, got {t!r}")
        try:
            xyz = np.asarray(t.get("xyz_mm", [0, 0, 0]), float).reshape(3) / 1000.0
            rpy = np.radians(np.asarray(t.get("rpy_deg", [0, 0, 0]), float).reshape(3))
        except (TypeError, ValueError):
            raise SpecError(f"hand file {p}: tips.{dg}: xyz_mm and rpy_deg must be three numbers each") from None
        if not (np.isfinite(xyz).all() and np.isfinite(rpy).all()):
            raise SpecError(f"hand file {p}: tips.{dg}: xyz_mm and rpy_deg must be finite")
        tips.append(f"{t['link']}@" + ",".join(repr(float(v)) for v in (*xyz, *rpy)))
    hl = hand_length
    if hl is None and "hand_length_mm" in d:
        try:
            hl = float(d["hand_length_mm"]) / 1000.0
        except (TypeError, ValueError):
            raise SpecError(f"hand file {p}: hand_length_mm: expected a number, got {d['hand_length_mm']!r}") from None
        if not (np.isfinite(hl) and hl > 0):
            raise SpecError(f"hand file {p}: hand_length_mm: expected a positive length, got {d['hand_length_mm']!r}")
    model, act, sampling, hl = load_hand(p.parent / d["urdf"], tips, None, p, hl, palm_frame="link")
    model.name = d.get("name", p.stem)
    return model, act, sampling, hl


FRAME_OPTIONS = ("palm_frame", "tip_frame", "tip_rotations", "open_posture", "palm_origin", "mirror")


@dataclass
class LoadedHand:
    """A hand ready to score: its model, actuation, sampling and encoding hand length (m); where it
    came from (``source``: reference | yaml | urdf | mjcf | spec); for an imported file the frames used,
    the estimated hand length and the import's warnings."""
    model: Any
    actuation: Any
    sampling: Any
    hand_length: float
    source: str
    frames: dict | None = None
    hand_length_estimate: float | None = None
    warnings: list[str] = field(default_factory=list)
    length_rule: str = ""            # how hand_length_estimate was made (imported files)


def load(hand, tips: Sequence[str] | None = None, palm: str | None = None, actuation=None,
         hand_length: float | None = None, samples: int | None = None, **frame_options) -> LoadedHand:
    """Any hand handopt reads, as a :class:`LoadedHand`: a reference name
    (:func:`handopt.hands.get_hand`), a ``hands/*.yaml``, a URDF/MJCF path (``tips`` required: five
    ``LINK`` or ``LINK@x,y,z[,roll,pitch,yaw]``, thumb first; a link, MJCF body or site) or a
    :class:`~handopt.spec.HandSpec`.  ``hand_length`` in metres overrides the hand's own.  An
    ``actuation`` YAML that names ``tips`` and ``hand_length_mm`` (an export sidecar) supplies them
    when they are not given.
    ``frame_options`` (URDF/MJCF only): ``palm_frame``, ``tip_frame``, ``tip_rotations``,
    ``open_posture`` of :func:`handopt.io.import_hand`."""
    from .kinematics import HandModel
    from .spec import HAND_LENGTH_RANGE, HandSpec, SpecError
    from .units import check_positive, check_range

    if hand_length is not None:
        hand_length = check_positive("hand_length", hand_length, "m", error=SpecError)
        check_range("hand_length", hand_length, "m", *HAND_LENGTH_RANGE, SpecError)
    unknown = set(frame_options) - set(FRAME_OPTIONS)
    if unknown:
        raise SpecError(f"unexpected options {sorted(unknown)}; allowed: {list(FRAME_OPTIONS)}")
    given = {k: v for k, v in frame_options.items()
             if v is not None and not (isinstance(v, (dict, list, tuple)) and len(v) == 0)}
    if isinstance(hand, HandSpec):
        if given:
            raise SpecError(f"hand {hand.name!r}: {sorted(given)} are for URDF/MJCF files; a HandSpec has its frames")
        return LoadedHand(HandModel.from_spec(hand), hand.actuation, hand.sampling, hand_length or hand.hand_length,
                          "spec")
    if not isinstance(hand, (str, Path)):
        raise SpecError(f"hand: expected a reference name, a hand file path or a HandSpec, got {type(hand).__name__}")
    p = Path(hand)
    if p.suffix.lower() in YAML_SUFFIXES:
        if tips or palm or actuation or given:
            raise SpecError(f"hand {p}: a hand file carries its own tips, palm and actuation (and frames); "
                            "do not give them")
        model, act, sampling, hl = load_hand_yaml(p, hand_length)
        return LoadedHand(model, act, sampling, hl, "yaml")
    if _is_hand_file(p) or p.exists():
        if isinstance(actuation, (str, Path)) and (not tips or hand_length is None):
            from .io.hand import actuation_file_hand   # an export sidecar names the tips and the hand length

            side = actuation_file_hand(actuation)
            tips = tips or side.get("tips")
            hand_length = hand_length if hand_length is not None else side.get("hand_length")
        if not tips:
            raise SpecError(f"tips: a URDF/MJCF hand ({p}) needs five fingertip links (a link, MJCF body "
                            "or site), LINK or LINK@x,y,z[,roll,pitch,yaw] (a point and a rotation in LINK), "
                            "thumb first; "
                            "a missing digit: PALM_LINK@x,y,z")
        from .io.hand import import_hand

        h = import_hand(p, list(tips), palm, actuation, hand_length, samples or 20000, **given)
        return LoadedHand(h.model, h.actuation, h.sampling, h.hand_length, h.source, h.frames, h.hand_length_estimate,
                          list(h.warnings), h.length_rule)
    from .hands import get_hand

    if tips or palm or actuation or given:
        raise SpecError(f"hand {hand!r}: tips, palm and actuation (and frame options) are for URDF/MJCF "
                        "files; a reference hand has its own")
    spec = get_hand(str(hand))
    return LoadedHand(HandModel.from_spec(spec), spec.actuation, spec.sampling, hand_length or spec.hand_length,
                      "reference")


def load_any_hand(hand, tips: Sequence[str] | None = None, palm: str | None = None, actuation=None,
                  hand_length: float | None = None, samples: int | None = None, **frame_options):
    """:func:`load` as a tuple (HandModel, Actuation, Sampling, hand length m, source)."""
    h = load(hand, tips, palm, actuation, hand_length, samples, **frame_options)
    return h.model, h.actuation, h.sampling, h.hand_length, h.source


ONE_CELL_FRACTION = 0.9  # warn when this share of the poses falls into a single latent cell


def score(hand, *, tips: Sequence[str] | None = None, palm: str | None = None, actuation=None,
          hand_length: float | None = None, samples: int | None = None, seed: int = 0, manifold=None,
          sweep_length: Sequence[float] | None = None, progress=None, grasps: bool = False,
          capability: bool = False, physics: bool = False, **frame_options) -> HandScore:
    """The Anthropomorphism Index of one hand.

    ``hand``: a reference name (``handopt.hands.REFERENCE_HANDS``), a ``hands/*.yaml`` path, a
    URDF/MJCF path (with ``tips``; optional ``palm`` link, ``actuation`` YAML, and the frame options
    ``palm_frame``, ``tip_frame``, ``tip_rotations``, ``open_posture`` of
    :func:`handopt.io.import_hand`) or a HandSpec.
    ``hand_length`` in metres (default: the hand's own, or estimated for a URDF/MJCF);
    ``samples``: that many uniform random actuator samples instead of the hand's own scheme;
    ``seed``: their seed; ``manifold``: a FrozenManifold or an ``.npz`` path (default:
    :func:`load_manifold`); ``sweep_length``: hand lengths in metres to try (the AI is the best
    of them, ``result.sweep`` the curve); ``progress(total, desc)``: a progress-bar factory for
    the sweep (:func:`handopt.progress.bar`); ``grasps``: also the grasp reach
    (:func:`handopt.reach.grasp_reach`, a few seconds: for each grasp type of the manifold's
    dataset the distance of the hand's nearest reachable pose to the human finals and whether it
    is within the human trial-to-trial distance); ``capability``: also the capability AI
    (:func:`handopt.capability.capability`, 1-4 s on 2 cores: the paper's AI of the human test
    poses the hand reproduces; its search draws its own uniform samples over the actuator
    ranges, so ``samples`` and the hand's sampling scheme do not change it); ``physics``: also the
    grasp test in MuJoCo (:func:`grasp_test` with ``seed``; 4-70 s: ``result.grasps_held``,
    ``result.grasp_test``; needs the ``mujoco`` package; a mirrored left hand is not simulated and
    gets a warning instead).  ``result.warnings`` says
    when the number looks like
    a frame problem (nearly every pose in one latent cell) or the import found something odd.
    """
    from .evaluate import score_model, sweep_hand_length
    from .spec import SpecError

    t0 = time.perf_counter()
    fm = load_manifold(manifold)
    if samples is not None and int(samples) < 1:
        raise SpecError(f"samples: must be >= 1, got {samples}")
    h = load(hand, tips, palm, actuation, hand_length, samples, **frame_options)
    model, act, sampling, hl, source = h.model, h.actuation, h.sampling, h.hand_length, h.source
    curve = None
    if sweep_length is not None:
        hl, _, curve = sweep_hand_length(None, fm, sweep_length, seed=seed, n_samples=samples, progress=progress,
                                         model=model, actuation=act, sampling=sampling)
    s = score_model(model, act, sampling, hl, fm, seed=seed, n_samples=samples, faithful=True, progress=progress)
    name = model.name if source != "spec" else hand.name
    reach = None
    if grasps:
        from .reach import grasp_reach

        reach = grasp_reach(model, act, hl, fm, name=name, n_samples=samples or 20000, seed=seed)
    cap = None
    if capability:
        from .capability import capability as _capability

        cap = _capability(model, act, hl, fm, name=name)
    held = None
    if physics:
        from .physics.grasp import grasp_test as _grasp_test
        from .physics.model import is_mirrored, mirrored_refusal

        if is_mirrored(h):   # a left hand scored as its mirror image cannot be simulated so
            h.warnings.append(f"physics: {mirrored_refusal(hand)}")
        else:
            held = _grasp_test(hand, tips=tips, palm=palm, actuation=actuation, hand_length=hl, seed=seed,
                               manifold=fm, **frame_options)
    frames = h.frames if h.frames is not None else {
        "palm": model.palm, "tips": list(model.tip_links), "tip_offsets": model.tip_offsets[:, :3, 3].tolist()}
    warnings = list(h.warnings)
    if s.n_samples:
        share = s.top_cell_share   # counted over every sample as they streamed
        if share >= ONE_CELL_FRACTION:
            warnings.append(f"{share:.0%} of the poses land in one latent cell (the random hands' value): check the "
                            "palm and fingertip frames (handopt render FILE --frames ...), the tip order and the "
                            "hand length")
    return HandScore(hand=str(name), ai=float(s.ai), n_samples=s.n_samples,
                     n_actuators=int(act.n_actuators), n_joints=int(model.n_joints), hand_length=float(hl),
                     manifold_hash=fm.content_hash, latent=s.latent, seconds=time.perf_counter() - t0,
                     source=source, seed=int(seed), joints=list(model.joint_names), sweep=curve, frames=frames,
                     ai_faithful=s.ai_faithful, recon_median=s.recon_median, grasp_reach=reach,
                     hand_length_estimate=h.hand_length_estimate, warnings=warnings,
                     actuators=list(getattr(act, "names", ()) or ()), hand_length_rule=h.length_rule,
                     ai_capability=None if cap is None else cap.ai_capability, capability=cap, grasp_test=held)


def run_study(config, n_trials: int | None = None, *, storage=None, study_name: str | None = None,
              workers: int = 1, manifold=None, threads: int | None = None, progress: bool = True,
              allow_new_manifold: bool = False):
    """Run, or top up, a design study to ``n_trials`` finished trials in total; returns the
    Optuna study.  ``config``: a study YAML path, a mapping or a StudyConfig; ``storage``: an
    Optuna storage URL or journal path (default ``results/studies.journal``); ``manifold``: a
    FrozenManifold or an ``.npz`` path, used by every worker and recorded in the study (a study
    scored on another manifold is refused unless ``allow_new_manifold``: then a new study named
    ``<name>-m<hash12>`` is used)."""
    from . import study as st

    cfg = config if isinstance(config, st.StudyConfig) else st.load_config(config)
    return st.run_study(cfg, n_trials=n_trials, storage=storage, study_name=study_name, workers=workers,
                        manifold=load_manifold(manifold), progress=progress, threads=threads,
                        allow_new_manifold=allow_new_manifold)


def grasp_test(hand, **kw):
    """The grasp test in physics (:func:`handopt.physics.grasp.grasp_test`): per grasp type of the
    GRASP taxonomy, whether the hand closed on the grasp's object keeps it under gravity along six
    palm-frame directions; a :class:`~handopt.physics.grasp.GraspTestResult` (``n_held``, ``table``)."""
    from .physics.grasp import grasp_test as _grasp_test

    return _grasp_test(hand, **kw)


__all__ = ["HandScore", "LoadedHand", "score", "grasp_test", "run_study", "load", "load_manifold", "load_any_hand",
           "load_hand_yaml", "HandoptError"]
