#!/usr/bin/env bash
# A small version of campaigns/bbob-small.toml end to end: run it, write its report (COCO's
# views first), export it in both formats and read the exports back against results.json.
# usage: bbob_campaign_test.sh GFOBENCH CHECK_EXPORTS_PY WORK_DIR
set -euo pipefail
gfobench=$1
check=$2
work=$3
rm -rf "$work"
mkdir -p "$work"
cat > "$work/bbob-tiny.toml" <<'TOML'
name = "bbob-tiny"
budget_per_dimension = 100
repetitions = 1
solvers = ["mc", "cmaes", "nlopt-direct"]
targets = "bbob"
[suite]
name = "bbob"
functions = [1, 6, 10, 15, 21]
dimensions = [2, 5]
instances = [1, 2]
TOML
"$gfobench" run "$work/bbob-tiny.toml" --out "$work/out" --jobs 2 > "$work/run.log" 2>&1
"$gfobench" report "$work/out" --out "$work/out/report" > "$work/report.log"
for plot in bbob-ecdf-all-2d bbob-ecdf-all-5d bbob-ecdf-separable-2d bbob-ecdf-moderate-5d \
    bbob-ecdf-ill-conditioned-2d bbob-ecdf-multimodal-5d bbob-ecdf-weakly-structured-2d \
    bbob-ert-f1 bbob-ert-f21; do
  test -s "$work/out/report/$plot.png" || { echo "missing $plot.png"; exit 1; }
done
grep -q "COCO's BBOB view" "$work/out/report/index.html"
"$gfobench" export "$work/out" --format iohprofiler --out "$work/ioh"
"$gfobench" export "$work/out" --format coco --out "$work/coco"
/usr/bin/python3 "$check" "$work/out" "$work/ioh" "$work/coco"
# A bad format is refused with the accepted ones.
if "$gfobench" export "$work/out" --format csv --out "$work/x" 2> "$work/error.txt"; then
  echo "--format csv was accepted"; exit 1
fi
grep -q "iohprofiler" "$work/error.txt"
echo "bbob campaign: run, report and both exports agree"
