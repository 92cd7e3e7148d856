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

# Whether the completion offers $1 for the words "${@:2}" (the last one being
# completed). Builtins only, here and below: a fork per option adds up.
offers() {
  local want=$1 w
  shift
  COMP_WORDS=("$@")
  COMP_CWORD=$(($# - 1))
  COMPREPLY=()
  "$fn"
  for w in "${COMPREPLY[@]}"; do [[ $w == "$want" ]] && return 0; done
  return 1
}

checked=0
warnings=$(mktemp)
trap 'rm -f "$warnings"' EXIT
for help in "$docs"/*.help; do
  name=$(basename "$help" .help)
  fn=_${name//[^A-Za-z0-9_]/_}
  page=$(LC_ALL=C.UTF-8 MANWIDTH=200 man --warnings -l "$docs/$name.1" 2>"$warnings" | col -b)
  if [ -s "$warnings" ]; then fail "$name.1: $(cat "$warnings")"; fi
  # shellcheck disable=SC1090
  source "$docs/$name.bash"
  cmd=()
  while IFS= read -r line; do
    if [[ $line == "@@ "* ]]; then
      read -ra cmd <<<"${line#@@ }"
      [[ $page == *"${cmd[*]}"* ]] || fail "$name.1 lacks '${cmd[*]}'"
      section=
      continue
    fi
    [[ $line =~ ^[A-Za-z]+:$ ]] && section=$line
    # An option line: two spaces, then its spellings up to a double space.
    if [[ $line =~ ^\ \ -[^\ ] ]]; then
      spellings=${line#  }
      spellings=${spellings%%  *}
      read -ra words <<<"${spellings//,/ }"
      for flag in "${words[@]}"; do
        [[ $flag =~ ^--?[A-Za-z0-9][-A-Za-z0-9]*$ ]] || continue
        checked=$((checked + 1))
        [[ $page == *"$flag"* ]] || fail "$name.1 lacks ${cmd[*]} $flag"
        offers "$flag" "${cmd[@]}" "${flag:0:2}" ||
          fail "completion of '${cmd[*]} ${flag:0:2}' lacks $flag"
      done
    elif [[ $section == Subcommands: && $line =~ ^\ \ ([a-z][-a-z0-9]*) ]]; then
      sub=${BASH_REMATCH[1]}
      checked=$((checked + 1))
      offers "$sub" "${cmd[@]}" "" || fail "completion of '${cmd[*]}' lacks $sub"
    fi
  done <"$help"
done
((checked > 0)) || fail "no options found in $docs/*.help"
echo "check-docs: $checked options and commands checked, $failures failed"
((failures == 0))
