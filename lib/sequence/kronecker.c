/* kronecker: the Kronecker (additive recurrence) sequence x_i = frac(s + i alpha),
 * one generator alpha_j per dimension.  By default Roberts' R_d generators
 * (M. Roberts, "The unreasonable effectiveness of quasirandom sequences",
 * 2018): alpha_j = 1 / phi_d^(j+1), j = 0..d-1, phi_d the unique positive root
 * of x^(d+1) = x + 1 (phi_1 the golden ratio, phi_2 the plastic number); or
 * the caller's generators (smp_params.alpha, sampgen --alpha).
 *
 * Exactness: i alpha in double loses the low bits of the fraction once i
 * grows (at i = 2^20 the fraction keeps 33 bits).  Here alpha is held as a
 * 64-bit fixed-point fraction A = floor(alpha 2^64) (exact for any double
 * alpha >= 2^-11, which has at most 53 significant bits), and i alpha mod 1
 * is i A mod 2^64 in uint64 arithmetic, exact for every i; the random shift
 * is another 64-bit fraction added mod 2^64.  The fraction's leading 53
 * significant bits make the double (frac_to_unit): one rounding, toward
 * zero, so always < 1, and a generator that is a double (0.3, say) gives
 * itself back exactly at i = 1.
 *
 * phi_d: Newton's iteration on f(x) = x^(d+1) - x - 1 from x0 = 3^(1/(d+1))
 * nudged up (the root is below: the root is < 2, so root^(d+1) = root + 1 < 3;
 * f is convex on x > 0 and f(x0) >= 0, so the iterates decrease
 * monotonically to the root, quadratically once near it),
 * in double-double (core/elementary.h's exact products), so that alpha_j =
 * phi_d^-(j+1), built by repeated double-double division, rounds to the
 * double nearest the true value but for rare ties; only +, -, *, / and
 * their exact error terms: the same bits on every target. */
#include <stdlib.h>

#include "core/bits.h"
#include "core/elementary.h"
#include "core/hash.h"
#include "core/sampler_impl.h"

struct kron_state {
    unsigned dims;
    uint64_t a[];      /* a[j] alpha_j as a 64-bit fraction, a[dims + j] the shift */
};

/* double-double helpers on smpi_dd (hi, lo) */
static smpi_dd dd_from(double x) { return smpi_ddx_make(x, 0.0); }
static smpi_dd dd_sub(smpi_dd a, smpi_dd b) { return smpi_ddx_add(a, smpi_ddx_make(-b.hi, -b.lo)); }

/* a / b in double-double: q1 = a/b, remainder r = a - q1 b exactly enough,
 * q2 = r / b (the classic long-division step). */
static smpi_dd dd_div(smpi_dd a, smpi_dd b)
{
    double q1 = a.hi / b.hi;
    smpi_dd r = dd_sub(a, smpi_ddx_mul(b, dd_from(q1)));
    double q2 = r.hi / b.hi;
    r = dd_sub(r, smpi_ddx_mul(b, dd_from(q2)));
    double q3 = r.hi / b.hi;
    return smpi_ddx_add(smpi_ddx_make(q1, q2), dd_from(q3));
}

/* x^k in double-double by repeated squaring. */
static smpi_dd dd_pow(smpi_dd x, unsigned k)
{
    smpi_dd r = dd_from(1.0);
    while (k) {
        if (k & 1)
            r = smpi_ddx_mul(r, x);
        x = smpi_ddx_mul(x, x);
        k >>= 1;
    }
    return r;
}

/* phi_d, the positive root of x^(d+1) = x + 1, in double-double. */
static smpi_dd kron_phi(unsigned d)
{
    smpi_dd x = dd_from(smpi_rootn(3.0, d + 1) * (1 + 0x1p-40));
    for (int it = 0; it < 100; it++) {
        smpi_dd xd = dd_pow(x, d);                       /* x^d */
        smpi_dd f = dd_sub(dd_sub(smpi_ddx_mul(xd, x), x), dd_from(1.0));
        smpi_dd fp = dd_sub(smpi_ddx_mul(dd_from((double)(d + 1)), xd), dd_from(1.0));
        smpi_dd step = dd_div(f, fp);
        x = dd_sub(x, step);
        if (step.hi == 0 || (step.hi < 0 ? -step.hi : step.hi) < x.hi * 0x1p-104)
            break;
    }
    return x;
}

