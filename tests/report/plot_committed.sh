#!/usr/bin/env bash
# reports/plot.py draws every figure of the committed data files (reports/data/<page>.json) without an error, and
# each drawn figure is the PNG committed under reports/figures/ (byte for byte: the PNGs are deterministic), and
# reports/figures/ holds no PNG of a figure that is no longer in the data. Exit 77 (ctest: skipped) without matplotlib.
set -euo pipefail
src=$1 work=$2
/usr/bin/python3 -c 'import matplotlib' 2>/dev/null || { echo "matplotlib not available to /usr/bin/python3"; exit 77; }
rm -rf "$work" && mkdir -p "$work"
pages=$(/usr/bin/python3 - "$src/reports/data" <<'PY'
import json, os, sys
d = sys.argv[1]
for f in sorted(os.listdir(d)):
    if f.endswith(".json"):
        j = json.load(open(os.path.join(d, f)))
        if isinstance(j, dict) and isinstance(j.get("figures"), list) and j["figures"]:
            print(f[:-5])
PY
)
test -n "$pages"
# shellcheck disable=SC2086
/usr/bin/python3 "$src/reports/plot.py" --data "$src/reports/data" --out "$work/figures" $pages > "$work/status.json"
/usr/bin/python3 - "$work/status.json" "$work/figures" "$src/reports/figures" <<'PY'
import json, os, sys
status = json.load(open(sys.argv[1]))
bad = {k: v for k, v in status.items() if v != "drawn"}
assert status and not bad, "not drawn: %s" % bad
drawn = {k + ".png" for k in status}
committed = {f for f in os.listdir(sys.argv[3]) if f.endswith(".png")}
stale = committed - drawn
assert not stale, "reports/figures holds PNGs of no figure in the data: %s" % sorted(stale)
for f in sorted(drawn):
    a = open(os.path.join(sys.argv[2], f), "rb").read()
    b = open(os.path.join(sys.argv[3], f), "rb").read() if os.path.exists(os.path.join(sys.argv[3], f)) else None
    assert a == b, "%s differs from the committed reports/figures/%s (regenerate reports/)" % (f, f)
print("%d figures drawn, all committed" % len(drawn))
PY
