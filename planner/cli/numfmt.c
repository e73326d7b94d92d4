/* numfmt.c: the shortest decimal form of a double that reads back to the
 * same double, so that reports say 0.24 and not 0.23999999999999999 while
 * still round-tripping exactly (a plan replayed from its YAML gives the
 * same tensions bit for bit).
 *
 * The text is, by definition, the one of trying every length: the first p
 * from 1 to 16 for which snprintf("%.*g", p, x) reads back to x with
 * strtod (17 always does: IEEE 754 binary64), printed with %.*g, except
 * that numbers from 1 to 1e15 keep %g's fixed notation (30, not 3e+01):
 * p is raised to the digits of the integer part.
 *
 * Speed: that costs up to 17 snprintf and strtod per number, and a report
 * of 600 numbers spent milliseconds on it (lockplan serve's answers:
 * docs/serve.md). The same text is now computed exactly with integers, as
 * Steele & White's and Burger & Dybvig's free-format printing does (Dragon4):
 * x = m 2^e is R / S 10^k with big integers R, S, and half the gaps to the
 * neighbouring doubles are M- / S and M+ / S (M- = M+ / 2 at a power of
 * two). The digits come one at a time (R = 10 R mod S); after the p-th,
 * R / S is what is left of x below them, so the correctly rounded p-digit
 * decimal (%.*g rounds half to even: 0.125 -> 0.12) is the truncation when
 * 2R < S (or = S with an even last digit), else the truncation plus one
 * unit, and it reads back to x (strtod rounds to nearest, ties to the even
 * mantissa) iff it lies within the gap: R < M- when rounded down, S - R <
 * M+ when rounded up, with equality allowed when m is even. The digits are
 * then laid out as %g lays them out. No floating point decides anything but
 * the first guess of k (corrected with integers) and the integer part's
 * digit count, computed as before (floor(log10(|x|)) + 1). R, S and the
 * gaps fit 64-bit integers for about 1e-2 to 1e15 (once their common
 * powers of two are dropped), 128-bit ones from 3e-20 to 1e35, and take
 * big integers beyond (or everywhere, on a compiler without __int128).
 * tests/planner/cli/cli_numfmt_check.c compares it with the snprintf
 * search on millions of doubles of every kind; zero and non-finite values
 * keep that search. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_internal.h"

/* ---------------------------------------------------------------- big integers */

/* Unsigned, little-endian 32-bit limbs. The largest value met: 10 S for x
 * near DBL_MAX (S = 4 10^309, under 2^1032) or 10 R for x = 2^-1074 (R
 * under 2^1080): 34 limbs. */
enum { BIG_LIMBS = 40 };

typedef struct big {
  int n; /* limbs in use; 0 for zero; d[n - 1] != 0 */
  uint32_t d[BIG_LIMBS];
} big;

static void big_set(big* a, uint64_t v) {
  a->n = 0;
  while (v) {
    a->d[a->n++] = (uint32_t)v;
    v >>= 32;
  }
}

static void big_shl(big* a, int bits) {
  if (a->n == 0 || bits == 0) return;
  int w = bits / 32, b = bits % 32;
  if (b) {
    uint32_t carry = 0;
    for (int i = 0; i < a->n; i++) {
      uint32_t v = a->d[i];
      a->d[i] = (v << b) | carry;
      carry = v >> (32 - b);
    }
    if (carry) a->d[a->n++] = carry;
  }
  if (w) {
    memmove(a->d + w, a->d, (size_t)a->n * sizeof a->d[0]);
    memset(a->d, 0, (size_t)w * sizeof a->d[0]);
    a->n += w;
  }
}

static void big_mul_small(big* a, uint32_t m) {
  uint64_t carry = 0;
  for (int i = 0; i < a->n; i++) {
    uint64_t v = (uint64_t)a->d[i] * m + carry;
    a->d[i] = (uint32_t)v;
    carry = v >> 32;
  }
  if (carry) a->d[a->n++] = (uint32_t)carry;
}

static void big_mul_pow10(big* a, int k) {
  for (; k >= 9; k -= 9) big_mul_small(a, 1000000000u);
  static const uint32_t p10[9] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000};
  if (k > 0) big_mul_small(a, p10[k]);
}

