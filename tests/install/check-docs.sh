#!/usr/bin/env bash
# The generated man pages and bash completions against the help they were made
# from (read here on its own, not by packaging/help/parse.awk): each page
# renders with no groff warning, and every command and option of every
# `--help` is in the page and is offered by the completion.
#   check-docs.sh DOCS_DIR   (build/packaging/docs: NAME.help, NAME.1, NAME.bash)
set -euo pipefail
docs=$1
failures=0
fail() { echo "check-docs: $*" >&2; failures=$((failures + 1)); }

# Offers of the completion for the words "$@" (the last one being completed).
offers() {
  COMP_WORDS=("$@")
  COMP_CWORD=$(($# - 1))
  COMPREPLY=()
  "$fn"
  printf '%s\n' "${COMPREPLY[@]}"
}

checked=0
for help in "$docs"/*.help; do
  name=$(basename "$help" .help)
  fn=_${name//[^A-Za-z0-9_]/_}
  page=$(LC_ALL=C.UTF-8 MANWIDTH=200 man --warnings -l "$docs/$name.1" 2>"$docs/$name.man-warnings" | col -b)
  [ -s "$docs/$name.man-warnings" ] && fail "$name.1: $(cat "$docs/$name.man-warnings")"
  # shellcheck disable=SC1090
  source "$docs/$name.bash"
  cmd=()
  while IFS= read -r line; do
    if [[ $line == "@@ "* ]]; then
      read -ra cmd <<<"${line#@@ }"
      grep -F -- "${cmd[*]}" <<<"$page" >/dev/null || fail "$name.1 lacks '${cmd[*]}'"
      section=
      continue
    fi
    [[ $line =~ ^[A-Za-z]+:$ ]] && section=$line
    # An option line: two spaces, then its spellings up to a double space.
    if [[ $line =~ ^\ \ -[^\ ] ]]; then
      spellings=${line#  }
      spellings=${spellings%%  *}
      for flag in $(grep -oE '(^|[ ,])--?[A-Za-z0-9][-A-Za-z0-9]*' <<<"$spellings" | tr -d ' ,'); do
        checked=$((checked + 1))
        grep -F -- "$flag" <<<"$page" >/dev/null || fail "$name.1 lacks ${cmd[*]} $flag"
        offers "${cmd[@]}" "${flag:0:2}" | grep -xF -- "$flag" >/dev/null ||
          fail "completion of '${cmd[*]} ${flag:0:2}' lacks $flag"
      done
    elif [[ $section == Subcommands: && $line =~ ^\ \ ([a-z][-a-z0-9]*) ]]; then
      sub=${BASH_REMATCH[1]}
      checked=$((checked + 1))
      offers "${cmd[@]}" "" | grep -xF -- "$sub" >/dev/null || fail "completion of '${cmd[*]}' lacks $sub"
    fi
  done <"$help"
done
((checked > 0)) || fail "no options found in $docs/*.help"
echo "check-docs: $checked options and commands checked, $failures failed"
((failures == 0))
