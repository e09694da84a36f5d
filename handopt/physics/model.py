"""Any hand as a MuJoCo model (MJCF): kinematic chain, capsule collision geometry, the coupling
``q = C u + q0`` as joint equalities and one position actuator per drive.

The model is built from the hand's kinematic chain (:class:`handopt.core.chain.HandModel`), so a
reference hand, a hand file, an imported URDF/MJCF, a study trial and an exported design all take
the same path.  The world frame is the hand's canonical palm frame (``handopt.core.spec``: x distal, y
radial, z dorsal); the palm is fixed in it.

Bodies and joints
    One body per link below the palm, placed by the chain's own link and joint transforms (the
    forward kinematics of the MJCF model equal :meth:`HandModel.tip_frames`, tested).  A movable
    joint of the chain that the hand does not drive is frozen at its fixed value.  Joint limits are
    the range the actuation reaches (:meth:`Actuation.joint_bounds`).

Collision geometry (``CAPSULE_RADIUS_HL``, ``PALM_HALF_THICKNESS_HL``)
    A capsule along each segment of each digit, from a link's origin to the next link on the way to
    the fingertip, and on the distal segment to the nail point less one radius along the nail
    normal (so the capsule's surface reaches the nail).  Radii are fractions of the hand length,
    by the segment's place counted from the fingertip (distal, middle, proximal, metacarpal), so a
    design is padded like a human hand of its length.  The palm is a box spanning the digits'
    first driven joints in the palm plane.  By default hand geoms collide with objects only, not
    with each other (``contype=1 conaffinity=0``; objects ``contype=0 conaffinity=1``).
    ``self_collision=True`` (``--self-collision``): they also collide with each other
    (``contype=3 conaffinity=2``), so a finger cannot pass through another or through the palm,
    except for what MuJoCo leaves out by itself (a body and its parent) and the pairs of bodies
    whose geoms already touch at the open posture (every actuator at the value nearest the flat
    hand): those are listed as ``<contact><exclude>`` (``HandMJCF.excluded``), since geometry that
    overlaps at rest (neighbouring metacarpals, the human thumb under the palm plane) is padding,
    not an obstacle; hand-hand contacts are frictionless (``condim=1``; hand-object contacts take
    the object's ``condim=4``).  Measured on the human model (README): self-collision holds more
    (18-21 of 33 over seeds 0-9, against 16-17 without) and makes the count depend more on the
    seed (a spread of 3 against 1), so it is an option, not the default.
    Values (a 185.2 mm hand): finger radii 8.0 / 8.7 / 9.6 mm (distal / middle / proximal), thumb
    8.9 / 10.0 mm, metacarpals 13.9 mm, palm 29.6 mm thick.  ESTIMATED from typical finger
    breadths of adult hands (about 16-20 mm across the interphalangeal joints, tapering distally)
    and the palm thickness at the metacarpal heads (about 30 mm for men, handopt/human/SOURCES.md,
    marked there as unverified).  An imported URDF/MJCF file's own primitive collision shapes
    (box, cylinder, sphere, capsule; :mod:`handopt.physics.collision`) replace the capsules (and, on
    the palm link, the palm box) of each link that has them; a link with a mesh collision or none
    keeps the capsules (``HandMJCF.collision`` says which).  Shapes on links above the palm link
    are not used (the palm is fixed; only the palm link and the links below it are bodies).

Coupling and drives (``DRIVE_DEFAULTS``)
    Every drive (column of ``C``) acts on its *leader*, the first joint it moves; every other joint
    it moves follows by a joint equality ``q_k = (q0_k - r q0_l) + r q_l`` with ``r = C_ka / C_la``
    (MJCF ``<equality><joint polycoef>``).  A joint moved by more than one drive cannot be written
    so and is refused.  One ``<position>`` actuator per drive on its leader, its control in the
    leader's joint angle (rad): ``ctrl = C_la u + q0_l``.  Force limit: ``joint_torque`` (N m) times
    the sum of ``|r|`` over the joints the drive moves (by virtual work, each joint then gets
    ``joint_torque``); stiffness ``kp`` = force limit / squeeze angle (the full force is reached
    when the object holds the leader back by the squeeze angle of the grasp test).  Joint damping
    and armature (reflected drive inertia) keep the step of 2 ms stable.  A slide (prismatic) leader,
    as in a parallel gripper, gets the force ``joint_torque / (SLIDE_LEVER_HL x HL)`` and the squeeze
    as the arc the squeeze angle sweeps at that lever.
"""
from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np
from scipy.optimize import lsq_linear

