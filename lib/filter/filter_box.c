/* The box filter: 1 on [-r, r] (PBRT 7.8.1). */
#include "filter/filter_impl.h"

static double box_eval(const struct smp_filter *f, double a)
{
    (void)f; (void)a;
    return 1.0;
}

static double box_integral(const struct smp_filter *f) { return 2.0 * f->p.radius; }

/* int_{-r}^{r} exp(-2 pi i nu x) dx = 2 r sinc(2 r nu). */
static double box_response(const struct smp_filter *f, double nu)
{
    return 2.0 * f->p.radius * smpi_sinc(2.0 * f->p.radius * nu);
}

const struct smpi_filter_family smpi_filter_box = {
    .name = "box", .defaults = { .kind = SMP_FILTER_BOX, .radius = 0.5 },
    .eval = box_eval,
    .integral = box_integral, .response = box_response,
};
