/* Internal: the batch loop the sequence samplers share -- points in chunks,
 * every dimension of a chunk filled while the chunk is in cache. */
#ifndef SMP_CHUNKED_FILL_H
#define SMP_CHUNKED_FILL_H

#include <stdint.h>

/* fill(ctx, first, n, out) writes n points of dims coordinates from index
 * first, point-major, at out; called on chunks of at most chunk points. */
typedef void smpi_chunk_fill_fn(const void *ctx, uint64_t first, uint64_t n, double *out);

static inline void smpi_fill_in_chunks(const void *ctx, unsigned dims, uint64_t chunk,
                                       uint64_t start, uint64_t count, double *out,
                                       smpi_chunk_fill_fn *fill)
{
    for (uint64_t done = 0; done < count; done += chunk) {
        uint64_t n = count - done < chunk ? count - done : chunk;
        fill(ctx, start + done, n, out + done * dims);
    }
}

#endif