static int big_cmp(const big* a, const big* b) {
  if (a->n != b->n) return a->n < b->n ? -1 : 1;
  for (int i = a->n - 1; i >= 0; i--)
    if (a->d[i] != b->d[i]) return a->d[i] < b->d[i] ? -1 : 1;
  return 0;
}

/* a -= b, for a >= b */
static void big_sub(big* a, const big* b) {
  int64_t borrow = 0;
  for (int i = 0; i < a->n; i++) {
    int64_t v = (int64_t)a->d[i] - (i < b->n ? (int64_t)b->d[i] : 0) - borrow;
    borrow = v < 0;
    a->d[i] = (uint32_t)(v + (borrow ? ((int64_t)1 << 32) : 0));
  }
  while (a->n > 0 && a->d[a->n - 1] == 0) a->n--;
}

/* sign of a + b - c */
static int big_add_cmp(const big* a, const big* b, const big* c) {
  big s;
  uint64_t carry = 0;
  int n = a->n > b->n ? a->n : b->n;
  for (int i = 0; i < n; i++) {
    uint64_t v = (uint64_t)(i < a->n ? a->d[i] : 0) + (i < b->n ? b->d[i] : 0) + carry;
    s.d[i] = (uint32_t)v;
    carry = v >> 32;
  }
  s.n = n;
  if (carry) s.d[s.n++] = (uint32_t)carry;
  return big_cmp(&s, c);
}

/* ---------------------------------------------------------------- digits */

/* Appends the next digit of R / S (R < S) and leaves R = 10 R mod S. */
static int next_digit(big* r, const big* s) {
  big_mul_small(r, 10);
  int d = 0;
  /* a guess from the leading limbs, then at most a step or two by hand */
  if (r->n >= s->n && s->n > 0) {
    int top = s->n - 1;
    uint64_t rt = r->d[top];
    if (r->n > s->n) rt += (uint64_t)r->d[top + 1] << 32;
    uint64_t q = rt / ((uint64_t)s->d[top] + 1); /* never above the digit */
    if (q > 0) {
      big t = *s;
      big_mul_small(&t, (uint32_t)q);
      big_sub(r, &t);
      d = (int)q;
    }
  }
  while (big_cmp(r, s) >= 0) {
    big_sub(r, s);
    d++;
  }
  return d;
}

/* The digits of x = m 2^e (the lengths as the header says) with big
 * integers: dig[0..*np-1] of 0.ddd 10^*kp, *upp set when they round up. */
static void digits_big(uint64_t m, int e, int asym, int even, int whole, char* dig, int* np,
                       int* kp, int* upp, double a) {
  /* x = R / S, the half gaps M- / S and M+ / S */
  big r, s, mp, mm;
  big_set(&r, m);
  big_set(&s, 1);
  big_set(&mp, 1);
  if (e >= 0) {
    big_shl(&r, e + 1 + asym);
    big_shl(&s, 1 + asym);
    big_shl(&mp, e + asym);
  } else {
    big_shl(&r, 1 + asym);
    big_shl(&s, 1 + asym - e);
    big_shl(&mp, asym);
  }
  big_set(&mm, 1);
  if (e >= 0) big_shl(&mm, e);

  /* 10^(k-1) <= x < 10^k, so that R / S 10^-k is in [0.1, 1) */
  int k = (int)ceil(log10(a));
  if (k >= 0) {
    big_mul_pow10(&s, k);
  } else {
    big_mul_pow10(&r, -k);
    big_mul_pow10(&mp, -k);
    big_mul_pow10(&mm, -k);
  }
  while (big_cmp(&r, &s) >= 0) {
    big_mul_small(&s, 10);
    k++;
  }
  for (;;) {
    big t = r;
    big_mul_small(&t, 10);
    if (big_cmp(&t, &s) >= 0) break;
    r = t;
    big_mul_small(&mp, 10);
    big_mul_small(&mm, 10);
    k--;
  }

  int shortest = 0, p = 0; /* the length found, the digits made */
  for (;;) {
    int d = next_digit(&r, &s);
    dig[p++] = (char)('0' + d);
    big_mul_small(&mp, 10);
    big_mul_small(&mm, 10);
    big t = r;
    big_mul_small(&t, 2); /* 2R against S: the correctly rounded p digits */
    int c = big_cmp(&t, &s);
    int round_up = c > 0 || (c == 0 && (d & 1));
    if (!shortest) {
      int ok;
      if (p >= 17) {
        ok = 1; /* 17 digits always read back */
      } else if (round_up) {
        int g = big_add_cmp(&r, &mp, &s);
        ok = g > 0 || (g == 0 && even);
      } else {
        int g = big_cmp(&r, &mm);
        ok = g < 0 || (g == 0 && even);
      }
      if (ok) shortest = p;
    }
    if (shortest && p >= whole) {
      *upp = round_up;
      break;
    }
  }
  *np = p;
  *kp = k;
}

