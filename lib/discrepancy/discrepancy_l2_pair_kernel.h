/* The pair-sum kernel of the L2 family, written once over a small set of
 * lane operations and included once per instruction set: discrepancy_l2_pairs.c
 * (one lane, portable C) and discrepancy_l2_pairs_avx2.c (four lanes, AVX2 +
 * FMA).  Every lane does the same IEEE operations in the same order, and every
 * pair term lands in the accumulator of its column j in the same row order, so
 * both give the same bits (C11 forbids contracting a * b + c unless asked).
 *
 * The includer defines V (a vector of PK_W doubles), M (a lane mask), PK(name)
 * (the name of this copy), and v_set, v_ld, v_add, v_sub, v_mul, v_fma
 * (a * b + c, one rounding), v_fms (a * b - c), v_min, v_max (both as
 * a < b ? a : b, a > b ? a : b), v_lt, v_gt, v_sel (m ? a : b), v_live (the
 * lanes below a count).
 *
 * Accuracy without double-double everywhere: each factor k1(a, b) is an
 * unevaluated sum h + l exact to about 2^-104 relative (error-free
 * transformations: Dekker's Fast2Sum where the operands' order is known,
 * Knuth's TwoSum otherwise, the FMA residual of a product), built from
 * per-point values computed once (1 - x, 1 + |x - 1/2|, ... as double-doubles)
 * so that most kernels need a compare and two selects.  The product over the
 * coordinates keeps the FMA residual of each step (Graillat 2009, "Accurate
 * floating-point product"), and each term goes into its column's accumulator
 * with TwoSum.  A term is then off by at most about 2 d 2^-104 of itself. */

/* The one-coordinate factor of each kernel for lanes j, j+1, ... against the
 * point at offset i (offsets are k * stride + index). */
static SMPI_ALWAYS_INLINE void PK(factor)(const struct pair_data *c,
                                                             enum smp_l2_kind kind, size_t i,
                                                             size_t j, V *h, V *l)
{
    const double *a0 = c->a[0], *a1 = c->a[1], *a2 = c->a[2], *a3 = c->a[3];
    V a = v_set(a0[i]), b = v_ld(a0 + j);
    switch (kind) {
    case SMP_L2_STAR: case SMP_L2_GENERALIZED: case SMP_L2_UNANCHORED: {
        /* (c - max) is the per-point c - x of the larger coordinate. */
        M i_max = v_gt(a, b);
        *h = v_sel(i_max, v_set(a1[i]), v_ld(a1 + j));
        *l = v_sel(i_max, v_set(a2[i]), v_ld(a2 + j));
        if (kind == SMP_L2_UNANCHORED) {   /* min (1 - max), min exact */
            V mn = v_min(a, b), p = v_mul(mn, *h);
            *l = v_fma(mn, *l, v_fms(mn, *h, p));
            *h = p;
        }
        return;
    }
    case SMP_L2_CENTERED: {
        /* 1 + min(u, v) on the same side of 1/2, else 1: the per-point
         * 1 + |x - 1/2| of the point nearer 1/2 (a[1] orders by nearness). */
        M same = v_gt(v_mul(a, b), v_set(0.0));
        M i_near = v_lt(v_set(a1[i]), v_ld(a1 + j));
        V fh = v_sel(i_near, v_set(a2[i]), v_ld(a2 + j));
        V fl = v_sel(i_near, v_set(a3[i]), v_ld(a3 + j));
        *h = v_sel(same, fh, v_set(1.0));
        *l = v_sel(same, fl, v_set(0.0));
        return;
    }
    default: break;
    }
    /* The others are polynomials in t = |a - b| = max - min (Fast2Sum). */
    V mx = v_max(a, b), mn = v_min(a, b);
    V th = v_sub(mx, mn), tl = v_sub(v_sub(mx, th), mn);
    if (kind == SMP_L2_SYMMETRIC) {   /* (1 - t), times 2 at the end */
        *h = v_sub(v_set(1.0), th);
        *l = v_sub(v_sub(v_sub(v_set(1.0), *h), th), tl);
        return;
    }
    /* w = t - s exactly (Fast2Sum: s has t's exponent or more), then w^2. */
    double s = kind == SMP_L2_MIXTURE ? 0.75 : 0.5;
    V wh = v_sub(th, v_set(s));
    V wl = v_add(v_sub(th, v_add(wh, v_set(s))), tl);
    V qh = v_mul(wh, wh), ql = v_fma(v_add(wh, wh), wl, v_fms(wh, wh, qh));
    if (kind == SMP_L2_WRAP) {        /* 3/2 - t + t^2 = 5/4 + w^2 */
        *h = v_add(v_set(1.25), qh);
        *l = v_add(v_sub(qh, v_sub(*h, v_set(1.25))), ql);
        return;
    }
    if (kind == SMP_L2_MIXTURE) {     /* 2 k1 = A(a) + A(b) + w^2, A = 51/32 - u/2 */
        V ai = v_set(a1[i]), sh = v_add(ai, v_ld(a1 + j));
        V sl = v_add(v_sub(v_ld(a1 + j), v_sub(sh, ai)), v_add(v_set(a2[i]), v_ld(a2 + j)));
        *h = v_add(sh, qh);
        *l = v_add(v_sub(qh, v_sub(*h, sh)), v_add(sl, ql));
        return;
    }
    /* Diaphony: k1 / (2 pi^2) = w^2 + 1/(2 pi^2) - 1/12 (TwoSum: signs differ). */
    V ch = v_set(c->diaph_c.hi), fh = v_add(qh, ch), bb = v_sub(fh, qh);
    V e = v_add(v_sub(qh, v_sub(fh, bb)), v_sub(ch, bb));
    *h = fh;
    *l = v_add(e, v_add(ql, v_set(c->diaph_c.lo)));
}

