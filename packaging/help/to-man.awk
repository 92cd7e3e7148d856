# The man page of one program from its parsed help (parse.awk): NAME and
# DESCRIPTION from its description, SYNOPSIS from every usage line, its
# options and commands, then each command's help in a subsection.
# Variables: version ("rotavg 0.1.0"), see_also ("rotavg-gui(1)", comma
# separated), datadir ("share/rotavg/datasets": listed under FILES).

function esc(s) {
  gsub(/\\/, "\\e", s)
  gsub(/-/, "\\-", s)
  return s
}

function out(s) {
  if (s ~ /^[.']/) s = "\\&" s
  print s
}

# "-n,--count INT=50" -> bold names, italic arguments.
function tag(nm,    parts, n, i, w, res, flag, arg) {
  n = spellings(nm, parts)
  res = ""
  for (i = 1; i <= n; i++) {
    w = parts[i]
    flag = w
    arg = ""
    if (match(w, / /)) { flag = substr(w, 1, RSTART - 1); arg = substr(w, RSTART + 1) }
    res = res (i > 1 ? ", " : "") "\\fB" esc(flag) "\\fR" (arg == "" ? "" : " \\fI" esc(arg) "\\fR")
  }
  return res
}

function heading(t) {
  if (t == "Options") return "OPTIONS"
  if (t == "Subcommands") return "COMMANDS"
  return "ARGUMENTS"
}

# Text as printed: blank lines part paragraphs, indented lines stay as laid out.
function text_lines(n, lines,    k, l, fill) {
  fill = 1
  for (k = 1; k <= n; k++) {
    l = lines[k]
    if (l == "") { if (!fill) print ".fi"; fill = 1; print ".PP"; continue }
    if (l ~ /^ / && fill) { print ".nf"; fill = 0 }
    if (l !~ /^ / && !fill) { print ".fi"; fill = 1 }
    out(esc(l))
  }
  if (!fill) print ".fi"
}

function entries(c, s,    e) {
  for (e = 1; e <= nent[c, s]; e++) {
    print ".TP"
    out(tag(name[c, s, e]))
    out(esc(text[c, s, e]))
  }
}

function copy_desc(c, lines,    k) {
  for (k = 1; k <= ndesc[c]; k++) lines[k] = desc[c, k]
  return ndesc[c]
}

function copy_foot(c, lines,    k) {
  for (k = 1; k <= nfoot[c]; k++) lines[k] = foot[c, k]
  return nfoot[c]
}

function emit(    c, s, k, n, lines, summary, prog, items, m) {
  prog = path[1]
  print ".\\\" Made from `" prog " --help` by packaging/help/to-man.awk: edit the help, not this."
  print ".TH " toupper(esc(prog)) " 1 \"\" \"" esc(version) "\" \"User Commands\""
  print ".nh"
  print ".ad l"

  n = copy_desc(1, lines)
  summary = ""
  for (k = 1; k <= n && lines[k] != ""; k++) summary = summary (k > 1 ? " " : "") lines[k]
  sub("^" prog ": ", "", summary)
  sub(/\. .*/, "", summary)
  sub(/\.$/, "", summary)
  print ".SH NAME"
  out(esc(prog) " \\- " esc(summary))

  print ".SH SYNOPSIS"
  for (c = 1; c <= ncmd; c++) {
    if (c > 1) print ".br"
    print ".B \"" esc(path[c]) "\""
    out(esc(substr(usage[c], length(path[c]) + 2)))
  }

  print ".SH DESCRIPTION"
  text_lines(n, lines)
  if (nfoot[1]) {
    print ".PP"
    text_lines(copy_foot(1, lines), lines)
  }
  for (s = 1; s <= nsec[1]; s++) {
    print ".SH " heading(title[1, s])
    entries(1, s)
  }

  for (c = 2; c <= ncmd; c++) {
    print ".SS \"" esc(usage[c]) "\""
    text_lines(copy_desc(c, lines), lines)
    for (s = 1; s <= nsec[c]; s++) {
      print ".PP"
      print "\\fI" title[c, s] ":\\fR"
      entries(c, s)
    }
    if (nfoot[c]) {
      print ".PP"
      text_lines(copy_foot(c, lines), lines)
    }
  }

  if (datadir != "") {
    print ".SH FILES"
    print ".TP"
    print "\\fIPREFIX\\fR/" esc(datadir) "/*.csv"
    print "The bundled sample data sets, the paper's four test cases (PREFIX is /usr for the Debian"
    print "package)."
  }
  if (see_also != "") {
    print ".SH SEE ALSO"
    m = split(see_also, items, ",")
    for (k = 1; k <= m; k++) {
      items[k] = trim(items[k])
      sub(/\(/, " (", items[k])
      print ".BR " esc(items[k]) (k < m ? " ," : "")
    }
  }
}
