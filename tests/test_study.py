import json

import numpy as np
import optuna
import pytest
import yaml

from handopt.cli import main
from handopt.study.export import score_export, select_trial
from handopt.core.spec import DIGITS
from handopt.reports.study_plots import plot_pareto
from handopt.study import (
    StudyError,
    front_ai_actuators,
    load_config,
    load_study,
    make_storage,
    n_finished,
    open_study,
    reference_points,
    run_study,
    trials_table,
)

optuna.logging.set_verbosity(optuna.logging.WARNING)


pytestmark = pytest.mark.usefixtures("one_thread")


@pytest.fixture(scope="module")
def manifold():
    # the shipped manifold is part of the package: missing or corrupted, every test here fails (no skip)
    from handopt.manifold.frozen import load_default

    return load_default()


def _cfg(**over):
    base = {"name": "t", "seed": 7, "n_trials": 4, "objectives": ["ai", "actuators"],
            "sampler": {"name": "nsga2", "population_size": 2}, "sampling": {"scheme": "random", "n": 300},
            "design": {"actuators": [1, 3]}}
    base.update(over)
    return load_config(base)


def _summary(study):
    return [(t.number, t.state.name, t.params, t.values, t.user_attrs.get("ai"), t.user_attrs.get("fail_reason"))
            for t in study.trials]


def test_same_seed_gives_the_same_study(manifold):
    cfg = _cfg()
    a = run_study(cfg, storage=":memory:", manifold=manifold, progress=False)
    b = run_study(cfg, storage=":memory:", manifold=manifold, progress=False)
    assert len(a.trials) == 4 and n_finished(a) == 4
    assert _summary(a) == _summary(b)                       # params, objective values and AI to the last digit
    c = run_study(_cfg(seed=8), storage=":memory:", manifold=manifold, progress=False)
    assert _summary(c) != _summary(a)
    for t in a.trials:
        if t.state.name == "COMPLETE":
            ua = t.user_attrs
            assert t.values == [ua["ai"], ua["n_actuators"]]
            assert ua["sample_seed"] == 7 + t.number and ua["n_samples"] == 300
            assert ua["manifold_hash"] == manifold.content_hash
            assert ua["seconds"] >= ua["seconds_score"] > 0
            assert 1 <= ua["n_actuators"] <= 3 and sum(ua["joints_per_digit"].values()) == ua["n_joints"]
            # the stored spec reproduces the trial's AI
            from handopt.study.export import trial_spec
            from handopt.measures.evaluate import score_spec

            assert score_spec(trial_spec(t), manifold, seed=ua["sample_seed"], n_samples=300).ai == ua["ai"]


def test_invalid_design_is_a_failed_trial_with_its_reason_and_the_study_goes_on(manifold):
    cfg = _cfg(n_trials=3, design={"actuators": [1, 2], "actuator_range_deg": [60.0, 90.0],
                                   "digits": {"thumb": {"j1": {"ratio": [0.3, 2.0]}}}},
               sampler={"name": "tpe", "n_startup_trials": 5})
    storage = make_storage(":memory:")
    study = open_study(cfg, storage)
    study.enqueue_trial({"thumb_n_joints": 4, "thumb_j1_ratio": 2.0, "thumb_j1_start_deg": 0.0,
                         "a0_range_deg": 90.0, "a1_range_deg": 90.0})
    study.enqueue_trial({"thumb_n_joints": 0})
    study = run_study(cfg, storage=storage, manifold=manifold, progress=False)
    t0 = study.trials[0]
    assert t0.state == optuna.trial.TrialState.FAIL
    assert "joint thumb_j1" in t0.user_attrs["fail_reason"] and "sweeps 0.0..180.0 deg" in t0.user_attrs["fail_reason"]
    assert study.trials[1].state == optuna.trial.TrialState.COMPLETE   # the study went on
    assert len(study.trials) == 3 and n_finished(study) == 3
    table = trials_table(study)
    assert table.loc[0, "state"] == "FAIL" and "thumb_j1" in table.loc[0, "fail_reason"]
    # --n-trials is the total: topping up to 5 runs exactly two more trials
    study = run_study(cfg, n_trials=5, storage=storage, manifold=manifold, progress=False)
    assert len(study.trials) == 5
    study = run_study(cfg, n_trials=5, storage=storage, manifold=manifold, progress=False)
    assert len(study.trials) == 5


