/* SPDX-License-Identifier: MIT */
/* Serial N_Vectors with arithmetic compiled with the project (see nvec.h; the
 * operations are in nvec_ops.c). */
#include "ode/nvec.h"

#include "numeric/vmath.h"

N_Vector lfi_ode_nvec_new_variant(int n, SUNContext ctx, int avx2)
{
    N_Vector v = N_VNew_Serial(n, ctx);
    if (!v) {
        return NULL;
    }
    /* (the table is copied to every clone by N_VCopyOps) */
#ifdef LF_AVX2_VARIANTS
    if (avx2 && lfi_num_vmath_vectorised()) { /* never on a processor without AVX2 */
        lfi_ode_nvec_set_ops_avx2(v->ops);
        return v;
    }
#else
    (void)avx2;
#endif
    lfi_ode_nvec_set_ops_generic(v->ops);
    return v;
}

N_Vector lfi_ode_nvec_new(int n, SUNContext ctx)
{
    /* AVX2 with the rest of the vector path (numeric/vmath.h) */
    return lfi_ode_nvec_new_variant(n, ctx, lfi_num_vmath_vectorised());
}
