"""Grasp synthesis: each hand finds its own grasp of a real object.

A *candidate* is a target pre-shape ``u*`` of the hand's own drives and an object pose in the palm
frame (equivalently, a palm pose around the object), both drawn from the trial's seed:

1. ``u*`` uniform in the actuator box.  The grasp type's opposition points at ``u*`` place the
   object (:meth:`Scene.place`): pad opposition between the thumb's pad and the mean pad of the VF2
   fingers (the pad: two distal capsule radii below the nail point, on the nail normal), side
   opposition between VF1's pad and the nearest side of VF2's distal segment, each centred between
   the two; palm opposition against the palm's palmar face (the palm box), shifted over the palm by
   a seeded offset (along the palm as far as the VF2 pads reach at ``u*``, where that is beyond the
   palm box: the object between a jaw hand's digits, not only on its palm).  The object's size
   across the grasp lies along the opposition axis; its roll about that axis is seeded (palm
   opposition: a long object's axis across the palm, +-20 deg normal; pad and side: uniform).
   Its contacts with the hand are stiff (``OBJECT_SOLREF``, ``OBJECT_SOLIMP``: in the closed grasp
   a squeezing digit stays within about half a millimetre of the surface, where MuJoCo's default
   softness let it sit several millimetres inside).
2. **Standoff and start without penetration.**  The object moves away from the palm (the
   approach axis, palm -z) until the open hand (:func:`handopt.physics.model.open_actuators`) is
   clear of it (:meth:`Scene.start`); the hand then starts on the straight line from the open
   posture to ``u*``, at the point nearest ``u*`` whose hand geoms all lie at least
   ``START_CLEARANCE`` from the object (checked at ``START_STEPS`` points).  A candidate with no
   clear standoff is rejected: no part ever passes through the object.
3. **Closing (the strategy, and why).**  Eigengrasp-like: every drive moves along the same line in
   actuator space, continued to ``CLOSE_T`` times the displacement from open to ``u*`` (clipped
   to the ranges), and each drive stops on its own when a part it moves comes within
   ``CONTACT_MARGIN`` of the object (GraspIt!'s auto-grasp rule, Miller & Allen 2004).  A line in
   the hand's own actuator space needs no model of which drive flexes what, works the same for one
   drive (SensorHand) and 23 (the human model), and lets a pre-shape drive (a thumb rotation) keep
   its seeded value instead of being driven to a limit; a contact-distance energy through the
   chain would need per-hand tuning of its weights, which this test must not have.  Once the
   object is pinched, both sides are brought to touch (:meth:`Scene._touch`): the stopped drives
   close on in fine steps while their parts are clear, and the object is centred between the two
   sides, as a closing hand centres a free object; without it a rigidly coupled hand (one drive
   for thumb and fingers) ends touching on one side only, the other a margin away.
4. **Ranking.**  The contacts of the kinematically closed hand give the Ferrari-Canny epsilon
   (:func:`handopt.physics.quality.epsilon`, friction ``MU``); a candidate whose contacts do not
   show the grasp type's opposition (:func:`opposition_ok`) ranks below every one that does.  The
   best ``simulate_best`` are closed in the dynamic simulation (:mod:`handopt.physics.grasp`).
"""
from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field

import numpy as np

from handopt.core.spec import DIGITS
from handopt.lazy import lazy
from handopt.physics.model import CAPSULE_RADIUS_HL, FRICTION, HandMJCF, fmt, open_actuators, quat, rot
from handopt.physics.objects import GraspObject, GraspType
from handopt.physics.quality import epsilon

mujoco = lazy("mujoco", extra="physics")

