#pragma once

/** @file
 * ACTPOLY_CLONES marks a small numeric kernel to be compiled for AVX2 as well
 * as for the baseline on x86-64; the loader picks one for the machine.
 * Elsewhere the kernel is compiled for the baseline only. The AVX2 clone
 * enables no FMA: both clones perform the same IEEE operations lane by lane
 * and give the same bits.
 *
 * The loader picks a clone by an ifunc resolver, which runs before any
 * constructor. ThreadSanitizer (and clang's MemorySanitizer) instrument the
 * resolver, whose instrumentation then calls a runtime that does not exist
 * yet: the program crashes before main. Under those sanitizers the kernels
 * are compiled for the baseline alone, with the same bits.
 */
#if defined(__has_feature)
#if __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define ACTPOLY_NO_CLONES
#endif
#endif
#if defined(__SANITIZE_THREAD__)
#define ACTPOLY_NO_CLONES
#endif

#if defined(__x86_64__) && defined(__GNUC__) && !defined(ACTPOLY_NO_CLONES)
#define ACTPOLY_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define ACTPOLY_CLONES
#endif
