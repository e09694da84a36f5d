"""The one registry of a hand's measures: each is defined here once, and studies (objectives,
directions, what a trial records), tables (columns), plots and the command line read it.

A :class:`Measure` names

* ``name``: the key everywhere (study objective, trial user attribute, table column);
* ``direction``: ``maximize`` or ``minimize`` when it may be a study objective, else None;
* ``compute``: the function that computes it (:mod:`handopt.study.objectives`), called as
  ``function(spec, manifold, model=..., seed=..., n_samples=...)``; it returns a dict of the values
  of every measure with the same ``compute`` (one call yields them all); None for an attribute of
  the built design (``design_attr``);
* ``on_request``: computed only when a study lists it as an objective or a record, or a command
  asks for it (e.g. grasp reach: seconds per design); the rest come from every scoring pass;
* ``kind``: ``float``, ``int`` or ``list``: the type a trial records;
* ``label``, ``unit``: for tables and plot axes (:func:`axis_label`);
* ``first``: may be a study's first objective (an AI the front is drawn for);
* ``front``: the study user attribute where :func:`handopt.study.results.record_front` records it
  for the designs of a front (trial number -> the compute function's dict), None when it is not
  recorded there.

Adding a measure is one entry in :data:`MEASURES` (plus its compute function).  The functions
below read the registry: which functions a scoring computes (:func:`spec_scores`), a trial's
objective values, user attributes and table columns.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Literal

from handopt.core.chain import HandModel
from handopt.errors import HandoptError
from handopt.measures.evaluate import Score
from handopt.physics.grasp import PROTOCOL as GRASP_PROTOCOL
from handopt.study import objectives


@dataclass(frozen=True)
class Measure:
    name: str
    label: str
    unit: str = ""
    direction: Literal["maximize", "minimize"] | None = None
    compute: Callable[..., dict] | None = None
    on_request: bool = False
    kind: type = float
    first: bool = False
    design_attr: str | None = None
    column: bool = True          # a column of trial tables and front summaries
    description: str = ""
    front: str | None = None     # the study user attribute of its front record (results.record_front)
    version_key: str | None = None   # a record of it counts only where this key of the same record ...
    version: int | None = None       # ... equals this (the grasp test's protocol)

    @property
    def objective(self) -> bool:
        return self.direction is not None


_SCORE = objectives.score_pass
_REACH = objectives.reach_scores
_HELD = objectives.held_scores
_CAPABILITY = objectives.capability_scores

MEASURES: dict[str, Measure] = {m.name: m for m in (
    Measure("ai", "AI", "%", "maximize", _SCORE, first=True,
            description="the paper's AI (eqs. 8-9): every sample of the study's sampling counts"),
    Measure("ai_faithful", "faithful AI", "%", "maximize", _SCORE, first=True,
            description="AI of the samples the human manifold reconstructs about as well as human poses"),
    Measure("ai_capability", "capability AI", "%", "maximize", _CAPABILITY, on_request=True, first=True,
            front="front_capability",
            description="AI of the human test poses the hand can reproduce (handopt.measures.capability): "
                        "what it can do, independent of its sampling"),
    Measure("capability_auc", "capability AUC", "%", "maximize", _CAPABILITY, on_request=True, first=True,
            front="front_capability",
            description="graded capability: the mean over tolerances 0..2 (60-D encoding) of the AI of the human "
                        "test poses the hand comes within the tolerance of (handopt.measures.capability; same "
                        "search as ai_capability)"),
    Measure("capability_fraction", "capability fraction", "", None, _CAPABILITY, on_request=True, column=False,
            front="front_capability",
            description="share of the human test poses the hand reproduces"),
    Measure("grasps_reached", "grasps reached", "grasps", "maximize", _REACH, on_request=True, kind=int,
            front="front_grasps",
            description="grasp types of the dataset the hand reaches (handopt.measures.reach)"),
    Measure("grasp_median_distance", "median grasp distance", "", None, _REACH, on_request=True, column=False,
            front="front_grasps",
            description="median distance to the grasps' final poses (handopt.measures.reach)"),
    Measure("grasps", "grasps reached (numbers)", "", None, _REACH, on_request=True, kind=list, column=False,
            front="front_grasps",
            description="the numbers of the grasp types reached"),
    Measure("grasps_held", "grasps held", "grasps", "maximize", _HELD, on_request=True, kind=int,
            front="front_held", version_key="grasp_protocol", version=GRASP_PROTOCOL,
            description="grasp types whose object the hand keeps in the MuJoCo grasp test (handopt.physics)"),
    Measure("grasps_held_ids", "grasps held (numbers)", "", None, _HELD, on_request=True, kind=list, column=False,
            front="front_held", version_key="grasp_protocol", version=GRASP_PROTOCOL,
            description="the numbers of the grasp types held"),
    Measure("grasp_protocol", "grasp test version", "", None, _HELD, on_request=True, kind=int, column=False,
            front="front_held",
            description="the grasp test's version that recorded grasps held (handopt.physics.grasp.PROTOCOL)"),
    Measure("recon_median", "median reconstruction error", "", None, _SCORE,
            description="median reconstruction error of the samples (hypercube-scaled pose units)"),
    Measure("faithful_fraction", "faithful fraction", "", None, _SCORE, column=False,
            description="share of samples under the reconstruction threshold"),
    Measure("actuators", "actuators", "", "minimize", None, design_attr="n_actuators", kind=int,
            column=False, description="independent actuators of the design"),
    Measure("joints", "joints", "", "minimize", None, design_attr="n_joints", kind=int, column=False,
            description="active joints of the design"),
)}


def get(name: str) -> Measure:
    """The measure ``name``; an unknown name raises HandoptError listing the known ones."""
    try:
        return MEASURES[name]
    except (KeyError, TypeError):
        raise HandoptError(f"measure {name!r} unknown; known measures: {', '.join(MEASURES)}") from None


def objective_names() -> list[str]:
    """Measures a study may optimise."""
    return [m.name for m in MEASURES.values() if m.objective]


def first_objective_names() -> list[str]:
    """Measures a study may list first (the AI its front is drawn for)."""
    return [m.name for m in MEASURES.values() if m.first]


def directions(names) -> list[str]:
    """Optuna directions of the objectives ``names``."""
    out = []
    for n in names:
        m = get(n)
        if m.direction is None:
            raise HandoptError(f"objectives: {n!r} is recorded, not optimised; "
                               f"objectives: {', '.join(objective_names())}")
        out.append(m.direction)
    return out


def on_request_groups(names) -> list[Callable[..., dict]]:
    """The ``compute`` functions an on-request measure among ``names`` needs (each once, in order)."""
    return list(dict.fromkeys(get(n).compute for n in names if get(n).on_request))


def columns() -> list[str]:
    """Recorded measures shown as columns of trial tables and front summaries."""
    return [m.name for m in MEASURES.values() if m.column and m.design_attr is None and m.name != "ai"]


def as_attr(name: str, value):
    """``value`` in the type a trial records for the measure ``name`` (unknown names: as given)."""
    m = MEASURES.get(name)
    if m is None or value is None or m.kind is list:
        return value
    return m.kind(value)


def axis_label(name: str) -> str:
    """``label [unit]`` of a measure for a plot axis or table header."""
    m = get(name)
    return f"{m.label} [{m.unit}]" if m.unit else m.label


def spec_scores(spec, manifold, seed: int = 0, n_samples: int | None = None, model: HandModel | None = None,
                grasps: bool = False, measures=()) -> tuple[Score, dict]:
    """(:class:`~handopt.measures.evaluate.Score` with the paper's AI, extra scores): ``ai_faithful``,
    ``recon_median`` (median reconstruction error of the samples), ``faithful_fraction`` (share of
    samples under the threshold) and the on-request measures named in ``measures`` (each compute
    function called once; ``grasps=True`` adds ``grasps_reached``, which also gives
    ``grasp_median_distance`` and ``grasps``)."""
    model = model or HandModel.from_spec(spec)
    score, extra = objectives.faithful_pass(spec, manifold, seed, n_samples, model)
    wanted = list(measures) + (["grasps_reached"] if grasps else [])
    for compute in on_request_groups(wanted):
        extra.update(compute(spec, manifold, model=model, seed=seed, n_samples=n_samples))
    return score, extra


def objective_values(names, ai: float, design, extra: dict) -> list[float]:
    """The study objectives' values, in the config's order (``names``)."""
    obj = {"ai": float(ai)}
    for name in names:
        m = get(name)
        if m.design_attr is not None:
            obj[name] = getattr(design, m.design_attr)
        elif name in extra and name not in obj:
            obj[name] = float(extra[name])
    missing = [o for o in names if o not in obj]
    if missing:
        raise HandoptError(f"objectives: {missing} not computed for this design")
    return [obj[o] for o in names]


def trial_attrs(extra: dict) -> dict:
    """The extra scores as trial user attributes, each in the type its measure records."""
    return {k: as_attr(k, v) for k, v in extra.items()}


def summary_columns(user_attrs) -> dict:
    """The measure columns of a trial's row in ``trials_table`` / ``front_summary`` (None when not recorded)."""
    return {c: user_attrs.get(c) for c in columns()}
