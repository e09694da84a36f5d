"""Studies that lose nothing (kill -9 and resume, parallel and multi-machine workers), bad input
met with one clear error, and the determinism and invariances of the AI."""
import json
import os
import signal
import subprocess
import sys
import uuid
from pathlib import Path

import numpy as np
import optuna
import pytest
import torch
import yaml
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from handopt.cli import main
from handopt.design.space import DesignError, DesignSpace
from handopt.core.encoding import encode
from handopt.measures.evaluate import poses_of
from handopt.core.chain import HandModel
from handopt.manifold.artifact import ArtifactError
from handopt.manifold.frozen import DEFAULT_PATH, FrozenManifold, load_default
from handopt.core.metric import hard_ai, occupied
from handopt.core.sampling import sample_actuators
from handopt.core.spec import Sampling
from handopt.study import DEFAULT_STORAGE, StudyError, load_config, load_study, make_storage, n_finished, run_study

optuna.logging.set_verbosity(optuna.logging.WARNING)
ROOT = Path(__file__).resolve().parents[1]
POSTGRES_URL = os.environ.get("HANDOPT_TEST_POSTGRES_URL")


pytestmark = pytest.mark.usefixtures("one_thread")


@pytest.fixture(scope="module")
def fm():
    return load_default()


def _env():
    env = dict(os.environ, PYTHONPATH=str(ROOT), OMP_WAIT_POLICY="PASSIVE", OMP_NUM_THREADS="1")
    env.pop("HANDOPT_MANIFOLD", None)
    return env


def _cli(*args, cwd=None, **kw):
    return subprocess.run([sys.executable, "-m", "handopt.cli", *map(str, args)], cwd=cwd or ROOT, env=_env(),
                          capture_output=True, text=True, **kw)


def _write_cfg(path: Path, **over) -> Path:
    cfg = {"name": "rel", "seed": 3, "n_trials": 6, "objectives": ["ai"], "sampler": {"name": "random"},
           "sampling": {"scheme": "random", "n": 500}, "design": {"actuators": [1, 3]}}
    cfg.update(over)
    path.write_text(yaml.safe_dump(cfg))
    return path


def _one_line_error(res, *fragments):
    """The CLI failed with exit code 2 and one ``handopt: error:`` line naming every fragment."""
    assert res.returncode == 2, res.stderr
    lines = [ln for ln in res.stderr.strip().splitlines() if ln.strip()]
    assert len(lines) == 1 and lines[0].startswith("handopt: error: "), res.stderr
    for f in fragments:
        assert f in lines[0], (f, lines[0])
    return lines[0]


def _states(study):
    return [t.state.name for t in study.get_trials(deepcopy=False)]


