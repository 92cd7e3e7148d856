#!/bin/sh
# Prints PROGRAM --help and the --help of each of its commands (and theirs),
# each after a line "@@ NAME [COMMAND...]": the one source that parse.awk
# turns into the man page and the bash completion.
#   dump-help.sh PROGRAM NAME > NAME.help
set -eu
program=$1
name=$2

# Without a display: rotavg-gui answers --help without one, and a display
# from the build's environment must not start a window. In a sanitized build,
# no leak report at exit.
help_of() {
  env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=0}" \
    "$program" "$@" --help
}

# The names listed under "Subcommands:" (CLI11's heading).
subcommands() {
  awk '/^Subcommands:$/ { on = 1; next }
       on && /^  [^ ]/ { print $1; next }
       on && !/^   / { on = 0 }'
}

dump() {
  echo "@@ $name${*:+ $*}"
  text=$(help_of "$@")
  printf '%s\n' "$text"
  for sub in $(printf '%s\n' "$text" | subcommands); do
    dump "$@" "$sub"
  done
}

dump
