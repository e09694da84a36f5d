"""The notebooks in notebooks/ run from top to bottom and show what they claim.

Each notebook is executed with nbclient in a kernel of this interpreter (a kernel spec written
to a temporary folder, so neither a user's nor the environment's ``python3`` spec is used), from
the notebooks/ folder as Jupyter would; the last notebook cell defines ``summary``, which an
appended cell prints as JSON for the assertions.  Nothing is written back and no committed file
under results/ may change.

``python tests/test_notebooks.py`` executes both notebooks and writes them back with their
outputs (what is committed).
"""
from __future__ import annotations

import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = ROOT / "notebooks"
KERNEL = "handopt-python"


def _kernel_manager(spec_dir: Path):
    """A kernel manager whose only kernel spec runs ipykernel in this interpreter."""
    from ipykernel.kernelspec import write_kernel_spec
    from jupyter_client.kernelspec import KernelSpecManager
    from jupyter_client.manager import KernelManager

    write_kernel_spec(spec_dir / KERNEL)  # argv: sys.executable -m ipykernel_launcher
    ksm = KernelSpecManager(kernel_dirs=[str(spec_dir)], ensure_native_kernel=False)
    return KernelManager(kernel_name=KERNEL, kernel_spec_manager=ksm)


def execute(path: Path, extra_source: str | None = None, timeout: int = 600):
    """Execute the notebook at ``path`` (from its folder; handopt importable from this checkout);
    ``extra_source``: a cell appended for the run.  Returns the executed notebook."""
    from nbclient import NotebookClient

    nb = nbformat.read(path, as_version=4)
    if extra_source:
        nb.cells.append(nbformat.v4.new_code_cell(extra_source))
    env_path = os.environ.get("PYTHONPATH")
    os.environ["PYTHONPATH"] = str(ROOT) + (os.pathsep + env_path if env_path else "")
    os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
    # tqdm.auto (imported by a dependency) warns in a kernel without ipywidgets, naming the environment's
    # own path in the committed output: the warning says nothing about the notebook
    warn = os.environ.get("PYTHONWARNINGS")
    os.environ["PYTHONWARNINGS"] = ",".join(filter(None, [warn, "ignore:IProgress not found"]))
    try:
        with tempfile.TemporaryDirectory() as spec_dir:
            client = NotebookClient(nb, km=_kernel_manager(Path(spec_dir)), timeout=timeout, record_timing=False,
                                    resources={"metadata": {"path": str(path.parent)}})
            client.execute()
    finally:
        if warn is None:
            os.environ.pop("PYTHONWARNINGS")
        else:
            os.environ["PYTHONWARNINGS"] = warn
        if env_path is None:
            os.environ.pop("PYTHONPATH")
        else:
            os.environ["PYTHONPATH"] = env_path
    return nb


def _results_state():
    """Size and mtime of the committed files under results/ (every file there outside a git checkout)."""
    try:
        out = subprocess.run(["git", "ls-files", "-z", "results"], cwd=ROOT, capture_output=True, check=True).stdout
        files = [ROOT / f for f in out.decode().split("\0") if f]
    except (OSError, subprocess.CalledProcessError):
        files = [p for p in (ROOT / "results").rglob("*") if p.is_file()]
    return {p.relative_to(ROOT): (p.stat().st_size, p.stat().st_mtime_ns) for p in files if p.is_file()}


def _run(name: str):
    """Execute notebooks/NAME.ipynb; returns (its summary, the executed notebook)."""
    before = _results_state()
    nb = execute(NOTEBOOKS / f"{name}.ipynb", "import json\nprint(json.dumps(summary, default=float))")
    after = _results_state()
    changed = {p for p, s in before.items() if after.get(p) != s}
    assert not changed, f"{name} changed files under results/: {sorted(map(str, changed))}"
    out = nb.cells[-1].outputs
    text = "".join(o.get("text", "") for o in out if o.get("output_type") == "stream" and o.get("name") == "stdout")
    return json.loads(text), nb


