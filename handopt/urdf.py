"""URDF/MJCF import (any hand: name the tip links) and URDF export of a HandSpec.

Export writes revolute joints with axes and limits, simple cylinder geometry sized from the
segments, ``<mimic>`` where one actuator drives a joint through a single leader joint, and a
sidecar actuation YAML holding the full coupling (``q = C u + q0``) in every case.
"""
from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Sequence

import numpy as np

from .spec import DIGITS, HandSpec, SpecError


def _fmt(v: Sequence[float]) -> str:
    return " ".join(repr(float(x)) for x in v)


def mimic_plan(spec: HandSpec) -> dict[str, tuple[str, float, float]]:
    """Joints expressible as URDF mimics: name -> (leader joint, multiplier, offset).

    A leader is the first joint driven by exactly one actuator k; every other joint driven by
    that actuator alone follows it with multiplier C[j,k]/C[l,k] and the matching offset.
    """
    C, q0 = spec.actuation.coupling, spec.actuation.offsets
    names = spec.joint_names
    leaders: dict[int, int] = {}
    plan = {}
    for j in range(len(names)):
        nz = np.flatnonzero(np.abs(C[j]) > 1e-12)
        if len(nz) != 1:
            continue
        k = int(nz[0])
        if k not in leaders:
            leaders[k] = j
            continue
        l = leaders[k]
        mult = C[j, k] / C[l, k]
        plan[names[j]] = (names[l], float(mult), float(q0[j] - mult * q0[l]))
    return plan


def spec_to_urdf(spec: HandSpec, geometry: bool = True, mimic: bool = False) -> str:
    """The HandSpec as a URDF document (tips become fixed ``<digit>_tip`` links)."""
    robot = ET.Element("robot", name=spec.name)
    radius = 0.045 * spec.hand_length  # estimated segment radius: ~8 mm for a 185 mm hand
    child_origins: dict[str, list] = {l: [] for l in spec.links}
    for j in spec.joints:
        child_origins[j.parent].append(j.xyz)
    tip_names = [f"{d}_tip" for d in DIGITS]
    for d, t in zip(DIGITS, spec.tips):
        child_origins[t.link].append(t.xyz)
    for link in spec.links + tip_names:
        el = ET.SubElement(robot, "link", name=link)
        if not geometry:
            continue
        for xyz in child_origins.get(link, []):
            v = np.asarray(xyz)
            L = float(np.linalg.norm(v))
            if L < 1e-6:
                continue
            # cylinder along v, centred halfway: rotate z onto v
            z = v / L
            pitch = math.acos(max(-1.0, min(1.0, z[2])))
            yaw = math.atan2(z[1], z[0])
            for tag in ("visual", "collision"):
                g = ET.SubElement(el, tag)
                ET.SubElement(g, "origin", xyz=_fmt(v / 2), rpy=_fmt((0.0, pitch, yaw)))
                geo = ET.SubElement(g, "geometry")
                ET.SubElement(geo, "cylinder", radius=repr(radius), length=repr(L))
        inertial = ET.SubElement(el, "inertial")
        ET.SubElement(inertial, "mass", value="0.01")
        ET.SubElement(inertial, "inertia", ixx="1e-6", iyy="1e-6", izz="1e-6", ixy="0", ixz="0", iyz="0")
    plan = mimic_plan(spec) if mimic else {}
    for j in spec.joints:
        el = ET.SubElement(robot, "joint", name=j.name, type=j.type)
        ET.SubElement(el, "parent", link=j.parent)
        ET.SubElement(el, "child", link=j.child)
        ET.SubElement(el, "origin", xyz=_fmt(j.xyz), rpy=_fmt(j.rpy))
        if j.type == "revolute":
            ET.SubElement(el, "axis", xyz=_fmt(j.axis))
            ET.SubElement(el, "limit", lower=repr(j.lower), upper=repr(j.upper), effort="1.0", velocity="1.0")
            if j.name in plan:
                leader, mult, off = plan[j.name]
                ET.SubElement(el, "mimic", joint=leader, multiplier=repr(mult), offset=repr(off))
    for d, t, tn in zip(DIGITS, spec.tips, tip_names):
        el = ET.SubElement(robot, "joint", name=f"{d}_tip_joint", type="fixed")
        ET.SubElement(el, "parent", link=t.link)
        ET.SubElement(el, "child", link=tn)
        ET.SubElement(el, "origin", xyz=_fmt(t.xyz), rpy=_fmt(t.rpy))
    ET.indent(robot)
    return '<?xml version="1.0"?>\n' + ET.tostring(robot, encoding="unicode") + "\n"


