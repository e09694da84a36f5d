"""The grasp test's parts that need no long simulation: the objects' data, the Wilson interval, the
Ferrari-Canny quality, the placement and the start without penetration."""
from __future__ import annotations

import math

import numpy as np
import pytest

import mujoco  # noqa: F401  (a test requirement: missing, the module fails to import, never skips)

from handopt.core.spec import SpecError


def test_every_grasp_type_has_real_objects_with_sources_and_the_taxonomy_s_classes():
    from handopt.human.grasps import GRASPS
    from handopt.physics.objects import grasp_types, load_table

    types = grasp_types()
    assert [t.number for t in types] == list(range(1, 34))
    for t, g in zip(types, GRASPS):
        assert (t.name, t.kind, t.opposition) == (g.name, g.kind, g.opposition)
        assert t.objects and all(o.source and o.mass > 0 for o in t.objects)
        assert (t.vf1 == ()) == (t.opposition == "palm")
    assert [t.number for t in types if t.hook] == [15]
    # real sizes, no scaling to the hand: YCB 005 tomato soup can, 66 x 101 mm, 349 g (Calli et al. 2015)
    can = load_table()[3].objects[0]
    assert can.shape == "cylinder" and can.size == pytest.approx((0.033, 0.0505)) and can.mass == pytest.approx(0.349)
    card = load_table()[16].objects[1]    # ISO/IEC 7810 ID-1: 85.60 x 53.98 x 0.76 mm
    assert card.size == pytest.approx((0.00038, 0.02699, 0.0428))


def test_a_bad_objects_file_is_refused_by_field(tmp_path):
    from handopt.physics.objects import load_table

    p = tmp_path / "o.yaml"
    p.write_text("grasps:\n  3: {name: Medium Wrap, kind: power, opposition: pad, vf1: [1], vf2: [2], load: all,"
                 " objects: [{name: x, shape: sphere, diameter_mm: 5, mass_g: 1, source: s}]}\n")
    with pytest.raises(SpecError, match="grasp 3.opposition"):
        load_table(p)
    p.write_text("grasps:\n  3: {name: Medium Wrap, kind: power, opposition: palm, vf1: palm, vf2: [2], load: all,"
                 " objects: [{name: x, shape: sphere, diameter_mm: -5, mass_g: 1, source: s}]}\n")
    with pytest.raises(SpecError, match=r"objects\[0\].diameter_mm"):
        load_table(p)


def test_wilson_interval_values():
    from handopt.physics.grasp import wilson

    # 10 of 10 at z = 1.96: lower bound n / (n + z^2) = 10 / 13.8416
    assert wilson(10, 10)[0] == pytest.approx(10 / (10 + 1.96 ** 2))
    assert wilson(10, 10)[1] == 1.0
    assert wilson(0, 10) == pytest.approx((0.0, 1.96 ** 2 / (10 + 1.96 ** 2)))
    # 9 of 10: (p + z^2/2n - z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n) with p = 0.9
    p, n, z = 0.9, 10, 1.96
    lo = (p + z * z / (2 * n) - z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))) / (1 + z * z / n)
    assert wilson(9, 10)[0] == pytest.approx(lo) and 0.59 < lo < 0.60
    assert wilson(8, 10)[0] < 0.5 < wilson(9, 10)[0]      # held at level 0.5: 9 or 10 of 10
    assert wilson(4, 4)[0] > 0.5 > wilson(3, 4)[0]        # the quick subset: all 4 of 4


