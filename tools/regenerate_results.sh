#!/usr/bin/env bash
# Regenerates everything under results/ from the shipped manifold, in dependency order.
# Run from the repository root in an installed environment (see README). About an hour and a half
# on two cores (the design studies about 20 minutes, the grasp tests of the fronts and the
# benches most of the rest). Studies go to results/studies.journal (not committed).
set -euo pipefail
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
R=results
H="python -m handopt.cli"

# the human reference and the manifold's figures
$H dataset check --out $R/human_realism.json --figure $R/human_realism.png
python -c "from handopt.reports.plots import plot_human_postures; plot_human_postures('$R/human_postures.png')"
$H manifold show -o $R/latent_space.png
python -c "from handopt.manifold.diagnostics import grasp_clusters; from handopt.manifold.frozen import load_default
grasp_clusters(load_default()).to_csv('$R/latent_clusters.csv', index=False)"
# (the model-selection sweep, about 30 min on 2 threads; the shipped table adds all-centre fits at 1, 2 and 4:
#  $H manifold sweep --gammas 0.35 0.5 0.7 1 1.4 2 2.8 4 5.6 --out $R/manifold_sweep.csv;
#  results/manifold_sweep_reference_hands.csv, the reference hands scored on each model of that sweep,
#  is made by no command and is not regenerated here)

# the paper's table and figures, the reference hands' grasp reach
$H reproduce --physics
for h in sensorhand michelangelo michelangelo-5dof frh4 human; do
  $H score $h --grasps --grasps-plot $R/grasp_reach_$h.png --json > $R/grasp_reach_$h.json
done
$H render michelangelo -o $R/render_michelangelo.png
$H render frh4 -o $R/render_frh4.png
$H render human -o $R/render_human.png

# design studies (two at a time on two cores), refinement, fronts, tables
for s in robot_hand faithful_hand prosthesis robot_hand_nsga2 two_drives capability_hand; do
  $H study run studies/$s.yaml
done
T=$(mktemp -d)
$H refine studies/robot_hand.yaml --trials pareto --objective ai_faithful -o $T/robot_hand.csv
$H refine studies/faithful_hand.yaml --trials pareto -o $T/faithful_hand.csv
$H refine studies/prosthesis.yaml --trials pareto --objective ai_faithful -o $T/prosthesis.csv
$H refine studies/two_drives.yaml --trials best --objective ai_faithful -o $T/two_drives.csv
# the capability study's front climbs the soft capability AI (docs/concepts/capability-ai.md); an improved
# design joins the study with its capability AI computed
$H refine studies/capability_hand.yaml --trials pareto --objective ai_capability -o $T/capability_hand.csv
# soft against hard capability over random designs, and that refinement of the capability study's front
# (before its improved designs joined it): results/capability_refine.csv + .png
python tools/capability_refine.py --refine-csv $T/capability_hand.csv --out $R/capability_refine.png
python - "$T" <<'PY'
import sys, pandas as pd
from handopt.study.refine import plot_refinements
parts = []
for s in ("robot_hand", "faithful_hand", "prosthesis", "two_drives", "capability_hand"):
    t = pd.read_csv(f"{sys.argv[1]}/{s}.csv"); t.insert(0, "study", s); parts.append(t)
t = pd.concat(parts); t.to_csv("results/refine_pareto.csv", index=False)
plot_refinements(t.to_dict("records"), "results/refine_pareto.png",
                 title="Pareto designs refined on the soft faithful AI (40 steps)",
                 ylabel="hard faithful AI [%] (study sampling)")
PY
# every front design: grasps reached, capability AI and grasps held in physics (recorded with the studies)
$H study pareto robot_hand faithful_hand prosthesis two_drives capability_hand --grasps --capability --physics \
  -o $R/study_fronts.png
$H study importance robot_hand -o $R/importance
$H export-urdf --study faithful_hand --trial best -o $R/robot_hand_best.urdf
$H export-urdf --study two_drives --trial best -o $R/robot_hand_best_2act.urdf
# the exported design as a user gets it: its tips, hand length and frames come from the actuation YAML
$H render $R/robot_hand_best.urdf --actuation $R/robot_hand_best.urdf.actuation.yaml --posture-fraction 0.6 --frames \
  -o $R/render_best_design.png
