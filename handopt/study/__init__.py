"""Design studies: configs, objectives, storage, the run loop and Pareto fronts.

A study config (YAML, see ``studies/``) names the study, its seed and trial budget, the
objectives, the Optuna sampler, the actuator-space sampling used to score each design and the
design space (:mod:`handopt.design.space`)::

    name: prosthesis
    seed: 0
    n_trials: 200
    objectives: [ai, actuators]        # measures of handopt.study.registry: ai or ai_faithful (max) first; then
                                       # grasps_reached (max), actuators, joints (min)
    record_grasps: false               # record grasps_reached for every trial (handopt.study.objectives)
    record_capability: false           # record ai_capability (handopt.measures.capability; may be the first objective)
    sampler: {name: nsga2, population_size: 20}   # nsga2 | tpe | random
    sampling: {scheme: random, n: 20000}          # or {scheme: grid, per_actuator: 5}
    enqueue_template: true             # first trials: the human-like template at 1..K actuators
    template_neighbours: 0             # then N jittered templates (neighbour_scale: 0.1 of each range)
    design: {actuators: [1, 3], ...}

Each trial is independent: it suggests every design parameter, builds the HandSpec (an invalid
design is *told* to Optuna as FAILED with the user attribute ``fail_reason`` and the study
goes on) and scores it with :func:`handopt.study.registry.spec_scores` (the samples and AI of
:func:`handopt.measures.evaluate.score_spec`, plus the faithful AI) under the config's sampling,
seeded with ``seed + trial.number`` so a rerun reproduces it.  Trial user attributes: ``ai``,
``ai_faithful``, ``recon_median``, ``faithful_fraction`` (and ``grasps_reached``,
``grasp_median_distance``, ``grasps`` when recorded), ``n_actuators``, ``n_joints``,
``joints_per_digit``, ``manifold_hash``, ``sample_seed``, ``n_samples``, ``seconds_build``,
``seconds_score``, ``seconds`` and ``spec`` (the full HandSpec as
JSON, so export never re-runs the sampler).

Storage: any Optuna storage URL; ``journal:///path`` (or a path ending in ``.log``/``.journal``)
is a JournalFileStorage, the default being ``results/studies.journal``: an append-only log
file that many local processes share under a file lock, so ``--workers 8`` never meets
SQLite's "database is locked".  ``sqlite:///FILE`` still works (one process at a time is what
SQLite is good at); ``postgresql://user:pw@host/db`` (driver: the ``postgres`` extra) lets
processes on several machines run one study.  ``n_trials`` is the study's *total* (designs added by
``handopt refine`` come on top): every
process, before it asks a trial, counts the study's finished trials (complete, pruned, or
failed with a ``fail_reason``) and the running ones, and stops at the total; a trial asked in
a race beyond it is told FAILED with the user attribute ``surplus`` and not counted.  So a rerun
tops an interrupted study up, and processes on several machines share one budget exactly.
Trials left RUNNING by a dead process of this machine are marked FAILED (user attribute
``interrupted``) and not counted; on a database server each trial also sends a heartbeat, and a
trial whose heartbeat stopped for ``STALE_AFTER_S`` seconds (its machine died) is failed by the
next process that looks.  Every trial is scored on the manifold the run was given (``--manifold``; workers load that
file and check its hash); the study's fingerprint records its hash, and a later run on another
manifold is refused with both hashes named (``allow_new_manifold`` / ``--allow-new-manifold``:
the run goes to the study ``<name>-m<hash12>`` instead).  With one worker a study is reproducible: the same
config and seed give
the same trials.  ``workers > 1`` runs that many processes, each its own ask/tell loop on the
shared storage with its own sampler seed (faster, no longer reproducible); a worker stops when
the process that started it is gone.
"""
from __future__ import annotations

from handopt.study.config import (
    DEFAULT_STORAGE,
    HEARTBEAT_S,
    JOURNAL_LOCK_GRACE_S,
    STALE_AFTER_S,
    ManifoldMismatch,
    SamplerConfig,
    SamplingConfig,
    StudyConfig,
    StudyError,
    example_configs,
    load_config,
)
from handopt.study.results import (
    FRONT_MEASURES,
    ai_key,
    completed,
    front_ai_actuators,
    front_summary,
    record_front,
    record_front_grasps,
    recorded,
    reference_points,
    select_trial,
    trial_grasps,
    trial_measure,
    trial_spec,
    trials_table,
)
from handopt.study.run import budget_left, enqueue_templates, finished_and_running, n_finished, run_study, run_trial
from handopt.study.storage import load_study, make_storage, manifold_study_name, open_study, storage_of, trial_id

__all__ = ["StudyConfig", "SamplerConfig", "SamplingConfig", "StudyError", "ManifoldMismatch", "load_config",
           "example_configs",
           "make_storage", "open_study", "load_study", "storage_of", "trial_id", "manifold_study_name",
           "run_study", "run_trial", "enqueue_templates", "n_finished", "finished_and_running", "budget_left",
           "completed",
           "ai_key", "front_ai_actuators", "trials_table", "reference_points", "front_summary", "select_trial",
           "trial_spec",
           "record_front", "trial_measure", "recorded", "FRONT_MEASURES",
           "record_front_grasps", "trial_grasps", "DEFAULT_STORAGE", "HEARTBEAT_S", "STALE_AFTER_S",
           "JOURNAL_LOCK_GRACE_S"]
