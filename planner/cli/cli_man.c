/* cli_man.c: the man page lockplan(1) and the bash completion script,
 * written from the same command tables as --help and the parser
 * (cli_command, cli_option), so an option cannot be documented, completed
 * or accepted on its own. The build runs `lockplan --dump-man` and
 * `lockplan --dump-completion` (main.c) into share/ of the build tree and
 * installs both.
 *
 * The man page: NAME, SYNOPSIS, DESCRIPTION, COMMANDS (a list, then one
 * subsection per command: its usage, description, options, notes and exit
 * codes), EXIT STATUS, ENVIRONMENT, FILES, SEE ALSO. Prose is filled by
 * roff; a line that starts with two spaces is an example, kept as it is. */
#include <stdio.h>
#include <string.h>

#include "cli_internal.h"

/* ---------------------------------------------------------------- roff text */

/* s[0..n) as roff text: '\' as \e, '-' as \- (a minus, as options need),
 * '~' as an unbreakable space, a '.' or '\'' that starts a line guarded */
static void roff_n(FILE* f, const char* s, size_t n, int line_start) {
  for (size_t i = 0; i < n; i++) {
    char c = s[i];
    if (line_start && (c == '.' || c == '\'')) fputs("\\&", f);
    line_start = 0;
    if (c == '\\') {
      fputs("\\e", f);
    } else if (c == '-') {
      fputs("\\-", f);
    } else if (c == '~') {
      fputs("\\ ", f);
    } else {
      fputc(c, f);
    }
  }
}

static void roff(FILE* f, const char* s) {
  roff_n(f, s, strlen(s), 1);
}

/* Prose: paragraphs filled by roff, blank lines between paragraphs, lines
 * that start with two spaces as examples (no fill, indented). */
static void prose(FILE* f, const cli_command* c, const char* text) {
  char buf[8192];
  const char* s = c ? cli_help_expand(c, text, buf, sizeof buf) : text;
  int in_example = 0;
  fputs(".PP\n", f);
  while (*s) {
    size_t len = strcspn(s, "\n");
    int example = len >= 2 && s[0] == ' ' && s[1] == ' ';
    if (example && !in_example) fputs(".RS 4\n.nf\n", f);
    if (!example && in_example) fputs(".fi\n.RE\n", f);
    in_example = example;
    if (len == 0) {
      fputs(".PP\n", f);
    } else {
      roff_n(f, example ? s + 2 : s, example ? len - 2 : len, 1);
      fputc('\n', f);
    }
    s += len;
    if (*s == '\n') s++;
  }
  if (in_example) fputs(".fi\n.RE\n", f);
}

/* ---------------------------------------------------------------- options */

/* \fB-o\fR, \fB--output\fR \fIFILE\fR */
static void option_label(FILE* f, const cli_option* table, const cli_option* o) {
  const cli_option* k = cli_option_canonical(table, o);
  if (o->letter) fprintf(f, "\\fB\\-%c\\fR, ", o->letter);
  fputs("\\fB", f);
  roff_n(f, o->name, strlen(o->name), 0);
  fputs("\\fR", f);
  if (k->arg) {
    fputs(" \\fI", f);
    roff_n(f, k->arg, strlen(k->arg), 0);
    fputs("\\fR", f);
  }
}

static void synopsis(FILE* f, const cli_command* c) {
  fprintf(f, ".PP\n\\fBlockplan %s\\fR", c->name);
  if (c->input) {
    fputs(" \\fI", f);
    roff_n(f, c->input, strlen(c->input), 0);
    fputs("\\fR", f);
  }
  for (int pass = 0; pass < 2; pass++) {
    for (const cli_option* o = c->options; o->name; o++) {
      if (o->alias_of || o->required != (pass == 0)) continue;
      const cli_option* k = cli_option_canonical(c->options, o);
      fputs(o->required ? "\n" : "\n[", f);
      char name[3] = {'-', o->letter, '\0'};
      fputs("\\fB", f);
      roff_n(f, o->letter ? name : o->name, strlen(o->letter ? name : o->name), 0);
      fputs("\\fR", f);
      if (k->arg) {
        fputs("\\ \\fI", f); /* an unbreakable space: the value stays with its option */
        roff_n(f, k->arg, strlen(k->arg), 0);
        fputs("\\fR", f);
      }
      /* \& : a "..]" that ends the line does not end a sentence */
      fputs(o->required ? "\\&" : "]\\&", f);
    }
  }
  fputc('\n', f);
}

