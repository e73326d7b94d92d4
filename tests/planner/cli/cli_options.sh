#!/usr/bin/env bash
# cli_options.sh: one option table per command is the source of its parser,
# its --help, the bash completion and the man page, so they name the same
# options:
#   - for every command, the options of `lockplan CMD --help`, of the
#     completion (`lockplan CMD -<TAB>`) and of its man page section are one
#     set; the parser accepts each of them (never "unknown option"), refuses
#     the other commands' usual options (--robot, --format, --max-steps, ...)
#     that are not in the set, and every option name the command's source
#     compares argv with is in the set;
#   - every completion word of a value (--format yaml, --planner RRT, ...) is
#     a value the parser takes;
#   - the completion completes commands, `help COMMAND`, values after
#     "--opt ", "--opt=" (split at '=' or not) and files by extension;
#   - the man page renders without a warning (man --warnings, else groff
#     -ww, else a structural check) and has a section per command; the files
#     in the build tree (what make install installs) are the current dumps;
#   - --opt=VALUE, -oFILE and -o - (stdout) work as the help says.
# Usage: bash cli_options.sh LOCKPLAN_BINARY SOURCE_DIR
set -u

LOCKPLAN=${1:?usage: cli_options.sh LOCKPLAN_BINARY SOURCE_DIR}
SRC=${2:?usage: cli_options.sh LOCKPLAN_BINARY SOURCE_DIR}
LOCKPLAN=$(readlink -f "$LOCKPLAN")
BUILD_SHARE=$(dirname "$LOCKPLAN")/share

. "$(dirname "$0")/lib_cli.sh"

commands=$("$LOCKPLAN" --help | sed -n '/^commands:/,/^$/s/^  \([a-z]*\) .*/\1/p')
[ -n "$commands" ] || fail "no commands in lockplan --help"

# the source file of each command's parser
source_of() {
  case $1 in
    solve) echo "$SRC/planner/cli/solve.c" ;;
    serve) echo "$SRC/planner/serve/cmd_serve.c" ;;
    *) echo "$SRC/planner/cli/cmd_$1.c" ;;
  esac
}

"$LOCKPLAN" --dump-man "$tmp/lockplan.1" || fail "--dump-man"
"$LOCKPLAN" --dump-completion "$tmp/completion.bash" || fail "--dump-completion"
# shellcheck disable=SC1091
. "$tmp/completion.bash"

# complete WORD...: COMPREPLY of the completion for the command line WORD...
# (the last word is the one being completed), one per line, sorted
complete_words() {
  COMP_WORDS=("$@")
  COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
  COMPREPLY=()
  _lockplan 2>/dev/null
  printf '%s\n' "${COMPREPLY[@]}" | sed '/^$/d' | sort
}

# option names of `lockplan CMD --help` ("-o, --output FILE" gives -o and --output)
help_options() {
  "$LOCKPLAN" "$1" --help | sed -n '/^options:/,/^$/p' |
    grep -oE '^  (-[a-z], )?--[a-z-]+' | tr ',' '\n' | tr -d ' ' | sed '/^$/d' | sort -u
}

# option names of the man page's section of CMD
man_options() {
  sed -n "/^\.SS \"lockplan $1\"/,/^\.S[SH] /p" "$tmp/lockplan.1" |
    sed -n '/^\.TP$/{n;p}' | sed 's/\\-/-/g' | grep -oE '\\fB-[-a-z]+' | sed 's/\\fB//' | sort -u
}

# value options of CMD's help: rows whose name is followed by a value
value_options() {
  "$LOCKPLAN" "$1" --help | sed -n '/^options:/,/^$/p' |
    grep -E '^  (-[a-z], )?--[a-z-]+ [^ ]' | grep -oE -- '--[a-z-]+' | head -n 1000 | sort -u
}

all_options=$(for c in $commands; do help_options "$c"; done | sort -u)
likely="--max-steps --robot --format --seed --time-limit --time --output -o --draw --chart --quiet
  --steps-csv --summary --report"

