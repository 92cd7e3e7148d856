#!/usr/bin/env bash
# rotavg as a user gets it, not as it was built: `cmake --install` into a
# scratch prefix and the Debian packages (`cpack -G DEB`) unpacked into a
# scratch root; then, with the build folder moved aside, the installed
# programs (version, averaging and a headless figure of an installed sample,
# the GUI's version and its bundled sample under xvfb-run), the man pages, the
# bash completion, the menu entry, a CMake project built against the
# packaged rotavg::core, and the Python module imported from the installed
# tree (when built). Installs nothing into the system.
#   tools/check-install.sh [BUILD_DIR]   (default: $BUILD_DIR or build/)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-${BUILD_DIR:-$root/build}}" && pwd)
scratch=$(mktemp -d)
aside=
restore() {
  [ -z "$aside" ] || mv "$aside" "$build"
  rm -rf "$scratch"
}
trap restore EXIT
trap 'exit 1' INT TERM HUP
step() { echo "check-install: $*"; }
fail() {
  echo "check-install: FAILED: $*" >&2
  exit 1
}

step "cmake --install, cpack -G DEB"
cmake --install "$build" --prefix "$scratch/prefix" >/dev/null
rm -f "$build"/rotavg_*.deb "$build"/rotavg-dev_*.deb "$build"/python3-rotavg_*.deb
(cd "$build" && cpack -G DEB >"$scratch/cpack.log" 2>&1) || fail "cpack: $(cat "$scratch/cpack.log")"
mkdir "$scratch/debs" "$scratch/root"
cp "$build"/rotavg_*.deb "$build"/rotavg-dev_*.deb "$scratch/debs/"
python=false
if grep -q '^ROTAVG_PYTHON:BOOL=ON' "$build/CMakeCache.txt"; then
  python=true
  cp "$build"/python3-rotavg_*.deb "$scratch/debs/"
  pydeb=$(echo "$scratch"/debs/python3-rotavg_*.deb)
  apt-get install -s -q "$pydeb" 2>&1 | grep -q '^Inst python3-rotavg ' ||
    fail "apt-get cannot resolve $(basename "$pydeb")'s dependencies: $(apt-get install -s -q "$pydeb" 2>&1 | tail -3)"