# ---------------------------------------------------------------------------------------------
# 1. kill -9 mid-trial, then resume
# ---------------------------------------------------------------------------------------------
# in the quick subset (-m "not slow") on purpose: the one kill-and-resume test it keeps
def test_kill_9_mid_trial_then_rerun_resumes_and_keeps_every_finished_trial_once(tmp_path, fm):
    # the run kills itself (SIGKILL) as its third trial starts scoring: two finished, one running
    cfgp = _write_cfg(tmp_path / "kill.yaml", name="kill", n_trials=5, sampling={"scheme": "random", "n": 500})
    url = str(tmp_path / "kill.journal")
    proc = subprocess.run([sys.executable, "-m", "handopt.cli", "study", "run", str(cfgp), "--storage", url],
                          cwd=ROOT, env={**_env(), "HANDOPT_FAULT": "scoring@3"}, capture_output=True, timeout=300,
                          check=False)
    assert proc.returncode == -signal.SIGKILL, proc.stderr
    victim = 2
    before = {t.number: (t.params, t.values, t.user_attrs["ai"])
              for t in load_study("kill", url).get_trials(deepcopy=False) if t.state.name == "COMPLETE"}
    assert sorted(before) == [0, 1]
    assert load_study("kill", url).trials[victim].state.name == "RUNNING"   # left behind by the dead process

    # the worst moment: killed while appending, holding the journal's lock (a dangling symlink)
    lock = Path(url + ".lock")
    if not lock.is_symlink():
        os.symlink(url, lock)
    res = _cli("study", "run", cfgp, "--storage", url, "--json")
    assert res.returncode == 0, res.stderr
    assert not lock.is_symlink()                                   # broken after JOURNAL_LOCK_GRACE_S
    assert json.loads(res.stdout.strip().splitlines()[-1])["finished"] == 5
    study = load_study("kill", url)
    trials = study.trials
    assert trials[victim].state.name == "FAIL" and trials[victim].user_attrs["interrupted"] is True
    assert "fail_reason" not in trials[victim].user_attrs          # not counted as a finished trial
    complete = [t for t in trials if t.state.name == "COMPLETE"]
    assert len(complete) == 5 == n_finished(study)
    assert len({t.number for t in complete}) == 5
    assert _states(study).count("FAIL") == 1 and len(trials) == 6   # nothing else left over, nothing repeated
    for t in complete:                                              # the earlier trials are kept as they were
        if t.number in before:
            assert (t.params, t.values, t.user_attrs["ai"]) == before[t.number]
    assert set(before) < {t.number for t in complete}
    # the resumed study's trials score as an uninterrupted run's: the same design (parameters) gets
    # the same AI and sample seed (an in-process run of the same config, never killed)
    clean = run_study(load_config(cfgp), storage=":memory:", manifold=fm, progress=False)
    ref = {tuple(sorted(t.params.items())): (t.values, t.user_attrs["sample_seed"]) for t in clean.trials
           if t.state.name == "COMPLETE"}
    resumed = {tuple(sorted(t.params.items())): (t.values, t.user_attrs["sample_seed"]) for t in complete}
    common = set(ref) & set(resumed)
    assert {tuple(sorted(before[n][0].items())) for n in before} <= common and len(common) >= 2
    assert all(resumed[k] == ref[k] for k in common), {k: (resumed[k], ref[k]) for k in common}
    # and every resumed trial's value is its design's AI recomputed now, whichever run made it
    from handopt.study.export import trial_spec
    from handopt.study.registry import spec_scores

    for t in complete:
        sc, _ = spec_scores(trial_spec(t), fm, seed=t.user_attrs["sample_seed"], n_samples=500)
        assert t.values == [sc.ai], t.number
    # a third run has nothing left to do
    res = _cli("study", "run", cfgp, "--storage", url, "--json")
    assert res.returncode == 0 and len(load_study("kill", url).trials) == 6


# ---------------------------------------------------------------------------------------------
# 2. parallel workers: 8 local processes on the default storage; several machines on PostgreSQL
# ---------------------------------------------------------------------------------------------
def _check_shared_budget(study, total: int, min_pids: int):
    """Exactly ``total`` finished trials with distinct numbers; every other trial a surplus ask;
    nothing left running; the study's best is the best of its trials."""
    trials = study.get_trials(deepcopy=False)
    finished = [t for t in trials if t.state.name == "COMPLETE" or "fail_reason" in t.user_attrs]
    others = [t for t in trials if t not in finished]
    assert len(finished) == total == n_finished(study)
    assert len({t.number for t in finished}) == total
    assert sorted(t.number for t in trials) == list(range(len(trials)))
    assert all(t.state.name == "FAIL" and t.user_attrs.get("surplus") for t in others), [
        (t.number, t.state.name, t.user_attrs) for t in others]
    assert len({t.user_attrs["pid"] for t in finished}) >= min_pids
    complete = [t for t in trials if t.state.name == "COMPLETE"]
    best = max(complete, key=lambda t: t.values[0])
    assert study.best_value == best.values[0] == best.user_attrs["ai"]
    assert study.best_trial.number in {t.number for t in complete if t.values[0] == best.values[0]}


@pytest.mark.slow  # over 5 s on 2 busy cores
def test_eight_workers_on_the_default_storage_never_lock(tmp_path):
    assert DEFAULT_STORAGE.endswith(".journal")
    cfgp = _write_cfg(tmp_path / "par.yaml", name="par", n_trials=16, sampling={"scheme": "random", "n": 1000})
    res = _cli("study", "run", cfgp, "--workers", 8, "--json", cwd=tmp_path, timeout=300)
    assert res.returncode == 0, res.stderr
    assert "database is locked" not in res.stderr and "Traceback" not in res.stderr
    out = json.loads(res.stdout.strip().splitlines()[-1])
    assert out["finished"] == 16 and out["storage"] == DEFAULT_STORAGE
    path = tmp_path / DEFAULT_STORAGE
    assert path.is_file()
    # every worker asks its first trial before any scores one (the run's start barrier), so with a
    # budget of 16 each of the eight holds at least one trial whatever order they start in
    _check_shared_budget(load_study("par", str(path)), 16, min_pids=8)


