/* Fast component-by-component (CBC) construction of rank-1 lattice rules
 * with n = 2^m points, and of lattice sequences embedded in 2^m_lo .. 2^m_hi
 * points.
 *
 * Figure of merit: the squared worst-case error of the rule in the weighted
 * Korobov space of smoothness alpha = 2 with product weights gamma_j (the
 * weighted P_2; Sloan and Joe, "Lattice Methods for Multiple Integration"
 * 1994, and Nuyens and Cools, Math. Comp. 75 (2006) 903-920, eq. (2)):
 *
 *   e^2(z) = -1 + (1/n) sum_{i<n} prod_j (1 + gamma_j omega({i z_j / n})),
 *   omega(x) = 2 pi^2 B_2(x) = 2 pi^2 (x^2 - x + 1/6),
 *
 * which is the dual-lattice sum sum_{h.z = 0 mod n, h != 0} prod_j r(h_j)^-2,
 * r(0) = 1, r(h) = |h| / gamma_j^(1/2) (the Fourier series of B_2 gives it).
 *
 * Component j keeps z_1 .. z_{j-1} and picks the z_j among the odd residues
 * that minimises e^2: with p_i = prod_{k<j} (1 + gamma_k omega({i z_k/n}))
 * that is the z minimising T(z) = sum_i p_i omega({i z / n}), a product of
 * the matrix [omega({i z / n})] with p.  Nuyens and Cools ("Fast
 * component-by-component construction of rank-1 lattice rules with a
 * non-prime number of points", J. Complexity 22 (2006) 4-28) make it fast for
 * n = 2^m: split i = 2^v u with u odd; then {i z / n} = {u z / 2^K}, K = m - v,
 * and u, z run over the unit group of Z/2^K, which is {+-5^t}, t < 2^(K-2)
 * (Gauss; the group is C2 x C_{2^(K-2)}).  omega(x) = omega(1 - x) removes the
 * sign, so each block is a cyclic correlation of length 2^(K-2), done with an
 * FFT: O(n log n) a component instead of O(n^2).
 *
 * Embedded (Cools, Kuo and Nuyens, "Constructing embedded lattice rules for
 * multivariate integration", SIAM J. Sci. Comput. 28 (2006) 2162-2188): one
 * z whose residues mod 2^m are good rules for every m in m_lo .. m_hi.  The
 * candidates are the odd z < 2^m_hi; component j takes the z minimising
 * max_m e^2_m(z) / min_z' e^2_m(z'), the worst ratio of its error at each
 * size to the best one the plain CBC step could take there.  With
 * m_lo == m_hi it is the plain CBC.  Ties go to the smaller z. */
#include <stdlib.h>

#include "core/elementary.h"
#include "core/sampler_impl.h"

#define TWO_PI2 19.739208802178717 /* 2 pi^2 */

/* The largest embedded size: 2^26 points (p vectors of 2^27 doubles). */
#define CBC_MAX_M 26

static double omega(double x)
{
    return TWO_PI2 * (x * x - x + 1.0 / 6.0);
}

struct cplx {
    double re, im;
};

/* In-place radix-2 FFT of length L (a power of two), sign -1 forward and
 * +1 inverse (unnormalised); tw[k] = exp(-2 pi i k / Lmax) for k < Lmax/2. */
static void fft(struct cplx *a, size_t L, const struct cplx *tw, size_t Lmax, int sign)
{
    /* the bit-reversal permutation */
    for (size_t i = 1, j = 0; i < L; i++) {
        size_t bit = L >> 1;
        for (; j & bit; bit >>= 1)
            j ^= bit;
        j |= bit;
        if (i < j) {
            struct cplx t = a[i];
            a[i] = a[j];
            a[j] = t;
        }
    }
    /* butterflies of span len, twiddle exp(-+2 pi i k / len) */
    for (size_t len = 2; len <= L; len <<= 1) {
        size_t step = Lmax / len;
        for (size_t s = 0; s < L; s += len)
            for (size_t k = 0; k < len / 2; k++) {
                struct cplx w = tw[k * step];
                if (sign > 0)
                    w.im = -w.im;
                struct cplx x = a[s + k], y = a[s + k + len / 2];
                struct cplx wy = { w.re * y.re - w.im * y.im, w.re * y.im + w.im * y.re };
                a[s + k] = (struct cplx){ x.re + wy.re, x.im + wy.im };
                a[s + k + len / 2] = (struct cplx){ x.re - wy.re, x.im - wy.im };
            }
    }
}

struct cbc {
    unsigned m_lo, m_hi;
    double *p[CBC_MAX_M + 1];      /* p_i at size 2^m, i < 2^m */
    double *T[CBC_MAX_M + 1];      /* T_m(+-5^s mod 2^m), s < 2^(m-2) */
    struct cplx *W[CBC_MAX_M + 1]; /* FFT of omega(5^t mod 2^K / 2^K), t < 2^(K-2) */
    struct cplx *tw, *buf;
    size_t Lmax;
};