static void options(FILE* f, const cli_command* c) {
  char buf[4096];
  fputs(".PP\n.B Options\n", f);
  for (const cli_option* o = c->options; o->name; o++) {
    fputs(".TP\n", f);
    option_label(f, c->options, o);
    fputc('\n', f);
    if (o->alias_of) {
      fputs("the same as \\fB", f);
      roff_n(f, o->alias_of, strlen(o->alias_of), 0);
      fputs("\\fR\n", f);
    } else {
      roff(f, cli_help_expand(c, o->help, buf, sizeof buf));
      fputc('\n', f);
    }
  }
  fputs(".TP\n\\fB\\-h\\fR, \\fB\\-\\-help\\fR\nshow the help of the command\n", f);
}

static void exits(FILE* f, const cli_exit* e, const char* title) {
  fprintf(f, ".PP\n.B %s\n", title);
  for (int i = 0; e[i].text; i++) {
    fprintf(f, ".TP\n.B %d\n", e[i].code);
    roff(f, e[i].text);
    fputc('\n', f);
  }
}

static void command_section(FILE* f, const cli_command* c) {
  fprintf(f, ".SS \"lockplan %s\"\n", c->name);
  synopsis(f, c);
  prose(f, c, c->description);
  options(f, c);
  if (c->notes) prose(f, c, c->notes);
  exits(f, c->exits, "Exit status");
}

/* ---------------------------------------------------------------- the page */

static void head(FILE* f) {
  fputs(
      ".\\\" lockplan(1), written by `lockplan --dump-man` from the command tables of\n"
      ".\\\" planner/cli/: edit those, not this file.\n",
      f);
  fprintf(f, ".TH LOCKPLAN 1 \"\" \"lockplan %s\" \"User Commands\"\n", LOCKPLAN_VERSION);
  fputs(
      ".ad l\n.nh\n.SH NAME\nlockplan \\- static model and lock planning for "
      "tendon\\-driven continuum robots with rod\\-based locking\n"
      ".SH SYNOPSIS\n\\fBlockplan\\fR \\fICOMMAND\\fR [\\fIOPTIONS\\fR] \\fIINPUT\\fR\n.br\n"
      "\\fBlockplan help\\fR [\\fICOMMAND\\fR]\n.br\n"
      "\\fBlockplan\\fR \\fB\\-\\-help\\fR | \\fB\\-\\-version\\fR | \\fB\\-v\\fR | "
      "\\fBversion\\fR\n",
      f);
  fputs(".SH DESCRIPTION\n", f);
  prose(f, NULL,
        "lockplan runs the 3D static model of a tendon-driven continuum robot whose passive\n"
        "backbones can be clamped by locking mechanisms on chosen disks, step by step through a\n"
        "lock and tension sequence, computes tip compliances and CMIs, plans lock sequences,\n"
        "tension paths and studies, calibrates robot files against measured shapes and draws\n"
        "the robot.\n\n"
        "Units are SI (m, N, N*m, rad) in every input and output; every compliance and CMI\n"
        "names its unit (the 6x6 CMI in rad^3/N^6, the translational one in m^3/N^3).\n\n"
        "An option's value is given as --name VALUE or --name=VALUE, and for an option with a\n"
        "letter as -o VALUE or -oVALUE; -- ends the options. Where -o is optional the output\n"
        "goes to stdout without it or with -o -. Every output file is written atomically: it\n"
        "appears complete or not at all.");
}