START_CLEARANCE = 0.0005   # m: every hand geom at least this far from the object at the start
START_STEPS = 8            # points on the line open -> u* tried for the start (from u* back to open)
STANDOFF_STEP_HL = 0.02    # the standoff search's step (3.7 mm at 185 mm) ...
STANDOFF_STEPS = 12        # ... and its most steps (0.24 x hand length)
CONTACT_MARGIN = 0.0015    # m: a drive stops when a part it moves comes this near the object
CLOSE_T = 2.0              # closing: the line open -> u* continued to this multiple (clipped to the ranges)
TOUCH = 0.0002             # m: the closing ends with both sides of the grasp this near the object ...
TOUCH_SPLIT = 8            # ... closing on in steps of this fraction of a closing step ...
TOUCH_STEPS = 80           # ... at most this many
CLOSE_STEPS = 40           # kinematic closing steps from the start to CLOSE_T
MAX_PUSH_HL = 0.25         # the kinematic closing pushes a one-sided touched object at most this x hand length
MU = FRICTION[0]           # friction coefficient of the quality's cones: the simulation's
DISTAL_HL = 0.12           # a contact within this x hand length of a digit's nail point is a fingertip contact
SIDE_COS = 0.5             # a side contact's normal within 60 deg of the palm's radial-ulnar axis (y)
PALM_ROLL_SD_DEG = 20.0    # palm opposition: a long object's axis across the palm, this spread
PALM_SHIFT = (-0.6, 0.6)   # palm opposition: offset across the palm (y), fractions of the palm box half width;
PALM_REACH_HL = 0.1        # along it (x): from half the palm box behind its centre to this x hand length beyond its end
                           # (or to the VF2 pads at the pre-shape, where further)
OBJECT_CONDIM = 4          # object contacts: sliding and torsional friction
# Hand-object contacts' softness (MuJoCo solref: time constant s, damping ratio; solimp: impedance
# d0, dwidth, width m), the object geom's by its priority; hand-hand contacts keep MuJoCo's
# defaults.  With the defaults (0.02 s; 0.9, 0.95, 0.001) the squeezing drives sat deep in the
# released object of the closed grasp, the state the hold test starts from (deepest penetration,
# median over the simulated candidates of seed 0: Michelangelo medium wrap 7.6 mm, human model
# lateral 8.9 mm); with these 0.24 and 0.56 mm (measured).  0.004 s is twice the 2 ms step, the
# stiffest time constant MuJoCo's documentation advises (at least two time steps); an impedance
# near 1 makes the contact nearly hard.  (While the object is held in place during the closing, a
# fingertip still goes 2-4 mm into a thin key: the hold resets the object, which the contact
# cannot push back.)
OBJECT_SOLREF = (0.004, 1.0)
OBJECT_SOLIMP = (0.95, 0.99, 0.001)


def _unit(v):
    n = np.linalg.norm(v)
    return v / n if n > 1e-12 else v


def _perp(v, n):
    w = v - (v @ n) * n
    if np.linalg.norm(w) < 1e-6:
        w = np.cross(n, [1.0, 0.0, 0.0]) if abs(n[0]) < 0.9 else np.cross(n, [0.0, 1.0, 0.0])
    return _unit(w)


def support(obj: GraspObject, R, d) -> float:
    """How far the object reaches from its centre along unit ``d`` (palm frame), posed by ``R``."""
    d = R.T @ np.asarray(d, float)
    if obj.shape == "sphere":
        return obj.size[0]
    if obj.shape in ("cylinder", "disc"):
        r, h = obj.size
        return r * math.sqrt(max(0.0, 1 - d[2] ** 2)) + h * abs(d[2])
    return float(np.abs(d) @ np.asarray(obj.size))


def object_axes(obj: GraspObject, n, b) -> np.ndarray:
    """Object rotation (columns: its axes in the palm frame) with its size across the grasp along
    ``n`` and its long axis (cylinder, box: length; disc: its axis) along ``b`` (orthogonal to n)."""
    n, b = _unit(n), _perp(b, _unit(n))
    return np.column_stack([n, np.cross(b, n), b])


@dataclass
class Contact:
    geom: int
    part: str          # "palm", or "<digit> tip" / "<digit> proximal"
    digit: int         # 0 thumb .. 4 little, -1 palm
    pos: np.ndarray
    normal: np.ndarray  # the direction the hand pushes the object
    dist: float


@dataclass
class Candidate:
    u_target: np.ndarray
    pos: np.ndarray
    R: np.ndarray
    u_start: np.ndarray = None
    u_closed: np.ndarray = None
    touched: np.ndarray = None     # per drive: stopped by a contact (squeezed in physics)
    quality: float = 0.0
    type_ok: bool = False
    contacts: list = field(default_factory=list)

    @property
    def key(self):
        return (self.type_ok, self.quality, len({c.part for c in self.contacts}))


