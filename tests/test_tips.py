"""Fingertips found from a hand file's own geometry when none are given (handopt.io.tips): the
gallery's hands find the tips their entries name, the reference hands' URDFs the tips their YAMLs
name, a leaf at its joint gets the nail point of the human proportions, and a hand whose digits
cannot be told apart gets one error naming the options to give."""
import json
import re
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from tests.known_hands import row_of_fingers
import torch
import yaml

from handopt.cli import main
from handopt.core.chain import HandModel, parse_tip
from handopt.core.spec import SpecError
from handopt.hands.gallery import entries
from handopt.hands.resolve import resolve
from handopt.human.model import NAIL_AT, NAIL_HEIGHT, PHALANGES, human_spec
from handopt.io.hand import read_chain
from handopt.io.tips import find_tips
from handopt.manifold.frozen import load_default
from handopt.measures.evaluate import score_model

ROOT = Path(__file__).resolve().parents[1]
HANDS = ROOT / "hands"
GALLERY = {e["name"]: e for e in entries()}
DIGITS = ("thumb", "index", "middle", "ring", "little")


@pytest.fixture(scope="module")
def fm():
    return load_default()


def _ai(h, fm):
    return score_model(h.model, h.actuation, h.sampling, h.hand_length, fm, seed=0, n_samples=20000).ai


def _found(path):
    chain, _, _, _ = read_chain(path)
    return find_tips(chain, {}, None, Path(path).stem)


# two fast cases (a file's own tip links; an MJCF body at its joint), the rest slow (a few s each on 2 busy cores)
FAST = ("ability_hand_right", "shadow_hand_right")


@pytest.mark.parametrize("name", [n if n in FAST else pytest.param(n, marks=pytest.mark.slow) for n in sorted(GALLERY)])
def test_gallery_hand_finds_the_tips_its_entry_names(name, fm):
    e = GALLERY[name]
    given = resolve(e["file"], list(e["tips"]), samples=20000)
    found = resolve(e["file"], samples=20000)
    rows = found.frames["tips_found"]["tips"]
    named = [parse_tip(t) for t in e["tips"]]
    assert [r["link"] for r in rows] == [n for n, _, _ in named]           # the same links, thumb first
    assert [r["digit"] for r in rows] == list(DIGITS[:len(named)])
    if all("@" not in t for t in e["tips"]):
        # the entry names the file's own tip links: the same tips, the same score
        assert found.model.tip_links == given.model.tip_links
        torch.testing.assert_close(found.model.tip_offsets, given.model.tip_offsets, rtol=0, atol=0)
        assert found.hand_length == given.hand_length
        assert _ai(found, fm) == _ai(given, fm)
        return
    # Shadow (MJCF, geoms stripped): the distal bodies sit at their joints and carry no geoms, so the
    # point is the rule's nail point, scaled by the segment before it: 25 mm (fingers: each distal
    # body's pos 0 0 0.025 in the file) and 32 mm (thumb); the entry names that point (its former
    # datasheet estimate, (0, 7, 22) mm, is a --tip override: docs/how-to/score-your-hand.md)
    text = Path(e["file"]).read_text()
    for r, (link, xyz, _) in zip(rows, named):
        seg = float(re.search(rf'<body name="{link}" pos="0 0 ([0-9.]+)"', text).group(1))
        hl = seg / PHALANGES[r["digit"]][1]
        want = [0.0, NAIL_HEIGHT * hl, NAIL_AT * PHALANGES[r["digit"]][2] * hl]
        np.testing.assert_allclose(np.asarray(r["xyz_mm"]) / 1000, want, atol=1e-6)
        np.testing.assert_allclose(np.asarray(r["xyz_mm"]) / 1000, xyz, atol=1e-6)   # where the entry puts it
    # the entry's tips (mm to 3 decimals) and the found ones: the same AI, the same hand length
    assert found.hand_length == pytest.approx(given.hand_length, abs=1e-5)
    assert _ai(found, fm) == pytest.approx(_ai(given, fm), abs=1e-9)
    # the printed options give back the same tips and the same score (they are what --tip takes, in mm)
    opts = found.frames["tips_found"]["options"].split()[1::2]
    again = resolve(e["file"], [_mm_to_m(t) for t in opts], samples=20000)
    assert _ai(again, fm) == pytest.approx(_ai(found, fm), abs=1e-9)


def _mm_to_m(tip: str) -> str:
    link, at, rest = tip.partition("@")
    return tip if not at else link + "@" + ",".join(repr(float(v) / 1000) for v in rest.split(","))


def _tip_points(chain, tips):
    m = HandModel(chain, [parse_tip(t) for t in tips])
    return m.tip_frames(torch.zeros(1, m.n_joints, dtype=m.dtype))[0, :, :3, 3]


@pytest.mark.parametrize("name", ["human", "michelangelo", "michelangelo-5dof", "sensorhand", "sensorhand-5dof",
                                  "frh4", "frh4-random"])
def test_reference_urdf_finds_the_tips_its_yaml_names(name):
    """Each reference hand's URDF: the found tips lie where its hands/NAME.yaml puts them (the YAML names
    a distal link with a point where the URDF also has a tip link there)."""
    d = yaml.safe_load((HANDS / f"{name}.yaml").read_text())
    named = [f"{d['tips'][g]['link']}@" + ",".join(repr(v / 1000) for v in d["tips"][g].get("xyz_mm", [0, 0, 0]))
             for g in DIGITS]
    path = HANDS / d["urdf"]
    found = _found(path)
    assert [r["digit"] for r in found.report["tips"]] == list(DIGITS)
    chain, _, _, _ = read_chain(path)
    torch.testing.assert_close(_tip_points(chain, found.tips), _tip_points(chain, named), rtol=0, atol=1e-6)


