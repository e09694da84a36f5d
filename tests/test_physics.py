"""Hands in physics: the MJCF model, the grasp objects and the grasp test (MuJoCo)."""
from __future__ import annotations

import json

import numpy as np
import pytest

import mujoco  # a test requirement (pyproject [test]): missing, the module fails to import, never skips

from handopt.core.spec import DIGITS, Actuation, SpecError

GRIPPER = """<robot name="gripper">
  <link name="palm"/><link name="left"/><link name="right"/><link name="left_tip"/><link name="right_tip"/>
  <link name="stub_a"/><link name="stub_b"/><link name="stub_c"/>
  <joint name="left_slide" type="prismatic"><parent link="palm"/><child link="left"/>
    <origin xyz="0.03 0.04 -0.03"/><axis xyz="0 -1 0"/><limit lower="0" upper="0.03" effort="10" velocity="1"/></joint>
  <joint name="right_slide" type="prismatic"><parent link="palm"/><child link="right"/>
    <origin xyz="0.03 -0.04 -0.03"/><axis xyz="0 1 0"/><limit lower="0" upper="0.03" effort="10" velocity="1"/></joint>
  <joint name="lt" type="fixed"><parent link="left"/><child link="left_tip"/><origin xyz="0.08 0 0"/></joint>
  <joint name="rt" type="fixed"><parent link="right"/><child link="right_tip"/><origin xyz="0.08 0 0"/></joint>
  <joint name="sa" type="fixed"><parent link="palm"/><child link="stub_a"/><origin xyz="0 0.01 -0.02"/></joint>
  <joint name="sb" type="fixed"><parent link="palm"/><child link="stub_b"/><origin xyz="0 0 -0.02"/></joint>
  <joint name="sc" type="fixed"><parent link="palm"/><child link="stub_c"/><origin xyz="0 -0.01 -0.02"/></joint>
</robot>"""


def _compiled(hm):
    m = mujoco.MjModel.from_xml_string(hm.xml())
    return m, mujoco.MjData(m)


@pytest.mark.parametrize("hand", ["michelangelo", "frh4"])
def test_mjcf_forward_kinematics_equal_the_chain(hand):
    import torch

    from handopt.hands.resolve import resolve
    from handopt.physics.model import hand_mjcf

    h = resolve(hand)
    hm = hand_mjcf(hand)   # (no self-collision, the default: driven to a random pose, digits may meet)
    m, d = _compiled(hm)
    act = h.actuation
    # one position actuator per drive, a joint equality per follower joint
    assert m.nu == act.n_actuators
    assert m.neq == int((np.abs(act.coupling) > 0).sum()) - act.n_actuators
    u = act.ranges[:, 0] + np.random.default_rng(3).random(act.n_actuators) * np.ptp(act.ranges, 1)
    q = act.coupling @ u + act.offsets
    for k, jn in enumerate(hm.joints):
        d.qpos[m.joint(jn).qposadr[0]] = q[k]
    mujoco.mj_forward(m, d)
    T = h.model.tip_frames(torch.tensor(q[None]))[0].numpy()
    for i, dg in enumerate(DIGITS):
        np.testing.assert_allclose(d.site(f"{dg}_tip").xpos, T[i, :3, 3], atol=1e-7)
        np.testing.assert_allclose(d.site(f"{dg}_tip").xmat.reshape(3, 3), T[i, :3, :3], atol=1e-7)
    # the drives' controls are the leader angles of u; the equalities hold the followers
    np.testing.assert_allclose(hm.ctrl(act, u), q[hm.leader_rows])
    d.ctrl[:] = hm.ctrl(act, u)
    for _ in range(300):
        mujoco.mj_step(m, d)
    got = np.array([d.qpos[m.joint(jn).qposadr[0]] for jn in hm.joints])
    np.testing.assert_allclose(got, q, atol=0.02)


def test_mjcf_refuses_a_joint_of_two_drives():
    from handopt.hands.reference import get_hand
    from handopt.core.chain import HandModel
    from handopt.physics.model import build_hand

    spec = get_hand("michelangelo")
    C = spec.actuation.coupling.copy()
    C[2, 1] = 0.1
    act = Actuation(C * 0.5, spec.actuation.offsets, spec.actuation.ranges)
    with pytest.raises(SpecError, match="several drives"):
        build_hand(HandModel.from_spec(spec), act, spec.hand_length)


