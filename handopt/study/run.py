"""The run loop: the trial budget, one trial, single- and multi-process runs.

The budget is handopt's own rather than Optuna's ``MaxTrialsCallback``: that callback runs
inside ``Study.optimize`` after a trial has finished and counts trials by state alone, while a
study here is an ask/tell loop shared by processes that must stop *before* asking once the
finished plus running trials reach the total, must not count designs added by refinement
(``refined_from``) or trials failed as ``interrupted`` / ``surplus``, and must tell a trial
asked in a race beyond the total (``_surplus``).
"""
from __future__ import annotations

import json
import math
import multiprocessing as mp
import os
import socket
import tempfile
import threading
import time
import warnings
from pathlib import Path

import numpy as np
import optuna
import torch

from handopt.core.spec import SpecError, spec_to_dict
from handopt.design.space import DesignError, DesignSpace
from handopt.errors import HandoptError
from handopt.faults import fault_point
from handopt.manifold.artifact import load_artifact
from handopt.manifold.frozen import FrozenManifold, load_default
from handopt.progress import open_bar
from handopt.study.config import DEFAULT_STORAGE, ManifoldMismatch, StudyConfig, StudyError
from handopt.study.registry import objective_values, spec_scores, trial_attrs
from handopt.study.storage import (
    heartbeat,
    load_study,
    make_storage,
    manifold_study_name,
    open_study,
    running_owners,
    storage_of,
    trial_id,
)


def _finished(trial) -> bool:
    """A finished trial of the study's budget; designs added by ``handopt refine`` (user attribute
    ``refined_from``) are extra and do not use it up."""
    if "refined_from" in trial.user_attrs:
        return False
    S = optuna.trial.TrialState
    return trial.state in (S.COMPLETE, S.PRUNED) or (trial.state == S.FAIL and "fail_reason" in trial.user_attrs)


def n_finished(study) -> int:
    return sum(_finished(t) for t in study.get_trials(deepcopy=False))


def _fail_interrupted(study) -> int:
    """Mark RUNNING trials of dead processes on this host as FAILED (``interrupted``).

    A trial's possible owners are its ``pid``/``host``, or while it has none yet (an enqueued
    trial claimed an instant ago) its claimants (:func:`handopt.study.storage.running_owners`);
    it is dead when every one of them is a process of this host that no longer exists.  A trial
    naming no owner, or one on another host, is left to its own process (or the heartbeat)."""
    host = socket.gethostname()
    n = 0
    for t in study.get_trials(deepcopy=False, states=(optuna.trial.TrialState.RUNNING,)):
        owners = running_owners(t)
        if owners is None or any(h != host or _alive(pid) for h, pid in owners):
            continue
        try:
            st, tid = storage_of(study), trial_id(study, t.number)
            st.set_trial_user_attr(tid, "interrupted", True)
            st.set_trial_state_values(tid, optuna.trial.TrialState.FAIL)
        except (optuna.exceptions.UpdateFinishedTrialError, RuntimeError):
            continue  # another process marked it first
        n += 1
    return n


def _reap(study) -> None:
    """Fail the trials of dead processes: this host's by pid, a database server's by heartbeat."""
    _fail_interrupted(study)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
        optuna.storages.fail_stale_trials(study)


def _counts(trial) -> bool:
    """Whether a trial uses up the budget: finished, running, or enqueued and waiting."""
    S = optuna.trial.TrialState
    return _finished(trial) or trial.state in (S.RUNNING, S.WAITING)


def budget_left(study, total: int) -> int:
    """How many more trials may be asked: ``total`` minus the finished and running trials."""
    S = optuna.trial.TrialState
    return total - sum(_finished(t) or t.state == S.RUNNING for t in study.get_trials(deepcopy=False))


def finished_and_running(study, total: int | None = None) -> tuple[int, int]:
    """From one read of the study: how many trials are finished, and how many running within the
    budget ``total``.  A trial another process asked beyond the budget an instant ago is RUNNING
    until its owner tells it FAILED as a surplus (:func:`_surplus`); it is not counted, so finished
    plus running never exceeds ``total``.  ``total`` None: every running trial."""
    S = optuna.trial.TrialState
    finished = running = before = 0
    for t in sorted(study.get_trials(deepcopy=False), key=lambda t: t.number):
        finished += _finished(t)
        if t.state == S.RUNNING and (total is None or before < total):
            running += 1
        before += _counts(t)
    return finished, running


