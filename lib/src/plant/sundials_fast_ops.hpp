// Optimised operations for SUNDIALS's serial vectors and dense linear solver (internal to the
// plant).
//
// Why: Debian bookworm's SUNDIALS 6.4.1 (libsundials-cvodes6 6.4.1+dfsg1-3) is built without
// optimisation: objdump shows -O0 code, every local kept on the stack. On the paper run its
// serial vector's loops and dense LU were 37% of all instructions, for vectors of 4 elements;
// with these the run takes 29% fewer instructions (callgrind, `ilc simulate --scheme
// error-tracking`: 2.53e9 against 1.81e9; 1.91e9 with the plain operations alone, before the
// fused ones and the fixed-length loops). These functions point an object's operation table at
// the same arithmetic compiled with the toolkit: the same special cases and the same order of
// operations, so every result is bit-identical to the library's (tested). The fused and
// vector-array operations, which the serial vector leaves disabled, are its generic fallbacks
// (sundials_nvector.c: loops over the plain operations) without the -O0 dispatch. The objects'
// content and memory stay the library's own.
#pragma once

#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>

namespace ilc {

// Objects of another type, or whose operations are not the library's, are left as they are.
// v: a serial vector (N_VNew_Serial). Clones copy the table, so every vector CVODES makes from v
// uses the fast operations too. The fused and vector-array ones are set only if none is (the
// default: N_VEnableFusedOps_Serial's kernels sum in another order, and are kept). Returns v.
N_Vector use_fast_serial_ops(N_Vector v);

// S: a dense linear solver (SUNLinSol_Dense): its setup (LU with partial pivoting) and solve.
// Returns S.
SUNLinearSolver use_fast_dense_ops(SUNLinearSolver S);

}  // namespace ilc
