# The bash completion of one program from its parsed help (parse.awk): its
# commands, each command's options, the values of options that list them
# ("--ball auto|show|hide") and file names where help says FILE, OUT or PNG.

function q(s) { return "\"" s "\"" }

# An option's argument as help shows it ("FORMAT=auto", "<F>", "OUT REQUIRED")
# -> "@file", its choices, or "" (a value to type).
function values(arg) {
  sub(/ .*/, "", arg)
  sub(/=.*/, "", arg)
  gsub(/[<>]/, "", arg)
  if (arg ~ /^(FILE|OUT|PNG)$/) return "@file"
  if (arg ~ /\|/) { gsub(/\|/, " ", arg); return arg }
  return ""
}

function emit(    fn, c, s, e, key, n, parts, k, w, arg, flag, opts, subs, subs_of, opts_of, args, files) {
  fn = "_" path[1]
  gsub(/[^A-Za-z0-9_]/, "_", fn)
  args = ""
  files = ""
  for (c = 1; c <= ncmd; c++) {
    key = path[c]
    opts = ""
    subs = ""
    for (s = 1; s <= nsec[c]; s++)
      for (e = 1; e <= nent[c, s]; e++) {
        if (title[c, s] == "Subcommands") { subs = subs (subs == "" ? "" : " ") name[c, s, e]; continue }
        if (title[c, s] != "Options") { files = files " [" q(key) "]=1"; continue }
        # The argument is written after the last spelling: "-o,--output FILE".
        n = spellings(name[c, s, e], parts)
        w = parts[n]
        arg = match(w, / /) ? substr(w, RSTART + 1) : ""
        for (k = 1; k <= n; k++) {
          flag = parts[k]
          sub(/ .*/, "", flag)
          opts = opts (opts == "" ? "" : " ") flag
          if (arg != "") args = args "\n  [" q(key "|" flag) "]=" q(values(arg))
        }
      }
    subs_of = subs_of "\n  [" q(key) "]=" q(subs)
    opts_of = opts_of "\n  [" q(key) "]=" q(opts)
  }
  print "# bash completion for " path[1] ": made from `" path[1] " --help` by"
  print "# packaging/help/to-bash.awk (edit the help, not this file)."
  print "declare -gA " fn "_subs=(" subs_of "\n)"
  print "declare -gA " fn "_opts=(" opts_of "\n)"
  print "# \"COMMAND|OPTION\": the option takes a value: @file, its choices, or \"\"."
  print "declare -gA " fn "_args=(" args "\n)"
  print "# Commands whose arguments are files."
  print "declare -gA " fn "_files=(" files " )"
  print ""
  print fn "() {"
  print "  local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD - 1]} cmd=" path[1] " i w"
  print "  COMPREPLY=()"
  print "  # The command so far: the words that name a command of the one before."
  print "  for ((i = 1; i < COMP_CWORD; i++)); do"
  print "    w=${COMP_WORDS[i]}"
  print "    [[ \" ${" fn "_subs[$cmd]-} \" == *\" $w \"* ]] && cmd+=\" $w\""
  print "  done"
  print "  if ((COMP_CWORD > 1)) && [[ -v " fn "_args[\"$cmd|$prev\"] ]]; then"
  print "    w=${" fn "_args[\"$cmd|$prev\"]}"
  print "    if [[ $w == @file ]]; then"
  print "      compopt -o filenames 2>/dev/null"
  print "      mapfile -t COMPREPLY < <(compgen -f -- \"$cur\")"
  print "    elif [[ -n $w ]]; then"
  print "      mapfile -t COMPREPLY < <(compgen -W \"$w\" -- \"$cur\")"
  print "    fi"
  print "    return 0"
  print "  fi"
  print "  if [[ $cur == -* ]]; then"
  print "    mapfile -t COMPREPLY < <(compgen -W \"${" fn "_opts[$cmd]-}\" -- \"$cur\")"
  print "  elif [[ -n ${" fn "_subs[$cmd]-} ]]; then"
  print "    mapfile -t COMPREPLY < <(compgen -W \"${" fn "_subs[$cmd]}\" -- \"$cur\")"
  print "  elif [[ -n ${" fn "_files[$cmd]-} ]]; then"
  print "    compopt -o filenames 2>/dev/null"
  print "    mapfile -t COMPREPLY < <(compgen -f -- \"$cur\")"
  print "  fi"
  print "  return 0"
  print "}"
  print "complete -F " fn " " path[1]
}
