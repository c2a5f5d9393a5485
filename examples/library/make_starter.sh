#!/usr/bin/env bash
# Writes starter.bundle.json: the examples' process lines as library entries, for
# `morphomap library import examples/library/starter.bundle.json`. Run from anywhere after a
# build: bash examples/library/make_starter.sh [path/to/morphomap]
set -euo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
morphomap=${1:-$repo/build/bin/morphomap}
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
export MORPHOMAP_LIBRARY=$scratch/starter.sqlite

save() {  # MODEL LINE ENTRY DOC
  "$morphomap" library save "$repo/examples/$1" --line "$2" --as "$3" --doc "$4" --author MorphoMap
}
save fabric_tearing/model.json modification fabric_tear \
  "tear a 2-map where simulated pairs stretch: pairs past a distance, the edges they share, unsewn (alpha 2)"
save plate_cracks/model.json modification plate_crack \
  "crack a 3-map of hexahedra where its lattice stretches: pairs past a distance, the faces they share, unsewn (alpha 3)"
save fine_tear/model.json initial_clustering flood_zones \
  "associate points and cells by flooding: each animation function gets an overlapping zone of cells"
save fine_tear/model.json modification zone_border_tear \
  "tear a fine map along a ragged edge between the flood zones of stretched pairs"
"$morphomap" library export fabric_tear plate_crack flood_zones zone_border_tear \
  -o "$scratch/bundle.json"
# the models' paths as seen from the repository, not from this machine
python3 - "$scratch/bundle.json" "$repo" "$repo/examples/library/starter.bundle.json" <<'PY'
import json, os, sys
bundle = json.load(open(sys.argv[1]))
for e in bundle["entries"]:
    e["source"]["model"] = os.path.relpath(e["source"]["model"], sys.argv[2])
with open(sys.argv[3], "w") as out:
    json.dump(bundle, out, indent=2)
    out.write("\n")
PY
echo "wrote $repo/examples/library/starter.bundle.json"
