#!/usr/bin/env bash
# Writes what every vmrd and vmrn command prints and writes, on fixed inputs, into one folder, so
# that two builds can be compared file by file (a refactoring must leave them byte-identical):
#
#   scripts/outputs.sh BUILD_DIR OUT_DIR [RUN_DIR]
#   diff -r OUT_A OUT_B
#
# BUILD_DIR holds apps/vmrd/vmrd (and apps/vmrn/vmrn). The vmrn part needs a run folder made by
# `vmrn train` (RUN_DIR, copied before use, so that both builds read the same one); without it,
# or without a vmrn program, only the vmrd commands run. Timings and the paths of OUT_DIR are
# the only things that differ between two runs of one build; they are left out.
set -uo pipefail
build=$(realpath "$1")
out=$(realpath -m "$2")
run=${3:-}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
vmrd=$build/apps/vmrd/vmrd
vmrn=$build/apps/vmrn/vmrn
rm -rf "$out"
mkdir -p "$out"
cd "$out"

# Runs a command, keeping its stdout, stderr and exit status under NAME.{out,err,rc}, with OUT_DIR
# written as @OUT so that two output folders compare equal.
record() {
  local name=$1
  shift
  "$@" >"$name.out" 2>"$name.err"
  echo $? >"$name.rc"
  sed -i -E "s|$out|@OUT|g; s|$here|@REPO|g; s/\(([0-9.]+ s)[^)]*\)/(@TIME)/" "$name.out" "$name.err"
}

small=$here/tests/data/fixtures/vmrd-small
golden=$here/tests/data/fixtures/eval-golden
example=$here/tests/data/eval-example

record synth "$vmrd" synth data --images 24 --seed 7
record synth-urdf "$vmrd" synth data-urdf --images 3 --seed 3 --urdf
record validate "$vmrd" validate data
record validate-json "$vmrd" validate data --json
record validate-small-json "$vmrd" validate "$small" --json
record stats "$vmrd" stats data
record stats-json "$vmrd" stats data --json
record stats-plot "$vmrd" stats data --plot stats.png
cp -r data split-data
record split "$vmrd" split split-data --test-ratio 0.25 --seed 3 --names dev,held --force
record order "$vmrd" order data 00001
record order-json "$vmrd" order data 00002 --json
record copy "$vmrd" copy data -o copy
record fix "$vmrd" fix "$small" -o fixed
record eval "$vmrd" eval "$golden" --split test --pred "$golden/predictions.json"
record eval-json "$vmrd" eval "$golden" --split test --pred "$golden/predictions.json" --json
record eval-example "$vmrd" eval "$example" --split test --pred "$example/predictions.json"
first=$(head -n 1 "$example/ImageSets/Main/test.txt")
record render "$vmrd" render data 00001 -o render.png
record render-pred "$vmrd" render "$example" "$first" -o render-pred.png \
  --pred "$example/predictions.json"
record to-coco "$vmrd" convert --from vmrd --to coco data -o coco.json
record from-coco "$vmrd" convert --from coco --to vmrd coco.json -o from-coco
record to-labelimg "$vmrd" convert --from vmrd --to labelimg data -o labelimg
record from-labelimg "$vmrd" convert --from labelimg --to vmrd labelimg -o from-labelimg
record to-scene-graph "$vmrd" convert --from vmrd --to scene-graph data -o scene-graph.json
record from-regrad "$vmrd" convert --from regrad --to vmrd "$here/tests/data/regrad" -o from-regrad
record tensors "$vmrd" export-tensors data --split trainval -o trainval.h5
record tensors-test "$vmrd" export-tensors data --split test -o test.h5
# An HDF5 file holds the time it was written: the files are compared by their contents.
for f in trainval test; do h5dump "$f.h5" >"$f.h5.txt" 2>&1 && rm "$f.h5"; done

if [[ -n $run && -x $vmrn ]]; then
  cp -r "$run" run
  rm -f run/report.md run/curves.png
  record predict "$vmrn" predict --model run --data data --split test -o pred.json
  record report "$vmrn" report --run run --data data --split test --pred pred.json
  record compare "$vmrn" compare run run -o compare.png
fi
for f in *.err; do [[ -s $f ]] || rm "$f"; done
echo "outputs in $out: $(find . -type f | wc -l) files"
