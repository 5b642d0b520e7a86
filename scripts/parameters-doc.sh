#!/usr/bin/env bash
# Regenerates the parameter tables of docs/parameters.md from the descriptions
# (`uuvsim params`, `uuvsim params --montecarlo`); a test (tests/sim/test_describe.cpp) fails
# when the file is stale.
# Usage: scripts/parameters-doc.sh [UUVSIM]   (default: build/default/apps/uuvsim)
set -euo pipefail
cd "$(dirname "$0")/.."
uuvsim="${1:-build/default/apps/uuvsim}"
table=$("$uuvsim" params)
montecarlo=$("$uuvsim" params --montecarlo)
python3 - "$table" "$montecarlo" <<'PY'
import sys
path = "docs/parameters.md"
text = open(path).read()
for name, table in (("parameters", sys.argv[1]), ("montecarlo", sys.argv[2])):
    begin, end = f"<!-- {name}:begin -->\n", f"<!-- {name}:end -->"
    b, e = text.index(begin) + len(begin), text.index(end)
    text = text[:b] + table + "\n" + text[e:]
open(path, "w").write(text)
PY
echo "docs/parameters.md updated"
