"""Results of studies: completed trials, fronts, tables, reference points, trial selection."""
from __future__ import annotations

import json
import math
import warnings
from typing import Any, Mapping, Sequence

import optuna
import pandas as pd

from handopt.core.spec import HandSpec, spec_from_dict
from handopt.errors import HandoptError
from handopt.hands import reference as hands
from handopt.manifold.frozen import load_default
from handopt.physics.grasp import REPORT_WORKERS, grasp_test
from handopt.study import registry
from handopt.study.config import StudyError
from handopt.study.registry import spec_scores, summary_columns


def completed(study):
    return study.get_trials(deepcopy=False, states=(optuna.trial.TrialState.COMPLETE,))


def ai_key(study) -> str:
    """The AI a study maximises: its first objective, ``ai`` (the paper's), ``ai_faithful``,
    ``ai_capability`` or ``capability_auc``."""
    objectives = (study.user_attrs.get("fingerprint") or {}).get("objectives") or ["ai"]
    return objectives[0] if objectives[0] in ("ai_faithful", "ai_capability", "capability_auc") else "ai"


def front_ai_actuators(trials, key: str = "ai") -> list:
    """The (max AI, min actuators) Pareto front: for each actuator count the best design, kept if it
    beats every design with fewer actuators.  Sorted by actuators.  ``key``: the AI to maximise,
    ``ai`` (the paper's) or ``ai_faithful`` (:func:`ai_key` of the study)."""
    def val(t):
        v = t.user_attrs.get(key)
        return -math.inf if v is None else float(v)

    best: dict[int, Any] = {}
    for t in trials:
        k = int(t.user_attrs["n_actuators"])
        if k not in best or val(t) > val(best[k]):
            best[k] = t
    out, top = [], -math.inf
    for k in sorted(best):
        if val(best[k]) > top:
            out.append(best[k])
            top = val(best[k])
    return out


def trials_table(study):
    """All trials as a DataFrame: number, state, objectives, attributes, params and two flags:
    ``front`` (on the AI-vs-actuators front) and ``pareto`` (non-dominated in all the study's
    objectives, e.g. also in joints)."""
    front = {t.number for t in front_ai_actuators(completed(study), ai_key(study))}
    pareto = {t.number for t in study.best_trials} if completed(study) else set()
    rows = []
    for t in study.get_trials(deepcopy=False):
        ua = t.user_attrs
        row = {"study": study.study_name, "number": t.number, "state": t.state.name,
               "ai": ua.get("ai"), "n_actuators": ua.get("n_actuators"), "n_joints": ua.get("n_joints"),
               "front": t.number in front, "pareto": t.number in pareto, "fail_reason": ua.get("fail_reason", ""),
               "seed_design": ua.get("seed_design", ""),
               "joints_per_digit": " ".join(f"{k}:{v}" for k, v in (ua.get("joints_per_digit") or {}).items()),
               "sample_seed": ua.get("sample_seed"), "n_samples": ua.get("n_samples"),
               "manifold_hash": ua.get("manifold_hash"), "seconds": ua.get("seconds"),
               "seconds_score": ua.get("seconds_score"),
               "datetime_start": t.datetime_start, "datetime_complete": t.datetime_complete}
        row.update(summary_columns(ua))  # ai_faithful, grasps_reached, recon_median
        row.update({m: trial_measure(study, t, m) for m in FRONT_MEASURES})
        row.update({f"param_{k}": v for k, v in t.params.items()})
        rows.append(row)
    return pd.DataFrame(rows)


def reference_points(manifold=None, n_samples: int = 20000, seed: int = 0,
                     names: Sequence[str] | None = None, held: bool = False) -> list[dict]:
    """AI of the reference hands (``handopt.hands.reference``) with ``n_samples`` uniform random actuator
    samples, as the designs are scored; a name that is not a reference hand (or a hand whose files
    cannot be read) is skipped with a warning that names it and says why.  ``held``: also their
    ``grasps_held`` (the grasp test in physics, :mod:`handopt.physics.grasp`, seed ``seed``; up to a
    minute a hand)."""
    fm = manifold or load_default()
    names = names or list(getattr(hands, "REFERENCE_HANDS", {}))
    out = []
    for n in names:
        try:
            spec = hands.get_hand(n)
        except HandoptError as e:
            warnings.warn(f"reference hand {n!r} skipped: {e}", stacklevel=2)
            continue
        s, ex = spec_scores(spec, fm, seed=seed, n_samples=n_samples)
        row = {"hand": n, "ai": float(s.ai), "ai_faithful": float(ex["ai_faithful"]),
               "n_actuators": spec.n_actuators, "n_joints": spec.n_joints}
        if held:
            row["grasps_held"] = grasp_test(n, manifold=fm, seed=seed, workers=REPORT_WORKERS).n_held
        out.append(row)
    return out