from handopt.core.spec import DIGITS, HandSpec, SpecError
from handopt.hands.gallery import entry as gallery_entry
from handopt.hands.resolve import GALLERY_PREFIX, LoadedHand, resolve
from handopt.lazy import available, lazy
from handopt.physics.collision import file_collision

mujoco = lazy("mujoco", extra="physics")

HUMAN_HAND_LENGTH = 0.1852   # m, the human model's default (Garrett 1970, handopt.human.model)

# capsule radius / hand length by segment from the fingertip (ESTIMATED, see the module docstring)
CAPSULE_RADIUS_HL = {
    "thumb": (0.048, 0.054, 0.075),            # distal, proximal, metacarpal
    "finger": (0.043, 0.047, 0.052, 0.075),    # distal, middle, proximal, metacarpal
}
PALM_HALF_THICKNESS_HL = 0.08    # palm 29.6 mm thick for a 185.2 mm hand (SOURCES.md: about 30 mm, unverified)
PALM_MARGIN_HL = 0.03            # the palm box reaches this far beyond the digits' base joints (estimated)

FRICTION = (1.0, 0.005, 0.0001)  # sliding, torsional (m), rolling (m): skin on common objects (estimated:
#                                  skin friction coefficients of about 0.5-1.5 are typical; torsional
#                                  length about a fingertip contact patch's radius, 5 mm)
TIMESTEP = 0.002                 # s
PEAK_FACTOR = 1.0                # a drive's force limit: this many times its grip at the squeeze (estimated)
SLIDE_LEVER_HL = 0.4             # a slide drive acts like a joint torque at 0.4 x hand length (74 mm at 185 mm)


@dataclass(frozen=True)
class DriveSettings:
    """Drive parameters of a hand kind: ``joint_torque`` N m per driven joint, ``squeeze_deg`` the
    grasp test's squeeze beyond the reached posture (degrees of the leader joint), ``damping``
    N m s/rad per joint, ``armature`` kg m^2 per joint."""
    joint_torque: float
    squeeze_deg: float = 15.0
    damping: float = 0.05
    armature: float = 0.001

    def __post_init__(self):
        for k in ("joint_torque", "squeeze_deg", "damping", "armature"):
            v = getattr(self, k)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
                raise SpecError(f"drive settings: {k} must be a positive number, got {v!r}")

    @property
    def squeeze(self) -> float:
        return math.radians(self.squeeze_deg)

    def squeeze_for(self, slide: bool, hand_length: float) -> float:
        """The squeeze in the leader's units: radians, or for a slide (prismatic) leader metres, the arc
        the squeeze angle sweeps at ``SLIDE_LEVER_HL`` x hand length."""
        return self.squeeze * SLIDE_LEVER_HL * hand_length if slide else self.squeeze


# Per hand kind (ESTIMATED).  human: 0.6 N m per joint, about a fifth of the maximal finger flexion
# moments (a fingertip force of a few newtons at a ~8 cm lever: a comfortable, not maximal, grip);
# prosthesis (reference hands): 1.0 N m per driven joint, a grip force of about 70 N (the order of
# commercial myoelectric hands' specified grip) shared by thumb and four fingers at a ~7 cm lever;
# design and imported hands: the human value.
DRIVE_DEFAULTS = {
    "human": DriveSettings(0.6),
    "prosthesis": DriveSettings(1.0),
    "design": DriveSettings(0.6),
    "imported": DriveSettings(0.6),
}
KIND_OF_SOURCE = {"reference": "prosthesis", "yaml": "prosthesis", "spec": "design", "urdf": "imported"}


