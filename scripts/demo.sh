#!/usr/bin/env bash
# The main job on the bundled default data: a synthetic dataset made from the builtin URDF object
# models (checked, summarised and pictured), the statistics and pick orders of the sample dataset
# in tests/data, then the published metrics of the evaluation worked example.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/build.sh --target vmrd >/dev/null
vmrd=build/apps/vmrd/vmrd
data=tests/data/sample
synth=build/demo-synth

echo "== vmrd synth $synth --images 200 --seed 1 (synthetic scenes from the builtin URDF models)"
rm -rf "$synth"
"$vmrd" synth "$synth" --images 200 --seed 1
echo
echo "== vmrd validate $synth"
"$vmrd" validate "$synth"
echo
echo "== vmrd stats $synth"
"$vmrd" stats "$synth"
echo
echo "== vmrd render $synth 00004 -o $synth-00004.png (boxes, what rests on what, the pick order)"
"$vmrd" render "$synth" 00004 -o "$synth-00004.png"
echo

echo "== vmrd stats $data"
"$vmrd" stats "$data"
echo
echo "== vmrd order $data 00002 (a notebook lying across two boxes, a phone on the notebook)"
"$vmrd" order "$data" 00002
echo
echo "== vmrd order $data 00005 --target 6 (what must go before the paper)"
"$vmrd" order "$data" 00005 --target 6
echo
echo "== vmrd eval tests/data/eval-example (the worked example of docs/evaluation.md)"
"$vmrd" eval tests/data/eval-example --split test --pred tests/data/eval-example/predictions.json
