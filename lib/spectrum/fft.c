/* The discrete Fourier transform of any length: mixed-radix decimation in
 * time (Cooley & Tukey 1965) with radix-4 and radix-2 butterflies and a
 * direct small DFT for the other prime factors up to 31; lengths with a larger
 * prime factor go through Bluestein's chirp-z convolution (Bluestein 1970)
 * with a power-of-two transform.  Forward only inside; the +1 sign is
 * conj(FFT(conj(x))). */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "core/elementary.h"
#include "spectrum/spectrum_impl.h"

enum { MAX_DIRECT_RADIX = 31, MAX_FACTORS = 64 };
#define FFT_MAX_N ((size_t)1 << 28)

struct smp_fft {
    size_t n;
    size_t nfac, fac[MAX_FACTORS];  /* radices, product n (direct plans) */
    double *tw;                     /* exp(-2 pi i j / n), j < n, interleaved */
    /* Bluestein: chirp w_j = exp(-pi i j^2 / n), transformed filter, sub plan */
    size_t m;
    double *chirp, *bhat;
    struct smp_fft *sub;
};

/* exp(-2 pi i num / den) with the angle reduced exactly to [-1/2, 1/2] turn. */
static void unit_root(uint64_t num, uint64_t den, double *re, double *im)
{
    double t = (double)(num % den) / (double)den;
    if (t > 0.5)
        t -= 1.0;
    double s;
    smpi_sincospi(2 * t, &s, re);   /* not libm's: the same bits everywhere */
    *im = -s;
}

/* Radices of n: fours first, then a two, then odd primes; 0 when a prime
 * factor exceeds MAX_DIRECT_RADIX. */
static size_t factorize(size_t n, size_t *fac)
{
    size_t k = 0;
    while (n % 4 == 0) { fac[k++] = 4; n /= 4; }
    if (n % 2 == 0) { fac[k++] = 2; n /= 2; }
    for (size_t p = 3; n > 1; p += 2) {
        if (p > MAX_DIRECT_RADIX)
            return 0;
        while (n % p == 0) { fac[k++] = p; n /= p; }
    }
    return k;
}

static int plan_direct(struct smp_fft *p, size_t n)
{
    p->tw = malloc(2 * n * sizeof *p->tw);
    if (!p->tw)
        return SMP_ENOMEM;
    for (size_t j = 0; j < n; j++)
        unit_root(j, n, &p->tw[2 * j], &p->tw[2 * j + 1]);
    return SMP_OK;
}

static int plan_bluestein(struct smp_fft *p, size_t n)
{
    size_t m = 1;
    while (m < 2 * n - 1)
        m *= 2;
    p->m = m;
    p->chirp = malloc(2 * n * sizeof *p->chirp);
    p->bhat = calloc(2 * m, sizeof *p->bhat);
    int rc = smp_fft_create(m, &p->sub);
    if (rc != SMP_OK || !p->chirp || !p->bhat)
        return rc != SMP_OK ? rc : SMP_ENOMEM;
    double *work = malloc(smp_fft_work_size(p->sub) * sizeof *work);
    if (!work)
        return SMP_ENOMEM;
    for (size_t j = 0; j < n; j++) {
        /* j^2 mod 2n keeps the chirp's angle exact for every n <= 2^28 */
        unit_root((uint64_t)j * j % (2 * n), 2 * n, &p->chirp[2 * j], &p->chirp[2 * j + 1]);
        p->bhat[2 * j] = p->chirp[2 * j];
        p->bhat[2 * j + 1] = -p->chirp[2 * j + 1];
        if (j) {
            p->bhat[2 * (m - j)] = p->bhat[2 * j];
            p->bhat[2 * (m - j) + 1] = p->bhat[2 * j + 1];
        }
    }
    smp_fft_exec(p->sub, p->bhat, -1, work);
    free(work);
    return SMP_OK;
}

int smp_fft_create(size_t n, smp_fft **out)
{
    if (!out || n < 1 || n > FFT_MAX_N)
        return SMP_EINVAL;
    struct smp_fft *p = calloc(1, sizeof *p);
    if (!p)
        return SMP_ENOMEM;
    p->n = n;
    p->nfac = factorize(n, p->fac);
    int rc = p->nfac || n == 1 ? plan_direct(p, n) : plan_bluestein(p, n);
    if (rc != SMP_OK) {
        smp_fft_free(p);
        return rc;
    }
    *out = p;
    return SMP_OK;
}

