#!/usr/bin/env bash
# scripts/reevaluate-sweep against a small recorded sweep: under the options the runs were trained with
# (inverse.fitted=false) every re-evaluated row equals the recorded one (to evaluate's two decimals), the other
# strategy's rows are the recorded bytes, only the asked trials change, and `report` reads the result; under
# inverse.fitted=true each replaced row is what `evaluate --set` says for that run and trial.
#   test_reevaluate_sweep.sh CLI SCRIPT
set -euo pipefail
cli=$(realpath "$1")
script=$(realpath "$2")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "test_reevaluate_sweep: $*" >&2; exit 1; }

"$cli" sweep --preset studio-2link --resolution 20 --strategies informed,random --seeds 1-2 --trials 20 \
  --eval-schedule 10 --jobs 2 --quiet --out sweep >/dev/null

B=$cli python3 "$script" sweep same 10,20 inverse.fitted=false >/dev/null
python3 - sweep/summary.csv same/summary.csv <<'EOF'
import csv, sys
old = list(csv.DictReader(open(sys.argv[1])))
new = list(csv.DictReader(open(sys.argv[2])))
assert len(old) == len(new) == 8, (len(old), len(new))
replaced = 0
for a, b in zip(old, new):
    assert (a["run"], a["trial"]) == (b["run"], b["trial"]), (a, b)
    if a["strategy"] != "informed":
        assert a == b, (a, b)
        continue
    replaced += 1
    for key in a:
        if key in ("mean_error", "std_error"):
            assert (a[key] == "") == (b[key] == ""), (key, a, b)
            if a[key]:
                assert f"{float(a[key]):.2f}" == b[key], (key, a[key], b[key])
        else:
            assert a[key] == b[key], (key, a, b)
assert replaced == 4, replaced
EOF
[[ -L same/runs && -f same/sweep.json ]] || fail "same/: runs/ is not a link to the sweep's or sweep.json is missing"
"$cli" report same --out same-report --top-k 1 --select-seeds 1 --report-seeds 2 --png-only >/dev/null ||
  fail "report refused the re-evaluated sweep"

B=$cli python3 "$script" sweep fitted 20 inverse.fitted=true >/dev/null
for run in r0000 r0001; do
  expected=$("$cli" evaluate "sweep/runs/$run" --at-trial 20 --set inverse.fitted=true |
    sed -n 's/.*mean error \([^ ]*\) cm (coverage error [^)]*), std \([^ ]*\) cm, failed tests \([0-9]*\).*/\1,\2,\3/p')
  [[ -n $expected ]] || fail "evaluate printed no evaluation line for $run"
  got=$(python3 -c 'import csv,sys
for r in csv.DictReader(open(sys.argv[1])):
    if r["run"] == sys.argv[2] and r["trial"] == "20": print(r["mean_error"] + "," + r["std_error"] + "," + r["failed"])' \
    fitted/summary.csv "$run")
  [[ $got == "$expected" ]] || fail "$run trial 20: summary row $got, evaluate says $expected"
done
echo "test_reevaluate_sweep: passed"