static void tail(FILE* f, const char* datadir) {
  for (int i = 0; cli_exit_codes[i].text; i++) {
    fprintf(f, ".TP\n.B %d\n", cli_exit_codes[i].code);
    roff(f, cli_exit_codes[i].text);
    fputc('\n', f);
  }
  prose(f, NULL, cli_exit_note); /* its lines, each guarded as a line of roff */
  fputs(".SH ENVIRONMENT\n.TP\n.B LOCKPLAN_NO_TMPFILE\n", f);
  roff(f,
       "set and not 0: write each output through a named temporary FILE.XXXXXX next to FILE "
       "instead of an unnamed one (O_TMPFILE)");
  fputs("\n.TP\n.BR OMPI_COMM_WORLD_SIZE \", \" PMI_SIZE \", \" PMIX_RANK\n", f);
  roff(f, "set by mpirun: lockplan study runs across its ranks (in a build with MPI)");
  fputs("\n.SH FILES\n", f);
  const char* share = datadir ? datadir : "share";
  fputs(".TP\n.I ", f);
  roff(f, share);
  fputs("/lockplan/configs\n", f);
  roff(f,
       "the shipped robots/, sequences/, sweeps/, goals/, measurements/ and studies/ files, "
       "each folder with a README.md that describes its format");
  fputs("\n.TP\n.IR FILE .XXXXXX\n", f);
  roff(f,
       "the temporary of an output where the file system has no O_TMPFILE; removed on SIGINT, "
       "SIGTERM and SIGHUP");
  fputs("\n.TP\n.IR RESULTS.csv .part\n", f);
  roff(f, "the rows of lockplan study so far, kept for --resume");
  fputs("\n.TP\n.I ", f);
  roff(f, share);
  fputs("/bash\\-completion/completions/lockplan\n", f);
  roff(f, "the bash completion of every command, option and option value");
  fputs("\n.SH SEE ALSO\n", f);
  roff(f,
       "README.md, docs/ and configs/*/README.md in the source tree: the model, "
       "its conventions and every file format.");
  fputc('\n', f);
}

int cli_write_man(FILE* f, const cli_command* const* cmds, int n, const char* datadir) {
  head(f);
  fputs(".SH COMMANDS\n", f);
  for (int i = 0; i < n; i++) {
    fprintf(f, ".TP\n.B %s\n", cmds[i]->name);
    roff(f, cmds[i]->summary);
    fputc('\n', f);
  }
  for (int i = 0; i < n; i++) command_section(f, cmds[i]);
  fputs(".SH EXIT STATUS\n", f);
  tail(f, datadir);
  return ferror(f) ? -1 : 0;
}

/* ---------------------------------------------------------------- bash completion */

static const char completion_head[] =
    "# bash completion of lockplan, written by `lockplan --dump-completion` from the\n"
    "# command tables of planner/cli/: edit those, not this file.\n"
    "\n"
    "# _lockplan_files CUR [EXT...]: files with one of the extensions, and directories\n"
    "_lockplan_files() {\n"
    "  local cur=$1 f e\n"
    "  shift\n"
    "  compopt -o filenames 2>/dev/null\n"
    "  local IFS=$'\\n'\n"
    "  for f in $(compgen -f -- \"$cur\"); do\n"
    "    if [[ -d $f || $# -eq 0 ]]; then COMPREPLY+=(\"$f\"); continue; fi\n"
    "    for e in \"$@\"; do\n"
    "      if [[ $f == *.\"$e\" ]]; then COMPREPLY+=(\"$f\"); break; fi\n"
    "    done\n"
    "  done\n"
    "}\n"
    "\n";

/* the completion of o's value: "file ...", "words ...", "none" (a number) */
static void value_kind(FILE* f, const cli_command* c, const cli_option* o) {
  const cli_option* k = cli_option_canonical(c->options, o);
  char buf[4096];
  fputs(k->complete ? cli_help_expand(c, k->complete, buf, sizeof buf) : "none", f);
}