def _surplus(study, trial, total: int) -> bool:
    """Whether a just-asked trial lies beyond the budget: ``total`` trials numbered before it are
    finished, running or waiting (another process asked in the same instant)."""
    return sum(t.number < trial.number and _counts(t) for t in study.get_trials(deepcopy=False)) >= total


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def _meet(started) -> None:
    """Wait at the workers' start barrier (if any); a barrier broken by a worker that died goes on."""
    if started is not None:
        try:
            started.wait()
        except threading.BrokenBarrierError:
            pass


def run_trial(study, cfg: StudyConfig, space: DesignSpace, manifold, total: int | None = None,
              started=None) -> dict:
    """Ask one trial, build and score its design, tell the result; returns its summary.

    With ``total``, a trial asked beyond the study's budget is told FAILED (``surplus``) at once
    and the summary's state is ``SURPLUS``.  ``started``: a barrier the worker processes of one
    run meet at once each holds its first trial (asked and owned), so every worker gets a trial
    whenever the budget has one for each, whatever the order the processes start in."""
    with warnings.catch_warnings():  # Optuna's note that heartbeats are meant for Study.optimize
        warnings.filterwarnings("ignore", message="Heartbeat of storage")
        trial = study.ask()
    fault_point("asked")
    if "pid" not in trial.user_attrs:   # a storage handopt did not open records no owner as it asks
        trial.set_user_attr("pid", os.getpid())
        trial.set_user_attr("host", socket.gethostname())
    _meet(started)
    if total is not None and _surplus(study, trial, total):
        trial.set_user_attr("surplus", True)
        study.tell(trial, state=optuna.trial.TrialState.FAIL)
        return {"number": trial.number, "state": "SURPLUS"}
    with heartbeat(study, trial):
        return _evaluate_trial(study, trial, cfg, space, manifold)


def _evaluate_trial(study, trial, cfg: StudyConfig, space: DesignSpace, manifold) -> dict:
    if isinstance(study.sampler, optuna.samplers.NSGAIISampler):
        # An enqueued trial (all parameters fixed) never reaches NSGA-II's sample_relative, so it
        # would get no generation and never become a parent: assign it to the current generation.
        study.sampler.get_trial_generation(study, storage_of(study).get_trial(trial_id(study, trial.number)))
    seed = int(cfg.seed + trial.number)
    sampling = cfg.sampling.sampling()
    t0 = time.perf_counter()
    try:
        design = space.build_trial(trial, sampling, name=f"{study.study_name}-{trial.number}")
    except (DesignError, SpecError) as e:
        trial.set_user_attr("fail_reason", str(e))
        trial.set_user_attr("seconds", time.perf_counter() - t0)
        study.tell(trial, state=optuna.trial.TrialState.FAIL)
        return {"number": trial.number, "state": "FAIL", "fail_reason": str(e)}
    t1 = time.perf_counter()
    fault_point("scoring")
    try:
        n = cfg.sampling.n if cfg.sampling.scheme == "random" else None
        score, extra = spec_scores(design.spec, manifold, seed=seed, n_samples=n, measures=cfg.requested_measures)
        if not math.isfinite(score.ai):
            raise SpecError(f"AI is not finite ({score.ai})")
    except SpecError as e:
        trial.set_user_attr("fail_reason", f"scoring failed: {e}")
        study.tell(trial, state=optuna.trial.TrialState.FAIL)
        return {"number": trial.number, "state": "FAIL", "fail_reason": str(e)}
    except BaseException as e:  # a bug or an interrupt: record it, then let it surface
        trial.set_user_attr("error", f"{type(e).__name__}: {e}")
        study.tell(trial, state=optuna.trial.TrialState.FAIL)
        raise
    t2 = time.perf_counter()
    attrs = {
        "ai": float(score.ai), "n_actuators": design.n_actuators, "n_joints": design.n_joints,
        "joints_per_digit": design.joints_per_digit, "manifold_hash": manifold.content_hash,
        "sample_seed": seed, "n_samples": score.n_samples, "sampling": cfg.sampling.scheme,
        "seconds_build": t1 - t0, "seconds_score": t2 - t1, "seconds": t2 - t0,
        "spec": json.dumps(spec_to_dict(design.spec)), **trial_attrs(extra),
    }
    for k, v in attrs.items():
        trial.set_user_attr(k, v)
    values = objective_values(cfg.objectives, score.ai, design, extra)
    study.tell(trial, values)
    return {"number": trial.number, "state": "COMPLETE", "ai": float(score.ai), **dict(zip(cfg.objectives, values))}