$H score $R/robot_hand_best.urdf --actuation $R/robot_hand_best.urdf.actuation.yaml \
  --grasps --grasps-plot $R/grasp_reach_best_design.png --json > $R/grasp_reach_best_design.json

# grasps held in physics by the exported best designs (seed 0)
$H grasp-test $R/robot_hand_best.urdf --actuation $R/robot_hand_best.urdf.actuation.yaml --json \
  > $R/grasps_held_best_design.json
$H grasp-test $R/robot_hand_best_2act.urdf --actuation $R/robot_hand_best_2act.urdf.actuation.yaml --json \
  > $R/grasps_held_best_design_2act.json

# grasps held in physics: the seed spread of the grasp test (handopt grasp-test) on three hands
python tools/grasp_seeds.py --hands michelangelo sensorhand frh4 --seeds 0 1 2 3 4 5 6 7 8 9 -o $R/grasps_held_seeds.png

# the gallery of third-party hands (hands/third_party/): results/gallery.csv and results/gallery/*.png
$H gallery --samples 20000 --physics -o $R/gallery.csv --render-dir $R/gallery
$H grasp-test human --workers 2 --json > $R/grasps_held_human.json

# couplings, the soft-AI surrogate, performance
$H coupling studies/robot_hand.yaml --actuators 2 -o $R/coupling_fit_2act.yaml
$H coupling studies/robot_hand.yaml --actuators 3 -o $R/coupling_fit_3act.yaml
$H surrogate studies/robot_hand.yaml -o $R/soft_vs_hard.png
$H surrogate studies/robot_hand.yaml --population template -o $R/soft_vs_hard_template.png
# bench.json, bench_noamx.json, bench_avx2.json and bench_soft.json were measured on an Intel Xeon with AMX
# (Sapphire Rapids): rerun them only on such a CPU, so that their figures keep the CPU they name
if grep -q amx_tile /proc/cpuinfo; then
  OMP_NUM_THREADS=2 $H bench --parts projection evaluation -o $R/bench.json
  OMP_NUM_THREADS=2 HANDOPT_AMX=0 $H bench --parts projection evaluation -o $R/bench_noamx.json
  OMP_NUM_THREADS=2 HANDOPT_AMX=0 HANDOPT_AVX512=0 ATEN_CPU_CAPABILITY=avx2 MKL_ENABLE_INSTRUCTIONS=AVX2 \
    $H bench --parts projection evaluation -o $R/bench_avx2.json
  OMP_NUM_THREADS=2 $H bench --parts soft -o $R/bench_soft.json
fi
# on a CPU with AVX2 and no AVX-512 (AMD EPYC): the automatic projector choice measured there
OMP_NUM_THREADS=2 $H bench --parts projection -o $R/bench_epyc_avx2.json
# the quick bench's projection: its first set (the human test set) against the others' median
OMP_NUM_THREADS=2 $H bench --quick --parts projection -o $R/bench_quick_projection.json
OMP_NUM_THREADS=2 $H bench --parts capability -o $R/bench_capability.json
OMP_NUM_THREADS=2 $H bench --parts physics -o $R/bench_physics.json
OMP_NUM_THREADS=2 $H bench --parts build -o $R/bench_build.json
OMP_NUM_THREADS=2 $H bench --parts memory -o $R/bench_memory.json
# capability AI against drives: reference hands, human model, shipped designs, the gallery (right hands) and
# every front design of the example studies
$H capability --studies robot_hand faithful_hand prosthesis robot_hand_nsga2 two_drives capability_hand \
  -o $R/capability_drives.png
# the study tables, after the capability report has recorded the NSGA-II study's front capability
for s in robot_hand faithful_hand prosthesis robot_hand_nsga2 two_drives capability_hand; do
  $H study table $s -o $R/study_$s.csv
done
python tests/test_notebooks.py   # re-executes the notebooks in place

# how far the reference can be trusted: the shipped manifold against one rebuilt from another dataset seed
OMP_NUM_THREADS=1 $H manifold build --seed 2014 --out $R/../manifold_seed2014.npz
$H manifold compare manifold_seed2014.npz -o $R/manifold_compare_seed2014.png --json-out $R/manifold_compare_seed2014.json
python tools/make_glove_example.py   # the example glove table and mapping under tests/data/