def front_summary(studies: Sequence, references: Sequence[Mapping] = (), manifold=None, n_samples: int = 20000,
                  seed: int = 0, rescore: bool = True, grasps: bool = False):
    """One row per front design of each study and per reference hand.  ``ai`` is the trial's own
    AI; ``ai_ref_sampling`` re-scores the design with the references' sampling (``n_samples``
    uniform random actuator samples, ``seed``), so designs and reference hands compare 1:1;
    ``ai_faithful`` (recorded) and ``ai_faithful_ref_sampling`` likewise; ``grasps``: compute
    ``grasps_reached`` of every front design (a few seconds each)."""
    manifold = manifold or load_default()

    rows = []
    for study in studies:
        for t in front_ai_actuators(completed(study), ai_key(study)):
            ua = t.user_attrs
            r = {"study": study.study_name, "name": f"trial {t.number}", "trial": t.number,
                 "n_actuators": ua["n_actuators"], "n_joints": ua["n_joints"], "ai": ua["ai"],
                 "sample_seed": ua["sample_seed"], "n_samples": ua["n_samples"],
                 "joints_per_digit": " ".join(f"{k}:{v}" for k, v in ua["joints_per_digit"].items())}
            r.update(summary_columns(ua))
            r.update({m: trial_measure(study, t, m) for m in FRONT_MEASURES})
            if rescore:
                need = grasps and r["grasps_reached"] is None   # grasp reach does not depend on the sampling
                sc, ex = spec_scores(trial_spec(t), manifold, seed=seed, n_samples=n_samples, grasps=need)
                r.update({"ai_ref_sampling": sc.ai, "ai_faithful_ref_sampling": ex["ai_faithful"]})
                if need:
                    r["grasps_reached"] = ex["grasps_reached"]
            rows.append(r)
    for ref in references:
        rows.append({"study": "reference", "name": ref["hand"], "n_actuators": ref["n_actuators"],
                     "n_joints": ref["n_joints"], "ai": ref["ai"], "ai_ref_sampling": ref["ai"],
                     "ai_faithful": ref.get("ai_faithful"), "ai_faithful_ref_sampling": ref.get("ai_faithful"),
                     "grasps_reached": ref.get("grasps_reached"), "ai_capability": ref.get("ai_capability"),
                     "capability_auc": ref.get("capability_auc"), "grasps_held": ref.get("grasps_held"),
                     "sample_seed": seed, "n_samples": n_samples})
    df = pd.DataFrame(rows)
    if "trial" in df:
        df["trial"] = df["trial"].astype("Int64")
    return df


def select_trial(study, which: str | int = "best", max_actuators: int | None = None):
    """``best`` (highest AI -- the faithful AI in a study that maximises it, see :func:`ai_key`;
    ties: fewer actuators, then fewer joints), optionally among designs with at most
    ``max_actuators`` actuators, or the trial number ``which``."""
    trials = completed(study)
    if str(which) == "best":
        if max_actuators is not None:
            trials = [t for t in trials if t.user_attrs["n_actuators"] <= max_actuators]
        if not trials:
            extra = f" with at most {max_actuators} actuators" if max_actuators is not None else ""
            raise StudyError(f"study {study.study_name!r} has no completed trial{extra}")
        key = ai_key(study)
        return max(trials, key=lambda t: (t.user_attrs.get(key, -math.inf), -t.user_attrs["n_actuators"],
                                          -t.user_attrs["n_joints"]))
    try:
        number = int(which)
    except (TypeError, ValueError):
        raise StudyError(f"which: expected 'best' or a trial number, got {which!r}") from None
    for t in study.get_trials(deepcopy=False):
        if t.number == number:
            if t.state.name != "COMPLETE" or "spec" not in t.user_attrs:
                reason = t.user_attrs.get("fail_reason", "")
                raise StudyError(f"trial {number} of study {study.study_name!r} is {t.state.name}"
                                 f"{': ' + reason if reason else ''}; only completed designs can be exported")
            return t
    raise StudyError(f"study {study.study_name!r} has no trial {number} (trials 0..{len(study.trials) - 1})")