def test_drive_defaults_and_overrides():
    from handopt.physics.model import DRIVE_DEFAULTS, drive_settings, hand_mjcf

    hm = hand_mjcf("michelangelo", joint_torque=2.0, squeeze_deg=10.0)
    m, _ = _compiled(hm)
    # main drive moves 5 joints (ratios 1, 0.89, 1, 1, 1 to its leader): grip = 2 N m x sum |r|
    main = m.actuator(hm.actuators.index("main_drive"))
    C = np.abs(np.array([0.89004552, 1.0, 1.0, 1.0, 1.0]))
    assert main.forcerange[1] == pytest.approx(2.0 * C.sum() / 0.89004552, rel=1e-6)
    assert main.gainprm[0] == pytest.approx(main.forcerange[1] / np.radians(10.0), rel=1e-6)
    assert drive_settings("human").joint_torque == DRIVE_DEFAULTS["human"].joint_torque
    with pytest.raises(SpecError, match="joint_torque"):
        drive_settings("human", joint_torque=-1.0)
    with pytest.raises(SpecError, match="kind"):
        drive_settings("robot")


def test_digits_collide_with_each_other_not_where_they_touch_at_rest(tmp_path):
    """Self-collision: the gripper's jaws driven past each other (no object) stop where their capsules
    meet, and pass through each other without it; the human model leaves out exactly the body pairs
    whose geoms touch at the open posture, and no run of its grasp test diverges."""
    from handopt.hands.resolve import resolve
    from handopt.physics.model import build_hand, hand_mjcf

    p = tmp_path / "gripper.urdf"
    p.write_text(GRIPPER.replace('upper="0.03"', 'upper="0.045"'))
    h = resolve(p, tips=["left_tip", "right_tip", "stub_a", "stub_b", "stub_c"], palm="palm", palm_frame="link",
             tip_frame="link", hand_length=0.1852)
    act = Actuation(np.ones((2, 1)), np.zeros(2), np.array([[0.0, 0.045]]))
    gap = {}
    for sc in (True, False):
        hm = build_hand(h.model, act, h.hand_length, "imported", self_collision=sc)
        m, d = _compiled(hm)
        d.ctrl[:] = hm.ctrl(act, [0.045])
        for _ in range(500):
            mujoco.mj_step(m, d)
        gap[sc] = float(d.site("thumb_tip").xpos[1] - d.site("index_tip").xpos[1])   # left jaw y - right jaw y
        assert ("digits collide with each other" in hm.collision) == sc
    from handopt.physics.model import CAPSULE_RADIUS_HL as R

    touch = 0.1852 * (R["thumb"][0] + R["finger"][0])   # the two jaws' distal capsule radii (16.9 mm)
    assert gap[False] < -0.005                  # through each other: the jaws swapped sides
    assert abs(gap[True] - touch) < 0.002       # stopped where the capsules meet (their ends tilt to the nail: ~1 mm)
    assert hand_mjcf("human").excluded == []          # the default: no self-collision
    hm = hand_mjcf("human", self_collision=True)
    m, d = _compiled(hm)
    excl = {(e.get("body1"), e.get("body2")) for e in hm.root.find("contact").findall("exclude")}
    assert excl == set(hm.excluded) and ("palm", "thumb_metacarpal") in excl
    # the open posture: with the exclusions no two hand bodies are in contact
    from handopt.physics.model import open_actuators

    ha = resolve("human").actuation
    q = ha.coupling @ open_actuators(ha) + ha.offsets
    for k, jn in enumerate(hm.joints):
        d.qpos[m.joint(jn).qposadr[0]] = q[k]
    mujoco.mj_forward(m, d)
    assert d.ncon == 0