static void completion_tables(FILE* f, const cli_command* const* cmds, int n) {
  fputs(
      "# _lockplan_value CMD OPTION: how OPTION's value completes, in kind ('': a flag or\n"
      "# no option)\n_lockplan_value() {\n  case \"$1 $2\" in\n",
      f);
  for (int i = 0; i < n; i++) {
    for (const cli_option* o = cmds[i]->options; o->name; o++) {
      if (!cli_option_canonical(cmds[i]->options, o)->arg) continue;
      fprintf(f, "    \"%s %s\"", cmds[i]->name, o->name);
      if (o->letter) fprintf(f, " | \"%s -%c\"", cmds[i]->name, o->letter);
      fputs(") kind=\"", f);
      value_kind(f, cmds[i], o);
      fputs("\" ;;\n", f);
    }
  }
  fputs("    *) kind= ;;\n  esac\n}\n\n", f);
  fputs(
      "# _lockplan_options CMD: the options of CMD, in opts\n_lockplan_options() {\n"
      "  case $1 in\n",
      f);
  for (int i = 0; i < n; i++) {
    fprintf(f, "    %s) opts=\"", cmds[i]->name);
    for (const cli_option* o = cmds[i]->options; o->name; o++) {
      if (o->letter) fprintf(f, "-%c ", o->letter);
      fprintf(f, "%s ", o->name);
    }
    fputs("-h --help\" ;;\n", f);
  }
  fputs("    *) opts= ;;\n  esac\n}\n\n", f);
}

static const char completion_main[] =
    "_lockplan() {\n"
    "  local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD - 1]}\n"
    "  local cmd=${COMP_WORDS[1]} opt= val= pre= kind opts\n"
    "  COMPREPLY=()\n"
    "  if ((COMP_CWORD == 1)); then\n"
    "    COMPREPLY=($(compgen -W \"$_lockplan_commands help version --help --version -v\" -- "
    "\"$cur\"))\n"
    "    return\n"
    "  fi\n"
    "  if [[ $cmd == help ]]; then\n"
    "    ((COMP_CWORD == 2)) && COMPREPLY=($(compgen -W \"$_lockplan_commands\" -- \"$cur\"))\n"
    "    return\n"
    "  fi\n"
    "  # the value of --opt VALUE, --opt=VALUE (one word, or three when '=' breaks words)\n"
    "  if [[ $cur == --*=* ]]; then\n"
    "    opt=${cur%%=*} val=${cur#*=} pre=\"$opt=\"\n"
    "  elif [[ $cur == = && $prev == --* ]]; then\n"
    "    opt=$prev val=\n"
    "  elif [[ $prev == = ]] && ((COMP_CWORD >= 3)); then\n"
    "    opt=${COMP_WORDS[COMP_CWORD - 2]} val=$cur\n"
    "  elif [[ $prev == -* ]]; then\n"
    "    opt=$prev val=$cur\n"
    "  fi\n"
    "  _lockplan_value \"$cmd\" \"$opt\"\n"
    "  if [[ -n $kind ]]; then\n"
    "    case $kind in\n"
    "      words\\ *) COMPREPLY=($(compgen -W \"${kind#words }\" -- \"$val\")) ;;\n"
    "      file) _lockplan_files \"$val\" ;;\n"
    "      file\\ *) _lockplan_files \"$val\" ${kind#file } ;;\n"
    "    esac\n"
    "    if [[ -n $pre ]]; then\n"
    "      local i\n"
    "      for i in \"${!COMPREPLY[@]}\"; do COMPREPLY[i]=$pre${COMPREPLY[i]}; done\n"
    "    fi\n"
    "    return\n"
    "  fi\n"
    "  if [[ $cur == -* ]]; then\n"
    "    _lockplan_options \"$cmd\"\n"
    "    COMPREPLY=($(compgen -W \"$opts\" -- \"$cur\"))\n"
    "    return\n"
    "  fi\n"
    "  _lockplan_files \"$cur\" yaml yml json\n"
    "}\n"
    "complete -F _lockplan lockplan\n";

int cli_write_completion(FILE* f, const cli_command* const* cmds, int n) {
  fputs(completion_head, f);
  completion_tables(f, cmds, n);
  fputs("_lockplan_commands=\"", f);
  for (int i = 0; i < n; i++) fprintf(f, "%s%s", i ? " " : "", cmds[i]->name);
  fputs("\"\n\n", f);
  fputs(completion_main, f);
  return ferror(f) ? -1 : 0;
}
