/* frf_accuracy.c - the forced-response identification's accuracy on
 * synthetic records of known modes (tests/unit/frf_sys.h: full drag's
 * pendulum and bowing, 0.085 Hz / 0.466 and 0.198 Hz / 0.420, driven by
 * towsim's multisine at 0.4 m/s RMS, 300 s, five periods after the first;
 * the ambient forcing at 0.1, 0.2 and 0.4, the per-line signal-to-noise
 * of az's response about 14, 7 and 3.5: the flights' is about 3), 100
 * records a case, fixed seeds: the targets (median damping error
 * within 5 %, the 90 % interval holding the truth in 80-97 % of the
 * records that found the mode, found in 90 of 100) held at 0.1 and 0.2;
 * with --all 0.4 as well, printed, not held (docs/measurements.md);
 * --level K the K-th level alone (0, 1, 2), --no-targets: none held.
 *   frf_accuracy [--records N] [--all | --level K] [--no-targets] */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "frf_sys.h"
#include "tow_frf.h"
#include "tow_sig.h"

static int unresolved; /* modes reported ok whose interval reaches below the lines' resolution: none */

/* records of 300 s of s (five periods after the first): per mode how
 * many found it (within 20 % in frequency, status ok), their median
 * damping error and their intervals' coverage of the truth */
static void accuracy(const sys_t *s, int records, double *median_err, double *coverage, int *found)
{
    enum { N = MAX_N };
    static double u[N], y[N * CH], err[2][400];
    int cov[2] = {0, 0};
    found[0] = found[1] = 0;
    for (int r = 0; r < records; ++r) {
        simulate(s, 1000 + (uint64_t)r, N, u, y);
        tow_frf_t F;
        tow_frf_fit_t fit;
        char why[128];
        if (tow_frf_estimate(u, y, N, CH, DT_S, TOW_FLY_MS_PERIOD_S, 2.0, &F, why, sizeof why) != 0 ||
            tow_frf_fit(&F, &fit, why, sizeof why) != 0)
            continue;
        for (int k = 0; k < fit.n_modes; ++k) /* tow_frf.h: an ok mode's interval within the resolved widths */
            unresolved += fit.mode[k].status == TOW_SSI_OK && 2 * fit.mode[k].zeta_lo * fit.mode[k].f_hz < 1.0 / F.period_s;
        for (int j = 0; j < 2; ++j)
            for (int k = 0; k < fit.n_modes; ++k) {
                const tow_ssi_mode_t *m = &fit.mode[k];
                if (fabs(m->f_hz / s->f_hz[j] - 1) > 0.2 || m->status != TOW_SSI_OK) continue;
                err[j][found[j]++] = m->zeta / s->zeta[j] - 1;
                cov[j] += m->zeta_lo <= s->zeta[j] && s->zeta[j] <= m->zeta_hi;
                break;
            }
    }
    for (int j = 0; j < 2; ++j) {
        double *e = err[j];
        const int n = found[j];
        median_err[j] = n ? tow_sig_median(e, (size_t)n) : NAN;
        coverage[j] = n ? (double)cov[j] / n : NAN;
    }
}

/* each ambient level's two modes against the targets (held at the first
 * two levels); 1 when every held one is met */
static int run(int records, int from, int to, int judge)
{
    int ok = 1;
    const double ambient[3] = {0.1, 0.2, 0.4};
    for (int i = from; i <= to; ++i) {
        sys_t s = frf_heavy;
        s.ambient = ambient[i];
        double med[2], cov[2];
        int found[2];
        accuracy(&s, records, med, cov, found);
        for (int j = 0; j < 2; ++j) {
            const int held = found[j] >= 0.9 * records && fabs(med[j]) <= 0.05 && cov[j] >= 0.80 && cov[j] <= 0.97;
            printf("frf ambient %.2f, mode %d (f %.3f Hz, zeta %.3f): found in %d of %d, median damping error %+.1f %%, "
                   "coverage %.1f %%%s\n", ambient[i], j + 1, s.f_hz[j], s.zeta[j], found[j], records, 100 * med[j],
                   100 * cov[j], i == 2 || !judge ? " (not held)" : held ? "" : "  TARGET MISSED");
            if (i < 2 && !held) ok = 0;
        }
    }
    return ok;
}

int main(int argc, char **argv)
{
    int records = 100, from = 0, to = 1, judge = 1, bad = 0;
    for (int i = 1; i < argc; ++i) {
        if (!strcmp(argv[i], "--all")) {
            to = 2;
        } else if (!strcmp(argv[i], "--level") && i + 1 < argc) {
            from = to = atoi(argv[++i]);
            bad |= from < 0 || from > 2;
        } else if (!strcmp(argv[i], "--records") && i + 1 < argc) {
            records = atoi(argv[++i]);
        } else if (!strcmp(argv[i], "--no-targets")) {
            judge = 0;
        } else {
            bad = 1;
        }
    }
    if (bad || records < 1 || records > 400) {
        fprintf(stderr, "usage: frf_accuracy [--records 1..400] [--all | --level 0..2] [--no-targets]\n");
        return 2;
    }
    const int ok = run(records, from, to, judge);
    if (unresolved) printf("FAIL: %d modes reported ok with an interval below the lines' resolution\n", unresolved);
    return (ok || !judge) && !unresolved ? 0 : 1;
}