@pytest.mark.slow  # over 5 s on 2 busy cores
def test_interrupted_trials_are_not_counted(manifold, tmp_path):
    cfg = _cfg(n_trials=2, sampler={"name": "random"})
    url = f"sqlite:///{tmp_path / 's.db'}"
    study = open_study(cfg, url)
    t = study.ask()  # a trial of a process that died
    t.set_user_attr("pid", 2 ** 22 + 12345)
    import socket

    t.set_user_attr("host", socket.gethostname())
    study = run_study(cfg, storage=url, manifold=manifold, progress=False)
    states = [x.state.name for x in study.trials]
    assert states[0] == "FAIL" and study.trials[0].user_attrs["interrupted"] is True
    assert states[1:] == ["COMPLETE", "COMPLETE"] and n_finished(study) == 2


def test_config_errors_name_the_field(tmp_path):
    with pytest.raises(StudyError, match=r"objectives: .*first objective must be 'ai'"):
        load_config({"name": "x", "objectives": ["actuators", "ai"]})
    with pytest.raises(StudyError, match=r"sampler.name"):
        load_config({"name": "x", "sampler": {"name": "cmaes"}})
    with pytest.raises(StudyError, match=r"bogus: Extra inputs are not permitted"):
        load_config({"name": "x", "bogus": 1})
    with pytest.raises(StudyError, match=r"design.digits.index.n_joints: allowed 0..4"):
        load_config({"name": "x", "design": {"digits": {"index": {"n_joints": [0, 6]}}}})
    p = tmp_path / "named_by_file.yaml"
    p.write_text(yaml.safe_dump({"n_trials": 3}))
    assert load_config(p).name == "named_by_file"
    # a stored study refuses a changed config
    storage = make_storage(":memory:")
    open_study(_cfg(), storage)
    with pytest.raises(StudyError, match="different config"):
        open_study(_cfg(sampling={"scheme": "random", "n": 400}), storage)


def test_front_table_and_pareto_plot(manifold, tmp_path):
    cfg = _cfg(n_trials=5, enqueue_template=True, template_neighbours=1, objectives=["ai", "actuators", "joints"],
               sampler={"name": "tpe", "n_startup_trials": 3})
    study = run_study(cfg, storage=":memory:", manifold=manifold, progress=False)
    done = [t for t in study.trials if t.state.name == "COMPLETE"]
    assert [t.user_attrs["n_actuators"] for t in done[:3]] == [1, 2, 3]   # templates at 1..3 actuators
    front = front_ai_actuators(done)
    ks = [t.user_attrs["n_actuators"] for t in front]
    ais = [t.user_attrs["ai"] for t in front]
    assert ks == sorted(ks) and ais == sorted(ais) and len(set(ks)) == len(ks)
    for t in done:  # nothing dominates a front member
        for f in front:
            assert not (t.user_attrs["n_actuators"] <= f.user_attrs["n_actuators"]
                        and t.user_attrs["ai"] > f.user_attrs["ai"])
    df = trials_table(study)
    assert list(df.number) == list(range(5)) and df.front.sum() == len(front)
    assert list(df.seed_design[:5]) == ["template"] * 3 + ["neighbour", ""]
    space = cfg.space()
    nb, tp = study.trials[3].params, space.template(study.trials[3].params["n_actuators"])
    assert nb != tp and all(nb[k] == tp[k] for k in nb if space.by_name[k].kind != "float")
    for k, x in nb.items():
        space.by_name[k].check(x)
    assert {"ai", "n_actuators", "n_joints", "manifold_hash", "seconds", "param_thumb_yaw_deg"} <= set(df.columns)
    with pytest.warns(UserWarning, match="reference hand 'no-such-hand' skipped: unknown reference hand"):
        refs = reference_points(manifold, n_samples=200, names=["sensorhand", "no-such-hand"])
    assert [r["hand"] for r in refs] == ["sensorhand"] and refs[0]["n_actuators"] == 1
    out = plot_pareto([study, study], tmp_path / "front.png", refs)
    assert out.stat().st_size > 10_000


