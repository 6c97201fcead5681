/* The family table: kinds to families, names to defaults.  Depends on the
 * family files only (filter.c, the table and the sampler depend on it). */
#include "filter/filter_impl.h"

#include <string.h>

static const struct smpi_filter_family *const families[SMP_FILTER_KIND_COUNT] = {
    [SMP_FILTER_BOX] = &smpi_filter_box,
    [SMP_FILTER_TENT] = &smpi_filter_tent,
    [SMP_FILTER_GAUSSIAN] = &smpi_filter_gaussian,
    [SMP_FILTER_MITCHELL] = &smpi_filter_mitchell,
    [SMP_FILTER_LANCZOS] = &smpi_filter_lanczos,
    [SMP_FILTER_SINC] = &smpi_filter_sinc,
    [SMP_FILTER_BLACKMAN_HARRIS] = &smpi_filter_blackman_harris,
    [SMP_FILTER_COSC] = &smpi_filter_cosc,
};

const struct smpi_filter_family *smpi_filter_family_of(enum smp_filter_kind k)
{
    return (unsigned)k < SMP_FILTER_KIND_COUNT ? families[k] : NULL;
}

const char *smp_filter_name(enum smp_filter_kind k)
{
    return (unsigned)k < SMP_FILTER_KIND_COUNT ? families[k]->name : NULL;
}

int smp_filter_params_default(struct smp_filter_params *p, const char *name)
{
    /* Presets of Mitchell-Netravali (1988), section 6. */
    static const struct { const char *name; double b, c; } presets[] = {
        { "catmull-rom", 0.0, 0.5 }, { "bspline", 1.0, 0.0 },
    };
    if (!p)
        return SMP_EINVAL;
    memset(p, 0, sizeof *p);
    if (!name)
        return SMP_EINVAL;
    for (size_t k = 0; k < sizeof presets / sizeof *presets; k++)
        if (!strcmp(name, presets[k].name)) {
            *p = smpi_filter_mitchell.defaults;
            p->b = presets[k].b;
            p->c = presets[k].c;
            return SMP_OK;
        }
    if (!strcmp(name, "triangle"))
        name = "tent";
    for (int k = 0; k < SMP_FILTER_KIND_COUNT; k++)
        if (!strcmp(name, families[k]->name)) {
            *p = families[k]->defaults;
            return SMP_OK;
        }
    return SMP_EINVAL;
}