for c in $commands; do
  help_opts=$(help_options "$c")
  comp_opts=$(complete_words lockplan "$c" -)
  man_opts=$(man_options "$c")
  [ -n "$help_opts" ] || fail "$c: no options in --help"
  if [ "$help_opts" = "$comp_opts" ]; then pass "$c: --help and the completion name the same options"; else
    fail "$c: --help and completion differ: $(diff <(echo "$help_opts") <(echo "$comp_opts") | grep '^[<>]' | tr '\n' ' ')"
  fi
  if [ "$help_opts" = "$man_opts" ]; then pass "$c: --help and the man page name the same options"; else
    fail "$c: --help and man page differ: $(diff <(echo "$help_opts") <(echo "$man_opts") | grep '^[<>]' | tr '\n' ' ')"
  fi
  # the parser takes every listed option; with no input file it stops at
  # "missing" (serve has no input file: a bad --port after the option stops it)
  stop=()
  [ "$c" = serve ] && stop=(--port -1)
  values=$(value_options "$c")
  for o in $help_opts; do
    case $o in -h | --help) continue ;; esac
    long=$o
    [ "$o" = -o ] && long=--output
    if grep -qxF -- "$long" <<<"$values"; then run "$c" "$o" x "${stop[@]}"; else run "$c" "$o" "${stop[@]}"; fi
    if grep -q "unknown option" "$tmp/err" || [ "$rc" -ne 2 ]; then
      fail "$c: the parser does not take $o (exit $rc)"
    fi
  done
  # and refuses the other commands' options (those that most often belong to
  # one command and not another; a run each is a process start, slow under
  # the sanitizers)
  for o in $all_options; do
    grep -qxF -- "$o" <<<"$help_opts" && continue
    case " $likely " in *" $o "*) ;; *) continue ;; esac
    run "$c" "$o" x
    grep -q "unknown option '$o'" "$tmp/err" || fail "$c: $o is not in --help but is not refused"
  done
  # every name the source compares argv with is an option of the table
  src_opts=$(grep -oE 'strcmp\((name|arg), "-[-a-z]+"\)' "$(source_of "$c")" | grep -oE '"-[-a-z]+"' |
    tr -d '"' | sort -u)
  for o in $src_opts; do
    grep -qxF -- "$o" <<<"$help_opts" || fail "$c: the source handles $o, which --help does not list"
  done
  # every completion word of a value is a value the parser takes: all of an
  # option's words in one run (each is checked as it is read, and only then
  # does the parser find the input missing)
  for o in $values; do
    words=$(complete_words lockplan "$c" "$o" "")
    args=()
    for w in $words; do
      [ -e "$w" ] || args+=("$o" "$w") # files are not words
    done
    [ ${#args[@]} -eq 0 ] && continue
    run "$c" "${args[@]}"
    grep -q "^lockplan $c: missing" "$tmp/err" ||
      fail "$c $o: a completion word the parser refuses: $(head -1 "$tmp/err")"
  done
done

# ---------------------------------------------------------------- completion
[ "$(complete_words lockplan so)" = solve ] || fail "completion: lockplan so"
[ "$(complete_words lockplan help ca)" = calibrate ] || fail "completion: lockplan help ca"
complete_words lockplan "" | grep -qx -- --version || fail "completion: lockplan --version"
want=$(printf 'csv\njson\nyaml\n')
[ "$(complete_words lockplan solve --format "")" = "$want" ] || fail "completion: solve --format VALUE"
[ "$(complete_words lockplan solve --format = "")" = "$want" ] || fail "completion: solve --format=VALUE split at ="
[ "$(complete_words lockplan solve --format=j)" = "--format=json" ] || fail "completion: --format=j in one word"
[ "$(complete_words lockplan path --planner RRTC)" = RRTConnect ] || fail "completion: path --planner RRTC"
[ -z "$(complete_words lockplan plan --seed "")" ] || fail "completion: a number has no completion"
mkdir -p "$tmp/files/sub" && : >"$tmp/files/a.yaml" && : >"$tmp/files/b.png" && : >"$tmp/files/c.txt"
(
  cd "$tmp/files" || exit 1
  [ "$(complete_words lockplan draw x.yaml -o "")" = "$(printf 'b.png\nsub\n')" ] || exit 1
  [ "$(complete_words lockplan solve "")" = "$(printf 'a.yaml\nsub\n')" ] || exit 2
) && pass "completion of files by extension" || fail "completion of files by extension (case $?)"

# ---------------------------------------------------------------- man page
for c in $commands; do
  grep -q "^\.SS \"lockplan $c\"" "$tmp/lockplan.1" || fail "man page: no section for $c"
done
for s in NAME SYNOPSIS DESCRIPTION COMMANDS "EXIT STATUS" ENVIRONMENT FILES; do
  grep -q "^\.SH $s" "$tmp/lockplan.1" || fail "man page: no $s section"
done
if command -v man >/dev/null; then
  LC_ALL=C.UTF-8 MANWIDTH=80 man --warnings -l "$tmp/lockplan.1" >"$tmp/man.txt" 2>"$tmp/err"
  if [ -s "$tmp/err" ] || ! grep -q "lockplan study" "$tmp/man.txt"; then fail "man -l: warnings or no text"; else
    pass "man --warnings -l renders the page without a warning"; fi
elif command -v groff >/dev/null; then
  groff -man -ww -z "$tmp/lockplan.1" 2>"$tmp/err"
  [ -s "$tmp/err" ] && fail "groff -ww: warnings" || pass "groff -man -ww: no warning"
else
  pass "neither man nor groff: the structural checks only"
fi
# what the build installs is the current dump
datadir=$(sed -n 's|^\.I \(.*\)/lockplan/configs$|\1|p' "$BUILD_SHARE/man/man1/lockplan.1" 2>/dev/null | sed 's/\\-/-/g')
"$LOCKPLAN" --dump-man "$tmp/fresh.1" "$datadir"
cmp -s "$tmp/fresh.1" "$BUILD_SHARE/man/man1/lockplan.1" || fail "share/man/man1/lockplan.1 of the build is not the current page"
cmp -s "$tmp/completion.bash" "$BUILD_SHARE/bash-completion/completions/lockplan" ||
  fail "share/bash-completion/completions/lockplan of the build is not the current script"

# ---------------------------------------------------------------- value forms
SEQ="$SRC/configs/sequences/case1.yaml"
run solve "$SEQ" -o -
head -1 "$tmp/out" | grep -q '^---' && pass "solve -o - writes to stdout" || fail "solve -o -"
run solve "$SEQ" --output="$tmp/eq.yaml"
[ "$rc" -eq 0 ] && [ -s "$tmp/eq.yaml" ] && pass "--output=FILE" || fail "--output=FILE"
run solve "$SEQ" -o"$tmp/short.json"
"$PY" -c 'import json, sys; json.load(open(sys.argv[1]))' "$tmp/short.json" 2>/dev/null &&
  pass "-oFILE" || fail "-oFILE"
run solve "$SEQ" --compliance=1
grep -q "takes no value" "$tmp/err" && [ "$rc" -eq 2 ] && pass "a flag refuses =VALUE" || fail "--compliance=1"
for c in $commands; do
  "$LOCKPLAN" "$c" --help | grep -q -- "--name=VALUE" || fail "$c --help does not give the --name=VALUE form"
done

finish