@pytest.mark.slow
def test_cli_export_mjcf_and_grasp_test(tmp_path, capsys):
    from handopt.cli import main

    out = tmp_path / "m.xml"
    assert main(["export-mjcf", "sensorhand", "-o", str(out), "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    m = mujoco.MjModel.from_xml_path(str(out))
    assert m.nu == len(d["actuators"]) == 1 and d["joint_torque_nm"] == 1.0
    assert main(["grasp-test", "sensorhand", "--grasps", "2", "--trials", "2", "--json", "--runs",
                 "--plot", str(tmp_path / "g.png")]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["n_grasps"] == 1 and d["grasps"][0]["grasp"] == 2 and (tmp_path / "g.png").exists()
    row = d["grasps"][0]
    assert row["trials"] == 2 and len(row["runs"]) == 2 and 0 <= row["held_trials"] <= 2
    # the rate sum: the held trials' share, summed over the types (one type here)
    assert d["held_rate_sum"] == pytest.approx(row["held_trials"] / 2)
    assert row["penetration_mm"] == 0.0 and d["grasps_held"] == int(row["held"])
    assert d["settings"]["self_collision"] is True and d["settings"]["hold_s"] >= 1.0
    assert main(["grasp-test", "sensorhand", "--grasps", "2", "--trials", "1"]) == 0
    text = capsys.readouterr().out
    assert "Small Diameter" in text and "grasp types held" in text
    assert main(["grasp-test", "sensorhand", "--trials", "0"]) == 2
    assert "--trials" in capsys.readouterr().err
    assert main(["grasp-test", "sensorhand", "--grasps", "2,x"]) == 2
    assert "--grasps" in capsys.readouterr().err
    assert main(["grasp-test", "sensorhand", "--joint-torque", "-1"]) == 2
    assert "--joint-torque" in capsys.readouterr().err
    assert main(["export-mjcf", "-o", str(out)]) == 2


def test_grasps_held_is_a_study_objective(monkeypatch):
    from handopt.study import registry
    from handopt.study.config import load_config

    cfg = load_config({"name": "held", "objectives": ["ai", "grasps_held", "actuators"]})
    assert cfg.directions == ["maximize", "maximize", "minimize"]

    class Design:
        n_actuators, n_joints = 2, 6

    assert registry.objective_values(cfg.objectives, 12.5, Design(), {"grasps_held": 3}) == [12.5, 3.0, 2]
    assert registry.trial_attrs({"grasps_held": 3.0, "grasps_held_ids": [2, 3, 11]}) == {
        "grasps_held": 3, "grasps_held_ids": [2, 3, 11]}
    assert registry.summary_columns({"grasps_held": 4})["grasps_held"] == 4


@pytest.mark.slow
def test_held_scores_of_a_hand_spec(monkeypatch):
    from handopt.study import objectives
    from handopt.hands.reference import get_hand
    from handopt.manifold.frozen import load_default

    from handopt.physics.grasp import grasp_test

    monkeypatch.setattr(objectives, "HELD_OPTIONS", {"trials": 1, "grasps": [2, 16]})
    fm = load_default()
    ex = objectives.held_scores(get_hand("michelangelo"), fm, seed=1)
    # the study's objective is the grasp test's own count and grasp numbers at the same options
    r = grasp_test(get_hand("michelangelo"), manifold=fm, seed=1, trials=1, grasps=[2, 16])
    assert ex["grasps_held"] == r.n_held == len(ex["grasps_held_ids"])
    assert ex["grasps_held_ids"] == [int(g) for g in r.table.grasp[r.table.held]]


def test_import_handopt_stays_light_and_exports_grasp_test():
    import subprocess
    import sys

    code = ("import sys, handopt; assert 'mujoco' not in sys.modules and 'handopt.physics' not in sys.modules; "
            "f = handopt.grasp_test; assert callable(f) and 'grasp_test' in handopt.__all__")
    assert subprocess.run([sys.executable, "-c", code], check=False).returncode == 0


def test_a_files_own_primitive_collision_shapes_replace_the_capsules(tmp_path):
    """A URDF with box collision pads on the jaws: the MJCF model carries the boxes (half sizes, placed
    by the origin) in place of the jaws' capsules; a mesh collision keeps the capsules; the pads hold
    a box between them."""
    from scipy.spatial.transform import Rotation

    from handopt.physics.collision import file_collision
    from handopt.physics.model import hand_mjcf
    from handopt.physics.objects import GraspObject

    pad = ('<collision><origin xyz="0.05 0 0" rpy="0 0 0.1"/><geometry><box size="0.06 0.004 0.02"/></geometry>'
           '</collision>')
    mesh = '<collision><geometry><mesh filename="stub.stl"/></geometry></collision>'
    text = (GRIPPER.replace('<link name="left"/>', f'<link name="left">{pad}</link>')
            .replace('<link name="right"/>', f'<link name="right">{pad.replace("0.1", "-0.1")}</link>')
            .replace('<link name="stub_a"/>', f'<link name="stub_a">{mesh}</link>'))
    p = tmp_path / "padded.urdf"
    p.write_text(text)
    shapes = file_collision(p)
    assert sorted(shapes.shapes) == ["left", "right"] and shapes.mesh == ["stub_a"]
    (s,) = shapes.shapes["left"]
    assert s.type == "box" and s.size == pytest.approx((0.03, 0.002, 0.01)) and s.pos == (0.05, 0.0, 0.0)
    w, x, y, z = s.quat
    np.testing.assert_allclose(Rotation.from_quat([x, y, z, w]).as_rotvec(), [0, 0, 0.1], atol=1e-12)

    tips = ["left_tip", "right_tip", "stub_a", "stub_b", "stub_c"]
    kw = {"tips": tips, "palm": "palm", "palm_frame": "link", "tip_frame": "link", "hand_length": 0.1852}
    hm = hand_mjcf(p, **kw)
    m, _ = _compiled(hm)
    assert m.geom("left_col0").type == mujoco.mjtGeom.mjGEOM_BOX
    np.testing.assert_allclose(m.geom("left_col0").size, [0.03, 0.002, 0.01])
    assert not [g for g in hm.geoms if g.startswith(("left_cap", "right_cap"))]
    assert "palm_box" in hm.geoms      # the palm link has no collision of its own
    assert hm.collision.startswith("the file's own on 2 links")
    # the pads close on a 40 mm box: the closed contacts are the pads', no capsule's
    act = Actuation(np.ones((2, 1)), np.zeros(2), np.array([[0.0, 0.03]]))
    from handopt.physics.model import build_hand, own_collision, physics_hand
    from handopt.physics.objects import GraspType
    from handopt.physics.synthesis import Candidate, Scene

    h, _ = physics_hand(p, **kw)
    hm = build_hand(h.model, act, h.hand_length, "imported", collision=own_collision(p, h))
    box = GraspObject("box", "box", (0.02, 0.02, 0.02), 0.1, "test")
    gt = GraspType(0, "jaws", "precision", "pad", (0,), (1,), "all", (box,))
    sc = Scene(hm, act, box)
    c = Candidate(np.array([0.03]), np.array([0.07, 0.0, -0.03]), np.eye(3))   # between the pads (x 0.05..0.11)
    # the start: the point of the 8-step line open -> u* nearest u* clear of the box; each pad's inner
    # face (2 mm half thickness, tilted 0.1 rad: its end 3 mm further in) clears the 20 mm half box
    # while each jaw has moved at most 40 - 2 - 3 - 20.5 = 14.5 mm: t = 3/8 (11.25 mm), not 4/8 (15 mm)
    assert sc.start(c) and c.u_start[0] == pytest.approx(0.375 * 0.03)
    sc.close_kinematic(c, gt)
    assert {sc.m.geom(x.geom).name for x in c.contacts} == {"left_col0", "right_col0"}


def test_mjcf_collision_geoms_are_read_with_their_placement(tmp_path):
    from scipy.spatial.transform import Rotation

    from handopt.physics.collision import file_collision

    xml = """<mujoco><compiler angle="degree"/><worldbody><body name="palm">
      <geom type="box" size="0.04 0.03 0.01" euler="0 0 90"/>
      <geom type="sphere" size="0.01" contype="0" conaffinity="0"/>
      <body name="f1"><geom type="capsule" size="0.008" fromto="0 0 0 0.03 0 0"/></body>
      <body name="f2"><geom type="mesh" mesh="m"/></body></body></worldbody></mujoco>"""
    p = tmp_path / "h.xml"
    p.write_text(xml)
    c = file_collision(p)
    assert sorted(c.shapes) == ["f1", "palm"] and c.mesh == ["f2"]
    (b,) = c.shapes["palm"]           # the visual sphere (contype = conaffinity = 0) is left out
    assert b.size == (0.04, 0.03, 0.01)
    np.testing.assert_allclose(b.quat, [np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)], atol=1e-12)
    (cap,) = c.shapes["f1"]
    assert cap.type == "capsule" and cap.size == pytest.approx((0.008, 0.015))
    assert cap.pos == pytest.approx((0.015, 0, 0))
    # the capsule's z axis along the fromto segment (x)
    w, x, y, z = cap.quat
    np.testing.assert_allclose(Rotation.from_quat([x, y, z, w]).as_matrix()[:, 2], [1, 0, 0], atol=1e-12)


@pytest.mark.slow
def test_the_gallery_table_has_grasps_held_with_physics(monkeypatch):
    import functools

    import handopt.reports.gallery as gal
    from handopt.hands.gallery import entry
    from handopt.reports.gallery import COLUMNS, run_gallery

    monkeypatch.setattr(gal, "grasp_test", functools.partial(gal.grasp_test, **SUBSET))
    df = run_gallery(samples=500, grasps=False, output=None, render_dir=None, names=["ability_hand_right"],
                     physics=True)
    assert "grasps_held" in COLUMNS and list(df.columns) == COLUMNS
    held = df.grasps_held.iloc[0]
    # the grasp test ran (a hand it cannot test is a warning and None: a failure here), with the
    # count the grasp test gives the entry's file and tips
    assert held is not None and not (isinstance(held, float) and np.isnan(held)), df.warnings.iloc[0]
    e = entry("ability_hand_right")
    ref = gal.grasp_test(e["file"], tips=list(e["tips"]), seed=0)
    assert int(held) == held == ref.n_held and df.held_rate_sum.iloc[0] == pytest.approx(ref.rate_sum, abs=1e-4)
    plain = run_gallery(samples=500, grasps=False, output=None, render_dir=None, names=["ability_hand_right"])
    assert plain.grasps_held.isna().all() and plain.held_rate_sum.isna().all()
    # the capability AI does not depend on the sampling: the same with either sample count
    assert plain.capability_ai.iloc[0] == df.capability_ai.iloc[0]


def test_pareto_labels_carry_grasps_held_where_recorded():
    from handopt.reports.study_plots import held_label

    assert held_label(None) == "" and held_label(float("nan")) == ""
    assert held_label(3) == ", 3 held" and held_label(0) == ", 0 held"


def test_a_mirrored_left_hand_is_refused_by_the_grasp_test():
    """A left hand is scored as its mirror image; a rigid-body model cannot be mirrored, so the grasp
    test refuses it (naming its right twin and --no-mirror) instead of holding nothing."""
    from handopt.hands import gallery
    from handopt.physics.model import physics_hand

    e = gallery.entry("shadow_hand_left")
    with pytest.raises(SpecError, match="a left hand is scored mirrored, but the grasp test needs a right hand"):
        physics_hand(e["file"], list(e["tips"]))
    h, _ = physics_hand(e["file"], list(e["tips"]), mirror=False)   # the file as it is: allowed
    assert "(mirrored" not in h.frames["palm"]["mode"]
    from handopt.api import score

    r = score(e["file"], tips=list(e["tips"]), samples=1000, physics=True)   # scored, not simulated
    assert r.grasps_held is None and "grasps_held" not in r.as_dict()
    assert any(w.startswith("physics: ") and "the grasp test needs a right hand" in w for w in r.warnings)


# a grasp test's subset for the tests that check how its count travels (score, the CLI, the
# paper table): two grasp types, two trials each; the full test is checked in test_grasp_*.py
SUBSET = {"grasps": [2, 16], "trials": 2}


def test_score_with_physics_reports_the_grasp_test(capsys, monkeypatch):
    """score(..., physics=OPTIONS) / score --physics: the grasp test's count beside the AIs, the same
    table as grasp_test with the same seed and options; a non-hand is refused by name."""
    import functools

    import handopt.api as api
    from handopt.api import grasp_test, score
    from handopt.cli import main

    r = score("michelangelo", samples=2000, seed=1, physics=SUBSET)
    ref = grasp_test("michelangelo", seed=1, **SUBSET)
    assert r.grasps_held == ref.n_held and r.as_dict()["grasps_held"] == ref.n_held
    assert r.as_dict()["grasp_test"]["grasps"] == ref.as_dict()["grasps"]
    assert [g["grasp"] for g in ref.as_dict()["grasps"]] == SUBSET["grasps"]
    json.loads(json.dumps(r.as_dict(), allow_nan=False))   # no NaN in the report (a run with no grasp: None)
    assert score("michelangelo", samples=2000).grasps_held is None
    # the command line's --physics runs the library's grasp test (here on the subset) and prints its count
    monkeypatch.setattr(api, "physics_grasp_test", functools.partial(api.physics_grasp_test, **SUBSET))
    main(["score", "michelangelo", "--samples", "2000", "--seed", "1", "--physics"])
    text = capsys.readouterr().out
    assert f"grasps held in physics: {ref.n_held} of {len(SUBSET['grasps'])}" in text
    rates = [g["held_trials"] / g["trials"] for g in ref.as_dict()["grasps"]]
    assert ref.rate_sum == pytest.approx(sum(rates)) and f"rates sum {sum(rates):.2f}" in text
    assert main(["score", "random", "--physics"]) == 2
    assert "score --physics: 'random' is no hand" in capsys.readouterr().err


def test_reproduce_physics_column_rows(monkeypatch):
    """reproduce(physics=True)'s grasps_held per row: a hand's grasp test (seed 0); none for the
    random hands and the human test set; frh4-random is FRH-4's."""
    import functools
    import math

    import handopt.reports.reproduce as rep
    from handopt.api import grasp_test
    from handopt.manifold.frozen import load_default

    fm = load_default()
    assert all(math.isnan(v) for v in rep.held_of(fm, "random") + rep.held_of(fm, "human-test"))
    assert rep.held_of(fm, "frh4-random", [{"hand": "frh4", "grasps_held": 3.0, "held_rate_sum": 4.5}]) == (3.0, 4.5)
    monkeypatch.setattr(rep, "grasp_test", functools.partial(rep.grasp_test, **SUBSET))
    ref = grasp_test("michelangelo", seed=0, **SUBSET)
    assert rep.held_of(fm, "michelangelo") == (ref.n_held, pytest.approx(ref.rate_sum, abs=1e-4))


MJCF_CLASSES = """<mujoco><compiler angle="radian"/>
  <default><geom contype="1" conaffinity="1"/>
    <default class="finger"><geom type="capsule" size="0.008 0.02"/>
      <default class="pad"><geom type="box" size="0.01 0.005 0.002" pos="0.01 0 0"/></default></default>
    <default class="visual"><geom contype="0" conaffinity="0" type="sphere" size="0.03"/></default>
  </default>
  <worldbody><body name="palm"><geom type="box" size="0.04 0.03 0.01"/><geom class="visual"/>
    <body name="f1" childclass="finger"><geom/><geom class="pad"/>
      <body name="f2"><geom size="0.007 0.01" euler="0 1.5707963 0"/></body></body>
  </body></worldbody></mujoco>"""


def test_mjcf_geom_classes_are_resolved(tmp_path):
    """Geoms that take their type, size and placement from <default> classes (a geom's class, a body's
    childclass, nested classes, the unnamed default): MuJoCo's compiled model and the XML reader (for
    files MuJoCo cannot compile) give the same shapes; visual-class geoms are left out."""
    import xml.etree.ElementTree as ET

    from handopt.physics.collision import _mjcf, _mjcf_compiled, file_collision

    XML = MJCF_CLASSES
    p = tmp_path / "c.xml"
    p.write_text(XML)
    assert _mjcf_compiled(p) is not None     # this file compiles: file_collision takes MuJoCo's reading
    c = file_collision(p)
    x = _mjcf(ET.fromstring(XML), "x")
    for got in (c, x):
        assert sorted(got.shapes) == ["f1", "f2", "palm"]
        assert [s.type for s in got.shapes["palm"]] == ["box"]
        assert [s.type for s in got.shapes["f1"]] == ["capsule", "box"]
        assert got.shapes["f1"][0].size == pytest.approx((0.008, 0.02))
        assert got.shapes["f1"][1].size == pytest.approx((0.01, 0.005, 0.002))
        assert got.shapes["f1"][1].pos == pytest.approx((0.01, 0, 0))
        (f2,) = got.shapes["f2"]
        assert f2.type == "capsule" and f2.size == pytest.approx((0.007, 0.01))
    for a, b in zip(c.shapes["f2"], x.shapes["f2"]):
        assert np.allclose(np.abs(a.quat), np.abs(b.quat), atol=1e-6)


def test_grasp_test_table_is_the_same_on_one_and_on_two_worker_processes():
    """Types are handed to whichever forked worker is free: every trial has its own seed and each
    scene is reset at every candidate, so the table and every run are those of one process."""
    from handopt.physics.grasp import grasp_test

    kw = dict(grasps=[1, 9, 14, 16], trials=2, candidates=8)
    one = grasp_test("michelangelo", workers=1, **kw)
    two = grasp_test("michelangelo", workers=2, **kw)
    assert list(two.table["grasp"]) == [1, 9, 14, 16]
    a = json.dumps(one.table.to_dict("records"), sort_keys=True, default=str)
    b = json.dumps(two.table.to_dict("records"), sort_keys=True, default=str)
    assert a == b
    assert json.dumps(one.runs, sort_keys=True, default=str) == json.dumps(two.runs, sort_keys=True, default=str)
    # and the test ran something: a trial closed on its object in each run
    assert any(r["palm_pose"] is not None for runs in two.runs.values() for r in runs)


def test_a_type_is_tested_on_its_own_object_whatever_ran_before_it():
    """Types 6 and 30 hold the same gelatin box with its axes in another order: each is simulated
    with its own box (a scene per object, not per name), so type 30 gives the same rows run alone
    as after type 6 in the same process."""
    from handopt.physics.grasp import test_type
    from handopt.physics.model import build_hand, drive_settings, physics_hand
    from handopt.physics.objects import grasp_types

    T = {g.number: g for g in grasp_types(None)}
    a, b = T[6].objects[0], T[30].objects[0]
    assert a.name == b.name and a.size != b.size          # the case this guards
    h, kind = physics_hand("michelangelo")
    hm = build_hand(h.model, h.actuation, h.hand_length, kind, drive_settings(kind, None, None), self_collision=True)
    alone = test_type(hm, h.actuation, T[30], 2, 0, None, {})
    scenes: dict = {}
    test_type(hm, h.actuation, T[6], 2, 0, None, scenes)
    after = test_type(hm, h.actuation, T[30], 2, 0, None, scenes)
    sizes = {tuple(round(float(v), 6) for v in sc.m.geom_size[sc.geom]) for sc in scenes.values()}
    assert sizes == {tuple(round(v, 6) for v in a.size), tuple(round(v, 6) for v in b.size)}
    def same(r):
        return json.dumps(r["runs"], sort_keys=True, default=str)

    assert same(alone) == same(after)


def test_a_diverged_run_is_counted_not_printed(tmp_path, monkeypatch, capfd):
    """While the grasp test runs, MuJoCo's warnings reach neither stderr nor a MUJOCO_LOG.TXT in the
    working directory; the run is still counted as diverged (the data's warning counters); the
    former handler comes back after."""
    from handopt.physics import grasp as G

    monkeypatch.chdir(tmp_path)
    m = mujoco.MjModel.from_xml_string("<mujoco><worldbody><body><freejoint/><geom size='.1'/></body>"
                                       "</worldbody></mujoco>")
    mine = []
    mujoco.set_mju_user_warning(mine.append)
    try:
        with G.counted_warnings():
            d = mujoco.MjData(m)
            d.qvel[:] = np.nan
            mujoco.mj_step(m, d)
            assert G._warnings(d) == 1
        assert mujoco.get_mju_user_warning() is not None and not mine
        d = mujoco.MjData(m)   # after the test: the former handler sees the next warning
        d.qvel[:] = np.nan
        mujoco.mj_step(m, d)
        assert mine and "QVEL" in mine[0]
    finally:
        mujoco.set_mju_user_warning(None)
    err = capfd.readouterr()
    assert "unstable" not in err.err + err.out and not (tmp_path / "MUJOCO_LOG.TXT").exists()
