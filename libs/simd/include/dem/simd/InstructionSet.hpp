#pragma once
/// \file InstructionSet.hpp
/// Which vector scan this build compiles, from the compiler's target (-march): the pair loop's
/// scan takes 8 listed pairs at a time across rows with AVX-512 (PairScanAvx512.hpp), 4 with AVX2
/// and FMA (PairScanAvx2.hpp), else one at a time (the pair loop's scalar scan). Either vector
/// scan needs each listed pair's row grain, which the Verlet list then keeps (VerletList::rows).

#if defined(__AVX512F__) && defined(__AVX512VL__)
#define DEM_PAIR_SCAN_AVX512 1
#elif defined(__AVX2__) && defined(__FMA__)
#define DEM_PAIR_SCAN_AVX2 1
#endif
#if defined(DEM_PAIR_SCAN_AVX512) || defined(DEM_PAIR_SCAN_AVX2)
#define DEM_PAIR_SCAN_ROWS 1
#endif