def hand_kind(source: str, name: str = "") -> str:
    """The drive-settings kind of a loaded hand (``LoadedHand.source``; the human model is ``human``)."""
    if name == "human":
        return "human"
    return KIND_OF_SOURCE.get(source, "imported")


def drive_settings(kind: str, joint_torque: float | None = None, squeeze_deg: float | None = None) -> DriveSettings:
    if kind not in DRIVE_DEFAULTS:
        raise SpecError(f"kind: {kind!r} not allowed; use one of {sorted(DRIVE_DEFAULTS)}")
    s = DRIVE_DEFAULTS[kind]
    if joint_torque is not None:
        s = replace(s, joint_torque=joint_torque)
    if squeeze_deg is not None:
        s = replace(s, squeeze_deg=squeeze_deg)
    return s


def require_mujoco():
    """The mujoco module, or one clear error saying how to install it."""
    if not available("mujoco"):
        raise SpecError("the MuJoCo model and the grasp test need the mujoco package: pip install 'handopt[physics]' "
                        "(or pip install mujoco)")
    return mujoco


def quat(R) -> list[float]:
    """A rotation matrix as MuJoCo's quaternion (w, x, y, z)."""
    require_mujoco()
    q = np.zeros(4)
    mujoco.mju_mat2Quat(q, np.ascontiguousarray(np.asarray(R, float).reshape(9)))
    return q.tolist()


def fmt(v) -> str:
    """Numbers as an MJCF attribute value (space-separated, 9 significant digits)."""
    return " ".join(f"{float(x):.9g}" for x in np.ravel(v))


def rot(axis, angle) -> np.ndarray:
    """The rotation matrix of ``angle`` (rad) about ``axis`` (Rodrigues)."""
    a = np.asarray(axis, float)
    a = a / np.linalg.norm(a)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + math.sin(angle) * K + (1 - math.cos(angle)) * K @ K


@dataclass
class HandMJCF:
    """The hand's MJCF tree and what the grasp test needs to drive it."""
    root: ET.Element
    name: str
    hand_length: float
    settings: DriveSettings
    joints: list[str]                 # driven joints, in the actuation's row order
    actuators: list[str]              # one per drive with a joint (columns of C in order)
    drive_columns: list[int]          # the column of C of each actuator
    leader_rows: list[int]            # the row (joint) each actuator acts on
    geoms: list[str]                  # the hand's collision geoms
    slide: list[bool] = field(default_factory=list)   # per actuator: its leader is a slide joint
    collision: str = "capsules"       # where the collision geometry came from (build_hand)
    excluded: list = field(default_factory=list)      # body pairs left out of self-collision (touching at rest)

    def xml(self) -> str:
        ET.indent(self.root)
        return ET.tostring(self.root, encoding="unicode")

    def joint_qadr(self, m) -> np.ndarray:
        """The driven joints' qpos addresses in the compiled model ``m``, in :attr:`joints` order."""
        return np.array([int(m.joint(jn).qposadr[0]) for jn in self.joints], int)

    def set_joints(self, m, d, q, qadr=None) -> None:
        """Set the driven joints' positions (``q``, in :attr:`joints` order) in MuJoCo data ``d`` of
        the compiled model ``m``; ``qadr``: :meth:`joint_qadr` of ``m``, for a caller that sets them
        often and looks the addresses up once."""
        a = self.joint_qadr(m) if qadr is None else qadr
        d.qpos[a] = np.asarray(q, float)[:len(a)]

    def ctrl(self, actuation, u) -> np.ndarray:
        """Leader joint angles (the actuators' controls) of actuator values ``u``."""
        u = np.asarray(u, float)
        C, q0 = actuation.coupling, actuation.offsets
        return np.array([C[r, c] * u[c] + q0[r] for r, c in zip(self.leader_rows, self.drive_columns)])