def trial_spec(trial) -> HandSpec:
    return spec_from_dict(json.loads(trial.user_attrs["spec"]))


# -- measures recorded for the designs of a front -------------------------------------------------
# (measures too slow to compute for every trial: the study stores them for its front designs,
# in the user attribute each one's registry entry names, ``front``)
FRONT_MEASURES = ("grasps_reached", "ai_capability", "capability_auc", "grasps_held")


def recorded(study, trial, key: str, attr: str | None = None):
    """A measure of a trial's design: its own user attribute ``key``, else the study's front record
    ``attr`` (default: the record the measure's registry entry names, :func:`record_front`); None
    when neither has it, or when the record is of another version than the measure's
    (``version_key``: grasps held recorded by another grasp test protocol are recomputed, not read)."""
    m = registry.MEASURES.get(key)

    def current(rec) -> bool:
        return m is None or m.version_key is None or rec.get(m.version_key) == m.version

    v = trial.user_attrs.get(key) if current(trial.user_attrs) else None
    if v is None:
        attr = attr or (m.front if m is not None else None)
        if attr is not None:
            rec = (study.user_attrs.get(attr) or {}).get(str(trial.number)) or {}
            v = rec.get(key) if current(rec) else None
    return v


def trial_measure(study, trial, name: str):
    """The measure ``name`` of a trial's design, recorded on the trial or by :func:`record_front`,
    in the type its registry entry records (None when not recorded)."""
    v = recorded(study, trial, name)
    return None if v is None else registry.as_attr(name, v)


def record_front(study, manifold, name: str, progress=None) -> int:
    """Compute the measure ``name`` (one of :data:`FRONT_MEASURES`: ``grasps_reached``,
    ``ai_capability``, ``grasps_held``) of every design on the study's AI-vs-actuators front that
    has none recorded, with its registry entry's ``compute`` function, and store the results with
    the study: the user attribute the entry names (``front_grasps``, ``front_capability``,
    ``front_held``) maps trial numbers to the function's dict (a finished trial cannot change),
    read back by :func:`trial_measure` and :func:`recorded`.  So Pareto plots and tables label the
    front with it without computing it for every trial; grasps held run the grasp test (seed 0,
    :data:`handopt.study.objectives.HELD_OPTIONS`; 15-70 s a design).  ``progress``: called with
    each trial number scored.  Returns how many trials were scored."""
    m = registry.get(name)
    if m.front is None or m.compute is None:
        raise StudyError(f"measure {name!r} is not recorded for fronts; these are: {', '.join(FRONT_MEASURES)}")
    rec = dict(study.user_attrs.get(m.front) or {})
    todo = [t for t in front_ai_actuators(completed(study), ai_key(study)) if recorded(study, t, name) is None]
    for t in todo:
        rec[str(t.number)] = m.compute(trial_spec(t), manifold)
        if progress is not None:
            progress(t.number)
    if todo:
        study.set_user_attr(m.front, rec)
    return len(todo)


# the former one-measure names (command line, capability report)
def record_front_grasps(study, manifold, progress=None) -> int:
    """:func:`record_front` of ``grasps_reached``."""
    return record_front(study, manifold, "grasps_reached", progress)


def record_front_capability(study, manifold, progress=None) -> int:
    """:func:`record_front` of ``ai_capability``."""
    return record_front(study, manifold, "ai_capability", progress)


def record_front_held(study, manifold, progress=None) -> int:
    """:func:`record_front` of ``grasps_held``."""
    return record_front(study, manifold, "grasps_held", progress)


def trial_grasps(study, trial) -> int | None:
    """:func:`trial_measure` of ``grasps_reached``."""
    return trial_measure(study, trial, "grasps_reached")


def trial_capability(study, trial) -> float | None:
    """:func:`trial_measure` of ``ai_capability``."""
    return trial_measure(study, trial, "ai_capability")


def trial_held(study, trial) -> int | None:
    """:func:`trial_measure` of ``grasps_held``."""
    return trial_measure(study, trial, "grasps_held")