def test_sequential_trials_extend_only_undecided_types_and_keep_the_first_ten(monkeypatch):
    """The standard test's stages (handopt.physics.grasp, step 5): 10 trials, 10 more while the
    interval contains the held level, up to 30; trial t keeps its seed (seed, grasp, t)."""
    from handopt.physics import grasp as G
    from handopt.physics.objects import grasp_types

    assert [k for k in range(11) if G.undecided(k, 10)] == [1, 2, 3, 4, 5]   # 0/10 and 6/10 decide
    gt = next(g for g in grasp_types() if g.number == 16)
    seen = []

    def scripted(pattern):
        def run_trial(scene, gt, rng, **kw):
            t = len(seen)
            seen.append(int(rng.integers(1 << 30)))
            return {"held": bool(pattern[t]), "palm_pose": None, "quality": 0.0, "penetration_mm": 0.0,
                    "unstable": False, "shift_mm": float("nan"), "turn_deg": float("nan"), "contacts": {},
                    "reason": "", "object": scene}
        return run_trial

    monkeypatch.setattr(G, "Scene", lambda hm, act, obj, ts: obj.name)
    # held at 10, not held at 10; 5/20 undecided, 5/30 decided at 30; 15/20 held at 20; 15/30 decided at 30
    cases = {(1,) * 6 + (0,) * 4: 10, (0,) * 10: 10, (1,) * 5 + (0,) * 25: 30,
             (1,) * 5 + (0,) * 5 + (1,) * 10: 20, (1, 0) * 15: 30}
    for pattern, n in cases.items():
        seen.clear()
        monkeypatch.setattr(G, "run_trial", scripted(pattern))
        r = G.test_type(None, None, gt, trials=10, seed=7, max_trials=30)
        assert r["trials"] == n == len(r["runs"]), pattern
        assert r["held_trials"] == sum(pattern[:n]) and r["held"] == (G.wilson(sum(pattern[:n]), n)[0] >= 0.3)
        first = list(seen[:10])
        seen.clear()
        G.test_type(None, None, gt, trials=10, seed=7)   # the fixed 10-trial test: the same first ten seeds
        assert seen == first
    assert G.test_type(None, None, gt, trials=10, seed=7)["trials"] == 10   # without max_trials: exactly 10


def test_count_spread_follows_the_sequential_rule():
    """count_spread draws each type's trials and decides them by the test's own stopping rule
    (next_stage, which test_type uses): rates of 0 and 1 never change verdict; a type at the level
    changes between seeds; a larger cap narrows the band that can fall either way."""
    from handopt.physics import grasp as G

    # the rule: 10, 10 more while the interval holds the level, up to the cap
    assert G.next_stage(0, 10, 10, 30) is None and G.next_stage(6, 10, 10, 30) is None
    assert G.next_stage(3, 10, 10, 30) == 20 and G.next_stage(9, 30, 10, 30) is None
    assert G.next_stage(9, 30, 10, 60) == 40 and G.next_stage(9, 20, 10, 25) == 25
    sure = G.count_spread([0.0] * 10 + [1.0] * 20, repeats=20)
    assert sure["mean_spread"] == 0 and sure["mean_count"] == 20 and sure["spread_at_most_2"] == 1.0
    assert sure["trials_a_seed"] == 300           # every type decided at its first 10 trials
    edge = G.count_spread([0.45] * 8, repeats=100)
    assert edge["mean_spread"] >= 2 and 0 < edge["mean_count"] < 8 and sum(edge["spreads"].values()) == 100
    # a type at 0.6: held in most seeds with 30 trials at most, in nearly all with 200
    at30, at200 = (G.count_spread([0.6] * 8, cap=cap, repeats=50)["mean_count"] for cap in (30, 200))
    assert 7.0 < at30 < 7.9 and at200 > 7.95
    assert G.count_spread([0.3], repeats=5, rng=np.random.default_rng(3)) == \
        G.count_spread([0.3], repeats=5, rng=np.random.default_rng(3))
    for bad, field in (([1.2], "rates"), ([[0.5]], "rates")):
        with pytest.raises(SpecError, match=field):
            G.count_spread(bad)
    with pytest.raises(SpecError, match="cap"):
        G.count_spread([0.5], cap=0)


def test_ferrari_canny_epsilon():
    from handopt.physics.quality import epsilon

    # six frictionless contacts at a cube's face centres, normals through the centre: no torque resisted
    P = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], float) * 0.02
    N = -P / 0.02
    assert epsilon(P, N, np.zeros(3), 0.0, 0.02) == 0.0
    e = epsilon(P, N, np.zeros(3), 0.5, 0.02)
    assert e > 0
    # two opposed point contacts cannot resist a torque about the line joining them
    assert epsilon(P[:2], N[:2], np.zeros(3), 1.0, 0.02) == 0.0
    # more friction never lowers it; a rotation of the whole grasp changes it only by the cone's
    # linearisation (8 edges: the inscribed octagon's radius is cos(pi/8) = 0.92 of the cone's)
    assert epsilon(P, N, np.zeros(3), 1.0, 0.02) >= e
    from scipy.spatial.transform import Rotation

    R = Rotation.from_rotvec([0.3, -0.2, 0.5]).as_matrix()
    assert epsilon(P @ R.T, N @ R.T, np.zeros(3), 0.5, 0.02) == pytest.approx(e, rel=1 - math.cos(math.pi / 8))
    # four contacts on one face push only one way (every force has x = -1): no grasp, whatever the friction
    F = np.array([[0.02, a, b] for a in (-0.005, 0.005) for b in (-0.005, 0.005)])
    assert epsilon(F, np.tile([-1.0, 0.0, 0.0], (4, 1)), np.zeros(3), 1.0, 0.02) == 0.0