@pytest.mark.slow  # over 5 s on 2 busy cores
def test_cli_run_export_and_rescore_reproduce_the_trial_ai(manifold, tmp_path, capsys, monkeypatch):
    import yourdfpy
    import pytorch_kinematics as pk

    cfgp = tmp_path / "tiny.yaml"
    cfgp.write_text(yaml.safe_dump({"name": "tiny", "seed": 2, "n_trials": 2, "enqueue_template": True,
                                    "sampler": {"name": "random"}, "sampling": {"scheme": "random", "n": 1500},
                                    "design": {"actuators": [2, 3]}}))
    url = f"sqlite:///{tmp_path / 'studies.db'}"
    assert main(["study", "run", str(cfgp), "--storage", url, "--study", "tiny-a", "--json"]) == 0
    res = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert res["study"] == "tiny-a" and res["finished"] == 2
    urdf = tmp_path / "best.urdf"
    assert main(["export-urdf", "--study", "tiny-a", "--trial", "best", "-o", str(urdf), "--storage", url,
                 "--json"]) == 0
    exp = json.loads(capsys.readouterr().out)
    side = tmp_path / "best.urdf.actuation.yaml"
    meta = yaml.safe_load(side.read_text())
    study = load_study("tiny-a", url)
    best = select_trial(study, "best")
    assert exp["trial"] == best.number and meta["ai"] == best.user_attrs["ai"]
    # re-score through the CLI exactly as the sidecar says
    args = meta["score_command"].split()[2:] + ["--json"]
    assert main(["score"] + args) == 0
    rescored = json.loads(capsys.readouterr().out)
    assert abs(rescored["ai"] - best.user_attrs["ai"]) < 0.05
    assert abs(score_export(urdf, manifold) - best.user_attrs["ai"]) < 0.05
    # loadable by pytorch-kinematics and yourdfpy, with mimic joints for the shared drives
    chain = pk.build_chain_from_urdf(urdf.read_text())
    assert len(chain.get_joint_parameter_names()) == best.user_attrs["n_joints"]
    robot = yourdfpy.URDF.load(str(urdf), load_meshes=False, build_scene_graph=True)
    assert len(robot.actuated_joint_names) == best.user_attrs["n_actuators"]
    assert {f"{d}_tip" for d in DIGITS} <= set(robot.link_map)
    spec_joints = {j["name"]: j for j in json.loads(best.user_attrs["spec"])["joints"]}
    for name, j in robot.joint_map.items():
        if j.type == "revolute":
            assert j.limit.lower == pytest.approx(spec_joints[name]["lower"])
            assert j.limit.upper == pytest.approx(spec_joints[name]["upper"])
            np.testing.assert_allclose(j.axis, spec_joints[name]["axis"])
    assert any(link.visuals and link.collisions for link in robot.link_map.values())
    # exporting a failed or missing trial says why
    with pytest.raises(StudyError, match="no trial 99"):
        select_trial(study, 99)
    assert main(["export-urdf", "--study", "nope", "-o", str(urdf), "--storage", url]) == 2
    assert "no study 'nope'" in capsys.readouterr().err
    # table and pareto commands
    csv = tmp_path / "t.csv"
    assert main(["study", "table", "tiny-a", "-o", str(csv), "--storage", url]) == 0
    assert csv.read_text().count("\n") == 3
    png = tmp_path / "p.png"
    assert main(["study", "pareto", "tiny-a", "-o", str(png), "--storage", url, "--no-refs"]) == 0
    assert png.exists()


def test_enqueued_templates_are_nsga2_parents(manifold):
    cfg = _cfg(n_trials=4, enqueue_template=True, sampler={"name": "nsga2", "population_size": 3},
               sampling={"scheme": "random", "n": 200})
    study = run_study(cfg, storage=":memory:", manifold=manifold, progress=False)
    gen = [t.system_attrs.get("NSGAIISampler:generation") for t in study.trials]
    assert gen == [0, 0, 0, 1]            # the templates are NSGA-II's first generation
    assert [t.user_attrs["seed_design"] for t in study.trials[:3]] == ["template"] * 3


