"""Scoring hands given as URDF / MJCF files (``handopt score FILE --tip ...``)."""
import json
import re
import shutil
import xml.etree.ElementTree as ET
from pathlib import Path
from types import SimpleNamespace

import pytest
import torch

from handopt.cli import main
from handopt.measures.evaluate import score_spec
from handopt.hands.reference import get_hand
from handopt.core.chain import HandModel
from handopt.manifold.frozen import load_default
from handopt.core.spec import SpecError
from handopt.hands.resolve import resolve
from handopt.io import spec_to_urdf
from handopt.core.spec import DIGITS, HandSpec, Joint, Tip, spec_to_dict
from handopt.io.hand import read_actuation
from handopt.measures.evaluate import score_model
from handopt.study.export import export_trial
from tests.known_hands import ai_recomputed

HANDS = Path(__file__).resolve().parents[1] / "hands"
TIPS = ["thumb_tip", "index_tip", "middle_tip", "ring_tip", "little_tip"]

def _score_cli(capsys, *args):
    assert main(["score", *args, "--json"]) == 0
    return json.loads(capsys.readouterr().out.strip().splitlines()[-1])


def test_urdf_with_actuation_file_reproduces_the_reference_score(capsys):
    ref = score_spec(get_hand("sensorhand"), load_default())
    args = [str(HANDS / "sensorhand.urdf")] + sum((["--tip", t] for t in TIPS), []) + \
        ["--actuation", str(HANDS / "sensorhand.yaml"), "--hand-length", "180", "--palm-frame", "link"]
    res = _score_cli(capsys, *args)
    assert res["n_samples"] == 100
    assert res["ai"] == pytest.approx(ref.ai, abs=1e-9)
    assert res["palm"] == "palm"


def test_urdf_without_actuation_samples_every_joint(capsys):
    args = [str(HANDS / "michelangelo-5dof.urdf")] + sum((["--tip", t] for t in TIPS), []) + ["--samples", "3000"]
    res = _score_cli(capsys, *args)
    assert res["n_samples"] == 3000
    assert len(res["joints"]) == len(get_hand("michelangelo-5dof").joint_names)
    assert res["ai"] == pytest.approx(ai_recomputed(HANDS / "michelangelo-5dof.urdf", TIPS, 3000), abs=1e-9)


def test_tip_offset_and_palm_default_to_common_ancestor():
    spec = get_hand("frh4")
    text = spec_to_urdf(spec)
    import pytorch_kinematics as pk

    chain = pk.build_chain_from_urdf(text)
    tips = [(t.link, t.xyz, t.rpy) for t in spec.tips]
    m = HandModel(chain, tips)
    ref = HandModel.from_spec(spec)
    assert m.palm == spec.palm or set(m.joint_names) == set(ref.joint_names)
    q = torch.zeros(1, ref.n_joints, dtype=torch.float64)
    assert torch.allclose(m.tip_frames(q[:, :m.n_joints]), ref.tip_frames(q), atol=1e-6)


def test_hand_inside_a_larger_robot(tmp_path):
    """The palm is found below an arm: the tips' nearest common ancestor."""
    spec = get_hand("sensorhand")
    text = spec_to_urdf(spec)
    arm = ('<link name="base"/><link name="upper_arm"/>'
           '<joint name="shoulder" type="revolute"><parent link="base"/><child link="upper_arm"/>'
           '<axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>'
           '<joint name="wrist" type="fixed"><parent link="upper_arm"/><child link="palm"/>'
           '<origin xyz="0.3 0 0" rpy="0 0 0"/></joint>')
    text = text.replace('<robot name="sensorhand">', '<robot name="arm_and_hand">' + arm)
    p = tmp_path / "robot.urdf"
    p.write_text(text)
    model = resolve(p, TIPS).model
    assert model.palm == "palm"
    assert "shoulder" not in model.joint_names


def test_clear_errors(tmp_path):
    urdf = HANDS / "sensorhand.urdf"
    with pytest.raises(SpecError, match="unknown link 'nope'"):
        resolve(urdf, ["nope"] + TIPS[1:])
    with pytest.raises(SpecError, match="give 5 tips"):
        resolve(urdf, TIPS[:3])
    with pytest.raises(SpecError, match="no hand"):
        resolve(urdf, ["index_tip", "index_tip", "middle_tip", "ring_tip", "little_tip"])
    serial = tmp_path / "arm.urdf"
    links = "".join(f'<link name="l{k}"/>' for k in range(6))
    joints = "".join(f'<joint name="j{k}" type="revolute"><parent link="l{k}"/><child link="l{k + 1}"/>'
                     f'<origin xyz="0.1 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>'
                     '</joint>' for k in range(5))
    serial.write_text(f'<robot name="arm">{links}{joints}</robot>')
    with pytest.raises(SpecError, match="no hand"):
        resolve(serial, [f"l{k}" for k in range(1, 6)])
    with pytest.raises(SpecError, match="give 3"):
        resolve(urdf, ["thumb_tip@1,2"] + TIPS[1:])
    bad = tmp_path / "bad.urdf"
    bad.write_text("<robot name='x'><link name='a'/><joint name='j' type='revolute'>")
    with pytest.raises(SpecError, match="could not be parsed"):
        resolve(bad, TIPS)
    with pytest.raises(SpecError, match="not found"):
        resolve(tmp_path / "missing.urdf", TIPS)
    assert main(["score", "no-such-hand", "--json"]) == 2



