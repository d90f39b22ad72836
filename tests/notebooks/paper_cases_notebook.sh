#!/usr/bin/env bash
# Executes notebooks/paper_cases.ipynb headless on the reduced set of the paper's cases (FLOATDYN_REDUCED=1),
# so the notebook cannot rot. Arguments: the floatdyn executable and the source directory.
set -euo pipefail
floatdyn=$1
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$source_dir/notebooks"
FLOATDYN_BIN="$floatdyn" FLOATDYN_FIGURES="$work" FLOATDYN_REDUCED=1 \
  /usr/bin/jupyter nbconvert --to notebook --execute --ExecutePreprocessor.timeout=900 \
  --output "$work/executed.ipynb" paper_cases.ipynb
for figure in paper_fig5_6_decay paper_fig7_sway_radiation paper_fig8_rao_dynpre paper_fig9_force_components \
              paper_fig10_psd paper_fig11_tension_series paper_fig12_tension_rao; do
  test -s "$work/$figure.png"
done