double smp_kronecker_phi(unsigned d)
{
    return d ? kron_phi(d).hi : 0.0;
}

/* A fraction in [0,1) to floor(x 2^64); values outside [0,1) are rejected
 * earlier.  x 2^64 is exact (a power-of-two scaling) and below 2^64. */
static uint64_t to_fixed(double x)
{
    double t = x * 0x1p64;
    return t >= 0x1p64 ? UINT64_MAX : (uint64_t)t;
}

static int kron_init(smp_sampler *s)
{
    const struct smp_params *p = &s->params;
    if (p->alpha)
        for (unsigned j = 0; j < p->dims; j++)
            if (!(p->alpha[j] > 0.0 && p->alpha[j] < 1.0))
                return SMP_EINVAL;
    struct kron_state *st = malloc(sizeof *st + 2 * (size_t)p->dims * sizeof st->a[0]);
    if (!st)
        return SMP_ENOMEM;
    st->dims = p->dims;
    if (p->alpha) {
        for (unsigned j = 0; j < p->dims; j++)
            st->a[j] = to_fixed(p->alpha[j]);
    } else {
        smpi_dd phi = kron_phi(p->dims), g = dd_from(1.0);
        for (unsigned j = 0; j < p->dims; j++) {
            g = dd_div(g, phi);                           /* phi^-(j+1) */
            /* hi 2^64 and lo 2^64 exactly; the sum's floor from both */
            double h = g.hi * 0x1p64, l = g.lo * 0x1p64;
            uint64_t a = h >= 0x1p64 ? UINT64_MAX : (uint64_t)h;
            /* h is an integer when g.hi >= 2^-11; l carries the bits below */
            if (l >= 1.0)
                a += (uint64_t)l;
            else if (l < 0.0 && a)
                a -= (uint64_t)(-l) + ((double)(uint64_t)(-l) != -l);
            st->a[j] = a;
        }
    }
    for (unsigned j = 0; j < p->dims; j++)
        st->a[p->dims + j] = p->scramble == SMP_SCRAMBLE_SHIFT
                                 ? smpi_hash3(p->seed, j, 0x6b726f6eu) : 0;
    s->params.alpha = NULL;   /* read at creation only: the caller's array may go */
    s->state = st;
    return SMP_OK;
}

/* x 2^-64 truncated to 53 significant bits: exact in double. */
static inline double frac_to_unit(uint64_t x)
{
    if (x >> 53) {
        unsigned drop = smpi_top_bit64(x) - 52;   /* bits below the 53rd */
        x &= ~((UINT64_C(1) << drop) - 1);
    }
    return (double)x * 0x1p-64;
}

static double kron_value(const smp_sampler *s, uint64_t i, unsigned dim)
{
    const struct kron_state *st = s->state;
    uint64_t x = i * st->a[dim] + st->a[st->dims + dim];  /* mod 2^64, exact */
    return frac_to_unit(x);
}

static void kron_fill(const smp_sampler *s, uint64_t start, uint64_t count, double *out)
{
    const struct kron_state *st = s->state;
    unsigned d = st->dims;
    for (unsigned j = 0; j < d; j++) {
        /* the same integer sums as kron_value, by addition */
        uint64_t a = st->a[j], x = start * a + st->a[d + j];
        for (uint64_t k = 0; k < count; k++, x += a)
            out[k * d + j] = frac_to_unit(x);
    }
}

const struct smp_family smp_family_kronecker = {
    .info = { "kronecker", "rd", "Kronecker sequence frac(i alpha), Roberts' R_d by default",
              SMP_KIND_SEQUENCE, 1024, 0, 1,
              SMP_SCRAMBLE_BIT(SMP_SCRAMBLE_NONE) | SMP_SCRAMBLE_BIT(SMP_SCRAMBLE_SHIFT),
              UINT64_MAX },
    .init = kron_init,
    .value = kron_value,
    .fill = kron_fill,
};
