"""Acceptance of the grasp test: hands whose answer is known hold (or do not hold) what they should.

Slow: each runs the synthesis and the six-direction hold test over seeded trials."""
from __future__ import annotations

import math

import numpy as np
import pytest

import mujoco  # noqa: F401  (a test requirement: missing, the module fails to import, never skips)

from handopt.core.spec import Actuation, HandSpec, Joint, Tip

HL = 0.1852
ARM, JAW, HALF_GAP = 0.04, 0.06, 0.045     # m: parallelogram arm, jaw length, jaw base off the middle


def gripper() -> HandSpec:
    """A two-finger parallel gripper built from revolute joints: each jaw on an arm that swings by
    ``theta`` about the palm normal, the jaw turning back by ``-theta`` (a parallelogram), so the jaws
    stay parallel to x and close along y.  Jaw axes 90 mm apart open, 2 (HALF_GAP - ARM sin 60deg) =
    20.7 mm closed; less the two distal capsules (8.9 + 8.0 mm) the opening is 73.1 mm.  The three
    other digits are stubs fixed to the palm."""
    j = []
    for side, s, digit in (("l", 1.0, "thumb"), ("r", -1.0, "index")):
        j.append(Joint(f"{side}_arm", "palm", f"{side}_arm", xyz=(0.02, s * HALF_GAP, -0.03), axis=(0, 0, -s),
                       lower=0.0, upper=math.radians(60)))
        j.append(Joint(f"{side}_jaw", f"{side}_arm", f"{side}_jaw", xyz=(ARM, 0, 0), axis=(0, 0, s),
                       lower=0.0, upper=math.radians(60)))
    for k, y in enumerate((0.01, 0.0, -0.01)):
        j.append(Joint(f"stub{k}", "palm", f"stub{k}", xyz=(0.0, y, -0.02), type="fixed"))
    tips = [Tip("l_jaw", (JAW, 0, 0), (-math.pi / 2, 0, 0)), Tip("r_jaw", (JAW, 0, 0), (math.pi / 2, 0, 0)),
            Tip("stub0"), Tip("stub1"), Tip("stub2")]
    act = Actuation(np.array([[1.0], [1.0], [1.0], [1.0]]), np.zeros(4), np.array([[0.0, math.radians(60)]]),
                    ("close",))
    return HandSpec("parallel-gripper", "palm", j, tips, act, hand_length=HL)


def paddle() -> HandSpec:
    """A single rigid paddle: five straight digits in the palm plane on one joint held at 0."""
    j = [Joint("hinge", "palm", "plate", xyz=(0.0, 0.0, 0.0), axis=(0, 1, 0), lower=0.0, upper=0.0)]
    tips = []
    for k, y in enumerate((0.04, 0.02, 0.0, -0.02, -0.04)):
        j.append(Joint(f"d{k}", "plate", f"d{k}", xyz=(0.05, y, 0.0), type="fixed"))
        tips.append(Tip(f"d{k}", (0.09, 0.0, 0.0)))
    act = Actuation(np.ones((1, 1)), np.zeros(1), np.array([[0.0, 0.0]]), ("none",))
    return HandSpec("paddle", "palm", j, tips, act, hand_length=HL)


def _pinch(*objects):
    from handopt.physics.objects import GraspType

    return GraspType(0, "jaw pinch", "precision", "pad", (0,), (1,), "all", tuple(objects))


def _run(spec, gt, trials, seed=0):
    from handopt.physics.grasp import test_type
    from handopt.physics.model import build_hand, physics_hand

    h, kind = physics_hand(spec)
    hm = build_hand(h.model, h.actuation, h.hand_length, kind, self_collision=True)
    return test_type(hm, h.actuation, gt, trials=trials, seed=seed)