def test_a_surplus_ask_is_not_counted_as_running():
    """The state `study run` reports is read at once and within the budget: a trial another process
    asked beyond it an instant ago (RUNNING until its owner tells it FAILED as a surplus) is not
    one of the running trials, so finished plus running never exceeds the budget (a report that
    read them apart once gave 59 finished + 2 running of 60)."""
    from handopt.study import finished_and_running

    study = optuna.create_study()
    done = [study.ask() for _ in range(59)]
    for t in done:
        study.tell(t, 1.0)
    last, extra = study.ask(), study.ask()             # #59 the budget's last trial, #60 beyond it
    assert finished_and_running(study, 60) == (59, 1)
    assert finished_and_running(study) == (59, 2)        # no budget given: every running trial
    study.tell(extra, state=optuna.trial.TrialState.FAIL)   # what its owner does (run_trial's surplus)
    assert finished_and_running(study, 60) == (59, 1)
    study.tell(last, 1.0)
    assert finished_and_running(study, 60) == (60, 0)
    refined = study.ask()                                 # a design added by refinement is extra
    refined.set_user_attr("refined_from", 3)
    assert finished_and_running(study, 60) == (60, 0)
    study.tell(refined, 1.0)
    assert finished_and_running(study, 60) == (60, 0)


@pytest.mark.skipif(not POSTGRES_URL, reason="HANDOPT_TEST_POSTGRES_URL not set (.ci/run starts a server)")
def test_one_study_shared_by_two_machines_on_postgresql(tmp_path):
    """Two `handopt study run` invocations (as on two machines) with the same config and URL,
    one with two worker processes, one with its single in-process worker, share one budget of 60
    trials."""
    name = f"pg-{uuid.uuid4().hex[:10]}"
    cfgp = _write_cfg(tmp_path / "pg.yaml", name=name, n_trials=60, sampling={"scheme": "random", "n": 1500})
    args = [sys.executable, "-m", "handopt.cli", "study", "run", str(cfgp), "--storage", POSTGRES_URL, "--json"]
    procs = [subprocess.Popen(args + ["--workers", w], cwd=ROOT, env=_env(), stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True) for w in ("2", "1")]
    outs = [p.communicate(timeout=400) for p in procs]
    for p, (out, err) in zip(procs, outs):
        assert p.returncode == 0, err
        res = json.loads(out.strip().splitlines()[-1])
        # the first to stop may leave the other machine's last trials running (they are its budget)
        assert res["finished"] + res["running"] == 60 and res["running"] <= 2
    study = load_study(name, POSTGRES_URL)
    _check_shared_budget(study, 60, min_pids=3)


