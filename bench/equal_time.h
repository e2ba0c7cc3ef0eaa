/* equal_time.h - the demo scene's workload comparisons of zt-bench:
 * pixel-owen against the baselines at equal time (issue 11) and the
 * blue-noise flag's error spectrum (issue 17).  See equal_time.c. */
#ifndef ZT_BENCH_EQUAL_TIME_H
#define ZT_BENCH_EQUAL_TIME_H

#include <stdio.h>

#include "bench.h"

/* Write equal_time.csv's rows (with its header) to csv: sampler, spp,
 * rmse, ns_per_camera_sample, efficiency, eff_vs_stratified,
 * eff_vs_random.  Returns 0, or 1 after saying why on stderr. */
int bench_equal_time(const bench_config *cfg, FILE *csv);

/* Write blue_noise.csv (spp, sampler, rmse, low_freq_ratio).  The
 * pixel-owen-bn rows are nan when the library refuses
 * ZT_FLAG_BLUE_NOISE (said once on stderr; not a failure). */
int bench_blue_noise(const bench_config *cfg, FILE *csv);

/* Both, into OUTDIR/equal_time.csv and OUTDIR/blue_noise.csv. */
int bench_workload(const bench_config *cfg, const char *outdir);

#endif
