#!/usr/bin/env bash
# Runs a small convergence study and executes notebooks/convergence.ipynb on it headless, so the notebook
# cannot rot. Arguments: the floatdyn executable and the source directory.
set -euo pipefail
floatdyn=$1
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$floatdyn" study convergence "$source_dir/validation/cases/oc4-semi-regular.yaml" \
  --set simulation.duration=40 --set simulation.output_dt=0.4 \
  --integrators newmark,hht,ida,cvode,esdirk --dt 0.4,0.2,0.1 --rtol 1e-4,1e-5,1e-6 --reference ida:1e-9 \
  -o "$work/study.h5"
FLOATDYN_STUDY="$work/study.h5" FLOATDYN_FIGURES="$work" \
  /usr/bin/jupyter nbconvert --to notebook --execute --ExecutePreprocessor.timeout=300 \
  --output "$work/executed.ipynb" "$source_dir/notebooks/convergence.ipynb"
test -s "$work/work_precision.png"
