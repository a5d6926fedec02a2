#!/usr/bin/env bash
# The main job on the bundled default data, end to end: synthesize a dataset from the builtin URDF
# object models, validate it, export the training tensors, train VMRN (`compact`) for a bounded
# time, predict on the test split, evaluate with the published metrics, and write a report (the
# metrics table, the training curves and test images drawn with their predictions) in the run
# folder. About 10 minutes on 2 cores after the build (8 of them training).
#
#   scripts/demo.sh [--minutes M] [--images N] [--out DIR] [--optimizer sgd|adam]
#                   [--no-class-head] [--lambda X|pairs] [--assign iou|atss]
#
# Defaults: 8 minutes of training with `vmrn train`'s defaults (the project's best recipe:
# docs/results.md; the last four options are vmrn train's, passed on), 1500 images (1350
# trainval, 150 test; another 100, of another seed, for the validation after every epoch),
# everything in build/main-job (replaced).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
minutes=8
images=1500
out=build/main-job
train_flags=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --minutes) minutes="$2"; shift 2 ;;
    --images) images="$2"; shift 2 ;;
    --optimizer | --lambda | --assign) train_flags+=("$1" "$2"); shift 2 ;;
    --no-class-head) train_flags+=("$1"); shift ;;
    --out) out="$2"; shift 2 ;;
    *) echo "usage: $0 [--minutes M] [--images N] [--out DIR] [--optimizer sgd|adam] [--no-class-head] [--lambda X|pairs] [--assign iou|atss]" >&2; exit 2 ;;
  esac
done
start=$(date +%s)
echo "== building vmrd and vmrn (scripts/build.sh)"
bash scripts/build.sh --target vmrd vmrn >/dev/null
vmrd=build/apps/vmrd/vmrd
vmrn=build/apps/vmrn/vmrn
built=$(date +%s)
rm -rf "$out"
mkdir -p "$out"
data="$out/data"
val="$out/val"
run="$out/run"

step() { echo; echo "== $*"; }

step "vmrd synth $data --images $images --seed 1 (synthetic scenes from the builtin URDF models)"
"$vmrd" synth "$data" --images "$images" --seed 1
step "vmrd synth $val --images 100 --seed 3 (validation images of another seed)"
"$vmrd" synth "$val" --images 100 --seed 3
step "vmrd validate $data"
"$vmrd" validate "$data"
step "vmrd stats $data"
"$vmrd" stats "$data"
step "vmrd export-tensors (trainval and validation, 300x300)"
"$vmrd" export-tensors "$data" --split trainval -o "$out/train.h5"
"$vmrd" export-tensors "$val" -o "$out/val.h5"
# vmrn train's defaults are the recipe docs/results.md measured best.
step "vmrn train --minutes $minutes --seed 1 ${train_flags[*]:-} (validation after every epoch)"
"$vmrn" train --data "$out/train.h5" --val "$out/val.h5" --out "$run" --minutes "$minutes" \
  --seed 1 "${train_flags[@]}"
step "vmrn predict on the test split"
"$vmrn" predict --model "$run" --data "$data" --split test -o "$run/predictions.json"
step "vmrd eval $data --split test (the published metrics)"
"$vmrd" eval "$data" --split test --pred "$run/predictions.json"
step "vmrn bench (latency per image at batch 1, on a test image)"
"$vmrn" bench --model "$run" --data "$out/val.h5" --runs 10 | tee "$run/bench.txt"
step "vmrn report"
"$vmrn" report --run "$run" --data "$data" --split test --pred "$run/predictions.json"
end=$(date +%s)
echo
echo "main job: $((end - built)) s after a $((built - start)) s build; the report is $run/report.md"