/* 5^t mod 2^K for t < 2^(K-2), and the FFT of omega at them. */
static void fill_omega_spectrum(struct cbc *c, unsigned K)
{
    size_t L = (size_t)1 << (K - 2);
    uint32_t mask = (uint32_t)(((uint64_t)1 << K) - 1), g = 1;
    for (size_t t = 0; t < L; t++, g = (g * 5u) & mask)
        c->W[K][t] = (struct cplx){ omega((double)g / (double)((uint64_t)1 << K)), 0.0 };
    fft(c->W[K], L, c->tw, c->Lmax, -1);
}

/*
 * T_m(+-5^s) for every s < 2^(m-2), m >= 3.  Block v (i = 2^v u, K = m - v
 * >= 3): S[s] = sum_t q[t] omega(5^(s+t) mod 2^K), q[t] = p_{2^v 5^t} +
 * p_{2^v (-5^t)}, a cyclic correlation, the convolution of q reversed with
 * omega; the blocks K = 2, 1 and i = 0 are the same for every z.
 */
static void cbc_scores(struct cbc *c, unsigned m)
{
    const double *p = c->p[m];
    size_t n = (size_t)1 << m, Lm = n >> 2;
    double *T = c->T[m];
    double base = p[0] * omega(0.0) + p[n >> 1] * omega(0.5) +
                  (p[n >> 2] + p[3 * (n >> 2)]) * omega(0.25);
    for (size_t s = 0; s < Lm; s++)
        T[s] = base;
    for (unsigned K = 3; K <= m; K++) {
        size_t L = (size_t)1 << (K - 2), stride = n >> K;
        uint32_t mask = (uint32_t)(((uint64_t)1 << K) - 1), g = 1;
        struct cplx *b = c->buf;
        /* q reversed: b[(L - t) mod L] = q[t] */
        for (size_t t = 0; t < L; t++, g = (g * 5u) & mask)
            b[(L - t) & (L - 1)] = (struct cplx){ p[stride * g] + p[stride * ((mask + 1 - g) & mask)], 0.0 };
        fft(b, L, c->tw, c->Lmax, -1);
        for (size_t k = 0; k < L; k++) {
            struct cplx x = b[k], w = c->W[K][k];
            b[k] = (struct cplx){ x.re * w.re - x.im * w.im, x.re * w.im + x.im * w.re };
        }
        fft(b, L, c->tw, c->Lmax, +1);
        /* z = +-5^s mod 2^m reduces to +-5^(s mod L) mod 2^K */
        for (size_t s = 0; s < Lm; s++)
            T[s] += b[s & (L - 1)].re / (double)L;
    }
}

/* Multiplies p at size 2^m by 1 + gamma omega({i z / 2^m}). */
static void cbc_update(struct cbc *c, unsigned m, uint32_t z, double gamma)
{
    size_t n = (size_t)1 << m;
    uint64_t mask = n - 1;
    for (size_t i = 0; i < n; i++)
        c->p[m][i] *= 1.0 + gamma * omega((double)((i * (uint64_t)z) & mask) / (double)n);
}

static void cbc_free(struct cbc *c)
{
    for (unsigned m = 0; m <= CBC_MAX_M; m++) {
        free(c->p[m]);
        free(c->T[m]);
        free(c->W[m]);
    }
    free(c->tw);
    free(c->buf);
}

static int cbc_alloc(struct cbc *c, unsigned m_lo, unsigned m_hi)
{
    *c = (struct cbc){ .m_lo = m_lo, .m_hi = m_hi };
    c->Lmax = m_hi >= 3 ? (size_t)1 << (m_hi - 2) : 1;
    c->tw = malloc((c->Lmax / 2 + 1) * sizeof *c->tw);
    c->buf = malloc(c->Lmax * sizeof *c->buf);
    int ok = c->tw && c->buf;
    for (unsigned m = m_lo; ok && m <= m_hi; m++) {
        size_t n = (size_t)1 << m;
        c->p[m] = malloc(n * sizeof(double));
        c->T[m] = malloc((n >= 4 ? n / 4 : 1) * sizeof(double));
        ok = c->p[m] && c->T[m];
        for (size_t i = 0; ok && i < n; i++)
            c->p[m][i] = 1.0;
    }
    for (unsigned K = 3; ok && K <= m_hi; K++)
        ok = (c->W[K] = malloc(((size_t)1 << (K - 2)) * sizeof(struct cplx))) != NULL;
    if (!ok) {
        cbc_free(c);
        return SMP_ENOMEM;
    }
    for (size_t k = 0; k < c->Lmax / 2 + 1; k++) {
        double s, co;
        smpi_sincospi(2.0 * (double)k / (double)c->Lmax, &s, &co);
        c->tw[k] = (struct cplx){ co, -s };
    }
    for (unsigned K = 3; K <= m_hi; K++)
        fill_omega_spectrum(c, K);
    return SMP_OK;
}