class Scene:
    """The hand's MJCF model with one free object (``obj``) in it, compiled, with what synthesis
    and the hold test need: the object's joint, the hand geoms' parts, the bodies each drive moves."""

    def __init__(self, hm: HandMJCF, actuation, obj: GraspObject, timestep: float | None = None):
        self.hm, self.act, self.obj = hm, actuation, obj
        root = ET.fromstring(ET.tostring(hm.root))
        world = root.find("worldbody")
        b = ET.SubElement(world, "body", name="object", pos="0 0 -1")
        ET.SubElement(b, "freejoint", name="object_free")
        ET.SubElement(b, "geom", name="object_geom", type={"disc": "cylinder"}.get(obj.shape, obj.shape),
                      size=fmt(obj.size), mass=f"{obj.mass:.9g}", contype="0", conaffinity="1",
                      condim=str(OBJECT_CONDIM), friction=fmt(FRICTION), priority="1",
                      solref=fmt(OBJECT_SOLREF), solimp=fmt(OBJECT_SOLIMP), rgba="0.3 0.5 0.8 1")
        self.m = mujoco.MjModel.from_xml_string(ET.tostring(root, encoding="unicode"))
        if timestep is not None:
            self.m.opt.timestep = float(timestep)
        self.d = mujoco.MjData(self.m)
        m = self.m
        self.body = m.body("object").id
        self.geom = m.geom("object_geom").id
        self.qadr = int(m.joint("object_free").qposadr[0])
        self._joint_qadr = hm.joint_qadr(m)   # looked up once: set_hand runs tens of thousands of times
        self.vadr = int(m.joint("object_free").dofadr[0])
        self.hand_geoms = {m.geom(g).id for g in hm.geoms}
        self._hand_ids = np.array(sorted(self.hand_geoms), int)
        self.HL = hm.hand_length
        self.u_open = open_actuators(actuation)
        lo, hi = actuation.ranges[:, 0], actuation.ranges[:, 1]
        self.lo, self.hi = lo, hi
        # digits: tip sites, their bodies and the bodies on the way to the palm
        self.tip_site = [m.site(f"{dg}_tip").id for dg in DIGITS]
        on = {}
        for k, s in enumerate(self.tip_site):
            bb = int(m.site_bodyid[s])
            while bb > 0 and m.body_parentid[bb] > 0:
                on.setdefault(bb, set()).add(k)
                bb = int(m.body_parentid[bb])
        self.digit_of_body = {bb: next(iter(ds)) for bb, ds in on.items() if len(ds) == 1}
        # the bodies (and geoms) each actuator's drive moves: its joints' bodies and all below them
        C = actuation.coupling
        self.drive_geoms = []
        for c in hm.drive_columns:
            moved = {int(m.joint(hm.joints[r]).bodyid[0]) for r in range(C.shape[0]) if abs(C[r, c]) > 1e-12}
            grow = True
            while grow:
                grow = False
                for bb in range(m.nbody):
                    if bb not in moved and int(m.body_parentid[bb]) in moved:
                        moved.add(bb)
                        grow = True
            self.drive_geoms.append({g for g in self.hand_geoms if int(m.geom_bodyid[g]) in moved})
        r = CAPSULE_RADIUS_HL
        self.pad_depth = [2 * self.HL * (r["thumb"][0] if k == 0 else r["finger"][0]) for k in range(5)]

    # -- posing ---------------------------------------------------------------------------------
    def set_hand(self, u) -> None:
        self.hm.set_joints(self.m, self.d, self.act.coupling @ np.asarray(u, float) + self.act.offsets,
                           self._joint_qadr)

    def set_object(self, pos, R) -> None:
        self.d.qpos[self.qadr:self.qadr + 3] = pos
        self.d.qpos[self.qadr + 3:self.qadr + 7] = quat(R)
        self.d.qvel[self.vadr:self.vadr + 6] = 0.0

    def object_pose(self):
        return self.d.qpos[self.qadr:self.qadr + 3].copy(), self.d.qpos[self.qadr + 3:self.qadr + 7].copy()

    def forward(self, margin: float = 0.0) -> None:
        """Kinematics and the hand-object contacts only (hand-hand pairs left out: the kinematic
        steps ignore self-collision, the dynamic closing has it), within ``margin`` of touching."""
        m = self.m
        saved = m.geom_conaffinity[self._hand_ids].copy()
        m.geom_conaffinity[self._hand_ids] = 0
        m.geom_margin[self.geom] = margin
        mujoco.mj_kinematics(m, self.d)
        mujoco.mj_collision(m, self.d)
        m.geom_margin[self.geom] = 0.0
        m.geom_conaffinity[self._hand_ids] = saved

    # -- contacts -------------------------------------------------------------------------------
    def part(self, geom: int, pos) -> tuple[str, int]:
        bb = int(self.m.geom_bodyid[geom])
        k = self.digit_of_body.get(bb)
        if k is None:
            return "palm", -1
        tip = self.d.site_xpos[self.tip_site[k]]
        return (f"{DIGITS[k]} {'tip' if np.linalg.norm(pos - tip) <= DISTAL_HL * self.HL else 'proximal'}", k)

    def contacts(self, within: float = 0.0) -> list[Contact]:
        """Hand-object contacts of the current state (after :meth:`forward` or a step) nearer than
        ``within``."""
        d = self.d
        if d.ncon == 0:
            return []
        con = d.contact
        G = np.asarray(con.geom)[:d.ncon]
        dist = np.asarray(con.dist)[:d.ncon]
        mine = ((G[:, 0] == self.geom) | (G[:, 1] == self.geom)) & (dist < within)
        out = []
        for i in np.flatnonzero(mine):
            g1, g2 = int(G[i, 0]), int(G[i, 1])
            other = g2 if g1 == self.geom else g1
            if other not in self.hand_geoms:
                continue
            n = np.array(con.frame[i][:3]) * (1.0 if g2 == self.geom else -1.0)
            p = np.array(con.pos[i])
            part, k = self.part(other, p)
            out.append(Contact(other, part, k, p, n, float(dist[i])))
        return out

    def penetration(self) -> float:
        """The deepest hand-object penetration of the current state (m, >= 0)."""
        return max([0.0] + [-c.dist for c in self.contacts(0.0)])

    # -- candidates -----------------------------------------------------------------------------
    def _pad(self, k: int) -> np.ndarray:
        s = self.tip_site[k]
        return self.d.site_xpos[s] - self.pad_depth[k] * self.d.site_xmat[s].reshape(3, 3)[:, 2]

    def _side(self, k: int, toward) -> np.ndarray:
        """The point of digit ``k``'s distal segment axis nearest ``toward``, moved one capsule radius
        toward it (the segment's surface on that side)."""
        s = self.tip_site[k]
        a = self.d.xpos[int(self.m.site_bodyid[s])]
        b = self.d.site_xpos[s] - 0.5 * self.pad_depth[k] * self.d.site_xmat[s].reshape(3, 3)[:, 2]
        ab = b - a
        t = float(np.clip((toward - a) @ ab / max(ab @ ab, 1e-12), 0.0, 1.0))
        p = a + t * ab
        return p + 0.5 * self.pad_depth[k] * _unit(toward - p)

    def _palm_face(self):
        """The palm's palmar face: its centre and its half sizes along x and y (the palm box)."""
        m, d = self.m, self.d
        try:
            g = m.geom("palm_box").id
        except KeyError:
            return np.array([0.0, 0.0, -0.01 * self.HL]), np.array([0.1, 0.1]) * self.HL
        X = d.geom_xmat[g].reshape(3, 3)
        k = int(np.argmax(np.abs(X[2])))
        face = d.geom_xpos[g] - m.geom_size[g][k] * X[:, k] * np.sign(X[2, k])
        half = np.array([np.abs(X[0]) @ m.geom_size[g], np.abs(X[1]) @ m.geom_size[g]])
        return face, half

    def place(self, gt: GraspType, u, rng):
        """The object pose (centre, R) of grasp type ``gt`` at pre-shape ``u`` (module docstring, step 1)."""
        self.set_hand(u)
        mujoco.mj_kinematics(self.m, self.d)
        obj = self.obj
        if gt.opposition == "palm":
            face, half = self._palm_face()
            n = np.array([0.0, 0.0, -1.0])
            if obj.shape == "disc":   # its flat face on the palm
                R = object_axes(obj, [1.0, 0.0, 0.0], rot(n, rng.normal(0, 0.3)) @ n)
            else:
                b = rot(n, math.radians(rng.normal(0.0, PALM_ROLL_SD_DEG))) @ np.array([0.0, 1.0, 0.0])
                R = object_axes(obj, n, b)
            # along the palm: from half the palm box behind its centre to its end plus PALM_REACH_HL, or
            # as far as the VF2 fingers' pads reach at the pre-shape where that is further (a hand
            # whose digits hold an object out beyond a short palm, between jaws)
            vf2 = [k for k in gt.vf2] or [1]
            reach = max(half[0] + PALM_REACH_HL * self.HL, float(np.mean([self._pad(k)[0] for k in vf2])) - face[0])
            shift = np.array([rng.uniform(-0.5 * half[0], reach), rng.uniform(*PALM_SHIFT) * half[1], 0.0])
            c = face + shift + (support(obj, R, n) + START_CLEARANCE + 1e-4) * n
            return c, R
        vf1 = gt.vf1 or (0,)
        vf2 = [k for k in gt.vf2 if k not in vf1] or [1]
        if gt.opposition == "pad":
            A = np.mean([self._pad(k) for k in vf1], 0)
            B = np.mean([self._pad(k) for k in vf2], 0)
        else:   # side: VF1's pad against the side of VF2's distal segment
            A = np.mean([self._pad(k) for k in vf1], 0)
            B = self._side(vf2[0], A)
        n = _unit(B - A) if np.linalg.norm(B - A) > 1e-6 else np.array([0.0, -1.0, 0.0])
        b = rot(n, rng.uniform(0, 2 * math.pi)) @ _perp(np.array([0.0, 0.0, 1.0]), n)
        return (A + B) / 2, object_axes(obj, n, b)

    def _touching(self, within: float) -> set:
        return {c.geom for c in self.contacts(within)}

    def start(self, cand: Candidate) -> bool:
        """Step 2: the standoff and the start.  The object moves away from the palm (along -z) in
        steps of ``STANDOFF_STEP_HL`` x hand length until the open hand is clear of it (at most
        ``STANDOFF_STEPS``; else the candidate is rejected), then the hand starts at the point of the
        line open -> u* nearest u* that is still clear."""
        away = np.array([0.0, 0.0, -1.0])
        for s in range(STANDOFF_STEPS + 1):
            pos = cand.pos + s * STANDOFF_STEP_HL * self.HL * away
            self.set_object(pos, cand.R)
            self.set_hand(self.u_open)
            self.forward(START_CLEARANCE)
            if self.contacts(START_CLEARANCE):
                continue
            cand.pos = pos
            for t in np.linspace(1.0, 0.0, START_STEPS + 1):
                u = self.u_open + t * (cand.u_target - self.u_open)
                self.set_hand(u)
                self.forward(START_CLEARANCE)
                if not self.contacts(START_CLEARANCE):
                    cand.u_start = u
                    return True
        return False

    def close_target(self, cand: Candidate) -> np.ndarray:
        return np.clip(self.u_open + CLOSE_T * (cand.u_target - self.u_open), self.lo, self.hi)

    def close_kinematic(self, cand: Candidate, gt: GraspType) -> None:
        """Step 3, kinematically: each drive moves toward :meth:`close_target` and stops when a part
        it moves comes within ``CONTACT_MARGIN`` of the object and the object is pinched (a VF1
        contact pushing against a VF2 contact, :func:`opposed`).  While it is not, the object is
        pushed along the contacts' mean normal (a quasi-static push, at most ``MAX_PUSH_HL`` x hand
        length), as a closing hand centres a free object; in palm opposition never away from the
        palm (the palm follows the object, as the arm keeps it against the palm).  The start is
        then checked again at the pushed pose (moved back along the line toward open where needed;
        none clear: the candidate is dropped)."""
        u = cand.u_start.copy()
        goal = self.close_target(cand)
        step = (goal - u) / CLOSE_STEPS
        cols = self.hm.drive_columns
        active = np.zeros(len(u), bool)
        active[cols] = np.abs(step[cols]) > 1e-12
        pos = cand.pos.copy()
        pushed = 0.0
        cs = []
        h = step.copy()
        lo_g, hi_g = np.minimum(u, goal), np.maximum(u, goal)
        for _ in range(CLOSE_STEPS * 3):
            if not active.any():
                break
            prev = u
            u = np.clip(u + np.where(active, h, 0.0), lo_g, hi_g)
            self.set_hand(u)
            for _push in range(4):
                self.set_object(pos, cand.R)
                self.forward(CONTACT_MARGIN)
                cs = self.contacts(CONTACT_MARGIN)
                if not cs or opposed(cs, gt) or pushed >= MAX_PUSH_HL * self.HL:
                    break
                nbar = np.sum([c.normal for c in cs], 0)
                if gt.opposition == "palm" and nbar[2] < 0:   # the palm follows the object: never pushed off it
                    nbar[2] = 0.0
                nbar = _unit(nbar)
                if np.linalg.norm(nbar) < 1e-9:
                    break
                delta = CONTACT_MARGIN - min(c.dist for c in cs) + 1e-4
                pos = pos + delta * nbar
                pushed += delta
            deep = {c.geom for c in cs if c.dist < -TOUCH}
            if deep:   # a part went into the object: that drive's step back, and a quarter of it from there
                for a, c in enumerate(cols):
                    if active[c] and deep & self.drive_geoms[a]:
                        u[c], h[c] = prev[c], h[c] / 4
                        active[c] = abs(h[c]) >= abs(step[c]) / TOUCH_SPLIT ** 2
                continue
            touch = {c.geom for c in cs} if cs and opposed(cs, gt) else set()
            for a, c in enumerate(cols):
                if active[c] and (touch & self.drive_geoms[a] or abs(u[c] - goal[c]) < 1e-12):
                    active[c] = False
        self.set_hand(u)
        self.set_object(pos, cand.R)
        self.forward(CONTACT_MARGIN)
        cs = self.contacts(CONTACT_MARGIN)
        stopped = ~active & (np.abs(step) > 1e-12) & (np.abs(u - goal) > 1e-9)
        if cs and opposed(cs, gt):
            before = pos
            u, pos = self._touch(cand, gt, u, pos, step, goal, stopped)
            pushed += float(np.linalg.norm(pos - before))
        cand.u_closed = u
        cand.touched = stopped
        if pushed > 0:   # the start, again, at the pushed pose
            cand.pos = pos
            self.set_object(pos, cand.R)
            ok = False
            for t in np.linspace(1.0, 0.0, START_STEPS + 1):
                us = self.u_open + t * (cand.u_start - self.u_open)
                self.set_hand(us)
                self.forward(START_CLEARANCE)
                if not self.contacts(START_CLEARANCE):
                    cand.u_start, ok = us, True
                    break
            if not ok:
                cand.u_start = None
                cand.contacts, cand.quality = [], 0.0
                return
        self.set_object(cand.pos, cand.R)
        self.set_hand(u)
        self.forward(CONTACT_MARGIN)
        # ranked only where the contacts show the type's opposition: the others are never simulated
        self.rank(cand, gt, self.contacts(CONTACT_MARGIN), only_shown=True)

    def _touch(self, cand: Candidate, gt: GraspType, u, pos, step, goal, stopped):
        """Both sides of the grasp brought to touch (module docstring, step 3): the drives a contact
        stopped close on in steps of ``1 / TOUCH_SPLIT`` of a closing step, each while its own parts
        are more than ``TOUCH`` from the object, and the object is centred between the two sides
        (moved along the opposition by half the difference of their gaps), as a closing hand
        centres a free object, until both sides are within ``TOUCH``; a step that would push a part
        more than ``TOUCH`` into the object is not taken."""
        cols = self.hm.drive_columns
        a_set = set(gt.vf1) | ({-1, 0} if gt.opposition == "palm" else set())
        b_set = set(gt.vf2) - a_set
        fine = step / TOUCH_SPLIT
        for _ in range(TOUCH_STEPS):
            self.set_object(pos, cand.R)
            self.set_hand(u)
            self.forward(CONTACT_MARGIN)
            cs = self.contacts(CONTACT_MARGIN)
            A = [c for c in cs if c.digit in a_set]
            B = [c for c in cs if c.digit in b_set]
            if not A or not B:
                break
            dA, dB = min(c.dist for c in A), min(c.dist for c in B)
            if max(dA, dB) <= TOUCH:
                break
            nA = _unit(np.sum([c.normal for c in A], 0))
            new_pos = pos + 0.5 * (dB - dA) * nA
            near = {}
            for c in cs:
                near[c.geom] = min(near.get(c.geom, np.inf), c.dist)
            move = np.zeros(len(u), bool)
            for a, c in enumerate(cols):
                if stopped[c]:
                    mine = [near[g] for g in self.drive_geoms[a] if g in near]
                    move[c] = not mine or min(mine) > TOUCH
            new_u = np.clip(u + np.where(move, fine, 0.0), np.minimum(goal, u), np.maximum(goal, u))
            self.set_object(new_pos, cand.R)
            self.set_hand(new_u)
            self.forward(CONTACT_MARGIN)
            cs2 = self.contacts(CONTACT_MARGIN)
            if cs2 and min(c.dist for c in cs2) < -TOUCH:
                break
            if np.allclose(new_u, u) and np.allclose(new_pos, pos):
                break
            u, pos = new_u, new_pos
        return u, pos

    def rank(self, cand: Candidate, gt: GraspType | None, contacts, only_shown: bool = False) -> None:
        """The candidate's contacts, whether they show ``gt``'s opposition and their epsilon quality;
        ``only_shown``: quality 0 without computing it where they do not (such a candidate is left out)."""
        cand.contacts = contacts
        if gt is not None:
            cand.type_ok = opposition_ok(gt, contacts)
        if only_shown and not cand.type_ok:
            cand.quality = 0.0
            return
        pos, _ = self.object_pose()
        cand.quality = epsilon([c.pos for c in contacts], [c.normal for c in contacts], pos, MU, self.obj.extent)