/* The factor in plain double for the first pass, with a known bound on its
 * relative error (plain_roundings in discrepancy_l2.c): each form adds
 * quantities of one sign, or keeps a cancellation's error small against a
 * large constant (5/4 + w^2, 51/16 - (u + v)/2 + w^2).  A per-point value's
 * own rounding (1 - x, 2 - x, 1 + |x - 1/2|) would repeat in every pair of
 * that point, so its relative low part comes back in *rho, to first order
 * (the error left is 2^-106).  Not for diaphony (its factor changes sign). */
static SMPI_ALWAYS_INLINE V PK(factor_plain)(const struct pair_data *c,
                                                                enum smp_l2_kind kind, int lows,
                                                                size_t i, size_t j, V *rho)
{
    const double *a0 = c->a[0], *a1 = c->a[1], *a3 = c->a[3], *a4 = c->a[4];
    V a = v_set(a0[i]), b = v_ld(a0 + j), mx = v_max(a, b), mn = v_min(a, b);
    *rho = v_set(0.0);
    switch (kind) {
    case SMP_L2_STAR: case SMP_L2_GENERALIZED: case SMP_L2_UNANCHORED: {
        if (!lows) {   /* c - x exact at every point: c - max = min(c - a, c - b), one op */
            V f = v_min(v_set(a1[i]), v_ld(a1 + j));
            return kind == SMP_L2_UNANCHORED ? v_mul(mn, f) : f;
        }
        M i_max = v_gt(a, b);
        V f = v_sel(i_max, v_set(a1[i]), v_ld(a1 + j));
        *rho = v_sel(i_max, v_set(a3[i]), v_ld(a3 + j));
        return kind == SMP_L2_UNANCHORED ? v_mul(mn, f) : f;
    }
    case SMP_L2_SYMMETRIC: return v_add(v_sub(v_set(1.0), mx), mn);
    case SMP_L2_CENTERED: {
        M same = v_gt(v_mul(a, b), v_set(0.0));
        M i_near = v_lt(v_set(a1[i]), v_ld(a1 + j));
        if (lows)
            *rho = v_sel(same, v_sel(i_near, v_set(a4[i]), v_ld(a4 + j)), v_set(0.0));
        return v_sel(same, v_sel(i_near, v_set(c->a[2][i]), v_ld(c->a[2] + j)), v_set(1.0));
    }
    case SMP_L2_WRAP: {
        V w = v_sub(v_sub(mx, mn), v_set(0.5));
        return v_fma(w, w, v_set(1.25));
    }
    case SMP_L2_MIXTURE: {   /* 51/16 - (u + v)/2 + w^2: every rounding of the pair */
        V w = v_sub(v_sub(mx, mn), v_set(0.75));
        V uv = v_add(v_set(a3[i]), v_ld(a3 + j));
        return v_fma(w, w, v_fma(v_set(-0.5), uv, v_set(51.0 / 16)));
    }
    default: (void)a4; return v_set(0.0);
    }
}

