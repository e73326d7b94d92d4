/* fuzz_driver.c: the fuzz target's deterministic driver, for compilers
 * without libFuzzer (gcc) and for ctest: `fuzz_inputs [N [SEED]]` makes N
 * inputs (default 2000) from the shipped configs/ files by seeded
 * mutations and feeds each to fuzz_one with the kind of the file it came
 * from (and, one case in eight, another kind), so the same N and SEED
 * always run the same cases.
 *
 * Mutations, 1 to 4 per case, chosen to reach the readers' edges: flip,
 * insert or delete bytes; cut the text; duplicate a line (a list grows) or
 * a line many times (past a limit: 12,000 copies, one case in 64); put a
 * YAML token where a value was (anchors, aliases, tags, flow brackets,
 * tabs, a second document, a duplicate key); replace a number by a
 * boundary value (0, -1, 1e308, -1e-320, .nan, .inf, 2147483648,
 * 99999999999999999999, a value in mm). Prints the count of inputs that
 * loaded and that were refused per kind; exits 0 unless a sanitizer or an
 * abort stops it.
 */
#define _POSIX_C_SOURCE 200809L

#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_inputs.h"

typedef struct text {
  char* s;
  size_t n;
} text;

static uint64_t state;

static uint64_t next(void) { /* splitmix64 */
  uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

static size_t below(size_t n) {
  return n ? (size_t)(next() % n) : 0;
}

static void* xrealloc(void* p, size_t n) {
  void* q = realloc(p, n);
  if (!q) {
    fputs("fuzz_inputs: out of memory\n", stderr);
    exit(2);
  }
  return q;
}

/* replace t[at, at + del) by ins (len k) */
static void splice(text* t, size_t at, size_t del, const char* ins, size_t k) {
  if (at > t->n) at = t->n;
  if (del > t->n - at) del = t->n - at;
  /* grow before the tail moves right, shrink after it moved left */
  if (k > del) t->s = xrealloc(t->s, t->n - del + k + 1);
  memmove(t->s + at + k, t->s + at + del, t->n - at - del);
  if (k <= del) t->s = xrealloc(t->s, t->n - del + k + 1);
  memcpy(t->s + at, ins, k);
  t->n = t->n - del + k;
  t->s[t->n] = '\0';
}

/* the line around position p: [*a, *b) including its '\n' */
static void line_at(const text* t, size_t p, size_t* a, size_t* b) {
  *a = p;
  while (*a > 0 && t->s[*a - 1] != '\n') (*a)--;
  *b = p;
  while (*b < t->n && t->s[*b] != '\n') (*b)++;
  if (*b < t->n) (*b)++;
}

static const char* const TOKENS[] = {"&a ",        "*a",       "!!str ",
                                     "[",          "]",        "{",
                                     "}",          ",",        ": ",
                                     "- ",         "\t",       "---\n",
                                     "...\n",      "'",        "\"",
                                     "|\n",        "#",        "?",
                                     "~",          "",         "\xff\xfe",
                                     "robot: x\n", "steps:\n", "name: a\nname: b\n",
                                     "\n  - ",     "null",     "[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[",
                                     "\\u0000"};
static const char* const NUMBERS[] = {"0",       "-1",         "1e308",
                                      "-1e-320", ".nan",       ".inf",
                                      "-.inf",   "2147483648", "99999999999999999999",
                                      "240",     "1e-300",     "-0",
                                      "0x10",    "1_000",      "3.0e9",
                                      "512"};

/* a number's span at or after p: [*a, *b), 0 if none */
static int number_at(const text* t, size_t p, size_t* a, size_t* b) {
  for (size_t i = p; i < t->n; i++)
    if ((t->s[i] >= '0' && t->s[i] <= '9') || t->s[i] == '.') {
      *a = i;
      while (*a > 0 && (t->s[*a - 1] == '-' || t->s[*a - 1] == '.')) (*a)--;
      *b = i;
      while (*b < t->n && strchr("0123456789.eE+-", t->s[*b])) (*b)++;
      return 1;
    }
  return 0;
}

static void mutate(text* t) {
  size_t p = below(t->n + 1), a, b;
  switch (below(9)) {
    case 0: /* flip a byte */
      if (t->n) t->s[below(t->n)] ^= (char)(1u << below(8));
      break;
    case 1: { /* insert a byte */
      char c = (char)(1 + below(255));
      splice(t, p, 0, &c, 1);
      break;
    }
    case 2: /* delete a span */
      splice(t, p, 1 + below(16), "", 0);
      break;
    case 3: /* cut the text */
      splice(t, p, t->n, "", 0);
      break;
    case 4: { /* duplicate a line, a few times or past a limit */
      line_at(t, p, &a, &b);
      size_t times = below(64) == 0 ? 12000 : 1 + below(4), k = b - a;
      char* line = malloc(k + 1);
      if (!line || k == 0) {
        free(line);
        break;
      }
      memcpy(line, t->s + a, k);
      char* block = malloc(k * times);
      if (block) {
        for (size_t i = 0; i < times; i++) memcpy(block + i * k, line, k);
        splice(t, b, 0, block, k * times);
      }
      free(block);
      free(line);
      break;
    }
    case 5:
    case 6: { /* a YAML token */
      const char* tok = TOKENS[below(sizeof TOKENS / sizeof *TOKENS)];
      splice(t, p, below(3) ? 0 : below(8), tok, strlen(tok));
      break;
    }
    default: /* a boundary number */
      if (number_at(t, p, &a, &b)) {
        const char* num = NUMBERS[below(sizeof NUMBERS / sizeof *NUMBERS)];
        splice(t, a, b - a, num, strlen(num));
      }
      break;
  }
}

/* every .yaml file of configs/DIR */
static int read_seeds(const char* src, const char* dir, text** out, int* n) {
  char path[1400];
  snprintf(path, sizeof path, "%s/configs/%s", src, dir);
  DIR* d = opendir(path);
  if (!d) return -1;
  struct dirent* e;
  while ((e = readdir(d))) {
    size_t len = strlen(e->d_name);
    if (len < 6 || strcmp(e->d_name + len - 5, ".yaml") != 0) continue;
    snprintf(path, sizeof path, "%s/configs/%s/%s", src, dir, e->d_name);
    FILE* f = fopen(path, "rb");
    if (!f) continue;
    text t = {NULL, 0};
    char buf[4096];
    size_t k;
    while ((k = fread(buf, 1, sizeof buf, f)) > 0) {
      t.s = xrealloc(t.s, t.n + k + 1);
      memcpy(t.s + t.n, buf, k);
      t.n += k;
    }
    fclose(f);
    if (!t.s) continue;
    t.s[t.n] = '\0';
    *out = xrealloc(*out, (size_t)(*n + 1) * sizeof **out);
    (*out)[(*n)++] = t;
  }
  closedir(d);
  return 0;
}

#ifndef TDCR_FUZZ_LIBFUZZER
int main(int argc, char** argv) {
  long n_case = argc > 1 ? atol(argv[1]) : 2000;
  state = argc > 2 ? strtoull(argv[2], NULL, 10) : 1;
  const char* src = getenv("TDCR_SOURCE_DIR");
  if (!src || !*src) src = ".";
  fuzz_base_set(src);
  text* seeds[FUZZ_KINDS] = {0};
  int n_seed[FUZZ_KINDS] = {0};
  for (int k = 0; k < FUZZ_KINDS; k++)
    if (read_seeds(src, fuzz_kind_dir[k], &seeds[k], &n_seed[k]) || n_seed[k] == 0) {
      fprintf(stderr, "fuzz_inputs: no seeds in %s/configs/%s\n", src, fuzz_kind_dir[k]);
      return 2;
    }
  long loaded[FUZZ_KINDS] = {0}, refused[FUZZ_KINDS] = {0};
  for (long c = 0; c < n_case; c++) {
    int from = (int)below(FUZZ_KINDS);
    const text* seed = &seeds[from][below((size_t)n_seed[from])];
    text t = {malloc(seed->n + 1), seed->n};
    if (!t.s) return 2;
    memcpy(t.s, seed->s, seed->n + 1);
    int m = 1 + (int)below(4);
    for (int i = 0; i < m; i++) mutate(&t);
    int kind = below(8) == 0 ? (int)below(FUZZ_KINDS) : from;
    if (fuzz_one(kind, t.s))
      loaded[kind]++;
    else
      refused[kind]++;
    free(t.s);
  }
  printf("fuzz_inputs: %ld cases (seed %llu)\n", n_case,
         (unsigned long long)(argc > 2 ? strtoull(argv[2], NULL, 10) : 1));
  static const char* const NAMES[FUZZ_KINDS] = {"robot", "sequence",   "sequence+robot",
                                                "goal",  "goal+robot", "measurements",
                                                "sweep", "study",      "scene"};
  for (int k = 0; k < FUZZ_KINDS; k++)
    printf("  %-15s %6ld loaded %6ld refused\n", NAMES[k], loaded[k], refused[k]);
  for (int k = 0; k < FUZZ_KINDS; k++) {
    for (int i = 0; i < n_seed[k]; i++) free(seeds[k][i].s);
    free(seeds[k]);
  }
  fuzz_base_clear();
  return 0;
}
#endif
