#!/bin/sh
# Builds tests/install/consumer against an installed rotavg and runs it:
#   check-consumer.sh PREFIX [DATA_FILE]
#   check-consumer.sh --install BUILD_DIR   (installs rotavg::core into a
#                                            temporary prefix first)
# PREFIX holds lib/cmake/rotavg (a `cmake --install` prefix, or usr/ of an
# unpacked rotavg-dev package).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if [ "$1" = --install ]; then
  prefix=$work/prefix
  cmake --install "$2" --component Development --prefix "$prefix" >/dev/null
  shift
else
  prefix=$1
fi
cmake -S "$here/consumer" -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$work/build" >/dev/null
shift
"$work/build/consumer" "$@" > "$work/out.txt"
cat "$work/out.txt"
# Every method ran, with the package found in PREFIX and no VTK or Qt.
grep -q '^ri-l1 ' "$work/out.txt"
grep -qxF "rotavg_DIR:PATH=$prefix/lib/cmake/rotavg" "$work/build/CMakeCache.txt"
if grep -qiE 'vtk|qt6' "$work/build/CMakeCache.txt"; then
  echo "check-consumer: the consumer's build found VTK or Qt" >&2
  exit 1
fi
