"""The human reference dataset, following the paper's protocol (Section V-A).

Five virtual subjects (hand lengths and breadths matching the paper's population,
185.2 +- 13.3 mm x 81.1 +- 7.4 mm) perform every grasp type twice; each trial is a trajectory
from the flat start posture to the grasp and back, sampled at 30 instants from movement onset
to return.  Trial 2 is the training set and trial 1 the test set, as in the paper.

Variation, all seeded (values ESTIMATED, chosen to give trial-to-trial differences of a few
degrees as between repeated human grasps):
* per subject: a posture style (a per-joint offset, sd 4 deg), a preferred object gap
  (x N(1, 0.1)) and a slightly non-flat rest posture (0-5 deg flexion);
* per subject and grasp: sd 3 deg on every finger joint of the final posture;
* per trial: sd 2.5 deg on every joint of the final posture, the phase timing
  (reach 40-48 % of the movement, hold 8-14 %), and per-digit onset/offset lags of up to 8 %
  of a phase, so digits are not perfectly synchronous.
Timing uses the minimum-jerk profile s(t) = 10t^3 - 15t^4 + 6t^5 (Flash & Hogan 1985) for
reach and return.  Noisy joint angles are kept inside the joint ranges by clamping with a
0.5 deg margin (generation only; user data is validated, never clamped).

User data (``load_user_dataset``): a CSV or NPZ with columns ``grasp, subject, trial, sample``
(``phase`` optional; ``is_final``, true at the grasp posture of each trial, optional here but
needed to fit a manifold, whose grid it sizes) and either
* joint angles on this model: the 23 columns ``q_<joint>`` in DEGREES (names in
  ``JOINT_ORDER``) plus ``hand_length_mm`` and ``hand_breadth_mm``; or
* fingertip poses: for each digit ``d`` in thumb..little the columns ``d_px, d_py, d_pz``
  (millimetres in the palm frame) and ``d_r00 .. d_r22`` (rotation matrix, row r column c),
  plus ``hand_length_mm``.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
import torch

from ..encoding import POSE_DIM, encode
from ..kinematics import HandModel
from ..spec import DIGITS
from .grasps import GRASPS, THUMB_IDX, Grasp, finger_angles, solve_thumb
from .model import DEG, JOINT_ORDER, human_spec

POPULATION = {"hand_length_mm": (185.2, 13.3), "hand_breadth_mm": (81.1, 7.4)}  # paper, Section V-A
LENGTH_BREADTH_CORR = 0.6  # estimated correlation of hand length and breadth
N_SUBJECTS = 5
N_SAMPLES = 30
# posture variation in degrees (estimated; see the module docstring)
SUBJECT_STYLE_SD = 4.0
SUBJECT_GRASP_SD = 3.0
TRIAL_SD = 2.5
DEFAULT_SEED = 2013

_DIGIT_OF_JOINT = np.array([DIGITS.index(n.split("_")[0]) for n in JOINT_ORDER])


@dataclass(frozen=True)
class Subject:
    index: int
    hand_length: float  # m
    hand_breadth: float  # m
    style: np.ndarray  # (23,) rad
    gap_scale: float
    rest: np.ndarray  # (23,) rad


def minimum_jerk(s: np.ndarray) -> np.ndarray:
    s = np.clip(s, 0.0, 1.0)
    return s ** 3 * (10 - 15 * s + 6 * s ** 2)


def make_subjects(seed: int = DEFAULT_SEED, n: int = N_SUBJECTS) -> list[Subject]:
    """Subjects whose sizes have exactly the paper's sample mean and standard deviation."""
    rng = np.random.default_rng(seed)
    cov = np.array([[1.0, LENGTH_BREADTH_CORR], [LENGTH_BREADTH_CORR, 1.0]])
    z = rng.multivariate_normal([0, 0], cov, size=n)
    z = (z - z.mean(0)) / z.std(0, ddof=1)
    (ml, sl), (mb, sb) = POPULATION["hand_length_mm"], POPULATION["hand_breadth_mm"]
    out = []
    for i in range(n):
        style = rng.normal(0, SUBJECT_STYLE_SD, len(JOINT_ORDER)) * DEG
        rest = np.zeros(len(JOINT_ORDER))
        flex = [k for k, nme in enumerate(JOINT_ORDER) if nme.endswith(("_mcp_flex", "_pip", "_dip"))]
        rest[flex] = rng.uniform(0, 5.0, len(flex)) * DEG
        out.append(Subject(i + 1, (ml + sl * z[i, 0]) / 1000, (mb + sb * z[i, 1]) / 1000, style,
                           float(rng.normal(1.0, 0.1)), rest))
    return out