def _without_tip_links(text: str) -> str:
    text = re.sub(r'<link name="\w+_tip">.*?</link>', "", text, flags=re.S)
    return re.sub(r'<joint name="\w+_tip_joint".*?</joint>', "", text, flags=re.S)


def test_leaf_at_its_joint_gets_the_nail_point_of_the_human_proportions(tmp_path):
    """The human model's URDF without its tip links: every distal link sits at its last joint and has
    no geometry, and the rule's nail point is the human model's own (handopt.human.model: NAIL_AT of
    the distal phalanx, NAIL_HEIGHT out of the nail), since the segment before it is the human one."""
    p = tmp_path / "human_no_tips.urdf"
    p.write_text(_without_tip_links((HANDS / "human.urdf").read_text()))
    found = _found(p)
    spec = human_spec()
    for r, t, tip in zip(found.report["tips"], spec.tips, found.tips):
        assert r["link"] == t.link and r["point"].startswith("at its joint, no geoms")
        np.testing.assert_allclose(parse_tip(tip)[1], t.xyz, atol=1e-6)


def test_side_leaves_and_an_arm_above_the_wrist_are_no_digits(tmp_path):
    """A sensor on a phalanx, a camera on the palm and an arm with a joint above the palm change
    nothing."""
    text = (HANDS / "human.urdf").read_text()
    extra = """
  <link name="forearm"/>
  <link name="elbow_camera"/>
  <link name="palm_camera"/>
  <link name="index_pad_sensor"/>
  <joint name="wrist_flex" type="revolute"><parent link="forearm"/><child link="palm"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="elbow_camera_joint" type="fixed"><parent link="forearm"/><child link="elbow_camera"/>
    <origin xyz="0.02 0 0" rpy="0 0 0"/></joint>
  <joint name="palm_camera_joint" type="fixed"><parent link="palm"/><child link="palm_camera"/>
    <origin xyz="0.01 0.01 0.03" rpy="0 0 0"/></joint>
  <joint name="index_pad_joint" type="fixed"><parent link="index_proximal"/><child link="index_pad_sensor"/>
    <origin xyz="0.02 0 -0.008" rpy="0 0 0"/></joint>
</robot>"""
    assert "index_proximal" in text
    p = tmp_path / "arm.urdf"
    p.write_text(text.replace("</robot>", extra))
    found = _found(p)
    assert found.tips == [f"{g}_tip" for g in DIGITS] and found.report["palm"] == "palm"


def test_digits_that_cannot_be_told_apart_get_one_error_naming_the_options(tmp_path):
    p = tmp_path / "row.urdf"
    p.write_text(row_of_fingers(5))
    with pytest.raises(SpecError, match=r"thumb cannot be told from the fingers .* five --tip LINK options .* thumb, "
                                        r"index, middle, ring, little"):
        resolve(p)
    # given tips, the same file loads: --tip overrides the search
    h = resolve(p, [f"f{k}_tip" for k in range(5)])
    assert h.model.tip_links == [f"f{k}_tip" for k in range(5)] and "tips_found" not in h.frames
    p.write_text(row_of_fingers(3))
    with pytest.raises(SpecError, match=r"needs five fingertip links and 3 digit chains leave its palm 'palm' .* "
                                        r"five --tip LINK options"):
        resolve(p)


def test_a_thumb_set_back_and_flexing_across_is_found_and_the_fingers_ordered_from_it(tmp_path):
    """The synthetic row with its first digit turned into a thumb (set back, flexing across the
    palm): thumb first, then the fingers from the one nearest the thumb (index) to the farthest."""
    p = tmp_path / "hand.urdf"
    p.write_text(row_of_fingers(5, thumb=True))
    assert _found(p).tips == ["f0_tip", "f1_tip", "f2_tip", "f3_tip", "f4_tip"]
    # the same hand with its fingers listed in another order in the file: the order follows the geometry
    root = ET.fromstring(p.read_text())
    for el in list(root):
        if el.tag == "joint" and el.get("name").startswith(("f1_", "f2_")):
            root.remove(el)
            root.append(el)
    p.write_text(ET.tostring(root, encoding="unicode"))
    assert _found(p).tips == ["f0_tip", "f1_tip", "f2_tip", "f3_tip", "f4_tip"]


def test_cli_prints_the_choice_and_tip_overrides_it(capsys):
    path = str(HANDS / "third_party" / "ability_hand_right.urdf")
    assert main(["score", path, "--samples", "500"]) == 0
    out = capsys.readouterr().out
    assert "fingertips found from the file's geometry" in out
    assert "as options: --tip thumb_tip --tip index_tip --tip middle_tip --tip ring_tip --tip pinky_tip" in out
    assert main(["score", path, "--samples", "500", "--json"]) == 0
    res = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert [t["link"] for t in res["tips_found"]["tips"]] == list(GALLERY["ability_hand_right"]["tips"])
    assert res["tips_found"]["rule"].startswith("fingertips from the file's geometry")
    opts = res["tips_found"]["options"].split()
    assert main(["score", path, "--samples", "500", "--json", *opts]) == 0
    given = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert "tips_found" not in given and given["ai"] == res["ai"]
