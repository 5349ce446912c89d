/* libFuzzer target over the whole C ABI (scripts/fuzz.sh builds and runs it).
 *
 * The input picks an export, seeds valid arguments for it (as the contract
 * test does), then decodes one directive per parameter (its own buffer,
 * NULL, or another parameter's buffer; a flag, count, value or view layout
 * from tables of legal and illegal ones) and a list of mutations (a double
 * of a buffer set to a special value or to 8 raw bytes). abi_harness.h
 * checks the contract on the call: a broken rule aborts, which libFuzzer
 * reports with the input that triggered it. */
#include "abi_harness.h"

#include <stdlib.h>

typedef struct reader {
  const uint8_t *p;
  size_t n;
} reader;

static unsigned byte_of(reader *r) {
  if (r->n == 0) return 0;
  r->n--;
  return *r->p++;
}

static uint64_t u64_of(reader *r) {
  uint64_t v = 0;
  int i;
  for (i = 0; i < 8; i++) v = v << 8 | byte_of(r);
  return v;
}

static double double_of(reader *r) {
  uint64_t bits = u64_of(r);
  double d;
  memcpy(&d, &bits, sizeof d);
  return d;
}

static const unsigned long long COUNTS[] = {0, 1, 2, 3, 4, 5, 1ull << 25, (1ull << 33) + 1, (1ull << 60) + 1,
                                            1ull << 62, (1ull << 63) + 5, ~0ull};
static const long long FLAGS[] = {0, 1, -1, 2, 3, -2147483647 - 1, 2147483647, 0};
static const size_t STRIDES[] = {0, 1, 2, 3, 4, 5, 8, 16};

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  reader r = {data, size};
  abi_case c;
  const abi_export *e;
  uint64_t seed;
  int fn, k;
  char why[160];
  if (size < 3) return 0;
  fn = (int)((byte_of(&r) | byte_of(&r) << 8) % ABI_N_EXPORTS);
  e = &ABI_EXPORTS[fn];
  seed = u64_of(&r);
  abi_fill_all(fn, &seed, &c);
  for (k = 0; k < e->nparams; k++) {
    unsigned m = byte_of(&r), arg = m >> 3;
    enum abi_kind kind = e->params[k].kind;
    switch (kind) {
    case ABI_FLAG: c.u[k] = (unsigned long long)FLAGS[arg % 8]; break;
    case ABI_COUNT:
      /* Only counts the buffers hold (≤ 3 elements, ≤ 5x5 blocks) or that
       * the export must reject. */
      c.u[k] = abi_count(e, k, COUNTS[arg % 12]);
      break;
    case ABI_DOUBLE: c.d[k] = m & 1 ? double_of(&r) : abi_special((int)arg); break;
    case ABI_TEXT_LEN: c.u[k] = c.u[k] * (arg % 9) / 8; break; /* a prefix of the text */
    case ABI_TEXT_SIZE: c.u[k] = arg % 4 == 0 ? c.u[k] : arg % 48; break;
    default:
      if ((m & 7) == 4) c.mode[k] = ABI_NULL;
      else if ((m & 7) == 5) c.mode[k] = ABI_ALIAS + (int)(arg % (unsigned)e->nparams);
      if (c.mode[k] >= ABI_ALIAS && !abi_kind_is_pointer(e->params[c.mode[k] - ABI_ALIAS].kind)) c.mode[k] = ABI_OWN;
      if (c.mode[k] == ABI_ALIAS + k) c.mode[k] = ABI_OWN;
      if ((kind == ABI_VIEW_IN || kind == ABI_VIEW_OUT) && (m & 7) == 6) {
        unsigned b = byte_of(&r);
        c.vx[k] = b & 15, c.vy[k] = (b >> 4) & 15, c.vz[k] = byte_of(&r) & 15;
        c.vstride[k] = STRIDES[byte_of(&r) & 7];
        c.vnull[k] = c.vx[k] == 15;
      }
    }
  }
  /* Mutations: parameter, position, and a special or raw double. */
  while (r.n >= 3 && e->nparams > 0) {
    unsigned pk = byte_of(&r) % (unsigned)e->nparams, pos = (byte_of(&r) | byte_of(&r) << 8) % 160, v = byte_of(&r);
    abi_buf[pk][pos] = v & 1 ? double_of(&r) : abi_special((int)(v >> 1));
  }
  abi_run(&c, why, sizeof why);
  if (why[0]) {
    fprintf(stderr, "contract broken by %s: %s\n", e->name, why);
    abort();
  }
  return 0;
}