def _resume_seed(seed: int, done: int, worker: int = 0) -> int:
    """Sampler seed of a (re)started run: the config seed for a fresh single-worker study, else
    derived from it, the number of finished trials and the worker index (no repeated draws)."""
    if done == 0 and worker == 0:
        return seed
    return int((seed * 1_000_003 + done * 7919 + worker * 104_729) % (2 ** 31 - 1))


def seed_designs(cfg: StudyConfig, space: DesignSpace) -> list[tuple[str, dict]]:
    """The first trials of a study, as (kind, parameter values): the human-like template at each
    actuator count (``enqueue_template``), then ``template_neighbours`` jittered templates: a
    random actuator count, every continuous parameter moved by a normal step of
    ``neighbour_scale`` times its range (kept inside the bounds), the discrete ones as the
    template.  Seeded by the study seed, so every run of a config lists the same seeds."""
    p = space.by_name["n_actuators"]
    ks = [int(p.fixed)] if p.is_fixed else list(range(int(p.low), int(p.high) + 1))
    seeds = [("template", space.template(k)) for k in ks] if cfg.enqueue_template else []
    rng = np.random.default_rng(cfg.seed)
    for _ in range(cfg.template_neighbours):
        k = int(ks[rng.integers(len(ks))])
        v = space.template(k)
        for q in space.sampled:
            if q.kind == "float":
                v[q.name] = float(np.clip(v[q.name] + rng.normal() * cfg.neighbour_scale * (q.high - q.low),
                                          q.low, q.high))
        seeds.append(("neighbour", v))
    return seeds


def _seeds_taken(study) -> set[int] | None:
    """The seed designs (``seed_index``) a study holds, waiting, running or finished; a seed
    whose trial was interrupted or asked as a surplus is free again.  None for a study whose
    seeds were enqueued all at once (no ``seed_index``)."""
    taken = set()
    for t in study.get_trials(deepcopy=False):
        ua = t.user_attrs
        if "seed_index" not in ua:
            if ua.get("seed_design") in ("template", "neighbour"):
                return None
            continue
        if t.state.name == "FAIL" and (ua.get("interrupted") or ua.get("surplus")):
            continue
        taken.add(int(ua["seed_index"]))
    return taken


def enqueue_templates(study, cfg: StudyConfig, space: DesignSpace, total: int | None = None) -> int:
    """Enqueue the seed designs (:func:`seed_designs`) the study does not hold yet, in order;
    with ``total``, only as many as fit its budget beside the finished, running and waiting
    trials, so none is left waiting when the budget is used up (a top-up enqueues the next).
    Returns how many were enqueued."""
    taken = _seeds_taken(study)
    if taken is None:
        return 0
    room = math.inf if total is None else total - sum(_counts(t) for t in study.get_trials(deepcopy=False))
    n = 0
    for i, (kind, values) in enumerate(seed_designs(cfg, space)):
        if n >= room:
            break
        if i not in taken:
            study.enqueue_trial(values, user_attrs={"seed_design": kind, "seed_index": i})
            n += 1
    return n


