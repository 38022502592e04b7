#pragma once
// WAYMARK_SIMD_CLONES before a function with a hot, vectorisable loop compiles it twice, for
// AVX2 and for the baseline x86-64 instruction set, and picks the clone at load time from the
// CPU (GCC's target_clones, resolved once through an ifunc). The build stays portable to any
// x86-64 while the machines that have AVX2 (nearly all since 2013) run 8 floats per instruction
// instead of 4. Elsewhere (other compilers or architectures) it expands to nothing.

//
// WAYMARK_POPCOUNT_CLONES does the same for a loop of bit counts: baseline x86-64 has no popcount
// instruction, and the library call it falls back to costs about ten times as much.

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define WAYMARK_SIMD_CLONES __attribute__((target_clones("avx2", "default")))
#define WAYMARK_POPCOUNT_CLONES __attribute__((target_clones("popcnt", "default")))
#else
#define WAYMARK_SIMD_CLONES
#define WAYMARK_POPCOUNT_CLONES
#endif