/* The e^2_m of candidate s at size 2^m, with P = sum p_i. */
static double cbc_e2(const struct cbc *c, unsigned m, size_t s, double P, double gamma)
{
    if (m < 3)  /* every odd z is the same rule: only z = 1 mod 4 and its negative */
        return -1.0 + (P + gamma * c->T[m][0]) / (double)((size_t)1 << m);
    size_t Lm = (size_t)1 << (m - 2);
    return -1.0 + (P + gamma * c->T[m][s & (Lm - 1)]) / (double)((size_t)1 << m);
}

/* T at sizes 1, 2 and 4, where the unit group is {1} or {1, -1}: directly. */
static void cbc_scores_small(struct cbc *c, unsigned m)
{
    size_t n = (size_t)1 << m;
    double t = 0.0;
    for (size_t i = 0; i < n; i++)
        t += c->p[m][i] * omega((double)i / (double)n);
    c->T[m][0] = t;
}

static int cbc_run(unsigned m_lo, unsigned m_hi, unsigned d, const double *gamma, uint32_t *z)
{
    struct cbc c;
    int rc = cbc_alloc(&c, m_lo, m_hi);
    if (rc != SMP_OK)
        return rc;
    size_t cands = m_hi >= 2 ? (size_t)1 << (m_hi - 2) : 1;
    uint32_t top = (uint32_t)(((uint64_t)1 << m_hi) - 1);
    double best_e2[CBC_MAX_M + 1], P[CBC_MAX_M + 1];
    for (unsigned j = 0; j < d; j++) {
        /* every size's scores, its sum of p and its best error */
        for (unsigned m = m_lo; m <= m_hi; m++) {
            if (m >= 3)
                cbc_scores(&c, m);
            else
                cbc_scores_small(&c, m);
            P[m] = 0.0;
            for (size_t i = 0; i < ((size_t)1 << m); i++)
                P[m] += c.p[m][i];
            size_t Lm = m >= 3 ? (size_t)1 << (m - 2) : 1;
            best_e2[m] = cbc_e2(&c, m, 0, P[m], gamma[j]);
            for (size_t s = 1; s < Lm; s++) {
                double e = cbc_e2(&c, m, s, P[m], gamma[j]);
                if (e < best_e2[m])
                    best_e2[m] = e;
            }
        }
        /* the candidate with the smallest worst ratio; z = +-5^s mod 2^m_hi */
        double best = 0.0;
        uint32_t best_z = 0, g = 1;
        for (size_t s = 0; s < cands; s++, g = (g * 5u) & top) {
            double worst = 0.0;
            for (unsigned m = m_lo; m <= m_hi; m++) {
                double r = cbc_e2(&c, m, s, P[m], gamma[j]) / best_e2[m];
                if (r > worst)
                    worst = r;
            }
            uint32_t zc = m_hi == 0 ? 1 : ((top + 1 - g) & top) < g ? (top + 1 - g) & top : g;
            if (best_z == 0 || worst < best || (worst == best && zc < best_z)) {
                best = worst;
                best_z = zc;
            }
        }
        z[j] = best_z;
        for (unsigned m = m_lo; m <= m_hi; m++)
            cbc_update(&c, m, best_z, gamma[j]);
    }
    cbc_free(&c);
    return SMP_OK;
}

static int weights_ok(unsigned d, const double *gamma)
{
    for (unsigned j = 0; j < d; j++)
        if (!(gamma[j] > 0.0 && gamma[j] < 1e300))
            return 0;
    return 1;
}

int smp_lattice_cbc_embedded(unsigned m_lo, unsigned m_hi, unsigned d, const double *gamma,
                             uint32_t *z)
{
    if (!z || !gamma || d == 0 || m_lo > m_hi || m_hi > CBC_MAX_M || !weights_ok(d, gamma))
        return SMP_EINVAL;
    return cbc_run(m_lo, m_hi, d, gamma, z);
}

int smp_lattice_cbc(uint64_t n, unsigned d, const double *gamma, uint32_t *z)
{
    if (n == 0 || (n & (n - 1)) != 0 || n > ((uint64_t)1 << CBC_MAX_M))
        return SMP_EINVAL;
    unsigned m = 0;
    while (((uint64_t)1 << m) < n)
        m++;
    return smp_lattice_cbc_embedded(m, m, d, gamma, z);
}

int smp_lattice_p2(uint64_t n, unsigned d, const uint32_t *z, const double *gamma, double *e2)
{
    if (!e2 || !z || !gamma || n == 0 || n > ((uint64_t)1 << 32) || d == 0 || !weights_ok(d, gamma))
        return SMP_EINVAL;
    double sum = 0.0;
    /* the direct O(n d) sum of the closed form */
    for (uint64_t i = 0; i < n; i++) {
        double t = 1.0;
        for (unsigned j = 0; j < d; j++)
            t *= 1.0 + gamma[j] * omega((double)((i * z[j]) % n) / (double)n);
        sum += t;
    }
    *e2 = -1.0 + sum / (double)n;
    return SMP_OK;
}