def test_candidates_start_clear_of_the_object_and_never_penetrate():
    """Every candidate that survives synthesis starts with every hand geom clear of the object;
    the open hand is never inside it (two hands, a power, a precision and a side type)."""
    from handopt.physics.model import hand_mjcf, physics_hand
    from handopt.physics.objects import load_table
    from handopt.physics.synthesis import START_CLEARANCE, Scene, candidates

    t = load_table()
    for hand in ("michelangelo", "human"):
        h, _ = physics_hand(hand)
        hm = hand_mjcf(hand, self_collision=True)
        for g in (3, 14, 16):
            sc = Scene(hm, h.actuation, t[g].objects[0])
            cs = candidates(sc, t[g], np.random.default_rng(5), 6)
            assert cs, (hand, g)
            for c in cs:
                sc.set_object(c.pos, c.R)
                sc.set_hand(c.u_start)
                sc.forward(0.0)
                assert sc.penetration() == 0.0
                d = [mujoco.mj_geomDistance(sc.m, sc.d, gg, sc.geom, 0.05, None) for gg in sc.hand_geoms]
                assert min(d) >= START_CLEARANCE - 1e-9, (hand, g)


def test_palm_placement_reaches_the_vf2_pads_and_contacts_are_stiff():
    """Palm opposition: the object's centre along the palm lies between half the palm box behind its
    centre and the farther of the box's end + PALM_REACH_HL and the VF2 pads at the pre-shape, so a
    jaw hand (the SensorHand's palm box is 11 mm long) gets objects between its digits; the object
    geom's contacts take its stiff solref / solimp (its priority over the hand's geoms)."""
    from handopt.physics.model import hand_mjcf, physics_hand
    from handopt.physics.objects import load_table
    from handopt.physics.synthesis import OBJECT_SOLIMP, OBJECT_SOLREF, PALM_REACH_HL, Scene

    t = load_table()
    h, _ = physics_hand("sensorhand")
    sc = Scene(hand_mjcf("sensorhand", self_collision=True), h.actuation, t[2].objects[0])
    rng = np.random.default_rng(3)
    beyond = 0
    for _ in range(200):
        u = sc.lo + rng.random(len(sc.lo)) * (sc.hi - sc.lo)
        c, _R = sc.place(t[2], u, rng)
        face, half = sc._palm_face()
        pads = float(np.mean([sc._pad(k)[0] for k in t[2].vf2])) - face[0]
        top = max(half[0] + PALM_REACH_HL * sc.HL, pads)
        x = c[0] - face[0]
        assert -0.5 * half[0] - 1e-9 <= x <= top + 1e-9
        beyond += x > half[0] + PALM_REACH_HL * sc.HL
    assert beyond > 50   # most draws lie past the former limit, out between the jaws
    assert tuple(sc.m.geom_solref[sc.geom]) == pytest.approx(OBJECT_SOLREF)
    assert tuple(sc.m.geom_solimp[sc.geom][:3]) == pytest.approx(OBJECT_SOLIMP)
    assert sc.m.geom_priority[sc.geom] > max(sc.m.geom_priority[g] for g in sc.hand_geoms)


def test_grasp_test_refuses_bad_options():
    from handopt.physics.grasp import grasp_test

    with pytest.raises(SpecError, match="grasps"):
        grasp_test("michelangelo", grasps=[40])
    with pytest.raises(SpecError, match="trials"):
        grasp_test("michelangelo", grasps=[2], trials=0)
    with pytest.raises(SpecError, match="max_trials"):
        grasp_test("michelangelo", grasps=[2], max_trials=0)
    with pytest.raises(SpecError, match="timestep"):
        grasp_test("michelangelo", grasps=[2], timestep=0.5)


def test_grasp_test_help_names_the_defaults_it_runs():
    """The command's help gives the synthesis's real candidate count and the sequential trials."""
    import argparse

    from handopt.cli import build_parser
    from handopt.physics.grasp import CANDIDATES, MAX_TRIALS, TRIALS

    sub = next(a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction))
    text = " ".join(sub.choices["grasp-test"].format_help().split())
    assert f"synthesis candidates per trial (default {CANDIDATES})" in text
    assert f"{TRIALS} a type" in text and f"up to {MAX_TRIALS}" in text
