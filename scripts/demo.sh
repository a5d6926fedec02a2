#!/usr/bin/env bash
# The main job on the bundled default data: statistics of the sample dataset in tests/data and the
# pick order of one of its images, then the published metrics of the evaluation worked example.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/build.sh --target vmrd >/dev/null
vmrd=build/apps/vmrd/vmrd
data=tests/data/sample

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
