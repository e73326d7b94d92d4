/* format_infer.c: the report format from the output file's extension when
 * --format is not given: -o r.json writes JSON, r.csv CSV, r.yaml or r.yml
 * YAML; anything else (stdout included) stays YAML, the default. An explicit
 * --format always wins. */
#include <string.h>
#include <strings.h>

#include "cli_internal.h"

static int ends_with(const char* s, const char* tail) {
  size_t n = strlen(s), m = strlen(tail);
  return n > m && strcasecmp(s + n - m, tail) == 0;
}

cli_format cli_format_resolve(cli_format given, const char* output) {
  if (given != CLI_FORMAT_AUTO) return given;
  if (output && ends_with(output, ".json")) return CLI_FORMAT_JSON;
  if (output && ends_with(output, ".csv")) return CLI_FORMAT_CSV;
  return CLI_FORMAT_YAML;
}