/* Adds prod_k k1(x_i, x_j) for j in [j0, j1) to the column accumulators at
 * j - base, PK_U vectors at a time (independent product chains fill the
 * pipelines); lanes at or past j1 read the zero padding and are masked. */
static SMPI_ALWAYS_INLINE void PK(row_tile)(const struct pair_data *c,
                                                               enum smp_l2_kind kind, int C,
                                                               unsigned D, size_t i, size_t j0,
                                                               size_t j1,
                                                               size_t base, double *acc_h,
                                                               double *acc_l, double *acc_q)
{
    const size_t st = c->stride;
    for (size_t j = j0; j < j1; j += PK_W * PK_U) {
        V ph[PK_U], pl[PK_U];
#pragma GCC unroll 4
        for (int u = 0; u < PK_U; u++) {
            if (C == 1)
                PK(factor)(c, kind, i, j + PK_W * u, &ph[u], &pl[u]);
            else   /* pl: the sum of the relative lows until the end */
                ph[u] = PK(factor_plain)(c, kind, C == 2, i, j + PK_W * u, &pl[u]);
        }
#pragma GCC unroll 8
        for (unsigned k = 1; k < D; k++)
#pragma GCC unroll 4
            for (int u = 0; u < PK_U; u++) {
                if (C != 1) {
                    V r;
                    ph[u] = v_mul(ph[u], PK(factor_plain)(c, kind, C == 2, k * st + i,
                                                          k * st + j + PK_W * u, &r));
                    pl[u] = v_add(pl[u], r);
                    continue;
                }
                V fh, fl;
                PK(factor)(c, kind, k * st + i, k * st + j + PK_W * u, &fh, &fl);
                V p = v_mul(ph[u], fh);
                pl[u] = v_fma(ph[u], fl, v_fma(pl[u], fh, v_fms(ph[u], fh, p)));
                ph[u] = p;
            }
        if (C != 1)   /* term = P (1 + sum of relative lows), to first order */
#pragma GCC unroll 4
            for (int u = 0; u < PK_U; u++)
                pl[u] = v_mul(ph[u], pl[u]);
#pragma GCC unroll 4
        for (int u = 0; u < PK_U; u++) {
            size_t jj = j + PK_W * u;
            if (jj >= j1)
                break;
            M live = v_live(j1 - jj);
            V th = v_sel(live, ph[u], v_set(0.0)), tl = v_sel(live, pl[u], v_set(0.0));
            V ah = v_ld(acc_h + (jj - base)), s = v_add(ah, th), bb = v_sub(s, ah);
            V e = v_add(v_sub(ah, v_sub(s, bb)), v_sub(th, bb));
            v_st(acc_h + (jj - base), s);
            v_st(acc_l + (jj - base), v_add(v_ld(acc_l + (jj - base)), v_add(e, tl)));
            if (C != 1)   /* the sum of squared terms, for the plain pass's error bound */
                v_st(acc_q + (jj - base), v_fma(th, th, v_ld(acc_q + (jj - base))));
        }
    }
}

/* Rows [r0, r1) against every later point, a tile of columns at a time (the
 * tile's coordinates stay in cache across the rows); each column's
 * accumulator is added into the block's double-double in column order. */