/* ---------------------------------------------------------------- 128 bits */

#ifdef __SIZEOF_INT128__
__extension__ typedef unsigned __int128 u128;

/* The digit loop on R < S with the half gaps M+ (mp) and M- (mm), in
 * integers of type T wide enough for 10 S and 11 S: the digits into dig,
 * their count into *np, *upp set when the last one rounds up (see the
 * header). */
#define DIGIT_LOOP(name, T)                                                                   \
  static void name(T r, T s, T mp, T mm, int even, int whole, char* dig, int* np, int* upp) { \
    T half = s >> 1; /* S is even */                                                          \
    int shortest = 0, p = 0;                                                                  \
    for (;;) {                                                                                \
      r *= 10;                                                                                \
      int d = 0;                                                                              \
      while (r >= s) {                                                                        \
        r -= s;                                                                               \
        d++;                                                                                  \
      }                                                                                       \
      dig[p++] = (char)('0' + d);                                                             \
      mp *= 10;                                                                               \
      mm *= 10;                                                                               \
      int round_up = r > half || (r == half && (d & 1));                                      \
      if (!shortest) {                                                                        \
        int ok;                                                                               \
        if (p >= 17)                                                                          \
          ok = 1;                                                                             \
        else if (round_up)                                                                    \
          ok = s - r < mp || (s - r == mp && even);                                           \
        else                                                                                  \
          ok = r < mm || (r == mm && even);                                                   \
        if (ok) shortest = p;                                                                 \
      }                                                                                       \
      if (shortest && p >= whole) {                                                           \
        *upp = round_up;                                                                      \
        break;                                                                                \
      }                                                                                       \
    }                                                                                         \
    *np = p;                                                                                  \
  }

DIGIT_LOOP(digits_64, uint64_t)
DIGIT_LOOP(digits_u128, u128)

/* the trailing zero bits of v > 0 */
static int ctz_128(u128 v) {
  uint64_t lo = (uint64_t)v;
  return lo ? __builtin_ctzll(lo) : 64 + __builtin_ctzll((uint64_t)(v >> 64));
}

/* The same digits with 128-bit integers, when S < 2^120 (then R, 10 R and
 * the half gaps over the 17 digits stay below 2^127): from about 3e-20 to
 * 1e35, the numbers of the reports. Returns 0 (nothing done) outside. */
static int digits_128(uint64_t m, int e, int asym, int even, int whole, char* dig, int* np, int* kp,
                      int* upp, double a) {
  const u128 limit = (u128)1 << 120;
  if (e < -116 || e > 64) return 0;
  u128 r, s, mp, mm;
  if (e >= 0) {
    r = (u128)m << (e + 1 + asym);
    s = (u128)1 << (1 + asym);
    mp = (u128)1 << (e + asym);
    mm = (u128)1 << e;
  } else {
    r = (u128)m << (1 + asym);
    s = (u128)1 << (1 + asym - e);
    mp = (u128)1 << asym;
    mm = 1;
  }
  int k = (int)ceil(log10(a));
  if (k >= 0) {
    for (int i = 0; i < k; i++) {
      if (s >= limit / 10) return 0;
      s *= 10;
    }
  } else {
    for (int i = 0; i < -k; i++) {
      if (r >= limit) return 0; /* R < 10 S keeps it below 2^124 when S fits */
      r *= 10;
      mp *= 10;
      mm *= 10;
    }
  }
  if (s >= limit) return 0;
  while (r >= s) {
    if (s >= limit / 10) return 0;
    s *= 10;
    k++;
  }
  while (10 * r < s) {
    r *= 10;
    mp *= 10;
    mm *= 10;
    k--;
  }
  /* R, S and the gaps share powers of two (S keeps one, so that S / 2 is
   * exact): without them the numbers of about 1e-2 to 1e15 fit 64 bits */
  int tz = ctz_128(r | mp | mm), ts = ctz_128(s) - 1;
  if (ts < tz) tz = ts;
  r >>= tz;
  s >>= tz;
  mp >>= tz;
  mm >>= tz;
  if (s < ((u128)1 << 60)) /* 10 S and the gaps after 17 digits (11 S) below 2^64 */
    digits_64((uint64_t)r, (uint64_t)s, (uint64_t)mp, (uint64_t)mm, even, whole, dig, np, upp);
  else
    digits_u128(r, s, mp, mm, even, whole, dig, np, upp);
  *kp = k;
  return 1;
}
#endif

