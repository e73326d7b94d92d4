/* suggest.c: "did you mean ...?" for a misspelt name (an unknown key of an
 * input file here, a command or an option in the CLI).
 *
 * The distance is Damerau-Levenshtein in its optimal-string-alignment form:
 * inserting, deleting or substituting one character, or swapping two
 * adjacent ones ("slove" -> "solve", "fromat" -> "format"), each counts 1;
 * case matters (a substitution). A word is suggested when it is within 2
 * edits and the edits are at most half of the longer name, so that "x" is
 * not "corrected" to "d". Two rows of the table and the one before are
 * kept (no allocation); names longer than TDCR_SUGGEST_MAX_LEN characters
 * are never suggested.
 */
#include <limits.h>
#include <string.h>

#include "tdcr_model.h"

enum { MAX_LEN = TDCR_SUGGEST_MAX_LEN };

static int min3(int a, int b, int c) {
  int m = a < b ? a : b;
  return m < c ? m : c;
}

int tdcr_edit_distance(const char* a, const char* b) {
  size_t na = strlen(a), nb = strlen(b);
  if (na > MAX_LEN || nb > MAX_LEN) return INT_MAX;
  int rows[3][MAX_LEN + 1];
  int *prev2 = rows[0], *prev = rows[1], *cur = rows[2];
  for (size_t j = 0; j <= nb; j++) prev[j] = (int)j;
  for (size_t i = 1; i <= na; i++) {
    cur[0] = (int)i;
    for (size_t j = 1; j <= nb; j++) {
      int cost = a[i - 1] != b[j - 1];
      cur[j] = min3(prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost);
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] &&
          prev2[j - 2] + 1 < cur[j])
        cur[j] = prev2[j - 2] + 1;
    }
    int* t = prev2;
    prev2 = prev;
    prev = cur;
    cur = t;
  }
  return prev[nb];
}

const char* tdcr_nearest_word(const char* typed, const char* const* words, int n_words) {
  const char* best = NULL;
  int best_d = INT_MAX;
  size_t nt = strlen(typed);
  for (int i = 0; n_words < 0 ? words[i] != NULL : i < n_words; i++) {
    if (!words[i] || strcmp(words[i], typed) == 0) continue;
    int d = tdcr_edit_distance(typed, words[i]);
    size_t nw = strlen(words[i]), longer = nt > nw ? nt : nw;
    if (d > TDCR_SUGGEST_MAX_EDITS || 2 * (size_t)d > longer) continue;
    if (d < best_d) {
      best = words[i];
      best_d = d;
    }
  }
  return best;
}
