#!/bin/sh
# Screenshots of rotavg-gui in its main states, the headless pendulum figure and plot,
# for the README (docs/screenshots/) and for review:
#   tools/gui-screenshots.sh [BUILD_DIR] [OUT_DIR]
# Runs under a private Xvfb (2600x1500x24) when there is no display. Each
# picture is the whole window after the first complete frame of the data set.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
out=${2:-$root/docs/screenshots}
gui=$build/app/gui/rotavg-gui
data=$root/resources/datasets
if [ ! -x "$gui" ]; then
  echo "gui-screenshots: $gui not found; build it first (cmake --build $build --target rotavg-gui)" >&2
  exit 2
fi
mkdir -p "$out"
run() {
  if [ -n "${DISPLAY:-}" ]; then
    "$@"
  else
    xvfb-run -a -s "-screen 0 2600x1500x24" "$@"
  fi
}
export QT_XCB_GL_INTEGRATION=xcb_glx
# The headless figure (OSMesa, no display needed), as the README shows it.
"$build/app/rotavg" render "$data/pendulum.csv" -o "$out/figure-pendulum.png" --size 1200x900
# Test case 2's 95% confidence regions, seen close to the averages.
"$build/app/rotavg" render "$data/case2.csv" -o "$out/figure-case2-confidence.png" --size 1200x900 \
  --confidence 0.95 --methods eu-svd,ri-rv,ri-l1,rva --camera 0.75,0.55,0.75,0.37,0.37,0.37,0,0,1
# The pendulum's regions from the side of its axis: needles along it.
"$build/app/rotavg" render "$data/pendulum.csv" -o "$out/figure-pendulum-confidence.png" --size 1200x900 \
  --confidence 0.95 --methods eu-svd,ri-rv,ri-l1,rva --ball hide \
  --camera 0.0593,-0.312,-0.0306,0.0193,-0.312,-0.0306,0,0,1
# The paper's Fig. 3 (right): the pendulum angle about the ri-rv axis, whole capture.
"$build/app/rotavg" plot "$data/pendulum-markers.c3d" -o "$out/plot-pendulum.png" --size 1200x750 \
  --angle-about 0,-1,0 --positive
run "$gui" "$data/pendulum.csv" --size 1500x950 --timing --screenshot "$out/gui-pendulum.png"
run "$gui" "$data/case3.csv" --size 1500x950 --select 2 --screenshot "$out/gui-case3-selected.png"
run "$gui" "$data/case1.csv" --size 1500x950 --view +z --screenshot "$out/gui-case1-top.png"
run "$gui" "$data/case2.csv" --size 1500x950 --screenshot "$out/gui-case2.png"
# The smallest window, a laptop's, a desktop's and a large one: the layout
# must hold at each (tabs below 1100 px), and at a scale factor of 2 (high DPI:
# 1250x720 logical pixels are 2500x1440 on the screen).
run "$gui" "$data/case3.csv" --size 800x600 --screenshot "$out/gui-case3-800x600.png"
run "$gui" "$data/case2.csv" --size 1280x800 --screenshot "$out/gui-case2-1280x800.png"
run "$gui" "$data/pendulum.csv" --size 1600x1000 --screenshot "$out/gui-pendulum-1600x1000.png"
run "$gui" "$data/pendulum.csv" --size 2560x1440 --screenshot "$out/gui-pendulum-2560x1440.png"
QT_SCALE_FACTOR=2 run "$gui" "$data/case3.csv" --size 1250x720 --screenshot "$out/gui-case3-scale2.png"
# The drill table's 144 groups in the Groups panel, the first one opened.
run "$gui" "$root/tests/groups/tables/drill.csv" --format quat-wxyz --columns Q1,Q2,Q3,Q4 \
  --drop-missing --group-by Subject,Joint,Position --size 1500x950 --screenshot "$out/gui-drill-groups.png"
# States only a driven window reaches: an error dialog, a 10^6-row load in progress.
tests=$build/tests/widgets/rotavg_widgets_tests
if [ -x "$tests" ]; then
  ROTAVG_SCREENSHOT_DIR=$out run "$tests" \
    --gtest_filter='Window.MalformedFile*:Window.MillionRows*:MarkerChooser.*' >/dev/null
fi
echo "gui-screenshots: wrote $out/figure-{pendulum,case2-confidence,pendulum-confidence}.png, $out/plot-pendulum.png and $out/gui-{pendulum,case3-selected,case1-top,case2,case3-800x600,case2-1280x800,pendulum-1600x1000,pendulum-2560x1440,case3-scale2,drill-groups,error,loading,marker-chooser}.png"
