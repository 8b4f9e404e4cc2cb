/*
 * malloc-histogram: counts a process's allocations (and frees) of 4 KiB
 * and more, by power-of-two size, and writes the table when it exits, to
 * $MALLOC_HISTOGRAM.<pid> (default /tmp/malloc-histogram.<pid>). For
 * Documentation/design.md, "Where the G-buffer's time goes": run a
 * program for N and for N + 20 frames and subtract, for the allocations a
 * frame. Diagnostic only; glibc only (it forwards to __libc_malloc & co).
 *
 *   gcc -O2 -shared -fPIC -o /tmp/malloc-histogram.so scripts/diagnostics/malloc-histogram.c
 *   xvfb-run -a env LD_PRELOAD=/tmp/malloc-histogram.so MALLOC_HISTOGRAM=/tmp/h \
 *     build/bin/BenchmarkRealScenes --channels-child 3 1 --frames 22
 */
#define _GNU_SOURCE
#include <errno.h>
#include <malloc.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

extern void* __libc_malloc(size_t);
extern void* __libc_calloc(size_t, size_t);
extern void* __libc_realloc(void*, size_t);
extern void* __libc_memalign(size_t, size_t);
extern void __libc_free(void*);

enum { Buckets = 40, Smallest = 4096 };
static unsigned long AllocCount[Buckets], AllocBytes[Buckets], FreeCount[Buckets];

static int Bucket(size_t n)
{
  int b = 0;
  while (b < Buckets - 1 && ((size_t)1 << (b + 1)) <= n)
  {
    ++b;
  }
  return b;
}

static void Note(size_t n)
{
  if (n >= Smallest)
  {
    const int b = Bucket(n);
    __atomic_add_fetch(&AllocCount[b], 1, __ATOMIC_RELAXED);
    __atomic_add_fetch(&AllocBytes[b], n, __ATOMIC_RELAXED);
  }
}

void* malloc(size_t n) { Note(n); return __libc_malloc(n); }
void* calloc(size_t a, size_t b) { Note(a * b); return __libc_calloc(a, b); }
void* realloc(void* p, size_t n) { Note(n); return __libc_realloc(p, n); }
void* memalign(size_t a, size_t n) { Note(n); return __libc_memalign(a, n); }
void* aligned_alloc(size_t a, size_t n) { Note(n); return __libc_memalign(a, n); }
int posix_memalign(void** p, size_t a, size_t n)
{
  Note(n);
  *p = __libc_memalign(a, n);
  return *p ? 0 : ENOMEM;
}
void free(void* p)
{
  if (p && malloc_usable_size(p) >= Smallest)
  {
    __atomic_add_fetch(&FreeCount[Bucket(malloc_usable_size(p))], 1, __ATOMIC_RELAXED);
  }
  __libc_free(p);
}

__attribute__((destructor)) static void Report(void)
{
  const char* base = getenv("MALLOC_HISTOGRAM");
  char name[512];
  snprintf(name, sizeof name, "%s.%d", base ? base : "/tmp/malloc-histogram", (int)getpid());
  FILE* f = fopen(name, "w");
  if (!f)
  {
    return;
  }
  for (int b = 0; b < Buckets; ++b)
  {
    if (AllocCount[b] || FreeCount[b])
    {
      fprintf(f, "%10lu-%10lu B: %8lu allocations (%9.1f MB), %8lu frees\n", 1ul << b,
        (1ul << (b + 1)) - 1, AllocCount[b], AllocBytes[b] / 1048576.0, FreeCount[b]);
    }
  }
  fclose(f);
}