def run_study(cfg: StudyConfig, n_trials: int | None = None, storage=None, study_name: str | None = None,
              workers: int = 1, manifold=None, progress: bool = True, threads: int | None = None,
              allow_new_manifold: bool = False):
    """Run (or top up) a study to ``n_trials`` finished trials in total; returns the study.

    Every trial, in this process or a worker, is scored on ``manifold`` (default: the packaged
    one), whose hash the study records; a study scored on another manifold is refused, or with
    ``allow_new_manifold`` continued under the name :func:`manifold_study_name` gives."""
    total = int(n_trials if n_trials is not None else cfg.n_trials)
    if total < 1:
        raise StudyError(f"n_trials: must be >= 1, got {total}")
    if workers < 1:
        raise StudyError(f"workers: must be >= 1, got {workers}")
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    url = storage if isinstance(storage, str) or storage is None else None
    if workers > 1 and (url in (":memory:", "memory") or (url is None and storage is not None)):
        raise StudyError("workers: more than 1 needs a storage the processes can share "
                         "(SQLite file, journal file, server)")
    manifold = manifold or load_default()
    mhash = manifold.content_hash
    st = storage if storage is not None and not isinstance(storage, str) else make_storage(storage)
    try:
        study = open_study(cfg, st, study_name, manifold_hash=mhash)
    except ManifoldMismatch as e:
        if not allow_new_manifold:
            raise
        study_name = manifold_study_name(e.study, mhash)
        study = open_study(cfg, st, study_name, manifold_hash=mhash)
    _fail_interrupted(study)
    done = n_finished(study)
    if cfg.enqueue_template or cfg.template_neighbours:
        enqueue_templates(study, cfg, cfg.space(), total)
    remaining = total - done
    if remaining <= 0:
        return study
    if workers == 1:
        if threads:
            torch.set_num_threads(threads)
        study = open_study(cfg, st, study.study_name, sampler_seed=_resume_seed(cfg.seed, done), manifold_hash=mhash)
        _loop(study, cfg, manifold, total, remaining, progress)
        return study
    _run_parallel(cfg, url or DEFAULT_STORAGE, study.study_name, workers, total, done, progress,
                  threads or max(1, torch.get_num_threads() // workers), manifold)
    return open_study(cfg, st, study.study_name, manifold_hash=mhash)


def _loop(study, cfg: StudyConfig, manifold, total: int, expected: int, progress: bool, parent: int | None = None,
          started=None):
    """Ask, score and tell trials until the study holds ``total`` finished (or running) trials;
    ``parent``: also stop when the process of that pid is no longer this one's parent;
    ``started``: the workers' barrier, met once, after the first ask (:func:`run_trial`)."""
    space = cfg.space()
    bar = open_bar(progress, expected, f"study {study.study_name}", unit="trial")
    best = -math.inf
    failed = 0
    try:
        while parent is None or os.getppid() == parent:
            _reap(study)
            if budget_left(study, total) <= 0:
                _meet(started)
                break
            r = run_trial(study, cfg, space, manifold, total, started)
            started = None
            if r["state"] == "SURPLUS":
                break
            if r["state"] == "COMPLETE":
                best = max(best, r["ai"])
            else:
                failed += 1
            bar.update(1)
            if hasattr(bar, "set_postfix"):
                bar.set_postfix(best_ai=f"{best:.2f}", failed=failed)
    finally:
        bar.close()


def _worker(cfg_json: str, url: str, name: str, worker: int, done: int, total: int, threads: int, manifold_path,
            manifold_hash: str, parent: int, started=None):
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    torch.set_num_threads(threads)
    cfg = StudyConfig.model_validate_json(cfg_json)
    manifold = FrozenManifold.load(manifold_path)
    if manifold.content_hash != manifold_hash:
        raise StudyError(f"manifold: worker {worker} read {manifold_path} with hash {manifold.content_hash[:16]}, "
                         f"expected {manifold_hash[:16]} (the file changed)")
    study = open_study(cfg, url, name, sampler_seed=_resume_seed(cfg.seed, done, worker + 1),
                       manifold_hash=manifold_hash)
    _loop(study, cfg, manifold, total, 0, progress=False, parent=parent, started=started)


def _manifold_file(manifold, tmp: str) -> str:
    """A file holding ``manifold`` for the worker processes: the one it was loaded from while
    that still has its hash, else a copy written to ``tmp``."""
    p = getattr(manifold, "path", None)
    if p is not None and Path(p).exists():
        try:
            if load_artifact(p)[1].get("content_hash") == manifold.content_hash:
                return str(p)
        except HandoptError:
            pass
    out = Path(tmp) / "manifold.npz"
    manifold.save(out)
    return str(out)


def _run_parallel(cfg, url, name, workers, total, done, progress, threads, manifold):
    ctx = mp.get_context("spawn")
    with tempfile.TemporaryDirectory(prefix="handopt-manifold-") as tmp:
        mpath = _manifold_file(manifold, tmp)
        # every worker asks its first trial before any scores one (a worker that dies before it
        # breaks the barrier: the parent aborts it below, and the others go on without waiting)
        started = ctx.Barrier(workers)
        procs = [ctx.Process(target=_worker, args=(cfg.model_dump_json(), url, name, w, done, total, threads, mpath,
                                                   manifold.content_hash, os.getpid(), started))
                 for w in range(workers)]
        for p in procs:
            p.start()
        study = load_study(name, url)
        remaining = total - done
        with open_bar(progress, remaining, f"study {name} ({workers} workers)", unit="trial") as bar:
            shown = 0
            while any(p.is_alive() for p in procs):
                time.sleep(1.0)
                if any(p.exitcode for p in procs):
                    started.abort()
                now = max(0, min(remaining, n_finished(study) - done))
                bar.update(now - shown)
                shown = now
            bar.update(max(0, min(remaining, n_finished(study) - done)) - shown)
        for p in procs:
            p.join()
    bad = [p.exitcode for p in procs if p.exitcode]
    if bad:
        raise StudyError(f"{len(bad)} worker process(es) failed (exit codes {bad})")