def _clamp(q: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    m = 0.5 * DEG
    return np.minimum(np.maximum(q, lo + m), hi - m)


def final_posture(model: HandModel, g: Grasp, subj: Subject, rng: np.random.Generator) -> np.ndarray:
    lo, hi = model.lower.numpy(), model.upper.numpy()
    q = finger_angles(g) + subj.style + rng.normal(0, SUBJECT_GRASP_SD, len(JOINT_ORDER)) * DEG
    q[THUMB_IDX] = 0.0
    q = _clamp(q, lo, hi)
    q[THUMB_IDX] = solve_thumb(model, q, g, gap_mm=g.gap * subj.gap_scale)
    return _clamp(q, lo, hi)


def trajectory(q_rest: np.ndarray, q_final: np.ndarray, rng: np.random.Generator, n: int = N_SAMPLES):
    """Rest -> grasp -> rest, n samples from onset to return; per-digit lags."""
    t = np.linspace(0.0, 1.0, n)
    reach = rng.uniform(0.40, 0.48)
    hold = rng.uniform(0.08, 0.14)
    ret0 = reach + hold
    s = np.zeros((n, len(q_rest)))
    for d in range(5):
        a, b = rng.uniform(0, 0.08, 2) * reach
        c, e = rng.uniform(0, 0.08, 2) * (1 - ret0)
        up = minimum_jerk((t - a) / (reach - a - b))
        down = minimum_jerk((t - ret0 - c) / (1 - ret0 - c - e))
        s[:, _DIGIT_OF_JOINT == d] = (up - down)[:, None]
    q = q_rest + s * (q_final - q_rest)
    phase = np.where(t < reach, "reach", np.where(t < ret0, "hold", "return"))
    final_idx = int(np.argmin(np.abs(t - (reach + hold / 2))))
    return t, q, phase, final_idx


def generate(seed: int = DEFAULT_SEED, grasps=None, n_samples: int = N_SAMPLES, progress=None) -> pd.DataFrame:
    """The full dataset as a DataFrame: labels, joint angles (rad) and 60-D encodings."""
    grasps = list(GRASPS if grasps is None else grasps)
    subjects = make_subjects(seed)
    rng = np.random.default_rng(seed + 1)
    rows = []
    Q, Y = [], []
    for subj in subjects:
        model = HandModel.from_spec(human_spec(subj.hand_length, subj.hand_breadth))
        lo, hi = model.lower.numpy(), model.upper.numpy()
        for g in grasps:
            base = final_posture(model, g, subj, rng)
            for trial in (1, 2):
                q_final = _clamp(base + rng.normal(0, TRIAL_SD, len(JOINT_ORDER)) * DEG, lo, hi)
                t, q, phase, fi = trajectory(_clamp(subj.rest, lo, hi), q_final, rng, n_samples)
                frames = model.tip_frames(torch.as_tensor(q))
                Y.append(encode(frames, subj.hand_length).numpy())
                Q.append(q)
                for k in range(n_samples):
                    rows.append((g.number, g.name, subj.index, trial, k, phase[k], t[k], k == fi,
                                 subj.hand_length, subj.hand_breadth))
            if progress is not None:
                progress(1)
    df = pd.DataFrame(rows, columns=["grasp", "grasp_name", "subject", "trial", "sample", "phase", "t",
                                     "is_final", "hand_length", "hand_breadth"])
    qcols = pd.DataFrame(np.concatenate(Q), columns=[f"q_{n}" for n in JOINT_ORDER])
    ycols = pd.DataFrame(np.concatenate(Y), columns=[f"y{i}" for i in range(POSE_DIM)])
    df = pd.concat([df, qcols, ycols], axis=1)
    df.attrs["seed"] = seed
    return df


def pose_matrix(df: pd.DataFrame) -> np.ndarray:
    return np.array(df[[f"y{i}" for i in range(POSE_DIM)]].to_numpy(dtype=np.float64), copy=True)


def save(df: pd.DataFrame, path: str | Path) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    if path.suffix == ".csv":
        df.to_csv(path, index=False)
    elif path.suffix == ".npz":
        np.savez_compressed(path, **{c: df[c].to_numpy() for c in df.columns}, _seed=np.array(df.attrs.get("seed", -1)))
    else:
        raise ValueError(f"--out {path}: use a .csv or .npz file name")
    return path


def _read_table(path: Path) -> pd.DataFrame:
    if not path.exists():
        raise ValueError(f"dataset {path}: file not found")
    if path.suffix == ".csv":
        return pd.read_csv(path)
    if path.suffix == ".npz":
        with np.load(path, allow_pickle=False) as z:
            return pd.DataFrame({k: z[k] for k in z.files if not k.startswith("_")})
    raise ValueError(f"dataset {path}: use a .csv or .npz file")


def load_user_dataset(path: str | Path) -> pd.DataFrame:
    """Read recorded human data (format in the module docstring) and encode it."""
    path = Path(path)
    df = _read_table(path)
    for c in ("grasp", "subject", "trial", "sample"):
        if c not in df.columns:
            raise ValueError(f"dataset {path}: missing column {c!r} (needed: grasp, subject, trial, sample)")
    qcols = [f"q_{n}" for n in JOINT_ORDER]
    pcols = [f"{d}_p{a}" for d in DIGITS for a in "xyz"]
    if all(c in df.columns for c in qcols):
        for c in ("hand_length_mm", "hand_breadth_mm"):
            if c not in df.columns:
                raise ValueError(f"dataset {path}: joint-angle data needs column {c!r}")
        _finite(df, qcols + ["hand_length_mm", "hand_breadth_mm"], path)
        Y = np.zeros((len(df), POSE_DIM))
        for (hl, hb), idx in df.groupby(["hand_length_mm", "hand_breadth_mm"]).groups.items():
            model = HandModel.from_spec(human_spec(hl / 1000, hb / 1000))
            q = torch.as_tensor(df.loc[idx, qcols].to_numpy(float) * DEG)
            lo, hi = model.lower, model.upper
            bad = (q < lo - 1e-9) | (q > hi + 1e-9)
            if bad.any():
                r, c = map(int, bad.nonzero()[0])
                raise ValueError(f"dataset {path}: row {idx[r]} column {qcols[c]} = {q[r, c] / DEG:.2f} deg outside "
                                 f"the joint range {lo[c] / DEG:.1f}..{hi[c] / DEG:.1f} deg")
            Y[np.asarray([df.index.get_loc(i) for i in idx])] = encode(model.tip_frames(q), hl / 1000).numpy()
    elif all(c in df.columns for c in pcols):
        rcols = [f"{d}_r{r}{c}" for d in DIGITS for r in range(3) for c in range(3)]
        missing = [c for c in rcols + ["hand_length_mm"] if c not in df.columns]
        if missing:
            raise ValueError(f"dataset {path}: fingertip-pose data misses columns {missing[:6]}")
        _finite(df, pcols + rcols + ["hand_length_mm"], path)
        n = len(df)
        F = np.zeros((n, 5, 4, 4))
        F[..., 3, 3] = 1
        F[..., :3, 3] = df[pcols].to_numpy(float).reshape(n, 5, 3) / 1000
        F[..., :3, :3] = df[rcols].to_numpy(float).reshape(n, 5, 3, 3)
        err = np.abs(np.einsum("ndij,ndik->ndjk", F[..., :3, :3], F[..., :3, :3]) - np.eye(3)).max((2, 3))
        if (err > 1e-3).any():
            r, d = map(int, np.argwhere(err > 1e-3)[0])
            raise ValueError(f"dataset {path}: row {r} {DIGITS[d]} rotation is not orthonormal (error {err[r, d]:.2e})")
        hl = df["hand_length_mm"].to_numpy(float) / 1000
        Y = encode(torch.as_tensor(F), torch.as_tensor(hl)[:, None, None]).numpy()
    else:
        raise ValueError(f"dataset {path}: give either the joint columns {qcols[:2]}... (degrees) or the "
                         f"fingertip columns {pcols[:3]}... (mm in the palm frame)")
    out = df.copy()
    if "is_final" not in out.columns:
        out["is_final"] = False
    for i in range(POSE_DIM):
        out[f"y{i}"] = Y[:, i]
    return out


def _finite(df, cols, path):
    vals = df[cols].to_numpy(float)
    if not np.isfinite(vals).all():
        r, c = map(int, np.argwhere(~np.isfinite(vals))[0])
        raise ValueError(f"dataset {path}: row {r} column {cols[c]!r} is not a finite number")
