#pragma once

/** @file
 * ACTPOLY_CLONES marks a small numeric kernel to be compiled for AVX2 as well
 * as for the baseline on x86-64; the loader picks one for the machine.
 * Elsewhere the kernel is compiled for the baseline only. The AVX2 clone
 * enables no FMA: both clones perform the same IEEE operations lane by lane
 * and give the same bits.
 */
#if defined(__x86_64__) && defined(__GNUC__)
#define ACTPOLY_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define ACTPOLY_CLONES
#endif