def build_hand(model, actuation, hand_length: float, kind: str = "imported", settings: DriveSettings | None = None,
               name: str | None = None, collision=None, self_collision: bool = False) -> HandMJCF:
    """The MJCF tree of a hand given as :class:`~handopt.core.chain.HandModel` + :class:`Actuation`.
    ``collision``: the file's own primitive shapes (:func:`handopt.physics.collision.file_collision`);
    a link that has them gets them in place of its capsules (the palm link: of the palm box);
    ``self_collision``: hand geoms collide with each other (module docstring)."""
    require_mujoco()
    settings = settings or DRIVE_DEFAULTS[kind]
    HL = float(hand_length)
    if not (math.isfinite(HL) and HL > 0):
        raise SpecError(f"hand_length: expected a positive length in metres, got {hand_length!r}")
    name = name or getattr(model, "name", "hand")
    arr = model._arrays
    chain = model.chain
    names = [chain.idx_to_frame[i] for i in range(arr.n_frames)]
    chain_joints = chain.get_joint_parameter_names()
    driven = {jn: k for k, jn in enumerate(model.joint_names)}
    qfix = model._q_fixed.detach().cpu().numpy()
    static = arr.static.detach().cpu().numpy()
    axes = arr.axes.detach().cpu().numpy()
    palm = int(model._palm_idx[0]) if hasattr(model._palm_idx, "__len__") else int(model._palm_idx)
    below = {palm}
    for f in range(arr.n_frames):
        if arr.parent[f] in below:
            below.add(f)
    joint_of = {}
    local = {}
    for f in below - {palm}:
        T = static[f].copy()
        jt, ji = arr.joint_type[f], arr.joint_index[f]
        jn = chain_joints[ji] if jt > 0 else None
        if jt > 0 and jn not in driven:   # a chain joint the hand does not drive: frozen at its value
            J = np.eye(4)
            if jt == 1:
                J[:3, :3] = rot(axes[ji], qfix[ji])
            else:
                J[:3, 3] = axes[ji] * qfix[ji]
            T = T @ J
        elif jt > 0:
            joint_of[f] = (jn, jt, axes[ji])
        local[f] = T

    # joint ranges: what the actuation reaches
    n_j = len(model.joint_names)
    if actuation.coupling.shape[0] != n_j:
        raise SpecError(f"actuation: {actuation.coupling.shape[0]} coupling rows for {n_j} driven joints")
    jlo, jhi = actuation.joint_bounds()

    # digit paths: palm -> tip frame; segment radii by rank from the fingertip
    tip_idx = [int(i) for i in model._tip_idx]
    tip_off = model.tip_offsets.detach().cpu().numpy()
    paths = []
    for t in tip_idx:
        p, f = [], t
        while f != palm and f >= 0:
            p.append(f)
            f = arr.parent[f]
        paths.append(p[::-1] if f == palm else [])
    shared = {f for f in below if sum(f in p for p in paths) > 1}
    capsules: dict[tuple[int, object], tuple[np.ndarray, np.ndarray, float]] = {}
    for d, (path, t) in enumerate(zip(paths, tip_idx)):
        segs = []
        for k, f in enumerate(path):
            if k + 1 < len(path):
                end, key = local[path[k + 1]][:3, 3], (f, path[k + 1])
            else:
                end, key = None, (f, "tip")
            segs.append((f, end, key))
        radii = CAPSULE_RADIUS_HL["thumb" if d == 0 else "finger"]
        rank = 0
        for f, end, key in reversed(segs):
            r = HL * radii[min(rank, len(radii) - 1)]
            if end is None:   # the distal segment: to the nail point, less one radius along the nail normal
                end = tip_off[d][:3, 3] - r * tip_off[d][:3, 2]
            if np.linalg.norm(end) < 1e-4 * HL:
                continue
            if f in shared:
                r = HL * radii[-1]
            capsules.setdefault(key, (np.zeros(3), end, r))
            rank += 1

    root = ET.Element("mujoco", model=name)
    ET.SubElement(root, "compiler", angle="radian", autolimits="true")
    ET.SubElement(root, "option", timestep=str(TIMESTEP), integrator="implicitfast", cone="elliptic",
                  impratio="10", gravity="0 0 0")
    default = ET.SubElement(root, "default")
    # condim 1 with self-collision: hand-hand contacts are frictionless (with friction, two light digits
    # pressed together by stiff drives made the human model's simulation unstable in 2 of 33 grasps);
    # a contact takes the larger condim of its two geoms, so hand-object contacts keep the objects' 4
    ET.SubElement(default, "geom", contype=str(HAND_CONTYPE if self_collision else 1),
                  conaffinity=str(HAND_CONAFFINITY if self_collision else 0), condim="1" if self_collision else "4",
                  friction=fmt(FRICTION),
                  density="1000", rgba="0.85 0.7 0.6 1")
    ET.SubElement(default, "joint", damping=f"{settings.damping:.9g}", armature=f"{settings.armature:.9g}")
    world = ET.SubElement(root, "worldbody")
    Tpalm = np.linalg.inv(model.palm_offset.detach().cpu().numpy())
    bodies = {palm: ET.SubElement(world, "body", name=names[palm], pos=fmt(Tpalm[:3, 3]),
                                  quat=fmt(quat(Tpalm[:3, :3])))}
    geoms: list[str] = []
    own = {f: collision.shapes[names[f]] for f in below if collision is not None and names[f] in collision.shapes}

    # the palm box: the digits' first driven joints in the canonical palm frame
    base_pts = []
    world_T = {palm: Tpalm}
    for f in sorted(below - {palm}):
        world_T[f] = world_T[arr.parent[f]] @ local[f]
    for path in paths:
        first = next((f for f in path if f in joint_of), None)
        if first is not None:
            base_pts.append(world_T[first][:3, 3])
    if base_pts and palm not in own:
        P = np.array(base_pts)
        m = PALM_MARGIN_HL * HL
        lo_xy = P[:, :2].min(0) - m
        hi_xy = P[:, :2].max(0) + np.array([0.0, m])
        lo_xy[0] = min(lo_xy[0], hi_xy[0] - 2 * m)
        half = np.array([*(hi_xy - lo_xy) / 2, PALM_HALF_THICKNESS_HL * HL])
        centre = np.array([*(hi_xy + lo_xy) / 2, P[:, 2].mean()])
        Tb = model.palm_offset.detach().cpu().numpy() @ np.block([[np.eye(3), centre[:, None]], [np.zeros((1, 3)), 1]])
        ET.SubElement(bodies[palm], "geom", name="palm_box", type="box", size=fmt(half), pos=fmt(Tb[:3, 3]),
                      quat=fmt(quat(Tb[:3, :3])))
        geoms.append("palm_box")

    for f in sorted(below - {palm}):
        T = local[f]
        b = ET.SubElement(bodies[arr.parent[f]], "body", name=names[f], pos=fmt(T[:3, 3]), quat=fmt(quat(T[:3, :3])))
        bodies[f] = b
        if f in joint_of:
            jn, jt, ax = joint_of[f]
            k = driven[jn]
            lo, hi = float(jlo[k]), float(jhi[k])
            if hi - lo < 1e-6:   # a drive that cannot move: a joint held at one angle
                lo, hi = lo - 1e-6, hi + 1e-6
            ET.SubElement(b, "joint", name=jn, type="hinge" if jt == 1 else "slide", axis=fmt(ax),
                          range=f"{lo:.9g} {hi:.9g}")
        mass = 2.0 * HL ** 3   # 12.7 g for a 185 mm hand: about a finger segment (estimated)
        ET.SubElement(b, "inertial", pos="0 0 0", mass=f"{mass:.9g}", diaginertia=fmt([mass * (0.1 * HL) ** 2] * 3))
    for d, t in enumerate(tip_idx):
        if t in bodies:
            ET.SubElement(bodies[t], "site", name=f"{DIGITS[d]}_tip", pos=fmt(tip_off[d][:3, 3]),
                          quat=fmt(quat(tip_off[d][:3, :3])), size=f"{0.01 * HL:.9g}")
    for f, shapes in own.items():
        for k, sh in enumerate(shapes):
            gname = f"{names[f]}_col{k}"
            ET.SubElement(bodies[f], "geom", name=gname, type=sh.type, size=fmt(sh.size), pos=fmt(sh.pos),
                          quat=fmt(sh.quat))
            geoms.append(gname)
    for (f, _), (a, e, r) in capsules.items():
        if f in own:
            continue
        gname = f"{names[f]}_cap{sum(g.startswith(names[f] + '_cap') for g in geoms)}"
        ET.SubElement(bodies[f], "geom", name=gname, type="capsule", size=f"{r:.9g}", fromto=fmt([*a, *e]))
        geoms.append(gname)

    # coupling: leaders, followers, actuators
    C, q0 = actuation.coupling, actuation.offsets
    nz = np.abs(C) > 1e-12
    multi = [model.joint_names[j] for j in range(n_j) if nz[j].sum() > 1]
    if multi:
        raise SpecError(f"actuation: joints {multi[:5]} are moved by several drives; the MJCF export writes each "
                        "joint as following one drive (joint equalities)")
    jtype = {jn: jt for jn, jt, _ in joint_of.values()}
    eq = ET.SubElement(root, "equality")
    act = ET.SubElement(root, "actuator")
    actuators, cols, leaders, slides = [], [], [], []
    anames = list(getattr(actuation, "names", ()) or [f"a{k}" for k in range(C.shape[1])])
    for c in range(C.shape[1]):
        rows = [j for j in range(n_j) if nz[j, c]]
        if not rows:
            continue
        lead = rows[0]
        r_sum = 0.0
        for k in rows:
            r = C[k, c] / C[lead, c]
            r_sum += abs(r)
            if k != lead:
                ET.SubElement(eq, "joint", name=f"couple_{model.joint_names[k]}", joint1=model.joint_names[k],
                              joint2=model.joint_names[lead],
                              polycoef=fmt([q0[k] - r * q0[lead], r, 0, 0, 0]))
        slide = jtype.get(model.joint_names[lead]) == 2
        force = settings.joint_torque * r_sum / (SLIDE_LEVER_HL * HL if slide else 1.0)
        lo, hi = sorted((C[lead, c] * actuation.ranges[c, 0] + q0[lead],
                         C[lead, c] * actuation.ranges[c, 1] + q0[lead]))
        sq = settings.squeeze_for(slide, HL)
        peak = PEAK_FACTOR * force
        ET.SubElement(act, "position", name=anames[c], joint=model.joint_names[lead], kp=f"{force / sq:.9g}",
                      ctrlrange=f"{lo - sq:.9g} {hi + sq:.9g}", forcerange=f"{-peak:.9g} {peak:.9g}")
        actuators.append(anames[c])
        slides.append(slide)
        cols.append(c)
        leaders.append(lead)
    if not len(eq):
        root.remove(eq)
    if not len(act):
        root.remove(act)
    if own:
        n_caps = len({f for f, _ in capsules} - set(own))
        note = f"the file's own on {len(own)} links, capsules on {n_caps}"
        meshed = [m for m in collision.mesh if m in {names[f] for f in below}]
        if meshed:
            note += f" (mesh collision on {len(meshed)} links, capsules there: {', '.join(meshed[:4])})"
    elif collision is not None and collision.mesh:
        note = f"capsules (the file's collision geometry is a mesh on {len(collision.mesh)} links)"
    else:
        note = "capsules"
    hm = HandMJCF(root, name, HL, settings, list(model.joint_names), actuators, cols, leaders, geoms, slides, note)
    if self_collision:
        hm.excluded = _exclude_touching_at_rest(hm, actuation)
        note += (f"; digits collide with each other ({len(hm.excluded)} body pairs touching at the open posture "
                 "excluded)")
    hm.collision = note
    return hm