@pytest.mark.slow
def test_parallel_gripper_holds_a_box_that_fits_and_no_sphere_larger_than_its_opening():
    from handopt.physics.objects import GraspObject

    box = GraspObject("box", "box", (0.02, 0.02, 0.02), 0.1, "test: 40 mm cube, 100 g")
    r = _run(gripper(), _pinch(box), trials=4, seed=3)   # the box's roll about the jaw axis: seeded, uniform
    assert r["held_trials"] == 4 and r["held"], r["runs"]
    assert r["penetration_mm"] == 0.0
    big = GraspObject("ball", "sphere", (0.045,), 0.1, "test: 90 mm sphere > the 73 mm opening")
    r = _run(gripper(), _pinch(big), trials=4, seed=3)
    assert r["held_trials"] == 0 and not r["held"]
    assert r["penetration_mm"] == 0.0


@pytest.mark.slow
def test_drives_that_cannot_move_and_a_rigid_paddle_hold_nothing():
    from handopt.physics.grasp import grasp_test
    from handopt.hands.reference import get_hand

    spec = get_hand("michelangelo")
    a = spec.actuation
    lo = a.ranges[:, 0]
    spec.actuation = Actuation(a.coupling, a.offsets, np.stack([lo, lo], 1), a.names)   # frozen open
    types = [3, 11, 14, 16]
    r = grasp_test(spec, grasps=types, trials=2)
    assert int(r.table.held_trials.sum()) == 0 and r.n_held == 0
    p = grasp_test(paddle(), grasps=types, trials=2)
    assert int(p.table.held_trials.sum()) == 0 and p.n_held == 0
    assert r.max_penetration_mm == 0.0 and p.max_penetration_mm == 0.0


@pytest.mark.slow
def test_michelangelo_holds_its_documented_grip_patterns():
    """Ottobock's Michelangelo grip patterns (Ottobock, "Michelangelo Hand" product information and
    instructions for use, grip patterns: opposition (power) grip, lateral grip (key), tripod /
    pinch grip): a power grasp of a cylinder, a lateral grasp of a flat object (a key or card) and
    a tripod or pinch of a small object."""
    from handopt.physics.grasp import grasp_test

    r = grasp_test("michelangelo", grasps=[2, 3, 16, 14, 9])   # the standard test (10 to 30 trials)
    held = set(r.table.grasp[r.table.held])
    assert held & {2, 3}, r.table[["grasp", "held_trials", "ci_low"]]
    assert 16 in held, r.table[["grasp", "held_trials", "ci_low"]]
    assert held & {14, 9}, r.table[["grasp", "held_trials", "ci_low"]]
    assert r.max_penetration_mm == 0.0


@pytest.mark.slow
def test_sensorhand_holds_a_cylinder_and_a_pinch():
    """The SensorHand's one grip is a three-jaw chuck (thumb against index and middle: the
    taxonomy's tripod, 14), so its pinch is the tripod, the palmar pinch (9) or the tip pinch (24)."""
    from handopt.physics.grasp import grasp_test

    r = grasp_test("sensorhand", grasps=[2, 3, 9, 14, 24])
    held = set(r.table.grasp[r.table.held])
    assert held & {2, 3} and held & {9, 14, 24}, r.table[["grasp", "held_trials", "ci_low"]]


@pytest.mark.slow
def test_every_trial_of_every_grasp_starts_without_penetration():
    from handopt.physics.grasp import grasp_test

    for hand in ("michelangelo", "sensorhand"):
        r = grasp_test(hand, trials=1, candidates=6)
        assert len(r.table) == 33
        assert all(x["penetration_mm"] == 0.0 for runs in r.runs.values() for x in runs)


@pytest.mark.slow
def test_freeing_a_coupling_never_lowers_a_type_beyond_its_interval():
    """The Michelangelo with its five digits free (michelangelo-5dof: the same geometry, each digit on
    its own drive) against the coupled hand: no grasp type's rate drops below the coupled hand's
    interval."""
    from handopt.physics.grasp import grasp_test

    types = [3, 14, 16]
    a = grasp_test("michelangelo", grasps=types, trials=6)
    b = grasp_test("michelangelo-5dof", grasps=types, trials=6)
    for ra, rb in zip(a.table.itertuples(), b.table.itertuples()):
        assert rb.ci_high >= ra.ci_low, (ra.grasp, ra.held_trials, rb.held_trials)
    assert b.n_held >= a.n_held - int(((a.table.ci_low < 0.5) & (a.table.ci_high >= 0.5)).sum())
