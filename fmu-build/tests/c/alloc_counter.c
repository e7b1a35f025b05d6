/* A malloc counter linked into a test program (with -rdynamic, so that the FMU binary's calls to
 * malloc resolve here): every allocation of the calling thread between alloc_counter_start and
 * alloc_counter_stop is counted, and forwarded to glibc's allocator. */
#define _GNU_SOURCE
#include <errno.h>
#include <stddef.h>

extern void *__libc_malloc(size_t);
extern void *__libc_calloc(size_t, size_t);
extern void *__libc_realloc(void *, size_t);
extern void *__libc_memalign(size_t, size_t);
extern void __libc_free(void *);

static __thread long count __attribute__((tls_model("initial-exec")));
static __thread int counting __attribute__((tls_model("initial-exec")));

void *malloc(size_t n) { count += counting; return __libc_malloc(n); }
void *calloc(size_t a, size_t b) { count += counting; return __libc_calloc(a, b); }
void *realloc(void *p, size_t n) { count += counting; return __libc_realloc(p, n); }
void *memalign(size_t a, size_t n) { count += counting; return __libc_memalign(a, n); }
void *aligned_alloc(size_t a, size_t n) { count += counting; return __libc_memalign(a, n); }
int posix_memalign(void **p, size_t a, size_t n) {
    count += counting;
    *p = __libc_memalign(a, n);
    return *p ? 0 : ENOMEM;
}
void free(void *p) { __libc_free(p); }

void alloc_counter_start(void) { count = 0; counting = 1; }
long alloc_counter_stop(void) { counting = 0; return count; }