def _read_actuation(path: str | Path, joint_names: list[str]):
    """Actuation YAML: ``coupling`` (rows = joints in ``joints`` order), ``offsets_deg``, ``ranges_deg``."""
    from .spec import Actuation, Sampling, load_yaml

    p = Path(path)
    d = load_yaml(p, "--actuation")
    if not isinstance(d, dict):
        raise SpecError(f"--actuation {p}: expected a mapping with keys joints, coupling, ranges_deg")
    joints = d.get("joints", joint_names)
    if isinstance(d.get("actuation"), dict):  # the layout of hands/*.yaml: actuation nested
        d = {**d, **d["actuation"]}
        if "actuators" in d and "names" not in d:
            d["names"] = d["actuators"]
    unknown = [j for j in joints if j not in joint_names]
    if unknown:
        raise SpecError(f"--actuation {p}: joints {unknown} are not movable joints between palm and tips ({joint_names})")
    for key in ("coupling", "ranges_deg"):
        if key not in d:
            raise SpecError(f"--actuation {p}: missing key {key!r}")
    C = np.asarray(d["coupling"], float)
    if C.ndim != 2 or C.shape[0] != len(joints):
        raise SpecError(f"--actuation {p}: coupling must have one row per joint ({len(joints)}), got shape {C.shape}")
    q0 = np.radians(np.asarray(d.get("offsets_deg", np.zeros(len(joints))), float))
    ranges = np.radians(np.asarray(d["ranges_deg"], float))
    # joints not listed stay at zero: expand to the model's joint order
    full_C = np.zeros((len(joint_names), C.shape[1]))
    full_q0 = np.zeros(len(joint_names))
    for r, j in enumerate(joints):
        full_C[joint_names.index(j)] = C[r]
        full_q0[joint_names.index(j)] = q0[r]
    act = Actuation(full_C, full_q0, ranges, tuple(d.get("names", ())))
    samp = dict(d.get("sampling", {"scheme": "random", "n": 20000}))
    samp.pop("n_points", None)  # informational in hands/*.yaml
    if "waypoints_deg" in samp:  # the layout of hands/*.yaml
        samp["waypoints"] = samp.pop("waypoints_deg")
    allowed = {"scheme", "n", "per_actuator", "waypoints", "segments", "per_segment"}
    if set(samp) - allowed:
        raise SpecError(f"--actuation {p}: sampling keys {sorted(set(samp) - allowed)} not allowed; use {sorted(allowed)}")
    if "waypoints" in samp:
        samp["waypoints"] = {k: np.radians(np.asarray(v, float)) for k, v in samp["waypoints"].items()}
        samp["segments"] = tuple(tuple(s) for s in samp.get("segments", ()))
    try:
        sampling = Sampling(**samp)
    except TypeError as e:
        raise SpecError(f"--actuation {p}: sampling: {e}") from None
    return act, sampling


def load_hand(path: str | Path, tips: Sequence[str], palm: str | None = None, actuation: str | Path | None = None,
              hand_length: float | None = None, n_samples: int = 20000):
    """Import a URDF or MJCF hand. Returns (HandModel, Actuation, Sampling, hand_length)."""
    import pytorch_kinematics as pk

    from .kinematics import HandModel, parse_tip
    from .spec import Actuation, Sampling

    p = Path(path)
    if not p.exists():
        raise SpecError(f"hand {p}: file not found")
    if len(tips) != 5:
        raise SpecError(f"--tip: give exactly 5 tips (thumb, index, middle, ring, little), got {len(tips)}")
    text = p.read_text()
    if "<robot" not in text and "<mujoco" not in text:
        raise SpecError(f"hand {p}: neither URDF (<robot>) nor MJCF (<mujoco>)")
    if "<robot" in text and "<joint" not in text:
        raise SpecError(f"hand {p}: the URDF has no joint, so it is no hand (its five fingertips must move)")
    try:
        if p.suffix.lower() == ".urdf" or "<robot" in text[:2000]:
            chain = pk.build_chain_from_urdf(text)
        elif "<mujoco" in text[:2000]:
            if not hasattr(pk, "build_chain_from_mjcf"):
                raise SpecError(f"hand {p}: MJCF import needs the mujoco package (pip install 'handopt[mjcf]')")
            chain = pk.build_chain_from_mjcf(text)
        else:
            raise SpecError(f"hand {p}: neither URDF (<robot>) nor MJCF (<mujoco>)")
    except SpecError:
        raise
    except Exception as e:  # parser errors of all kinds
        raise SpecError(f"hand {p}: could not be parsed as URDF/MJCF ({type(e).__name__}: {e})") from None
    parsed = [parse_tip(t) for t in tips]
    model = HandModel(chain, parsed, palm=palm, name=p.stem)
    if model.n_joints == 0:
        raise SpecError(f"hand {p}: no movable joint between the palm {model.palm!r} and the tips; this model is no hand")
    if actuation:
        act, sampling = _read_actuation(actuation, model.joint_names)
    else:
        lo, hi = model.lower.numpy(), model.upper.numpy()
        if not (np.all(np.isfinite(lo)) and np.all(np.isfinite(hi))) or np.any(hi - lo > 2 * math.pi + 1e-9):
            bad = [j for j, a, b in zip(model.joint_names, lo, hi) if not (np.isfinite(a) and np.isfinite(b))]
            raise SpecError(f"hand {p}: joints {bad[:5]} have no finite limits; give --actuation with ranges")
        act = Actuation.independent(lo, hi, names=model.joint_names)
        sampling = Sampling("random", n=n_samples)
    if hand_length is None:
        hand_length = estimate_hand_length(model)
    return model, act, sampling, hand_length


def estimate_hand_length(model) -> float:
    """Hand length guess for an imported hand from the palm-to-middle-tip distance in the zero posture:
    in the human model the dorsum-to-middle-nail distance of the flat hand is 0.70 HL.
    Use --hand-length or --sweep-length to override."""
    import torch

    T = model.tip_frames(torch.zeros(1, model.n_joints, dtype=model.dtype))
    d = float(T[0, 2, :3, 3].norm())
    return max(0.02, min(1.0, d / 0.70))