def opposed(contacts, gt: GraspType, cos: float = -0.2) -> bool:
    """Does a contact of VF1 push the object against one of VF2 (normals more than ~100 deg apart)?
    VF1 of palm opposition: the palm and the thumb (which closes over the object with the palm)."""
    a = set(gt.vf1) | ({-1, 0} if gt.opposition == "palm" else set())
    b = set(gt.vf2) - a
    A = np.array([c.normal for c in contacts if c.digit in a]).reshape(-1, 3)
    B = np.array([c.normal for c in contacts if c.digit in b]).reshape(-1, 3)
    return len(A) > 0 and len(B) > 0 and float((A @ B.T).min()) < cos


def opposition_ok(gt: GraspType, contacts) -> bool:
    """Do the contacts show the grasp type's opposition?  Palm (power): a palm or proximal-segment
    contact and a VF2 finger touching; a hook needs only VF2 fingers.  Pad: a fingertip contact of
    VF1 (the thumb) and of a VF2 finger, and for a precision grasp no palm contact.  Side: VF1
    touching and a VF2 digit touched on its side (the contact normal within 60 deg of the palm's
    radial-ulnar axis)."""
    parts = {c.part for c in contacts}
    digits = {c.digit for c in contacts}
    vf2 = set(gt.vf2)
    if gt.hook:
        return bool(digits & vf2)
    if gt.opposition == "palm":
        return ("palm" in parts or any(p.endswith("proximal") for p in parts)) and bool(digits & vf2)
    if gt.opposition == "pad":
        tips = {c.digit for c in contacts if c.part.endswith("tip")}
        ok = bool(tips & set(gt.vf1)) and bool(tips & vf2)
        return ok and not (gt.kind == "precision" and "palm" in parts)
    side = any(c.digit in vf2 and abs(c.normal[1]) >= SIDE_COS for c in contacts)
    return bool(digits & set(gt.vf1)) and side


def candidates(scene: Scene, gt: GraspType, rng, n: int) -> list[Candidate]:
    """``n`` candidates of grasp type ``gt`` (module docstring, steps 1-4), best first; those whose
    open hand touches the object are left out."""
    out = []
    lo, hi = scene.lo, scene.hi
    for _ in range(n):
        u = lo + rng.random(len(lo)) * (hi - lo)
        pos, R = scene.place(gt, u, rng)
        cand = Candidate(u, pos, R)
        if not scene.start(cand):
            continue
        scene.close_kinematic(cand, gt)
        if cand.u_start is None:
            continue
        out.append(cand)   # close_kinematic has set its contacts, type_ok and quality
    out.sort(key=lambda c: c.key, reverse=True)
    return out