fi
deb=$(echo "$scratch"/debs/rotavg_*.deb)
for d in "$scratch"/debs/*.deb; do dpkg-deb -x "$d" "$scratch/root"; done
echo "  $(basename "$deb"): Depends: $(dpkg-deb -f "$deb" Depends)"
# What `apt install ./rotavg_*.deb` would do here (simulated: nothing installed).
apt-get install -s -q "$deb" 2>&1 | grep -q '^Inst rotavg ' ||
  fail "apt-get cannot resolve $(basename "$deb")'s dependencies: $(apt-get install -s -q "$deb" 2>&1 | tail -3)"

step "no build or source path in the installed files"
if found=$(grep -rlF -e "$build" -e "$root" "$scratch/root" "$scratch/prefix"); then
  fail "these name $root: $found"
fi

[ ! -e "$build.check-install-aside" ] ||
  fail "$build.check-install-aside is left from an interrupted run: move it back to $build"
aside=$build.check-install-aside
python3 "$root/tools/write-tiny-mat.py" "$scratch/tiny.mat"
mv "$build" "$aside"
step "installed programs, with $build moved aside"
for usr in "$scratch/root/usr" "$scratch/prefix"; do
  samples=$usr/share/rotavg/datasets
  version=$("$usr/bin/rotavg" --version)
  [[ $version == "rotavg "[0-9]* ]] || fail "rotavg --version said '$version'"
  "$usr/bin/rotavg" average "$samples/pendulum.csv" >"$scratch/average.txt"
  for id in eu-svd eu-pd ri-m ri-rv qaa rva ri-l1; do
    grep -q "$id" "$scratch/average.txt" || fail "rotavg average printed no $id"
  done
  # A MAT-file: the static rotavg hands it to libexec/rotavg/rotavg-dynamic,
  # which loads the package's libmatio.
  "$usr/bin/rotavg" average "$scratch/tiny.mat" --methods ri-rv >"$scratch/mat.txt" ||
    fail "rotavg average of a MAT-file failed: $(cat "$scratch/mat.txt")"
  grep -q "2 rotations, format mat v5 rotvec" "$scratch/mat.txt" ||
    fail "rotavg average read the MAT-file as: $(head -1 "$scratch/mat.txt")"
  "$usr/bin/rotavg" average "$samples/pendulum-markers.c3d" --methods ri-rv >"$scratch/c3d.txt" ||
    fail "rotavg average of the bundled C3D capture failed"
  env -u DISPLAY -u WAYLAND_DISPLAY "$usr/bin/rotavg" render "$samples/case1.csv" \
    -o "$scratch/figure.png" --size 320x240
  [ "$(head -c 8 "$scratch/figure.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] ||
    fail "rotavg render wrote no PNG"
  gui_version=$(env -u DISPLAY -u WAYLAND_DISPLAY "$usr/bin/rotavg-gui" --version)
  [ "$gui_version" = "rotavg-gui ${version#rotavg }" ] || fail "rotavg-gui --version said '$gui_version'"
  echo "  $usr: $version, average (CSV, MAT, C3D), render, $gui_version"
done
usr=$scratch/root/usr
if command -v xvfb-run >/dev/null; then
  # The sample must come from the installed share folder, not be generated
  # into the cache.
  mkdir -m 700 "$scratch/run"
  XDG_CACHE_HOME=$scratch/cache XDG_RUNTIME_DIR=$scratch/run xvfb-run -a -s "-screen 0 1280x1024x24" \
    "$usr/bin/rotavg-gui" --sample case3 --export-results "$scratch/case3.json"
  grep -qF "\"path\": \"$usr/share/rotavg/datasets/case3.csv\"" "$scratch/case3.json" ||
    fail "rotavg-gui --sample case3 did not open the installed sample: $(head -c 300 "$scratch/case3.json")"
  echo "  rotavg-gui --sample case3: opened $usr/share/rotavg/datasets/case3.csv"
fi

if $python; then
  step "the Python module, imported from the installed trees"
  for usr in "$scratch/root/usr" "$scratch/prefix"; do
    site=$usr/lib/python3/dist-packages
    out=$(cd "$scratch" && PYTHONPATH=$site /usr/bin/python3 -c '
import sys, rotavg
assert rotavg.__file__.startswith(sys.argv[1]), rotavg.__file__
r = rotavg.average(sys.argv[2], methods="ri-rv,eu-svd")
print(rotavg.__version__, r["ri-rv"].status, r.input["count"])
' "$site" "$usr/share/rotavg/datasets/pendulum.csv") || fail "import rotavg from $site failed"
    [[ $out == "${version#rotavg } ok "[0-9]* ]] || fail "rotavg from $site said '$out'"
    echo "  $site: rotavg $out"
  done
fi

step "man pages, bash completion, menu entry"
for page in rotavg rotavg-gui; do
  text=$(LC_ALL=C.UTF-8 MANWIDTH=80 man --warnings -l "$usr/share/man/man1/$page.1" 2>"$scratch/warnings")
  [ ! -s "$scratch/warnings" ] || fail "man $page: $(cat "$scratch/warnings")"
  grep -q "^NAME" <<<"$text" || fail "man $page shows no NAME section"
  bash -c 'source "$1" && complete -p "$2" >/dev/null' _ \
    "$usr/share/bash-completion/completions/$page" "$page" || fail "no completion for $page"
done
desktop=$usr/share/applications/rotavg.desktop
grep -qx 'MimeType=text/csv;text/tab-separated-values;' "$desktop" || fail "$desktop opens no CSV"
[ -f "$usr/share/icons/hicolor/48x48/apps/rotavg.png" ] || fail "no 48x48 icon"
if command -v desktop-file-validate >/dev/null; then desktop-file-validate "$desktop"; fi

step "find_package(rotavg) from the rotavg-dev package"
"$root/tests/install/check-consumer.sh" "$usr" "$usr/share/rotavg/datasets/case1.csv" | tail -1
step "passed"