static SMPI_ALWAYS_INLINE void PK(row_block)(const struct pair_data *c,
                                                                enum smp_l2_kind kind, int C,
                                                                unsigned D, size_t r0, size_t r1,
                                                                smpi_dd *out, double *sq)
{
    double acc_h[TILE + PK_W * PK_U], acc_l[TILE + PK_W * PK_U], acc_q[TILE + PK_W * PK_U];
    double q = 0;
    smpi_dd s = smpi_dd_make(0);
    for (size_t jt = r0; jt < c->n; jt += TILE) {
        size_t jend = jt + TILE < c->n ? jt + TILE : c->n;
        for (size_t t = 0; t < TILE; t++)
            acc_h[t] = acc_l[t] = acc_q[t] = 0.0;
        for (size_t i = r0; i < r1 && i + 1 < jend; i++)
            PK(row_tile)(c, kind, C, D, i, i + 1 > jt ? i + 1 : jt, jend, jt, acc_h, acc_l, acc_q);
        for (size_t t = 0; t < jend - jt; t++) {
            s = smpi_dd_add(s, (smpi_dd){acc_h[t], acc_l[t]});
            q += acc_q[t];
        }
    }
    *out = s;
    *sq = q;
}

/* A copy per dimension up to 8 (the product over k unrolls into registers). */
static SMPI_ALWAYS_INLINE void PK(row_block_d)(const struct pair_data *c,
                                                                  enum smp_l2_kind kind, int C,
                                                                  size_t r0, size_t r1, smpi_dd *out,
                                                                  double *sq)
{
#ifdef __SANITIZE_ADDRESS__
    /* Sanitizer builds: one copy (the same operations, so the same bits);
     * nine instrumented copies take minutes to compile. */
    PK(row_block)(c, kind, C, c->d, r0, r1, out, sq);
    return;
#endif
    switch (c->d) {
    case 1: PK(row_block)(c, kind, C, 1, r0, r1, out, sq); return;
    case 2: PK(row_block)(c, kind, C, 2, r0, r1, out, sq); return;
    case 3: PK(row_block)(c, kind, C, 3, r0, r1, out, sq); return;
    case 4: PK(row_block)(c, kind, C, 4, r0, r1, out, sq); return;
    case 5: PK(row_block)(c, kind, C, 5, r0, r1, out, sq); return;
    case 6: PK(row_block)(c, kind, C, 6, r0, r1, out, sq); return;
    case 7: PK(row_block)(c, kind, C, 7, r0, r1, out, sq); return;
    case 8: PK(row_block)(c, kind, C, 8, r0, r1, out, sq); return;
    default: PK(row_block)(c, kind, C, c->d, r0, r1, out, sq); return;
    }
}

/* A copy per kernel (the switch in the factor folds away). */
static SMPI_ALWAYS_INLINE void PK(row_block_c)(const struct pair_data *c,
                                                                  int C, size_t r0, size_t r1,
                                                                  smpi_dd *out, double *sq)
{
    switch (c->kind) {
    case SMP_L2_STAR: PK(row_block_d)(c, SMP_L2_STAR, C, r0, r1, out, sq); return;
    case SMP_L2_CENTERED: PK(row_block_d)(c, SMP_L2_CENTERED, C, r0, r1, out, sq); return;
    case SMP_L2_WRAP: PK(row_block_d)(c, SMP_L2_WRAP, C, r0, r1, out, sq); return;
    case SMP_L2_MIXTURE: PK(row_block_d)(c, SMP_L2_MIXTURE, C, r0, r1, out, sq); return;
    case SMP_L2_SYMMETRIC: PK(row_block_d)(c, SMP_L2_SYMMETRIC, C, r0, r1, out, sq); return;
    case SMP_L2_GENERALIZED: PK(row_block_d)(c, SMP_L2_GENERALIZED, C, r0, r1, out, sq); return;
    case SMP_L2_UNANCHORED: PK(row_block_d)(c, SMP_L2_UNANCHORED, C, r0, r1, out, sq); return;
    case SMP_L2_DIAPHONY: PK(row_block_d)(c, SMP_L2_DIAPHONY, C, r0, r1, out, sq); return;
    default: *out = smpi_dd_make(0); *sq = 0; return;
    }
}

/* C: 1 the compensated pass; 0 the plain one, 2 the plain one with the
 * relative lows of the per-point values (when some are not 0). */
static void PK(row_block_any)(const struct pair_data *c, size_t r0, size_t r1, smpi_dd *out,
                              double *sq)
{
    if (!c->plain)
        PK(row_block_c)(c, 1, r0, r1, out, sq);
    else if (c->lows)
        PK(row_block_c)(c, 2, r0, r1, out, sq);
    else
        PK(row_block_c)(c, 0, r0, r1, out, sq);
}