HAND_CONTYPE, HAND_CONAFFINITY = 3, 2   # hand geoms: bit 1 meets objects (conaffinity 1), bit 2 other hand geoms


def open_actuators(actuation) -> np.ndarray:
    """Actuator values whose joint angles come nearest to the flat hand (q = 0), inside the ranges."""
    lo, hi = actuation.ranges[:, 0], actuation.ranges[:, 1]
    free = hi - lo > 1e-12
    u = lo.copy()
    if free.any():
        C = actuation.coupling[:, free]
        rhs = -(actuation.offsets + actuation.coupling[:, ~free] @ lo[~free])
        u[free] = lsq_linear(C, rhs, bounds=(lo[free], hi[free])).x if C.size else lo[free]
    return u


def _exclude_touching_at_rest(hm: HandMJCF, actuation) -> list[tuple[str, str]]:
    """Add ``<contact><exclude>`` for every pair of hand bodies whose geoms touch at the open
    posture (:func:`open_actuators`); returns the pairs (body names)."""
    require_mujoco()
    m = mujoco.MjModel.from_xml_string(hm.xml())
    d = mujoco.MjData(m)
    hm.set_joints(m, d, actuation.coupling @ open_actuators(actuation) + actuation.offsets)
    mujoco.mj_forward(m, d)
    pairs = set()
    for c in d.contact[:d.ncon]:
        if c.dist < 0:
            a, b = (m.body(int(m.geom_bodyid[g])).name for g in (c.geom1, c.geom2))
            if a != b:
                pairs.add(tuple(sorted((a, b))))
    if pairs:
        contact = hm.root.find("contact")
        if contact is None:
            contact = ET.SubElement(hm.root, "contact")
        for a, b in sorted(pairs):
            ET.SubElement(contact, "exclude", body1=a, body2=b)
    return sorted(pairs)