COMMITTED_EXPORT = Path(__file__).resolve().parents[1] / "results" / "robot_hand_best.urdf"


def _spec_of_export(urdf: Path):
    """The HandSpec an exported design's URDF and sidecar were written from (joints, tips, the
    sidecar's full actuation; a leader joint's limits in the file are the range its actuator
    reaches, which is what the writer gives back for it), and the sidecar."""
    root = ET.parse(urdf).getroot()

    def vec(el, key):
        return tuple(float(v) for v in el.get(key).split())

    joints, tips = [], {}
    for j in root.iter("joint"):
        o, parent, child = j.find("origin"), j.find("parent").get("link"), j.find("child").get("link")
        if j.get("name") == "wrist_mount_joint":   # the mount above the palm: the writer adds it
            continue
        if j.get("name").endswith("_tip_joint"):
            tips[j.get("name")[:-len("_tip_joint")]] = Tip(parent, vec(o, "xyz"), vec(o, "rpy"))
        elif j.get("type") == "fixed":
            joints.append(Joint(j.get("name"), parent, child, vec(o, "xyz"), vec(o, "rpy"), type="fixed"))
        else:
            lim = j.find("limit")
            joints.append(Joint(j.get("name"), parent, child, vec(o, "xyz"), vec(o, "rpy"), vec(j.find("axis"), "xyz"),
                                float(lim.get("lower")), float(lim.get("upper"))))
    side = Path(str(urdf) + ".actuation.yaml")
    act, sampling, _ = read_actuation(side, [j.name for j in joints if j.type == "revolute"])
    import yaml

    meta = yaml.safe_load(side.read_text())
    return HandSpec(root.get("name"), "palm", joints, [tips[d] for d in DIGITS], act, sampling,
                    hand_length=meta["hand_length_mm"] / 1000), meta


@pytest.fixture(scope="module")
def reexported(tmp_path_factory):
    """The committed best design re-exported from its spec by ``export_trial`` (a stand-in trial
    holding the spec), and that spec and sidecar."""
    spec, meta = _spec_of_export(COMMITTED_EXPORT)
    trial = SimpleNamespace(number=meta["trial"], user_attrs={
        "spec": json.dumps(spec_to_dict(spec)), "n_samples": 2000, "sample_seed": meta["sample_seed"],
        "ai": meta["ai"], "n_actuators": meta["n_actuators"], "n_joints": meta["n_joints"]})
    out = tmp_path_factory.mktemp("export") / "best.urdf"
    export_trial(SimpleNamespace(study_name=meta["study"]), trial, out)
    return out, spec, meta


def test_exported_design_imports_at_its_hand_length_without_sidecar(reexported, tmp_path):
    """The export carries a wrist mount link above the palm: the URDF alone (no sidecar, no
    options) gives the design's 185.2 mm within 2 %, where the same file without the mount (as
    exports were written before) gives 171 mm by the proportions."""
    out, spec, _ = reexported
    text = out.read_text()
    assert '<link name="wrist_mount" />' in text

    def rounded(t):   # the sidecar holds the offsets in degrees: a float's last digit may differ
        return re.sub(r"-?\d+\.\d+(?:e-?\d+)?", lambda m: f"{float(m.group()):.10g}", t)

    assert rounded(text) == rounded(COMMITTED_EXPORT.read_text())   # the committed export is this writer's
    alone = tmp_path / "best.urdf"
    shutil.copy(out, alone)
    h = resolve(alone)
    assert "wrist mount (origin of link 'wrist_mount')" in h.length_rule
    assert abs(h.hand_length - spec.hand_length) < 0.02 * spec.hand_length
    # the fault mended: without the mount link and its joint the file alone is 171 mm
    no_mount = re.sub(r'\s*<link name="wrist_mount" />|\s*<joint name="wrist_mount_joint".*?</joint>', "", text,
                      flags=re.S)
    assert "wrist_mount" not in no_mount
    alone.write_text(no_mount)
    assert abs(resolve(alone).hand_length - spec.hand_length) > 0.05 * spec.hand_length


def test_exported_design_scores_as_before_with_its_sidecar(reexported):
    """The mount link changes nothing where the sidecar gives the frames and the hand length."""
    out, _, meta = reexported
    fm = load_default()
    ai = []
    for u in (out, COMMITTED_EXPORT):
        h = resolve(u, actuation=str(u) + ".actuation.yaml", samples=2000)
        ai.append(score_model(h.model, h.actuation, h.sampling, h.hand_length, fm, seed=meta["sample_seed"],
                              n_samples=2000).ai)
    assert ai[0] == ai[1]