def _png_outputs(nb) -> int:
    return sum("image/png" in o.get("data", {}) for c in nb.cells if c.cell_type == "code" for o in c.outputs)


def _errors(nb) -> list:
    return [o for c in nb.cells if c.cell_type == "code" for o in c.outputs if o.get("output_type") == "error"]


@pytest.mark.slow  # over 5 s on 2 busy cores
def test_score_a_hand_notebook():
    summary, nb = _run("01_score_a_hand")
    assert not _errors(nb)
    from handopt.hands.reference import get_hand
    from handopt.manifold.frozen import load_default
    from handopt.measures.evaluate import score_spec

    fm = load_default()
    ref = summary["reference_ai"]
    assert set(ref) >= {"sensorhand", "sensorhand-5dof", "michelangelo", "michelangelo-5dof", "frh4", "human"}
    # the notebook's values recomputed here by the library (seed 0, each hand's own sampling), not
    # read from results/paper_table.csv (which the code writes); FRH-4 is scored at the length its
    # sweep picks (handopt reproduce): not recomputed here
    for hand in ("sensorhand", "sensorhand-5dof", "michelangelo", "michelangelo-5dof"):
        sc = score_spec(get_hand(hand), fm, seed=0)
        assert summary["reference_samples"][hand] == sc.n_samples, hand
        assert ref[hand] == pytest.approx(sc.ai, rel=1e-9), hand
    assert summary["human_test_ai"] == pytest.approx(fm.ai(fm.extras["Y_test"]), rel=1e-9)
    assert max(v for k, v in ref.items() if k != "human") < summary["human_test_ai"]
    # the URDF hand re-scores through the importer to the AI its study recorded
    assert summary["urdf_samples"] == 20000
    assert summary["urdf_ai"] == pytest.approx(summary["urdf_recorded_ai"], abs=1e-9)
    assert summary["urdf_ai"] > ref["michelangelo"]
    assert _png_outputs(nb) >= 3  # latent space, two projections


@pytest.mark.slow  # over 5 s on 2 busy cores
def test_design_study_notebook():
    summary, nb = _run("02_design_study")
    try:
        assert not _errors(nb)
        refined = summary["refined"]
        improved = [r for r in refined if r["improved"]]
        # the study's 12 trials, one per improved refinement on top
        assert summary["n_trials"] == 12 + len(improved)
        assert len(improved) + 2 <= summary["n_complete"] <= summary["n_trials"]
        front = summary["front"]
        assert front and all(1 <= k <= 3 for _, k, _ in front)
        assert [k for _, k, _ in front] == sorted(k for _, k, _ in front)
        assert [ai for _, _, ai in front] == sorted(ai for _, _, ai in front)
        assert sorted(r["trial"] for r in refined) == sorted(n for n, _, _ in front)
        for r in refined:
            # refinement starts from the stored design (same samples, same AI) and never loses AI
            assert r["ai_start"] == pytest.approx(r["ai_parent"], abs=1e-9)
            assert r["ai_refined"] >= r["ai_start"]
            assert (r["new_trial"] is not None) == r["improved"]
        # the exported best design re-scores from its URDF to the trial's AI
        assert summary["exported_ai"] == pytest.approx(summary["best_ai"], abs=1e-12)
        assert summary["rescored_ai"] == pytest.approx(summary["exported_ai"], abs=1e-9)
        assert math.isfinite(summary["rescored_ai"]) and summary["rescored_ai"] > 1.0
        assert _png_outputs(nb) >= 2  # Pareto front, rendering
    finally:
        shutil.rmtree(summary["work"], ignore_errors=True)


if __name__ == "__main__":
    for p in sorted(NOTEBOOKS.glob("*.ipynb")) if len(sys.argv) < 2 else map(Path, sys.argv[1:]):
        nbformat.write(execute(p), p)
        print(f"executed {p}")
