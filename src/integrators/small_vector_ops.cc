// Vector kernels for small serial vectors (see small_vector_ops.h). Each
// computes its operation of the SUNDIALS N_Vector API with the serial
// vector's rounding (the same operations in the same order, so CVODE's
// results do not change by a bit); z may be one of the inputs (every
// kernel is elementwise).
#include "integrators/small_vector_ops.h"

#include <nvector/nvector_serial.h>

#include <cmath>

namespace aquasim::integrators {
namespace {

// z = a·x + b·y, rounded as the serial vector rounds it: a·(x ± y) where
// b = ±a (its other special cases round the same as the general form).
void LinearSum(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y, N_Vector z) {
  const sunindextype n = NV_LENGTH_S(x);
  const sunrealtype* xd = NV_DATA_S(x);
  const sunrealtype* yd = NV_DATA_S(y);
  sunrealtype* zd = NV_DATA_S(z);
  if (a == b) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] + yd[i]);
  } else if (a == -b) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] - yd[i]);
  } else {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * xd[i] + b * yd[i];
  }
}

// z = c·x
void Scale(sunrealtype c, N_Vector x, N_Vector z) {
  const sunindextype n = NV_LENGTH_S(x);
  const sunrealtype* xd = NV_DATA_S(x);
  sunrealtype* zd = NV_DATA_S(z);
  for (sunindextype i = 0; i < n; ++i) zd[i] = c * xd[i];
}

// sqrt(Σ (x_i·w_i)² / n)
sunrealtype WrmsNorm(N_Vector x, N_Vector w) {
  const sunindextype n = NV_LENGTH_S(x);
  const sunrealtype* xd = NV_DATA_S(x);
  const sunrealtype* wd = NV_DATA_S(w);
  sunrealtype sum = 0.0;
  for (sunindextype i = 0; i < n; ++i) {
    const sunrealtype term = xd[i] * wd[i];
    sum += term * term;
  }
  return std::sqrt(sum / static_cast<sunrealtype>(n));
}

// z = Σ_k c_k·X_k, summed in k's order (two terms: as the linear sum).
int LinearCombination(int nvec, sunrealtype* c, N_Vector* X, N_Vector z) {
  if (nvec == 2) {
    LinearSum(c[0], X[0], c[1], X[1], z);
    return 0;
  }
  const sunindextype n = NV_LENGTH_S(z);
  sunrealtype* zd = NV_DATA_S(z);
  for (sunindextype i = 0; i < n; ++i) {
    sunrealtype sum = c[0] * NV_DATA_S(X[0])[i];
    for (int k = 1; k < nvec; ++k) sum += c[k] * NV_DATA_S(X[k])[i];
    zd[i] = sum;
  }
  return 0;
}

// Z_k = a_k·x + Y_k
int ScaleAddMulti(int nvec, sunrealtype* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  const sunindextype n = NV_LENGTH_S(x);
  const sunrealtype* xd = NV_DATA_S(x);
  for (int k = 0; k < nvec; ++k) {
    const sunrealtype* yd = NV_DATA_S(Y[k]);
    sunrealtype* zd = NV_DATA_S(Z[k]);
    for (sunindextype i = 0; i < n; ++i) zd[i] = a[k] * xd[i] + yd[i];
  }
  return 0;
}

}  // namespace

void UseSmallVectorOps(N_Vector v) {
  v->ops->nvlinearsum = LinearSum;
  v->ops->nvscale = Scale;
  v->ops->nvwrmsnorm = WrmsNorm;
  v->ops->nvlinearcombination = LinearCombination;
  v->ops->nvscaleaddmulti = ScaleAddMulti;
}

}  // namespace aquasim::integrators