def is_mirrored(h) -> bool:
    """Whether a loaded hand (:class:`handopt.hands.resolve.LoadedHand`) is scored as its mirror image (a left
    hand as its right twin): a rigid-body simulation cannot reflect a hand, and the grasp objects,
    posed in the (right) palm frame, would sit on the wrong side of it."""
    return "(mirrored" in str(((h.frames or {}).get("palm") or {}).get("mode", ""))


def mirrored_refusal(hand) -> str:
    """Why the grasp test refuses a mirrored hand, and what to do instead."""
    return (f"hand {hand}: a left hand is scored mirrored, but the grasp test needs a right hand; test its right "
            "twin (or pass --no-mirror / mirror=False to simulate the file as it is, with the objects of a right "
            "hand)")


def physics_hand(hand, tips=None, palm=None, actuation=None, hand_length=None,
                 **frame_options) -> tuple[LoadedHand, str]:
    """(LoadedHand, drive-settings kind) of any hand :func:`handopt.hands.resolve.resolve` reads; a hand
    scored as its mirror image is refused (:func:`mirrored_refusal`)."""
    h = resolve(hand, tips, palm, actuation, hand_length, **frame_options)
    if is_mirrored(h):
        raise SpecError(mirrored_refusal(hand))
    nm = hand.name if isinstance(hand, HandSpec) else str(hand)
    return h, hand_kind(h.source, nm)


def own_collision(hand, h):
    """The primitive collision shapes of an imported URDF/MJCF file (``h``: its LoadedHand), else None."""
    if h.source not in ("urdf", "mjcf") or not isinstance(hand, (str, Path)):
        return None
    if isinstance(hand, str) and hand.startswith(GALLERY_PREFIX):   # a gallery hand: its file
        hand = gallery_entry(hand[len(GALLERY_PREFIX):])["file"]
    return file_collision(hand)


def hand_mjcf(hand, *, tips=None, palm=None, actuation=None, hand_length=None, joint_torque=None,
              squeeze_deg=None, self_collision: bool = False, **frame_options) -> HandMJCF:
    """The MJCF model of any hand (a reference name, a hand file, a URDF/MJCF with ``tips``, a
    HandSpec); ``joint_torque`` (N m) and ``squeeze_deg`` override the hand kind's defaults;
    ``self_collision``: :func:`build_hand`'s."""
    h, kind = physics_hand(hand, tips, palm, actuation, hand_length, **frame_options)
    return build_hand(h.model, h.actuation, h.hand_length, kind, drive_settings(kind, joint_torque, squeeze_deg),
                      collision=own_collision(hand, h), self_collision=self_collision)

