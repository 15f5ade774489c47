#!/usr/bin/env bash
# ParaView check (label "paraview"): runs a short 2D and 3D case and opens them in pvbatch
# (tests/paraview/check_readers.py). Skipped (exit 77) where pvbatch or xvfb-run is missing:
# install them with  apt-get install python3-paraview xvfb
set -euo pipefail
grit=$1 source_dir=$2 work=$3
for tool in pvbatch xvfb-run; do
  if ! command -v "$tool" > /dev/null; then
    echo "skipped: $tool not found (Debian: apt-get install python3-paraview xvfb)"
    exit 77
  fi
done
rm -rf "$work" && mkdir -p "$work"
cd "$source_dir"
fields='output.fields=["position", "velocity", "density", "pressure", "plastic_strain", "damage"]'
# 2D: A1 coarse, 6 frames; 3D: the grain coarse, 3 frames.
"$grit" run cases/square_al6061_2d.toml --out "$work/a1" --threads 2 \
  --set target.resolution=200e-6 --set 'end={time=5e-6}' --set output.interval=1e-6 --set "$fields" > "$work/a1.log"
"$grit" run cases/grain_al6061_3d.toml --out "$work/grain" --threads 2 \
  --set target.resolution=500e-6 --set 'end={time=2e-6}' --set output.interval=1e-6 --set "$fields" > "$work/grain.log"
count() { /usr/bin/python3 -c "import json,sys; s=json.load(open(sys.argv[1])); print(s['particles'])" "$1/summary.json"; }
frames() { ls "$1/frames" | grep -c '^[0-9]*\.h5$'; }
status=0
for run in a1 grain; do
  echo "$run:"
  xvfb-run -a pvbatch tests/paraview/check_readers.py "$work/$run" "$(count "$work/$run")" "$(frames "$work/$run")" \
    "$work/$run.png" 2>&1 | grep -v '^$' || status=1
done
# The render script from a run folder, without arguments: the target in colour, the impactor in grey.
echo "render:"
xvfb-run -a pvbatch scripts/render.py "$work/a1" --no-animation 2>&1 | grep -v '^$' || status=1
for picture in last crater; do
  /usr/bin/python3 tests/paraview/check_picture.py "$work/a1/pictures/$picture.png" || status=1
done
exit $status