def test_front_records_compute_each_front_design_once_and_read_back(monkeypatch):
    """record_front_grasps / record_front_capability / record_front_held: only the AI-vs-actuators front is scored, a
    design with its own recorded value is skipped, a second call scores nothing, and trial_grasps /
    trial_capability read the record back (the trial's own attribute first)."""
    import dataclasses

    import optuna

    from handopt.study import registry
    from handopt.study import results as R

    def compute(name, fn):   # the measure's registry entry computed by fn
        monkeypatch.setitem(registry.MEASURES, name, dataclasses.replace(registry.MEASURES[name], compute=fn))

    study = optuna.create_study(directions=["maximize", "minimize"])
    for number, (ai, k, own) in enumerate([(10.0, 1, None), (30.0, 2, 7), (20.0, 3, None), (40.0, 3, None)]):
        attrs = {"ai": ai, "n_actuators": k, "spec": "{}"} | ({} if own is None else {"grasps_reached": own})
        study.add_trial(optuna.trial.create_trial(values=[ai, k], user_attrs=attrs))
    monkeypatch.setattr(R, "trial_spec", lambda t: t.number)   # the "spec" is the trial number
    calls = []
    compute("grasps_reached", lambda spec, fm: calls.append(spec) or {"grasps_reached": 10 + spec})
    compute("ai_capability", lambda spec, fm: {"ai_capability": 0.5 * spec})
    front = [t.number for t in R.front_ai_actuators(R.completed(study))]
    assert front == [0, 1, 3]                                    # trial 2 is beaten by trial 3
    assert R.record_front_grasps(study, None) == 2 and calls == [0, 3]   # trial 1 has its own value
    assert R.record_front_grasps(study, None) == 0 and calls == [0, 3]
    t = {x.number: x for x in study.get_trials()}
    assert [R.trial_grasps(study, t[n]) for n in (0, 1, 2, 3)] == [10, 7, None, 13]
    assert R.record_front_capability(study, None) == 3
    assert [R.trial_capability(study, t[n]) for n in (0, 1, 2, 3)] == [0.0, 0.5, None, 1.5]
    from handopt.physics.grasp import PROTOCOL

    version = {"grasp_protocol": PROTOCOL}
    compute("grasps_held", lambda spec, fm: {"grasps_held": 20 + spec, "grasps_held_ids": []} | version)
    study2 = optuna.create_study(directions=["maximize", "minimize"])
    for number, (ai, k, own) in enumerate([(10.0, 1, 4), (30.0, 2, None), (20.0, 3, None), (40.0, 3, None)]):
        attrs = {"ai": ai, "n_actuators": k, "spec": "{}"} | ({} if own is None else {"grasps_held": own} | version)
        study2.add_trial(optuna.trial.create_trial(values=[ai, k], user_attrs=attrs))
    assert R.record_front_held(study2, None) == 2 and R.record_front_held(study2, None) == 0
    t2 = {x.number: x for x in study2.get_trials()}
    assert [R.trial_held(study2, t2[n]) for n in (0, 1, 2, 3)] == [4, 21, None, 23]
    assert R.trials_table(study2)["grasps_held"].tolist()[:2] == [4, 21]
    # records of another grasp test version (or of none: before versions) are recomputed, never read
    study3 = optuna.create_study(directions=["maximize", "minimize"])
    for ai, k, own in [(10.0, 1, {"grasps_held": 4}), (30.0, 2, {"grasps_held": 5, "grasp_protocol": PROTOCOL - 1})]:
        study3.add_trial(optuna.trial.create_trial(values=[ai, k], user_attrs={"ai": ai, "n_actuators": k,
                                                                                "spec": "{}"} | own))
    study3.set_user_attr("front_held", {"0": {"grasps_held": 9, "grasp_protocol": PROTOCOL - 1}})
    t3 = {x.number: x for x in study3.get_trials()}
    assert [R.trial_held(study3, t3[n]) for n in (0, 1)] == [None, None]
    assert R.record_front_held(study3, None) == 2 and R.record_front_held(study3, None) == 0
    t3 = {x.number: x for x in study3.get_trials()}
    assert [R.trial_held(study3, t3[n]) for n in (0, 1)] == [20, 21]
