// Vector kernels for the small state vectors of these models (2 states for
// the joint actuator, 18 for the hexapod) put into a SUNDIALS serial
// vector's operation table. The serial vector's own kernels are written
// for long vectors: each call tests for special coefficients and goes
// through a second function layer, which for two components costs several
// times the arithmetic; CVODE calls them some 40 times a step. These do
// the same operations in one loop each, rounded as the serial kernels round
// them (bit-identical results). The vector's data layout stays the
// serial one; clones copy the table (N_VCloneEmpty_Serial), so every work
// vector CVODE makes from this one uses them too.
#pragma once

#include <sundials/sundials_nvector.h>

namespace aquasim::integrators {

// Replaces the hot operations of the serial vector `v` (linear sum, scale,
// weighted RMS norm, linear combination, scale-add-multi).
void UseSmallVectorOps(N_Vector v);

}  // namespace aquasim::integrators