/* The slow, obvious way (every length in turn), kept for zero and
 * non-finite values. */
static void by_search(char* buf, size_t sz, double x) {
  int p = 1;
  for (; p < 17; p++) {
    snprintf(buf, sz, "%.*g", p, x);
    if (strtod(buf, NULL) == x) break;
  }
  snprintf(buf, sz, "%.*g", p, x);
}

/* buf = %.*g (precision p) of the value 0.d[0]d[1]...d[p-1] 10^k, with
 * sign: fixed notation when p > X >= -4 for the exponent X = k - 1, else
 * d.ddde+XX; trailing zeros of the fraction dropped. */
static void layout(char* buf, size_t sz, int neg, const char* d, int p, int k) {
  char out[48];
  int n = 0, x = k - 1, nd = p;
  while (nd > 1 && d[nd - 1] == '0') nd--;
  if (neg) out[n++] = '-';
  if (p > x && x >= -4) {
    if (x < 0) {
      out[n++] = '0';
      out[n++] = '.';
      for (int i = 0; i < -x - 1; i++) out[n++] = '0';
      for (int i = 0; i < nd; i++) out[n++] = d[i];
    } else {
      for (int i = 0; i <= x; i++) out[n++] = i < nd ? d[i] : '0';
      if (nd > x + 1) {
        out[n++] = '.';
        for (int i = x + 1; i < nd; i++) out[n++] = d[i];
      }
    }
  } else {
    out[n++] = d[0];
    if (nd > 1) {
      out[n++] = '.';
      for (int i = 1; i < nd; i++) out[n++] = d[i];
    }
    int ax = x < 0 ? -x : x;
    out[n++] = 'e';
    out[n++] = x < 0 ? '-' : '+';
    if (ax >= 100) out[n++] = (char)('0' + ax / 100);
    out[n++] = (char)('0' + ax / 10 % 10);
    out[n++] = (char)('0' + ax % 10);
  }
  if (sz == 0) return;
  size_t len = (size_t)n < sz - 1 ? (size_t)n : sz - 1; /* as snprintf cuts */
  memcpy(buf, out, len);
  buf[len] = '\0';
}

void cli_shortest(char* buf, size_t sz, double x) {
  double a = fabs(x);
  if (a == 0.0 || !isfinite(a)) {
    by_search(buf, sz, x);
    return;
  }
  uint64_t bits;
  memcpy(&bits, &a, sizeof bits);
  int be = (int)(bits >> 52);
  uint64_t frac = bits & (((uint64_t)1 << 52) - 1);
  uint64_t m = be ? frac | ((uint64_t)1 << 52) : frac;
  int e = be ? be - 1075 : -1074;
  int asym = frac == 0 && be > 1; /* the gap below is half the one above */
  int even = (m & 1) == 0;        /* strtod's ties go to x */
  /* the integer part's digits, as %g's fixed notation needs them (the same
   * floating-point expression as before, so the same count) */
  int whole = 0;
  if (a >= 1.0 && a < 1e15) whole = (int)floor(log10(a)) + 1;
  char dig[24];
  int p = 0, k = 0, up = 0; /* the digits made, the exponent, rounding up at the last */
#ifdef __SIZEOF_INT128__
  if (!digits_128(m, e, asym, even, whole, dig, &p, &k, &up, a))
#endif
    digits_big(m, e, asym, even, whole, dig, &p, &k, &up, a);

  /* the p digits rounded, a carry past the first making it 10^k */
  if (up) {
    int i = p - 1;
    while (i >= 0 && dig[i] == '9') dig[i--] = '0';
    if (i >= 0) {
      dig[i]++;
    } else {
      dig[0] = '1';
      k++;
    }
  }
  layout(buf, sz, x < 0, dig, p, k);
}
