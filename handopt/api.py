"""handopt's front door: score a hand, run a design study, load a manifold.

::

    import handopt
    r = handopt.score("michelangelo")                 # a reference hand (handopt.hands.reference)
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
from typing import Any, Mapping, Sequence

import numpy as np

from handopt import study
from handopt.core.spec import SpecError
from handopt.errors import HandoptError
from handopt.hands.resolve import frame_warning, resolve
from handopt.manifold.frozen import FrozenManifold, load_default
from handopt.measures.capability import capability as capability_ai
from handopt.measures.evaluate import score_model, sweep_hand_length
from handopt.measures.reach import grasp_reach
from handopt.physics.grasp import grasp_test as physics_grasp_test
from handopt.physics.model import is_mirrored, mirrored_refusal


@dataclass
class HandScore:
    """The result of :func:`score`: the Anthropomorphism Index of one hand and what it was computed from.

    The optional measures are None unless :func:`score` was asked for them: ``grasp_reach`` with
    ``score(..., grasps=True)``, ``ai_capability``, ``capability_auc`` and ``capability`` with
    ``score(..., capability=True)``, ``grasp_test`` with ``score(..., physics=True)``.

    Attributes
    ----------
    hand : str
        The hand's name.
    ai : float
        The Anthropomorphism Index, in percent of the human manifold's reachable cells.
    n_samples : int
        The number of actuator samples scored.
    n_actuators : int
        The hand's number of actuators.
    n_joints : int
        The hand's number of joints.
    hand_length : float
        Hand length in metres: the encoding's normalisation (with ``sweep_length``, the best one).
    manifold_hash : str
        The content hash of the frozen manifold the hand was scored on.
    latent : numpy.ndarray
        (M, 2) the projections of the samples onto the manifold's latent space (latent units).
    seconds : float
        Wall-clock time of the score, in seconds.
    source : str
        What the hand was read from: ``reference``, ``yaml``, ``urdf``, ``mjcf`` or ``spec`` (default ``spec``).
    seed : int
        The seed of the samples (default 0).
    joints : list of str
        The hand's joint names.
    sweep : list of (float, float) or None
        With ``sweep_length``: the curve ``[(hand length in m, AI in %), ...]``; else None.
    frames : dict or None
        The palm and fingertip frames the poses were taken in.
    ai_faithful : float or None
        The faithful AI, in percent: only samples the human manifold reconstructs as well as human poses
        count.
    grasp_reach : handopt.measures.reach.ReachResult or None
        When asked for (``score(..., grasps=True)``): a :class:`handopt.measures.reach.ReachResult` (per
        grasp type: distance, threshold, reached); else None.
    recon_median : float or None
        The median reconstruction error of the samples (60-D encoding units), beside ``ai_faithful``.
    hand_length_estimate : float or None
        For an imported URDF/MJCF: the estimated hand length, in metres.
    warnings : list of str
        When the number looks like a frame problem (nearly every pose in one latent cell) or the import
        found something odd.
    actuators : list of str
        The actuators' names.
    hand_length_rule : str
        How ``hand_length_estimate`` was made (imported files); empty otherwise.
    ai_capability : float or None
        With ``score(..., capability=True)``: the capability AI, in percent
        (:mod:`handopt.measures.capability`: the paper's AI of the human test poses the hand reproduces).
    capability_auc : float or None
        With ``score(..., capability=True)``, beside ``ai_capability``: the graded capability, in percent:
        the normalised area under the capability against a tolerance from 0 to
        ``handopt.measures.capability.TOLERANCE_MAX`` (60-D encoding units), from the same search.
    capability : handopt.measures.capability.CapabilityResult or None
        With ``score(..., capability=True)``: the full :class:`handopt.measures.capability.CapabilityResult`
        (``capability.curve()``).
    grasp_test : handopt.physics.grasp.GraspTestResult or None
        With ``score(..., physics=True)``: the grasp test in physics,
        a :class:`handopt.physics.grasp.GraspTestResult` (``n_held``, ``table``).

    See Also
    --------
    score : makes it.
    HandScore.as_dict : a JSON-serialisable summary.

    Examples
    --------
    >>> import handopt
    >>> r = handopt.score("michelangelo")
    >>> print(r.ai, r.n_samples, r.manifold_hash)
    >>> r.as_dict()["hand_length_mm"]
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
    ai_capability: float | None = None   # score(..., capability=True): handopt.measures.capability
    capability_auc: float | None = None  # score(..., capability=True): the graded capability's area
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
        if self.capability is not None:   # capability AI (handopt.measures.capability)
            d["ai_capability"] = float(self.ai_capability)
            d["capability_auc"] = float(self.capability_auc)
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
    """The frozen human manifold.

    Loading verifies the artifact and never refits it; a file is loaded once per process.

    Parameters
    ----------
    path : str, pathlib.Path or FrozenManifold, optional
        An ``.npz`` from ``handopt manifold build``; a FrozenManifold is returned as it is.  Default:
        ``$HANDOPT_MANIFOLD``, else the one shipped with handopt.

    Returns
    -------
    FrozenManifold
        The manifold every AI is computed on.

    Raises
    ------
    HandoptError
        The file does not exist, or is not a manifold artifact handopt can read.

    Examples
    --------
    >>> import handopt
    >>> fm = handopt.load_manifold()                   # $HANDOPT_MANIFOLD, else the shipped one
    >>> fm = handopt.load_manifold("my_manifold.npz")  # from `handopt manifold build --out my_manifold.npz`
    >>> fm.content_hash
    """
    if isinstance(path, FrozenManifold):
        return path
    return load_default(None if path is None else str(path))


def score(hand, *, tips: Sequence[str] | None = None, palm: str | None = None, actuation=None,
          hand_length: float | None = None, samples: int | None = None, seed: int = 0, manifold=None,
          sweep_length: Sequence[float] | None = None, progress=None, grasps: bool = False,
          capability: bool = False, physics: bool | Mapping[str, Any] = False, **frame_options) -> HandScore:
    """The Anthropomorphism Index of one hand.

    The hand's actuator samples (its own sampling scheme, or ``samples`` uniform random ones) are
    projected onto the frozen human manifold's latent grid; the AI is the confidence-weighted area of
    the cells they occupy, in percent of the human manifold's reachable cells.  The options add
    further measures to the result.

    Parameters
    ----------
    hand : str, pathlib.Path or HandSpec
        A reference name (``handopt.hands.reference.REFERENCE_HANDS``), a ``hands/*.yaml`` path, a URDF/MJCF
        path (with ``tips``; optional ``palm``, ``actuation`` and frame options) or a HandSpec.
    tips : sequence of str, optional
        For a URDF/MJCF path: the fingertip links (see :func:`handopt.io.import_hand`).
    palm : str, optional
        For a URDF/MJCF path: the palm link.
    actuation : str or pathlib.Path, optional
        For a URDF/MJCF path: an actuation YAML.
    hand_length : float, optional
        Hand length in metres (default: the hand's own, or estimated for a URDF/MJCF).
    samples : int, optional
        That many uniform random actuator samples instead of the hand's own scheme (>= 1).
    seed : int, default 0
        The samples' seed (also the grasp test's with ``physics``).
    manifold : FrozenManifold or str or pathlib.Path, optional
        A FrozenManifold or an ``.npz`` path (default: :func:`load_manifold`).
    sweep_length : sequence of float, optional
        Hand lengths in metres to try: the AI is the best of them, ``result.sweep`` the curve.
    progress : callable, optional
        ``progress(total, desc)``: a progress-bar factory for the sweep (:func:`handopt.progress.bar`).
    grasps : bool, default False
        Also the grasp reach (:func:`handopt.measures.reach.grasp_reach`, a few seconds): for each grasp
        type of the manifold's dataset the distance of the hand's nearest reachable pose to the human
        finals and whether it is within the human trial-to-trial distance (``result.grasp_reach``).
    capability : bool, default False
        Also the capability AI (:func:`handopt.measures.capability.capability`, 1-4 s on 2 cores: the
        paper's AI of the human test poses the hand reproduces), and ``capability_auc``, the graded
        capability's area, from the same search.  Its search draws its own uniform samples over the
        actuator ranges, so ``samples`` and the hand's sampling scheme do not change it.
    physics : bool or mapping, default False
        Also the grasp test in MuJoCo (:func:`grasp_test` with ``seed``; the full test takes one to five
        minutes a hand on 2 cores): ``result.grasps_held``, ``result.grasp_test``.  A mapping instead of
        True passes its options, e.g. ``{"grasps": [2, 16], "trials": 4}``.  Needs the ``mujoco`` package;
        a mirrored left hand is not simulated and gets a warning instead.
    **frame_options
        For a URDF/MJCF path: the frame options ``palm_frame``, ``tip_frame``, ``tip_rotations``,
        ``open_posture`` (and ``palm_origin``, ``mirror``) of :func:`handopt.io.import_hand`.

    Returns
    -------
    HandScore
        The AI and what it was computed from.  ``result.warnings`` says when the number looks like a
        frame problem (nearly every pose in one latent cell) or the import found something odd.

    Raises
    ------
    HandoptError
        Input that cannot be used (an unknown reference hand, ``samples`` below 1, a missing manifold
        file, ...); the message names the parameter.

    See Also
    --------
    grasp_test : the grasp test in physics on its own.

    Examples
    --------
    >>> import handopt
    >>> r = handopt.score("michelangelo")                 # a reference hand (handopt.hands.reference)
    >>> r = handopt.score("hands/michelangelo.yaml")      # a hand file (URDF + tips + actuation)
    >>> r = handopt.score("my_hand.urdf", tips=["th_tip", "if_tip", "mf_tip", "rf_tip", "lf_tip"])
    >>> print(r.ai, r.n_samples, r.manifold_hash)
    >>> r = handopt.score("michelangelo", grasps=True, capability=True)
    >>> r = handopt.score("michelangelo", physics={"grasps": [2, 16], "trials": 4})
    """
    t0 = time.perf_counter()
    fm = load_manifold(manifold)
    if samples is not None and int(samples) < 1:
        raise SpecError(f"samples: must be >= 1, got {samples}")
    h = resolve(hand, tips, palm, actuation, hand_length, samples, **frame_options)
    model, act, sampling, hl, source = h.model, h.actuation, h.sampling, h.hand_length, h.source
    curve = None
    if sweep_length is not None:
        hl, _, curve = sweep_hand_length(None, fm, sweep_length, seed=seed, n_samples=samples, progress=progress,
                                         model=model, actuation=act, sampling=sampling)
    s = score_model(model, act, sampling, hl, fm, seed=seed, n_samples=samples, faithful=True, progress=progress)
    name = model.name if source != "spec" else hand.name
    reach = None
    if grasps:
        reach = grasp_reach(model, act, hl, fm, name=name, n_samples=samples or 20000, seed=seed)
    cap = None
    if capability:
        cap = capability_ai(model, act, hl, fm, name=name)
    held = None
    if physics:
        if is_mirrored(h):   # a left hand scored as its mirror image cannot be simulated so
            h.warnings.append(f"physics: {mirrored_refusal(hand)}")
        else:
            options = dict(physics) if isinstance(physics, Mapping) else {}
            held = physics_grasp_test(hand, tips=tips, palm=palm, actuation=actuation, hand_length=hl, seed=seed,
                                      manifold=fm, **options, **frame_options)
    frames = h.frames if h.frames is not None else {
        "palm": model.palm, "tips": list(model.tip_links), "tip_offsets": model.tip_offsets[:, :3, 3].tolist()}
    warnings = list(h.warnings)
    if s.n_samples and (w := frame_warning(s.top_cell_share)):   # counted over every sample as they streamed
        warnings.append(w)
    return HandScore(hand=str(name), ai=float(s.ai), n_samples=s.n_samples,
                     n_actuators=int(act.n_actuators), n_joints=int(model.n_joints), hand_length=float(hl),
                     manifold_hash=fm.content_hash, latent=s.latent, seconds=time.perf_counter() - t0,
                     source=source, seed=int(seed), joints=list(model.joint_names), sweep=curve, frames=frames,
                     ai_faithful=s.ai_faithful, recon_median=s.recon_median, grasp_reach=reach,
                     hand_length_estimate=h.hand_length_estimate, warnings=warnings,
                     actuators=list(getattr(act, "names", ()) or ()), hand_length_rule=h.length_rule,
                     ai_capability=None if cap is None else cap.ai_capability,
                     capability_auc=None if cap is None else cap.capability_auc, capability=cap, grasp_test=held)


def run_study(config, n_trials: int | None = None, *, storage=None, study_name: str | None = None,
              workers: int = 1, manifold=None, threads: int | None = None, progress: bool = True,
              allow_new_manifold: bool = False):
    """Run, or top up, a design study to ``n_trials`` finished trials in total.

    Every trial, in this process or a worker, is scored on ``manifold``, whose hash the study records.

    Parameters
    ----------
    config : str, pathlib.Path, mapping or StudyConfig
        A study YAML path, a mapping or a StudyConfig.
    n_trials : int, optional
        Finished trials the study should hold in total (>= 1; default: the config's ``n_trials``).
    storage : str or optuna storage, optional
        An Optuna storage URL or journal path (default ``results/studies.journal``), or a storage object.
        More than one worker needs a storage the processes can share (SQLite file, journal file, server).
    study_name : str, optional
        The study's name (default: the config's name).
    workers : int, default 1
        Processes that run trials (>= 1).
    manifold : FrozenManifold or str or pathlib.Path, optional
        A FrozenManifold or an ``.npz`` path (default: :func:`load_manifold`), used by every worker and
        recorded in the study.
    threads : int, optional
        Torch threads per process (default: with several workers, the machine's threads shared among them).
    progress : bool, default True
        Show a progress bar of the trials (on stderr).
    allow_new_manifold : bool, default False
        A study scored on another manifold is refused unless ``allow_new_manifold``: then a new study named
        ``<name>-m<hash12>`` is used.

    Returns
    -------
    optuna.study.Study
        The Optuna study.

    Raises
    ------
    HandoptError
        A bad config or option (``n_trials`` or ``workers`` below 1, several workers on a storage the
        processes cannot share), or a study scored on another manifold without ``allow_new_manifold``.

    Examples
    --------
    >>> import handopt
    >>> study = handopt.run_study("studies/prosthesis.yaml", n_trials=50, workers=2)
    >>> study.best_trials
    """
    cfg = config if isinstance(config, study.StudyConfig) else study.load_config(config)
    return study.run_study(cfg, n_trials=n_trials, storage=storage, study_name=study_name, workers=workers,
                        manifold=load_manifold(manifold), progress=progress, threads=threads,
                        allow_new_manifold=allow_new_manifold)


def grasp_test(hand, **kw):
    """The grasp test in physics (:func:`handopt.physics.grasp.grasp_test`).

    Per grasp type of the GRASP taxonomy: whether the hand, closed on the grasp's object, keeps it under
    gravity along six palm-frame directions.  Needs the ``mujoco`` package.

    Parameters
    ----------
    hand : str, pathlib.Path or HandSpec
        Any hand :func:`score` takes (a reference name, a ``hands/*.yaml`` path, a URDF/MJCF path with
        ``tips``, a HandSpec).
    **kw
        The options of :func:`handopt.physics.grasp.grasp_test`, passed on: ``tips``, ``palm``, ``actuation``,
        ``hand_length`` (m) and the frame options as for :func:`score`; ``grasps`` (grasp numbers, default
        all 33), ``seed``, ``trials`` per type, ``candidates``, ``simulate_best``, ``timestep`` (s),
        ``joint_torque`` (N m), ``squeeze_deg``, ``self_collision``, ``workers``, ...

    Returns
    -------
    handopt.physics.grasp.GraspTestResult
        A :class:`~handopt.physics.grasp.GraspTestResult` (``n_held``, ``table``).

    Raises
    ------
    HandoptError
        An option that cannot be used (e.g. ``trials`` below 1, a grasp number that does not exist).

    Examples
    --------
    >>> import handopt
    >>> res = handopt.grasp_test("michelangelo", grasps=[2, 16], trials=4)
    >>> res.n_held
    """
    return physics_grasp_test(hand, **kw)


__all__ = ["HandScore", "score", "grasp_test", "run_study", "load_manifold", "HandoptError"]
