#!/bin/sh
# The man page and the bash completion of PROGRAM, both made from its --help
# (and each command's), so that neither can say other than the program does:
#   make-docs.sh PROGRAM NAME OUT_DIR VERSION SEE_ALSO DATADIR
# writes OUT_DIR/NAME.help (the help text), NAME.1 and NAME.bash.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
program=$1 name=$2 out=$3 version=$4 see_also=$5 datadir=$6
mkdir -p "$out"
"$here/dump-help.sh" "$program" "$name" > "$out/$name.help.tmp"
awk -v version="$version" -v see_also="$see_also" -v datadir="$datadir" \
  -f "$here/parse.awk" -f "$here/to-man.awk" "$out/$name.help.tmp" > "$out/$name.1.tmp"
awk -f "$here/parse.awk" -f "$here/to-bash.awk" "$out/$name.help.tmp" > "$out/$name.bash.tmp"
for f in help 1 bash; do mv "$out/$name.$f.tmp" "$out/$name.$f"; done