void smp_fft_free(smp_fft *p)
{
    if (!p)
        return;
    free(p->tw);
    free(p->chirp);
    free(p->bhat);
    smp_fft_free(p->sub);
    free(p);
}

size_t smp_fft_work_size(const smp_fft *p)
{
    return p->sub ? 2 * p->m + smp_fft_work_size(p->sub) : 2 * p->n;
}

/* (a + ib)(c + id) into (re, im). */
static inline void cmul(double a, double b, double c, double d, double *re, double *im)
{
    *re = a * c - b * d;
    *im = a * d + b * c;
}

/* Radix 3: X_{1,2} = t0 - (t1+t2)/2 -+ i (sqrt 3 / 2)(t1 - t2). */
static void butterfly3(const double *t, double *out, size_t m)
{
    const double h = 0.86602540378443864676;
    double sr = t[2] + t[4], si = t[3] + t[5], dr = t[2] - t[4], di = t[3] - t[5];
    double mr = t[0] - 0.5 * sr, mi = t[1] - 0.5 * si;
    out[0] = t[0] + sr;
    out[1] = t[1] + si;
    out[2 * m] = mr + h * di;
    out[2 * m + 1] = mi - h * dr;
    out[4 * m] = mr - h * di;
    out[4 * m + 1] = mi + h * dr;
}

/* Radix 5 with c_k = cos(2 pi k / 5), s_k = sin(2 pi k / 5), pairing
 * t1 with t4 and t2 with t3. */
static void butterfly5(const double *t, double *out, size_t m)
{
    const double c1 = 0.30901699437494742410, c2 = -0.80901699437494742410;
    const double s1 = 0.95105651629515357212, s2 = 0.58778525229247312917;
    double a1r = t[2] + t[8], a1i = t[3] + t[9], b1r = t[2] - t[8], b1i = t[3] - t[9];
    double a2r = t[4] + t[6], a2i = t[5] + t[7], b2r = t[4] - t[6], b2i = t[5] - t[7];
    double p1r = t[0] + c1 * a1r + c2 * a2r, p1i = t[1] + c1 * a1i + c2 * a2i;
    double p2r = t[0] + c2 * a1r + c1 * a2r, p2i = t[1] + c2 * a1i + c1 * a2i;
    double q1r = s1 * b1r + s2 * b2r, q1i = s1 * b1i + s2 * b2i;   /* X1 = p1 - i q1 */
    double q2r = s2 * b1r - s1 * b2r, q2i = s2 * b1i - s1 * b2i;   /* X2 = p2 - i q2 */
    out[0] = t[0] + a1r + a2r;
    out[1] = t[1] + a1i + a2i;
    out[2 * m] = p1r + q1i;     out[2 * m + 1] = p1i - q1r;
    out[8 * m] = p1r - q1i;     out[8 * m + 1] = p1i + q1r;
    out[4 * m] = p2r + q2i;     out[4 * m + 1] = p2i - q2r;
    out[6 * m] = p2r - q2i;     out[6 * m + 1] = p2i + q2r;
}

/* The radix-r DFT of t[0..r) (complex, twiddled already), written to
 * out[l*m] for l < r; root(j) = exp(-2 pi i j / r) is tw[j * (N / r)]. */
