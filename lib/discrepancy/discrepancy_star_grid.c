/* The grid of critical values for the exact star discrepancy and its bounds:
 * the sup over anchored boxes is attained at a corner q whose every q_k is
 * a point's k-th coordinate or 1 (Niederreiter 1972; Dobkin, Eppstein and
 * Mitchell 1996, sec. 5), so each axis is reduced to those values, sorted,
 * and every point to its ranks in them. */
#include <stdlib.h>

#include "sampling.h"
#include "discrepancy/star_grid.h"

/* The k-th smallest of v[0..m) (quickselect, three-way partition). */
uint32_t smpi_star_select(uint32_t *v, size_t m, size_t k)
{
    size_t l = 0, h = m;
    while (h - l > 1) {
        uint32_t piv = v[l + (h - l) / 2];
        size_t lt = l, i = l, gt = h;
        while (i < gt) {
            uint32_t t = v[i];
            if (t < piv) {
                v[i++] = v[lt];
                v[lt++] = t;
            } else if (t > piv) {
                v[i] = v[--gt];
                v[gt] = t;
            } else {
                i++;
            }
        }
        if (k < lt)
            h = lt;
        else if (k >= gt)
            l = gt;
        else
            return piv;
    }
    return v[l];
}

void smpi_star_grid_free(struct smpi_star_grid_store *s)
{
    free(s->vals);
    free(s->g);
    free(s->count);
    free(s->rank);
}

static int cmp_double(const void *pa, const void *pb)
{
    double a = *(const double *)pa, b = *(const double *)pb;
    return (a > b) - (a < b);
}

size_t smpi_star_axis_coords(const double *x, size_t n, unsigned d, unsigned k, double *v)
{
    for (size_t i = 0; i < n; i++)
        v[i] = x[i * d + k];
    v[n] = 1.0;
    qsort(v, n + 1, sizeof *v, cmp_double);
    size_t u = 0;
    for (size_t i = 0; i <= n; i++)
        if (u == 0 || v[i] != v[u - 1])
            v[u++] = v[i];
    return u;
}

/* The index of the first value >= y in the sorted v[0..u). */
static size_t lower_index(const double *v, size_t u, double y)
{
    size_t lo = 0, hi = u;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (v[mid] >= y)
            hi = mid;
        else
            lo = mid + 1;
    }
    return lo;
}

int smpi_star_grid_build(struct smpi_star_grid_store *s, const double *x, size_t n, unsigned d)
{
    *s = (struct smpi_star_grid_store){0};
    if (n >= UINT32_MAX)
        return SMP_ERANGE;
    s->vals = malloc((size_t)d * (n + 1) * sizeof *s->vals);
    s->g = malloc(d * sizeof *s->g);
    s->count = malloc(d * sizeof *s->count);
    s->rank = malloc(n * d * sizeof *s->rank);
    if (!s->vals || !s->g || !s->count || !s->rank)
        return SMP_ENOMEM;
    for (unsigned k = 0; k < d; k++) {
        double *v = s->vals + (size_t)k * (n + 1);
        size_t u = smpi_star_axis_coords(x, n, d, k, v);
        s->g[k] = v;
        s->count[k] = u;
        for (size_t i = 0; i < n; i++)
            s->rank[i * d + k] = (uint32_t)lower_index(v, u, x[i * d + k]);
    }
    s->grid = (struct smpi_star_grid){s->g, s->count, s->rank};
    return SMP_OK;
}
