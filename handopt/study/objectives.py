"""The compute functions of the measures a design study records and optimises beside the paper's AI.

* ``ai``: the paper's AI (eqs. 8-9) under the study's sampling;
* ``ai_faithful``: the faithful AI (:meth:`FrozenManifold.faithful_ai`): only poses that the human
  manifold reconstructs about as well as human poses count, so a design cannot score on poses the
  manifold does not explain;
* ``grasps_reached``: how many of the dataset's grasp types the hand reaches (:mod:`handopt.measures.reach`);
  a few seconds per design, so computed only when it is an objective or asked for;
* ``ai_capability`` (:mod:`handopt.measures.capability`) and ``grasps_held`` (:mod:`handopt.physics.grasp`)
  likewise on request.

Each measure (its direction, what a trial records, its label, which of these functions computes
it) is defined once in :mod:`handopt.study.registry`, which imports this module; this module
imports nothing of :mod:`handopt.study`.  Every compute function is called as
``function(spec, manifold, model=..., seed=..., n_samples=...)`` and returns a dict of the values of
every measure it yields.

``ai`` and ``ai_faithful`` come from one pass (one forward kinematics and one projection,
:func:`handopt.measures.evaluate.score_model` with ``faithful=True``), the same samples and latent points
as :func:`handopt.measures.evaluate.score_spec`; the reconstruction error
adds the sparse GP's posterior mean at the projected points (200 inducing points: one 20 000 x 200
kernel and a 200 x 60 product), measured 0.16 s against 0.09 s for the paper AI alone at 20 000
samples (Michelangelo, one thread, 2-core Xeon, shared load).
"""
from __future__ import annotations

from handopt.core.chain import HandModel
from handopt.hands.reference import human
from handopt.measures.capability import capability
from handopt.measures.evaluate import Score, score_model
from handopt.measures.reach import grasp_reach
from handopt.physics.grasp import PROTOCOL, QUICK_TRIALS, grasp_test

REACH_OPTIONS = {"n_samples": 20000, "steps": 100}   # grasp reach of a study trial (handopt.measures.reach defaults)


def faithful_pass(spec, manifold, seed: int = 0, n_samples: int | None = None,
                  model: HandModel | None = None) -> tuple[Score, dict]:
    """One scoring pass (:func:`handopt.measures.evaluate.score_model` with ``faithful=True``): the
    :class:`~handopt.measures.evaluate.Score` with the paper's AI, and ``ai_faithful``,
    ``recon_median``, ``faithful_fraction``."""
    model = model or HandModel.from_spec(spec)
    score = score_model(model, spec.actuation, spec.sampling, spec.hand_length, manifold, seed=seed,
                        n_samples=n_samples, name=spec.name, faithful=True)
    return score, {"ai_faithful": score.ai_faithful, "recon_median": score.recon_median,
                   "faithful_fraction": score.faithful_fraction}


def score_pass(spec, manifold, model: HandModel | None = None, seed: int = 0, n_samples: int | None = None) -> dict:
    """The measures of one scoring pass (one forward kinematics, one projection): ``ai``,
    ``ai_faithful``, ``recon_median``, ``faithful_fraction``."""
    score, extra = faithful_pass(spec, manifold, seed, n_samples, model)
    return {"ai": float(score.ai), **extra}


# -- grasps held in physics ----------------------------------------------------------------------
# a study trial's grasp test: the quick subset (handopt.physics.grasp.QUICK_TRIALS trials a grasp type,
# held when 3 of 4 hold; its difference from the full test is measured in docs/concepts/grasps-held.md)
HELD_OPTIONS = {"trials": QUICK_TRIALS, "workers": 1}


def held_scores(spec, manifold, model: HandModel | None = None, seed: int = 0, n_samples: int | None = None) -> dict:
    """``grasps_held``: how many of the 33 grasp types the design keeps in the MuJoCo grasp test
    (:func:`handopt.physics.grasp.grasp_test` with :data:`HELD_OPTIONS`: the quick subset, about
    half a minute to two minutes a hand on 2 cores), and their numbers (``grasps_held_ids``); the
    study's ``n_samples`` plays no part; ``grasp_protocol``: the test's version
    (:data:`handopt.physics.grasp.PROTOCOL`), so that a record of another version is not read as this one's."""
    r = grasp_test(spec, manifold=manifold, seed=seed, **HELD_OPTIONS)
    return {"grasps_held": r.n_held, "grasps_held_ids": [int(g) for g in r.table.grasp[r.table.held]],
            "grasp_protocol": PROTOCOL}


# -- capability AI (handopt.measures.capability) --------------------------------------------------------
def capability_scores(spec, manifold, model: HandModel | None = None, seed: int = 0,
                      n_samples: int | None = None) -> dict:
    """The capability AI of a design over the full human test set (2-4 s; the study's sampling,
    ``seed`` and ``n_samples`` play no part), the graded capability's area ``capability_auc`` from the
    same search, and the share of human test poses it reproduces."""
    r = capability(model or HandModel.from_spec(spec), spec.actuation, spec.hand_length, manifold, name=spec.name)
    return {"ai_capability": r.ai_capability, "capability_auc": r.capability_auc, "capability_fraction": r.fraction}


def reach_scores(spec, manifold, model: HandModel | None = None, seed: int = 0, n_samples: int | None = None) -> dict:
    """``grasps_reached``, ``grasp_median_distance`` and ``grasps`` of a hand
    (:func:`handopt.measures.reach.grasp_reach` with :data:`REACH_OPTIONS`; the study's sampling, ``seed``
    and ``n_samples`` play no part)."""
    r = grasp_reach(model or HandModel.from_spec(spec), spec.actuation, spec.hand_length, manifold,
                    name=spec.name, **REACH_OPTIONS)
    return {"grasps_reached": r.n_reached, "grasp_median_distance": r.median_distance,
            "grasps": [int(g) for g in r.table.grasp[r.table.reached]]}


def human_levels(manifold, n_samples: int = 20000, seed: int = 0) -> dict:
    """Paper and faithful AI of the human test set and of the human model sampled over its ranges:
    the reference levels of a Pareto plot."""
    Y, _ = manifold.human_set("test")
    a, f, _ = manifold.faithful_scores(Y)
    s, ex = faithful_pass(human(), manifold, seed=seed, n_samples=n_samples)
    return {"human_test": {"ai": float(a), "ai_faithful": float(f)},
            "human_model": {"ai": float(s.ai), "ai_faithful": float(ex["ai_faithful"])}}