static void butterfly(const struct smp_fft *p, const double *t, size_t r, double *out, size_t m)
{
    if (r == 2) {
        out[0] = t[0] + t[2];
        out[1] = t[1] + t[3];
        out[2 * m] = t[0] - t[2];
        out[2 * m + 1] = t[1] - t[3];
        return;
    }
    if (r == 4) {
        double a0r = t[0] + t[4], a0i = t[1] + t[5], a1r = t[0] - t[4], a1i = t[1] - t[5];
        double a2r = t[2] + t[6], a2i = t[3] + t[7], a3r = t[2] - t[6], a3i = t[3] - t[7];
        /* -i (a3r + i a3i) = a3i - i a3r */
        out[0] = a0r + a2r;             out[1] = a0i + a2i;
        out[2 * m] = a1r + a3i;         out[2 * m + 1] = a1i - a3r;
        out[4 * m] = a0r - a2r;         out[4 * m + 1] = a0i - a2i;
        out[6 * m] = a1r - a3i;         out[6 * m + 1] = a1i + a3r;
        return;
    }
    if (r == 3) {
        butterfly3(t, out, m);
        return;
    }
    if (r == 5) {
        butterfly5(t, out, m);
        return;
    }
    size_t step = p->n / r;
    for (size_t l = 0; l < r; l++) {
        double sr = 0, si = 0;
        size_t jl = 0;   /* j * l mod r */
        for (size_t j = 0; j < r; j++) {
            const double *w = p->tw + 2 * (jl * step);
            sr += t[2 * j] * w[0] - t[2 * j + 1] * w[1];
            si += t[2 * j] * w[1] + t[2 * j + 1] * w[0];
            jl += l;
            if (jl >= r)
                jl -= r;
        }
        out[2 * l * m] = sr;
        out[2 * l * m + 1] = si;
    }
}

/* out[0..n) = DFT of in[0], in[stride], ...: r sub-transforms of length
 * m = n / r, then twiddle and butterfly column by column (in place). */
static void fft_rec(const struct smp_fft *p, const double *in, size_t stride, double *out,
                    size_t n, const size_t *fac)
{
    size_t r = fac[0], m = n / r;
    double t[2 * MAX_DIRECT_RADIX];
    if (m == 1) {
        for (size_t j = 0; j < r; j++) {
            t[2 * j] = in[2 * j * stride];
            t[2 * j + 1] = in[2 * j * stride + 1];
        }
        butterfly(p, t, r, out, 1);
        return;
    }
    for (size_t j = 0; j < r; j++)
        fft_rec(p, in + 2 * j * stride, stride * r, out + 2 * j * m, m, fac + 1);
    size_t scale = p->n / n;
    for (size_t q = 0; q < m; q++) {
        for (size_t j = 0; j < r; j++) {
            const double *w = p->tw + 2 * (j * q * scale);
            cmul(out[2 * (j * m + q)], out[2 * (j * m + q) + 1], w[0], w[1], &t[2 * j], &t[2 * j + 1]);
        }
        butterfly(p, t, r, out + 2 * q, m);
    }
}

/* Bluestein: X_k = w_k sum_j (x_j w_j) conj(w_{k-j}), a cyclic convolution
 * of length m done with the sub plan. */
static void bluestein(const struct smp_fft *p, double *data, double *work)
{
    size_t n = p->n, m = p->m;
    double *a = work, *subwork = work + 2 * m;
    memset(a, 0, 2 * m * sizeof *a);
    for (size_t j = 0; j < n; j++)
        cmul(data[2 * j], data[2 * j + 1], p->chirp[2 * j], p->chirp[2 * j + 1], &a[2 * j], &a[2 * j + 1]);
    smp_fft_exec(p->sub, a, -1, subwork);
    for (size_t j = 0; j < m; j++)
        cmul(a[2 * j], a[2 * j + 1], p->bhat[2 * j], p->bhat[2 * j + 1], &a[2 * j], &a[2 * j + 1]);
    smp_fft_exec(p->sub, a, +1, subwork);
    for (size_t k = 0; k < n; k++) {
        cmul(a[2 * k], a[2 * k + 1], p->chirp[2 * k], p->chirp[2 * k + 1], &data[2 * k], &data[2 * k + 1]);
        data[2 * k] /= (double)m;
        data[2 * k + 1] /= (double)m;
    }
}

static void conjugate(double *data, size_t n)
{
    for (size_t j = 0; j < n; j++)
        data[2 * j + 1] = -data[2 * j + 1];
}

void smp_fft_exec(const smp_fft *p, double *data, int sign, double *work)
{
    if (p->n == 1)
        return;
    if (sign > 0)
        conjugate(data, p->n);
    if (p->sub) {
        bluestein(p, data, work);
    } else {
        memcpy(work, data, 2 * p->n * sizeof *work);
        fft_rec(p, work, 1, data, p->n, p->fac);
    }
    if (sign > 0)
        conjugate(data, p->n);
}