# ---------------------------------------------------------------------------------------------
# 3. bad input: one clear error each, and a study that goes on
# ---------------------------------------------------------------------------------------------
@pytest.mark.parametrize("text, fragments", [
    ("name: [unclosed\n", ["not valid YAML"]),
    ("- just\n- a list\n", ["expected a mapping"]),
    ("name: x\nn_trials: 0\n", ["n_trials", "greater than or equal to 1"]),
    ("name: x\nsampling: {scheme: random, n: -5}\n", ["sampling.n", "greater than or equal to 1"]),
    ("name: x\nsampling: {scheme: sobol}\n", ["sampling.scheme", "'random' or 'grid'"]),
    ("name: x\nsampler: {name: nsga2, population_size: 1}\n",
     ["sampler.population_size", "greater than or equal to 2"]),
    ("name: x\nneighbour_scale: 3\n", ["neighbour_scale", "less than or equal to 1"]),
    ("name: x\ndesign: {actuators: [0, 3]}\n", ["actuators"]),
    ("name: x\ndesign: {digits: {index: {n_joints: [0, 6]}}}\n", ["design.digits.index.n_joints", "allowed 0..4"]),
])
def test_bad_study_config_is_one_line_naming_the_field(tmp_path, capsys, text, fragments):
    p = tmp_path / "bad.yaml"
    p.write_text(text)
    assert main(["study", "run", str(p), "--storage", str(tmp_path / "s.journal")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and err.startswith("handopt: error: ") and str(p) in err
    for f in fragments:
        assert f in err, (f, err)
    assert not (tmp_path / "s.journal").exists() or not load_study_names(tmp_path / "s.journal")


def load_study_names(path):
    return [s.study_name for s in optuna.get_all_study_summaries(make_storage(str(path)))]


def test_unknown_hand_and_non_hand_urdf_are_one_clear_error(tmp_path, capsys):
    assert main(["score", "NOSUCHHAND"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.splitlines() == [err]
    assert "unknown reference hand 'NOSUCHHAND'" in err and "known hands: sensorhand" in err
    tips = sum((["--tip", t] for t in ("thumb_tip", "index_tip", "middle_tip", "ring_tip", "little_tip")), [])
    # no robot at all
    junk = tmp_path / "junk.urdf"
    junk.write_text("<html><body>not a robot</body></html>")
    assert main(["score", str(junk), *tips]) == 2
    err = _handopt_error(capsys)
    assert "junk.urdf" in err and "neither URDF (<robot>) nor MJCF (<mujoco>)" in err
    # XML that claims to be a robot but is broken
    broken = tmp_path / "broken.urdf"
    broken.write_text('<robot name="x"><link name="a"/><joint name="j" type="revolute"><parent link="a"/>')
    assert main(["score", str(broken), *tips]) == 2
    assert "could not be parsed as URDF" in _handopt_error(capsys)   # (the parser may print warnings too)
    # a robot, but a tip link it lacks
    sh = ROOT / "hands" / "sensorhand.urdf"
    bad_tips = tips[:-1] + ["pinky_tip"]
    assert main(["score", str(sh), *bad_tips]) == 2
    err = capsys.readouterr().err.strip()
    assert err.splitlines() == [err] and "unknown link 'pinky_tip'" in err
    # a one-link robot: no joints, so no hand
    one = tmp_path / "one.urdf"
    one.write_text('<robot name="brick"><link name="a"/></robot>')
    assert main(["score", str(one), *sum((["--tip", "a"] for _ in range(5)), [])]) == 2
    assert "one.urdf: the URDF has no joint, so it is no hand" in _handopt_error(capsys)


def _handopt_error(capsys) -> str:
    lines = [ln for ln in capsys.readouterr().err.splitlines() if ln.startswith("handopt: error: ")]
    assert len(lines) == 1
    return lines[0]


def test_python_api_refuses_nan_inf_and_wrong_shapes(fm):
    Y = fm.human_set("test")[0][:40].copy()
    nan_row = Y.copy()
    nan_row[7, 3] = np.nan
    inf_row = Y.copy()
    inf_row[2, 59] = -np.inf
    with pytest.raises(ValueError, match=r"Y: row 7 holds NaN or inf"):
        fm.project(nan_row)
    with pytest.raises(ValueError, match=r"Y: row 2 holds NaN or inf"):
        fm.ai(inf_row)
    with pytest.raises(ValueError, match=r"Y: row 7 holds NaN or inf"):
        fm.ai(nan_row, fast=True)
    for bad in (Y[:, :59], Y[0], Y[None], np.zeros((0, 59))):
        with pytest.raises(ValueError, match=r"Y: expected shape \(N, 60\) pose vectors, got"):
            fm.ai(bad)
    assert fm.ai(np.zeros((0, 60))) == 0.0
    with pytest.raises(ValueError, match=r"X: latent points must be finite"):
        hard_ai(torch.tensor([[0.0, 0.0], [np.nan, 1.0]]), fm.grid, fm.confidence)
    with pytest.raises(ValueError, match=r"X: latent points must be finite"):
        fm.ai_latent(np.array([[np.inf, 0.0]]))
    with pytest.raises(ValueError, match=r"X: expected latent points of shape \(M, 2\), got \(3, 3\)"):
        hard_ai(torch.zeros(3, 3), fm.grid, fm.confidence)
    with pytest.raises(ValueError, match=r"confidence: expected \d+ cells, got 5"):
        hard_ai(torch.zeros(3, 2), fm.grid, np.ones(5))
    frames = torch.eye(4, dtype=torch.float64).repeat(3, 5, 1, 1)
    assert encode(frames, 0.19).shape == (3, 60)
    frames[1, 2, 0, 3] = np.nan
    with pytest.raises(ValueError, match=r"frames: sample 1 holds NaN or inf"):
        fm.encode(frames, 0.19)
    with pytest.raises(ValueError, match=r"frames: expected shape \(B, 5, 4, 4\), got \(3, 4, 4, 4\)"):
        fm.encode(frames[:, :4], 0.19)
    for hl in (float("nan"), 0.0, -0.2, float("inf")):
        with pytest.raises(ValueError, match=r"hand_length: must be a positive finite length"):
            encode(torch.eye(4, dtype=torch.float64).repeat(1, 5, 1, 1), hl)


def test_non_finite_fingertip_poses_fail_the_trial_and_the_study_goes_on(fm, monkeypatch):
    import handopt.measures.evaluate as ev

    real = ev.actuators_to_joints
    calls = []

    def sometimes_nan(act, u):   # trials 1 and 3 get one NaN joint angle in one sample
        q = real(act, u)
        calls.append(len(calls))
        if len(calls) in (2, 4):
            q = torch.as_tensor(q).clone()
            q[len(q) // 2, 0] = float("nan")
        return q

    monkeypatch.setattr("handopt.core.poses.actuators_to_joints", sometimes_nan)
    cfg = load_config({"name": "nan", "seed": 1, "n_trials": 5, "objectives": ["ai"], "sampler": {"name": "random"},
                       "sampling": {"scheme": "random", "n": 300}, "design": {"actuators": [1, 2]}})
    study = run_study(cfg, storage=":memory:", manifold=fm, progress=False)
    assert len(calls) == 5
    assert _states(study) == ["COMPLETE", "FAIL", "COMPLETE", "FAIL", "COMPLETE"]
    for t in (study.trials[1], study.trials[3]):
        assert "fingertip poses are not finite" in t.user_attrs["fail_reason"]
    assert n_finished(study) == 5 and all(np.isfinite(t.values[0]) for t in study.trials[::2])


def test_corrupted_manifold_file_stops_before_any_trial(tmp_path):
    bad = tmp_path / "broken.npz"
    data = bytearray(DEFAULT_PATH.read_bytes())
    data[len(data) // 3:len(data) // 3 + 256] = bytes(256)
    bad.write_bytes(bytes(data))
    with pytest.raises(ArtifactError, match="broken.npz"):
        FrozenManifold.load(bad)
    _one_line_error(_cli("score", "sensorhand", "--samples", 100, "--manifold", bad), "broken.npz", "corrupted")
    cfgp = _write_cfg(tmp_path / "c.yaml", n_trials=2)
    journal = tmp_path / "s.journal"
    _one_line_error(_cli("study", "run", cfgp, "--storage", journal, "--manifold", bad), "broken.npz")
    assert not journal.exists() or not load_study_names(journal)      # no study was started


def test_unwritable_results_folder_is_one_clear_error(tmp_path, capsys):
    # running as root, permissions do not stop a write: a folder below a regular file does
    blocker = tmp_path / "file.txt"
    blocker.write_text("a file, not a folder")
    cfgp = _write_cfg(tmp_path / "c.yaml", n_trials=1, sampling={"scheme": "random", "n": 200})
    for storage in (blocker / "sub" / "s.journal", f"sqlite:///{blocker}/sub/s.db", f"journal://{blocker}/s.log"):
        assert main(["study", "run", str(cfgp), "--storage", str(storage)]) == 2
        err = capsys.readouterr().err.strip()
        assert err.splitlines() == [err] and "--storage" in err and "file.txt" in err, err
    (tmp_path / "d.journal").mkdir()
    with pytest.raises(StudyError, match=r"is a folder, expected a journal file"):
        make_storage(str(tmp_path / "d.journal"))
    with pytest.raises(StudyError, match=r"expected an Optuna storage URL"):
        make_storage("results/studies")
    # outputs of the other commands: a study first, then a table / URDF below the file
    good = tmp_path / "ok.journal"
    assert main(["study", "run", str(cfgp), "--storage", str(good), "--study", "ok", "--json"]) == 0
    capsys.readouterr()
    for cmd in (["study", "table", "ok", "-o", f"{blocker}/sub/t.csv"],
                ["export-urdf", "--study", "ok", "-o", f"{blocker}/sub/h.urdf"]):
        assert main(cmd + ["--storage", str(good)]) == 2
        err = capsys.readouterr().err.strip()
        assert err.splitlines() == [err] and err.startswith("handopt: error: ") and "file.txt" in err, err


def test_unreachable_database_server_is_one_clear_error_without_the_password():
    with pytest.raises(StudyError, match=r"cannot open the storage") as e:
        make_storage("postgresql://someone:s3cret@127.0.0.1:1/none")
    assert "s3cret" not in str(e.value) and "someone:***@127.0.0.1:1" in str(e.value)


# ---------------------------------------------------------------------------------------------
# 4. determinism and properties
# ---------------------------------------------------------------------------------------------
_DETERMINISM = """
import sys, torch
torch.set_num_threads(1)
from handopt.design.space import DesignSpace
from handopt.measures.evaluate import score_spec
from handopt.hands.reference import get_hand
from handopt.manifold.frozen import load_default
from handopt.core.spec import Sampling
from handopt.study import load_config, run_study
fm = load_default()
space = DesignSpace({})
for seed in map(int, sys.argv[1:]):
    out = [score_spec(get_hand("michelangelo"), fm, seed=seed, n_samples=4000).ai,
           score_spec(space.build(space.template(2), Sampling("random", n=4000)).spec, fm, seed=seed).ai,
           score_spec(get_hand("michelangelo"), fm, seed=seed, n_samples=4000, fast=False).ai]
    cfg = load_config({"name": "d", "seed": seed, "n_trials": 3, "objectives": ["ai"], "sampler": {"name": "tpe"},
                       "sampling": {"scheme": "random", "n": 1500}})
    out += [t.values[0] for t in run_study(cfg, storage=":memory:", manifold=fm, progress=False).trials]
    print(repr(out))
"""


def _determinism_run(seeds):
    """One fresh process scoring each seed in turn; the repr of its AIs per seed."""
    r = subprocess.run([sys.executable, "-c", _DETERMINISM, *map(str, seeds)], cwd=ROOT, env=_env(),
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    return r.stdout.strip().splitlines()[-len(seeds):]


@pytest.mark.slow  # over 5 s on 2 busy cores
def test_same_seed_gives_bit_identical_ai_in_separate_processes():
    a, c = _determinism_run([5, 6])      # two processes: the second draws seed 6 before seed 5
    c2, b = _determinism_run([6, 5])
    assert a == b and c == c2                      # repr of every float, i.e. to the last bit
    va, vc = eval(a), eval(c)
    assert len(va) == 6 and all(0.0 <= v <= 100.0 for v in va)
    assert va[0] == va[2]                          # fast path == dense reference path
    assert va != vc                                # another seed changes the draws


def _human_train_cells(fm):
    Ytr, _ = fm.human_set("train")
    return occupied(fm.project(Ytr), fm.grid).numpy()


@pytest.fixture(scope="module")
def grid_slack(fm):
    """AI of the human training set, and what the grid allows above it: the confidence share of the
    cells no training pose occupies (a hand can add at most these to the training set's cells)."""
    occ = _human_train_cells(fm)
    c = np.asarray(fm.confidence)
    return fm.ai(fm.human_set("train")[0]), 100.0 * c[~occ].sum() / c.sum(), occ


_SPACE = DesignSpace({})


@st.composite
def _design_values(draw):
    v = {}
    for p in _SPACE.sampled:
        if p.kind == "float":
            v[p.name] = draw(st.floats(p.low, p.high, allow_nan=False, allow_infinity=False))
        elif p.kind == "int":
            v[p.name] = draw(st.integers(int(p.low), int(p.high)))
        else:
            v[p.name] = draw(st.sampled_from(list(p.choices)))
    return v


@settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture,
                                                                  HealthCheck.too_slow])
@given(values=_design_values(), seed=st.integers(0, 2 ** 31 - 1), perm_seed=st.integers(0, 2 ** 31 - 1))
def test_ai_of_random_valid_designs_is_bounded_and_order_free(fm, grid_slack, values, seed, perm_seed):
    ai_train, slack, train_cells = grid_slack
    try:
        d = _SPACE.build(values, Sampling("random", n=400))
    except DesignError:   # e.g. every digit without joints: not a valid design
        assume(False)
    model = HandModel.from_spec(d.spec)
    act = d.spec.actuation
    u = sample_actuators(act, d.spec.sampling, seed=seed)
    Y = poses_of(model, act, u, d.spec.hand_length, fm)
    ai = fm.ai(Y, fast=True)
    assert np.isfinite(ai) and 0.0 <= ai <= 100.0
    # reordering the samples changes nothing, to the last bit
    perm = np.random.default_rng(perm_seed).permutation(len(u))
    assert fm.ai(poses_of(model, act, u[perm], d.spec.hand_length, fm), fast=True) == ai
    # the dense reference projection's cells give the same AI
    cells = occupied(fm.project(Y), fm.grid).numpy()
    c = np.asarray(fm.confidence)
    assert ai == pytest.approx(100.0 * c[cells].sum() / c.sum(), abs=1e-9)
    # above the human training set only by the cells the training set leaves empty: what this hand
    # occupies there, and never more than the grid holds there
    gain = 100.0 * c[cells & ~train_cells].sum() / c.sum()
    assert ai <= ai_train + gain + 1e-9
    assert ai <= ai_train + slack + 1e-9
