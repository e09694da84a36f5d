#!/usr/bin/env bash
# Regenerates the grasp test's results (grasps held) under results/ from the shipped manifold: the
# paper table's column (with the table), the gallery's column (with its rows and pictures), the exported
# best designs' grasp tests and the physics bench.  About 30 minutes on two cores.  The full
# regeneration (studies included) is tools/regenerate_results.sh.
set -euo pipefail
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
R=results
H="python -m handopt.cli"
$H reproduce --physics
$H gallery --samples 20000 --physics -o $R/gallery.csv --render-dir $R/gallery
$H grasp-test $R/robot_hand_best.urdf --actuation $R/robot_hand_best.urdf.actuation.yaml --workers 2 --json \
  > $R/grasps_held_best_design.json
$H grasp-test $R/robot_hand_best_2act.urdf --actuation $R/robot_hand_best_2act.urdf.actuation.yaml --workers 2 --json \
  > $R/grasps_held_best_design_2act.json
OMP_NUM_THREADS=2 $H bench --parts physics -o $R/bench_physics.json
