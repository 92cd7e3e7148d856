# Reads the output of dump-help.sh: blocks of `--help` text (CLI11's or Qt's
# layout), each after "@@ NAME [COMMAND...]". Fills, per command c = 1..ncmd:
#   path[c]                 "rotavg generate case1"
#   usage[c]                the usage line without "Usage: " and with path[c]
#                           in front (help prints the build's argv[0])
#   ndesc[c], desc[c,k]     description lines ("" between paragraphs)
#   nsec[c], title[c,s]     sections: "Options", "Positionals", "Subcommands",
#                           "Arguments"; entries nent[c,s], name[c,s,e], text[c,s,e]
#   nfoot[c], foot[c,k]     the text after the last section, lines as printed
# Then calls emit(), which the including program defines.

function trim(s) {
  sub(/^[ \t]+/, "", s)
  sub(/[ \t]+$/, "", s)
  return s
}

# Where a description starts when a name fills its column and leaves one
# space: the column most entries of this command agree on.
function description_column(c,    s, e, line, n, best, count, k) {
  split("", count)
  for (s = 1; s <= nsec[c]; s++)
    for (e = 1; e <= nent[c, s]; e++) {
      line = raw[c, s, e]
      if (match(line, /^  [^ ]([^ ]| [^ ])*  +/)) count[RLENGTH]++
    }
  best = 0
  n = 0
  for (k in count)
    if (count[k] > n || (count[k] == n && k + 0 < best)) { n = count[k]; best = k + 0 }
  return best
}

# Splits each entry's first line into name and text: at a gap of two or more
# spaces; else, when the text follows on the next lines (CLI11 moves it there
# for a long name), the line is all name; else at the column.
function split_entries(c,    s, e, col, line, cut) {
  col = description_column(c)
  for (s = 1; s <= nsec[c]; s++)
    for (e = 1; e <= nent[c, s]; e++) {
      line = raw[c, s, e]
      cut = 0
      if (match(line, /^  [^ ]([^ ]| [^ ])*  +/)) cut = RLENGTH
      else if (more[c, s, e] == "" && col > 0 && length(line) > col && substr(line, col, 1) == " ")
        cut = col
      name[c, s, e] = trim(cut ? substr(line, 1, cut) : line)
      text[c, s, e] = trim((cut ? substr(line, cut + 1) : "") more[c, s, e])
    }
}

# Splits an entry's name into its spellings ("-n,--count INT", "-f, --format
# <F>"): at each comma before a dash, not those of "--mean X,Y,Z". Returns n.
function spellings(nm, parts,    n) {
  n = 0
  while (match(nm, /, ?-/)) {
    parts[++n] = trim(substr(nm, 1, RSTART - 1))
    nm = substr(nm, RSTART + 1)
  }
  parts[++n] = trim(nm)
  return n
}

function is_heading(line) {
  return line ~ /^(Options|Positionals|Subcommands|Arguments):$/
}

/^@@ / {
  path[++ncmd] = substr($0, 4)
  c = ncmd
  state = "head"
  next
}

/^Usage: / {
  rest = substr($0, 8)
  sub(/^[^ ]+/, "", rest)
  # CLI11 repeats the command names after argv[0]; Qt does not.
  n = split(path[c], words, " ")
  for (k = 2; k <= n; k++) sub("^ " words[k], "", rest)
  usage[c] = path[c] rest
  next
}

is_heading($0) && state != "foot" {
  s = ++nsec[c]
  title[c, s] = substr($0, 1, length($0) - 1)
  state = "section"
  next
}

state == "section" && /^  [^ ]/ {
  e = ++nent[c, s]
  raw[c, s, e] = $0
  more[c, s, e] = ""
  next
}

state == "section" && /^   / {
  more[c, s, e] = more[c, s, e] " " trim($0)
  next
}

state == "section" && /^$/ { state = "after"; next }

state == "after" && /^$/ { next }

state == "head" {
  if ($0 == "" && (ndesc[c] == 0 || desc[c, ndesc[c]] == "")) next
  desc[c, ++ndesc[c]] = $0
  next
}

{
  state = "foot"
  foot[c, ++nfoot[c]] = $0
}

END {
  for (c = 1; c <= ncmd; c++) {
    split_entries(c)
    while (ndesc[c] > 0 && desc[c, ndesc[c]] == "") ndesc[c]--
    while (nfoot[c] > 0 && foot[c, nfoot[c]] == "") nfoot[c]--
  }
  emit()
}
