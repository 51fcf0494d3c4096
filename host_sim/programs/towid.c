/* towid - flight-test identification: the body's modes measured from a
 * flight log, set beside what each model predicts, and which model the
 * measured damping favours (docs/identification.md).
 *
 *   towid --config FILE [--csv FILE] [--json FILE] [options] LOG...
 *   towid --config FILE --plot FILE.png --plot-modes CSV
 *
 * Any log towreplay reads. Per log: the inputs' series (frames decoded as
 * the advisory decodes them; a refused value is counted and leaves a
 * gap); the conditions (cable length, airspeed, density) on a 1 s grid;
 * the steady segments (tow_segment.h) and the free decays after payout
 * pulses; in each, the channels (the body
 * IMU's 1803-1806 and the tension, whichever the log has) resampled to
 * 50 Hz, detrended, scaled to unit RMS and decimated to 8 samples a period
 * of the fastest predicted mode; SSI-cov with its bootstrap, or ERA on a
 * decay with its residual bootstrap (tow_ssi.h); in a steady segment whose
 * payout is a continuous periodic excitation (a "forced" segment: towsim's
 * multisine), the plane of symmetry's forced response (tow_frf.h) beside
 * SSI-cov on the motion less its periodic part (prefer_forced); where the predicted
 * modes fall in two groups far apart, the slow group identified again on
 * its own (slow_band); each mode named after the nearest predicted one
 * (tow_modes.h); the verdict over every ambient segment (tow_verdict.h).
 * Output: CSV (stdout or --csv), JSON (--json, SPEC's shape), a summary on
 * stderr. Exit codes as every program's (tow_cli.h): a log with nothing to
 * identify is "not enough data", not an error.
 */
#include <errno.h>
#include <float.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "tow_advisor.h"
#include "tow_cli.h"
#include "tow_frf.h"
#include "tow_gnuplot.h"
#include "tow_ini.h"
#include "tow_isa.h"
#include "tow_json.h"
#include "tow_logrd.h"
#include "tow_modes.h"
#include "tow_segment.h"
#include "tow_sig.h"
#include "tow_ssi.h"
#include "tow_verdict.h"

#define PROG "towid"
_Static_assert(TOW_VD_MODELS == TOW_MD_COUNT, "the verdict weighs every model towid predicts");
#define MAX_SEG 256
#define IMU_DT_S 0.02 /* the grid the channels are resampled to: the IMU's 50 Hz */

/* the channels identification reads, in this order, and the plane of
 * each: the plane of symmetry's (0: bowing, pendulum, pitching) and the
 * lateral (1: (61)'s lateral and yawing modes) are identified apart, each
 * from its own channels and named against its own predicted modes (the
 * lateral mode's frequency lies near the pendulum's) */
static const tow_input_t channels[] = {TOW_IN_BODY_AZ, TOW_IN_BODY_Q, TOW_IN_BODY_AY, TOW_IN_BODY_R, TOW_IN_TENSION};
static const int channel_plane[] = {0, 0, 1, 1, 0}; /* 1: the modes tow_md_is_lateral names */
#define N_CH (int)(sizeof channels / sizeof channels[0])
#define N_PLANE 2

// ---- contents ----
typedef struct {
    double *t, *v;
    size_t n, cap;
    double gap_s; /* the longest interval that is not a gap (series_gap, once the log is read) */
} series_t;
typedef struct {
    series_t in[TOW_IN_COUNT];
    unsigned long long refused[TOW_IN_COUNT]; /* NaN, out of range, a bad type or service code */
    unsigned long long records, bad;
} flight_t;
typedef struct {
    const char *name; /* a predicted mode's name, or "unmatched" */
    int plane;        /* the channels it was identified from (channel_plane) */
    int forced;       /* 1: from the forced response (tow_frf.h), 0: SSI-cov or ERA */
    tow_ssi_mode_t m;
    const tow_md_pred_t *pred[TOW_MD_COUNT]; /* each model's mode of that name, or NULL */
} idmode_t;
typedef struct {
    tow_segment_t s;
    const char *status;          /* "ok", "not enough data", ... */
    tow_ssi_pole_t *poles;       /* the stabilisation diagram (owned) */
    tow_md_pred_t pred[TOW_MD_COUNT][TOW_MD_MAX];
    idmode_t mode[TOW_SSI_MAX_MODES];
    int n_pred[TOW_MD_COUNT];
    int used[N_CH], n_used;
    int isa_rho;                 /* no air data: the ISA sea-level density */
    int decay;                   /* 1: a free decay after a payout pulse (ERA); 0: ambient (SSI-cov) */
    double period_s;             /* > 0: the payout is periodic, the plane of symmetry forced (tow_frf.h) */
    double forced_lo_hz, forced_hi_hz; /* its excited band (NaN: no response estimated) */
    char forced_why[96];         /* why a forced segment has no forced response ("": it has) */
    int n_modes, n_poles;
} seg_t;
typedef struct {
    const char *cfg_path, *csv, *json, *format, *plot, *stab_dir, *plot_modes;
    tow_segment_opt_t seg;
    int segments, boot;
} args_t;
static int series_add(series_t *s, double t, double v);
static int read_log(const char *path, const char *format, const tow_config_t *cfg, flight_t *fl, char *why,
                    size_t len);
static double series_gap(const series_t *s);
static void conditions(const flight_t *fl, double t0, size_t n, double *cab, double *tas, double *rho,
                       unsigned char *ok, int *isa);
static int segments_of(const flight_t *fl, const args_t *a, seg_t *g, int cap);
static void identify(const flight_t *fl, const tow_config_t *cfg, const args_t *a, seg_t *g);
static void write_csv(FILE *f, const char *log, const seg_t *g, int ng);
static void write_json(FILE *f, const char *log, const char *cfg, const seg_t *g, int ng, const tow_vd_t *v);
static int read_plot_modes(const char *path);

// ---- the log ----

static int series_add(series_t *s, double t, double v)
{
    if (s->n == s->cap) {
        const size_t cap = s->cap ? 2 * s->cap : 4096;
        double *nt = realloc(s->t, cap * sizeof(double)), *nv;
        if (!nt) return -1;
        s->t = nt;
        nv = realloc(s->v, cap * sizeof(double));
        if (!nv) return -1;
        s->v = nv, s->cap = cap;
    }
    if (s->n > 0 && t <= s->t[s->n - 1]) return 0; /* out of order or repeated: not a new sample */
    s->t[s->n] = t, s->v[s->n++] = v;
    return 0;
}

/* a value as the advisory would take it (tow_input_plausible: finite and
 * in its plausible range, the scaled ones by the configuration) */
static int plausible(const tow_config_t *cfg, tow_input_t i, double v)
{
    return isfinite(v) && fabs(v) <= FLT_MAX && tow_input_plausible(cfg, i, (float)v);
}

static int read_log(const char *path, const char *format, const tow_config_t *cfg, flight_t *fl, char *why,
                    size_t len)
{
    FILE *in = fopen(path, "r");
    if (!in) {
        snprintf(why, len, "%s", strerror(errno));
        return -1;
    }
    static tow_logrd_t rd; /* large (a BLF's buffer): one at a time */
    if (tow_logrd_open(&rd, in, path, format, why, len) != 0) {
        fclose(in);
        return -1;
    }
    tow_rec_t rec;
    int rc = 0;
    while (rc == 0 && tow_logrd_next(&rd, &rec)) {
        const double t = (double)rec.t_us * 1e-6;
        ++fl->records;
        if (rec.kind == TOW_REC_BAD) {
            ++fl->bad;
        } else if (rec.kind == TOW_REC_FRAME && rec.u.dec.r != TOW_RX_UNKNOWN_ID) {
            const tow_input_t w = rec.u.dec.which;
            if ((unsigned)w >= (unsigned)TOW_IN_COUNT) continue;
            if (rec.u.dec.r == TOW_RX_OK && plausible(cfg, w, rec.u.dec.value))
                rc = series_add(&fl->in[w], t, rec.u.dec.value);
            else
                ++fl->refused[w];
        } else if (rec.kind == TOW_REC_ROW) {
            for (int i = 0; i < TOW_IN_COUNT && rc == 0; ++i) {
                if (isnan(rec.u.in[i])) continue;
                if (plausible(cfg, (tow_input_t)i, rec.u.in[i]))
                    rc = series_add(&fl->in[i], rec.t_s, rec.u.in[i]);
                else
                    ++fl->refused[i];
            }
        }
    }
    for (int i = 0; i < TOW_IN_COUNT; ++i) fl->in[i].gap_s = series_gap(&fl->in[i]);
    if (rc != 0) snprintf(why, len, "out of memory");
    if (rc == 0 && ferror(rd.f)) {
        snprintf(why, len, "%s", tow_logrd_read_error(&rd));
        rc = -1;
    }
    tow_logrd_close(&rd);
    fclose(in);
    return rc;
}

// ---- conditions and segments ----

/* the longest interval that is still not a gap: 2.5 times the median one */
static double series_gap(const series_t *s)
{
    if (s->n < 3) return 0;
    double *d = malloc((s->n - 1) * sizeof(double));
    if (!d) return 0;
    for (size_t k = 0; k + 1 < s->n; ++k) d[k] = s->t[k + 1] - s->t[k];
    tow_sig_sort(d, s->n - 1);
    const double g = 2.5 * d[(s->n - 1) / 2];
    free(d);
    return g;
}

/* one series at the grid t0 + k (1 s), NaN where it has a gap */
static void on_grid(const series_t *s, double t0, size_t n, double gap, double *out)
{
    if (s->n < 2) {
        for (size_t k = 0; k < n; ++k) out[k] = NAN;
        return;
    }
    (void)tow_sig_resample(s->t, s->v, s->n, t0, 1.0, gap, out, n);
}

static void conditions(const flight_t *fl, double t0, size_t n, double *cab, double *tas, double *rho,
                       unsigned char *ok, int *isa)
{
    const series_t *c = &fl->in[TOW_IN_CABLE], *v = &fl->in[TOW_IN_TAS];
    const series_t *p = &fl->in[TOW_IN_P_STATIC], *tk = &fl->in[TOW_IN_SAT];
    on_grid(c, t0, n, fmax(c->gap_s, 1.0), cab);
    on_grid(v, t0, n, fmax(v->gap_s, 1.0), tas);
    *isa = p->n < 2 || tk->n < 2;
    double *pg = malloc(n * sizeof(double)), *tg = malloc(n * sizeof(double));
    if (!pg || !tg) *isa = 1;
    if (!*isa) {
        on_grid(p, t0, n, fmax(p->gap_s, 1.0), pg);
        on_grid(tk, t0, n, fmax(tk->gap_s, 1.0), tg);
    }
    /* the density as towsim reckons it (tow_isa_rho: why not the core's R) */
    for (size_t k = 0; k < n; ++k) rho[k] = *isa ? 1.225 : tow_isa_rho(pg[k], tg[k]);
    free(pg), free(tg);
    /* every channel the log has must be there without a gap */
    memset(ok, 1, n);
    for (int ch = 0; ch < N_CH; ++ch) {
        const series_t *s = &fl->in[channels[ch]];
        if (s->n < 2) continue;
        const double gap = s->gap_s;
        for (size_t k = 0; k < n; ++k) {
            const double t = t0 + (double)k;
            if (t - 0.5 < s->t[0] || t + 0.5 > s->t[s->n - 1]) ok[k] = 0;
        }
        for (size_t j = 0; j + 1 < s->n; ++j) {
            if (s->t[j + 1] - s->t[j] <= gap) continue;
            const double a = ceil(s->t[j] - t0 - 0.5), b = s->t[j + 1] - t0 + 0.5;
            for (long k = a > 0 ? (long)a : 0; (double)k <= b && k < (long)n; ++k) ok[k] = 0;
        }
    }
}

// ---- segments: steady stretches and free decays ----

#define PULSE_RATE_MPS 0.2 /* |payout rate| from this: the winch is moving */
#define PULSE_MAX_S 30.0   /* a pulse moves the winch for at most this long */
#define DECAY_MAX_S 90.0   /* a decay: from the pulse's end for at most this long, or to the next movement */
#define DECAY_MIN_S 20.0   /* and at least this long */

/* the free decays: after each pulse of the payout rate, the stretch until
 * the winch moves again (at most DECAY_MAX_S) where the conditions stay in
 * their bands and every channel has data, if DECAY_MIN_S or longer */
static int find_decays(const flight_t *fl, const double *cab, const double *tas, const double *rho,
                       const unsigned char *ok, size_t n, double t0, const tow_segment_opt_t *so, seg_t *g, int cap)
{
    const series_t *r = &fl->in[TOW_IN_PAYOUT_RATE];
    int count = 0;
    tow_segment_opt_t o = *so;
    o.min_s = DECAY_MIN_S;
    for (size_t k = 0; k < r->n && count < cap;) {
        if (!(fabs(r->v[k]) >= PULSE_RATE_MPS)) {
            ++k;
            continue;
        }
        const double ts = r->t[k];
        while (k < r->n && fabs(r->v[k]) >= PULSE_RATE_MPS) ++k;
        if (k >= r->n) break;
        const double te = r->t[k]; /* the first sample at rest */
        size_t j = k;
        while (j < r->n && !(fabs(r->v[j]) >= PULSE_RATE_MPS) && r->t[j] < te + DECAY_MAX_S) ++j;
        const double t1 = j < r->n ? r->t[j] : r->t[r->n - 1];
        if (te - ts > PULSE_MAX_S) continue;
        /* the grid's seconds inside [te, t1] */
        const double a = ceil(te - t0), b = floor(t1 - t0);
        if (a < 0 || b >= (double)n || b - a < DECAY_MIN_S) continue;
        tow_segment_t sg;
        const size_t i0 = (size_t)a, len = (size_t)(b - a) + 1;
        if (tow_segments(cab + i0, tas + i0, rho + i0, ok + i0, len, t0 + a, 1.0, &o, &sg, 1) == 1 && sg.t0_s == t0 + a) {
            memset(&g[count], 0, sizeof g[count]);
            g[count].s = sg, g[count].s.t0_s = te, g[count].decay = 1;
            ++count;
        }
    }
    return count;
}

/* the log's steady segments and its free decays into g (each its
 * conditions, isa_rho, decay), by their start; how many */
static int segments_of(const flight_t *fl, const args_t *a, seg_t *g, int cap)
{
    double t0 = INFINITY, t1 = -INFINITY;
    for (int ch = 0; ch < N_CH; ++ch) {
        const series_t *s = &fl->in[channels[ch]];
        if (s->n >= 2) t0 = fmin(t0, s->t[0]), t1 = fmax(t1, s->t[s->n - 1]);
    }
    t0 = ceil(t0);
    const size_t n = t1 > t0 ? (size_t)floor(t1 - t0) + 1 : 0;
    double *cab = malloc(n * sizeof(double)), *tas = malloc(n * sizeof(double)), *rho = malloc(n * sizeof(double));
    unsigned char *ok = malloc(n ? n : 1);
    static tow_segment_t sg[MAX_SEG];
    int isa = 0, ng = 0;
    if (n > 0 && cab && tas && rho && ok) {
        conditions(fl, t0, n, cab, tas, rho, ok, &isa);
        ng = tow_segments(cab, tas, rho, ok, n, t0, 1.0, &a->seg, sg, cap);
        for (int i = 0; i < ng; ++i) memset(&g[i], 0, sizeof g[i]), g[i].s = sg[i];
        ng += find_decays(fl, cab, tas, rho, ok, n, t0, &a->seg, g + ng, cap - ng);
    }
    for (int i = 0; i < ng; ++i) g[i].isa_rho = isa;
    free(cab), free(tas), free(rho), free(ok);
    /* by their start (insertion: a few hundred at most) */
    for (int i = 1; i < ng; ++i)
        for (int j = i; j > 0 && g[j].s.t0_s < g[j - 1].s.t0_s; --j) {
            const seg_t tmp = g[j];
            g[j] = g[j - 1], g[j - 1] = tmp;
        }
    return ng;
}

// ---- one segment ----

/* the mode predicted under name, by model */
static const tow_md_pred_t *pred_of(const seg_t *g, int model, const char *name)
{
    for (int k = 0; k < g->n_pred[model]; ++k)
        if (!strcmp(g->pred[model][k].name, name)) return &g->pred[model][k];
    return NULL;
}

/* a measured mode takes the name of the nearest predicted one within this
 * frequency ratio, else it is "unmatched" */
#define NAME_RATIO 1.5
static void name_modes(seg_t *g)
{
    for (int i = 0; i < g->n_modes; ++i) {
        idmode_t *x = &g->mode[i];
        double best = log(NAME_RATIO);
        x->name = "unmatched";
        for (int md = 0; md < TOW_MD_COUNT; ++md)
            for (int k = 0; k < g->n_pred[md]; ++k) {
                if (tow_md_is_lateral(g->pred[md][k].name) != x->plane) continue;
                const double d = fabs(log(x->m.f_hz / g->pred[md][k].f_hz));
                if (d < best) best = d, x->name = g->pred[md][k].name;
            }
    }
    /* a name once: the closest in frequency keeps it */
    for (int i = 0; i < g->n_modes; ++i)
        for (int j = 0; j < g->n_modes; ++j) {
            if (i == j || strcmp(g->mode[i].name, g->mode[j].name) != 0 || !strcmp(g->mode[i].name, "unmatched"))
                continue;
            const tow_md_pred_t *p = pred_of(g, TOW_MD_PAPER, g->mode[i].name);
            const double fi = g->mode[i].m.f_hz, fj = g->mode[j].m.f_hz, fp = p ? p->f_hz : sqrt(fi * fj);
            if (fabs(log(fj / fp)) > fabs(log(fi / fp))) g->mode[j].name = "unmatched";
        }
    for (int i = 0; i < g->n_modes; ++i)
        for (int md = 0; md < TOW_MD_COUNT; ++md)
            g->mode[i].pred[md] = strcmp(g->mode[i].name, "unmatched") ? pred_of(g, md, g->mode[i].name) : NULL;
}

/* a decay's named mode that no model's prediction lets the record measure
 * (tow_era_within_span: every model has it decayed within 1 / TOW_ERA_SPAN
 * of the record): "not enough data", as tow_era_identify says of its own
 * estimate. A
 * lightly damped estimate of such a mode is the ambient motion that fills
 * the rest of the record, fitted as a decay (measured on the flights:
 * pitching 0.002-0.008 where every model and the truth say 0.096) */
static void gate_decay(seg_t *g)
{
    const double rec_s = g->s.t1_s - g->s.t0_s;
    for (int i = 0; i < g->n_modes; ++i) {
        idmode_t *x = &g->mode[i];
        int predicted = 0, within = 0;
        for (int md = 0; md < TOW_MD_COUNT; ++md)
            if (x->pred[md] && x->pred[md]->zeta > 0)
                predicted = 1, within |= tow_era_within_span(x->pred[md]->f_hz, x->pred[md]->zeta, rec_s);
        if (predicted && !within) x->m.status = TOW_SSI_SHORT;
    }
}

/* every model's modes at the segment's conditions; their frequency span by plane */
static void predict_all(const tow_config_t *cfg, int segments, seg_t *g, double f_lo[N_PLANE], double f_hi[N_PLANE])
{
    for (int p = 0; p < N_PLANE; ++p) f_lo[p] = INFINITY, f_hi[p] = 0;
    for (int md = 0; md < TOW_MD_COUNT; ++md) {
        /* a model that fails here, or does not apply, predicts nothing (*n 0) */
        (void)tow_md_predict(cfg, (tow_md_model_t)md, g->s.cable_m, g->s.tas_mps, g->s.rho_kgm3, segments,
                             g->pred[md], &g->n_pred[md]);
        for (int k = 0; k < g->n_pred[md]; ++k) {
            const int p = tow_md_is_lateral(g->pred[md][k].name);
            f_lo[p] = fmin(f_lo[p], g->pred[md][k].f_hz);
            f_hi[p] = fmax(f_hi[p], g->pred[md][k].f_hz);
        }
    }
}

/* the segment's record: each channel the log has resampled to 50 Hz,
 * detrended and scaled to unit RMS, into y (n x used, row-major); a frozen
 * channel dropped. Returns the channels kept, or -1 (a gap: g->status) */
static int build_record(const flight_t *fl, seg_t *g, size_t n, double *y, double *col)
{
    int c = 0;
    for (int ch = 0; ch < N_CH; ++ch) {
        if (!g->used[ch]) continue;
        const series_t *s = &fl->in[channels[ch]];
        if (tow_sig_resample(s->t, s->v, s->n, g->s.t0_s, IMU_DT_S, s->gap_s, col, n) != 0) {
            g->status = "a channel has a gap";
            return -1;
        }
        tow_sig_detrend(col, n, 1);
        double ss = 0;
        for (size_t k = 0; k < n; ++k) ss += col[k] * col[k];
        const double sd = sqrt(ss / (double)n);
        if (!(sd > 0)) { /* a frozen channel carries nothing */
            g->used[ch] = 0;
            continue;
        }
        for (size_t k = 0; k < n; ++k) y[k * (size_t)g->n_used + (size_t)c] = col[k] / sd;
        ++c;
    }
    if (c > 0 && c < g->n_used) /* a frozen channel dropped: pack the rest */
        for (size_t k = 0; k < n; ++k)
            for (int j = 0; j < c; ++j) y[k * (size_t)c + (size_t)j] = y[k * (size_t)g->n_used + (size_t)j];
    g->n_used = c;
    return c;
}

/* The slow band a segment's plane is identified in as well: the plane's
 * predicted frequencies (every model's) split at their widest gap when it is a
 * ratio of SPLIT_RATIO or more, and the modes below it identified again,
 * decimated for them and with lags for their own periods (a 0.06 Hz
 * pendulum beside a 1 Hz pitching mode gets too few lags from the whole
 * band's sampling). Not for a decay (a short record). *lo, *hi: the slow
 * band's predicted range, *split its window's top. 0 (no slow band) or 1. */
#define SPLIT_RATIO 2.5
/* the slow band's block rows span at least this share of its slowest
 * period (docs/measurements.md: 0.3 and 0.6 tried) */
#define BAND_LAGS 0.6
static int slow_band(const seg_t *g, int plane, double *lo, double *hi, double *split)
{
    double f[TOW_MD_COUNT * TOW_MD_MAX];
    size_t nf = 0;
    for (int md = 0; md < TOW_MD_COUNT; ++md)
        for (int k = 0; k < g->n_pred[md]; ++k)
            if (tow_md_is_lateral(g->pred[md][k].name) == plane) f[nf++] = g->pred[md][k].f_hz;
    if (g->decay || nf < 2) return 0;
    tow_sig_sort(f, nf);
    size_t at = 0;
    for (size_t k = 2; k < nf; ++k)
        if (f[k] / f[k - 1] > f[at + 1] / f[at]) at = k - 1;
    if (f[at + 1] / f[at] < SPLIT_RATIO) return 0;
    *lo = f[0], *hi = f[at], *split = sqrt(f[at] * f[at + 1]);
    return 1;
}

/* after the slow band's modes (from `from` on) were added to the plane's
 * (from `first` on): the whole band's modes below the split that a
 * slow-band mode within the naming tolerance (NAME_RATIO) replaces are
 * dropped; the slow band's lost modes too */
static void merge_slow(seg_t *g, int first, int from, double split)
{
    int w = first;
    for (int k = first; k < g->n_modes; ++k) {
        const tow_ssi_mode_t *x = &g->mode[k].m;
        int drop = k >= from && x->status == TOW_SSI_SHORT;
        for (int j = from; j < g->n_modes && k < from && x->f_hz < split && !drop; ++j)
            drop = g->mode[j].m.status != TOW_SSI_SHORT && fabs(log(g->mode[j].m.f_hz / x->f_hz)) < log(NAME_RATIO);
        if (!drop) g->mode[w++] = g->mode[k];
    }
    g->n_modes = w;
}

/* one band's identification of the record y (n x c at IMU_DT_S, decimated
 * here in place: the caller's copy) for the predicted modes in [f_lo,
 * f_hi], poles up to f_top; slow: the slow band (its lags, BAND_LAGS); its
 * modes and poles added to g's. 0, or -1 (nothing identified in it) */
static int identify_band(seg_t *g, const args_t *a, double *y, size_t n, int c, double f_lo, double f_hi,
                         double f_top, int slow)
{
    int factor = (int)floor(1.0 / (8 * f_hi) / IMU_DT_S); /* 8 samples a period of the fastest */
    if (factor < 1) factor = 1;
    const double dtd = IMU_DT_S * factor;
    const size_t nd = tow_sig_decimate(y, n, c, IMU_DT_S, factor);
    if (nd == 0) return -1;
    /* the block rows: the channels' rows together span the slowest period;
     * in the slow band the lags alone at least BAND_LAGS of it as well */
    int rows = (int)ceil((slow ? fmax(1.0 / c, BAND_LAGS) : 1.0 / c) / f_lo / dtd);
    if (rows < 8) rows = 8;
    if (rows * c > 400) rows = 400 / c;
    tow_ssi_opt_t o;
    tow_ssi_defaults(&o, 0.5 * f_lo, fmin(fmin(1.5 * f_hi, f_top), 0.45 / dtd), rows);
    o.order_max = 2 * (TOW_MD_MAX / 2 + 6);
    if (o.order_max > (rows - 1) * c) o.order_max = ((rows - 1) * c) & ~1;
    if (o.order_max > TOW_SSI_MAX_ORDER) o.order_max = TOW_SSI_MAX_ORDER;
    o.boot_n = a->boot;
    o.zeta_max = 0.8; /* full drag predicts bowing and pendulum damping of 0.3-0.6: their replicates must count */
    tow_ssi_result_t r;
    char why[160];
    const double *yy[1] = {y};
    if (g->decay && rows > (int)(nd / 3)) o.block_rows = rows = (int)(nd / 3); /* a short record */
    if (g->decay && o.order_max > (rows - 1) * c) o.order_max = ((rows - 1) * c) & ~1;
    const int idr = g->decay ? (rows >= 2 && o.order_max >= 2 ? tow_era_identify(yy, &nd, 1, c, dtd, &o, &r, why, sizeof why) : -1)
                             : tow_ssi_identify(y, nd, c, dtd, &o, &r, why, sizeof why);
    if (idr != 0) return -1;
    for (int k = 0; k < r.n_modes && g->n_modes < TOW_SSI_MAX_MODES; ++k) {
        g->mode[g->n_modes].m = r.mode[k];
        g->mode[g->n_modes++].forced = 0;
    }
    if (!g->poles) { /* kept for --stab-dir */
        g->poles = r.poles, g->n_poles = r.n_poles;
        return 0;
    }
    tow_ssi_pole_t *pp = realloc(g->poles, (size_t)(g->n_poles + r.n_poles) * sizeof *pp);
    if (pp) {
        memcpy(pp + g->n_poles, r.poles, (size_t)r.n_poles * sizeof *pp);
        g->poles = pp, g->n_poles += r.n_poles;
    }
    tow_ssi_free(&r);
    return 0;
}

/* A steady segment whose payout is a continuous periodic excitation (a
 * flight test's, towsim's multisine) of a period between these: the plane
 * of symmetry from its forced response (tow_frf.h) as well, its lines up
 * to FORCED_F_MAX. Continuous: the winch moving at a tenth of its fastest
 * or more for at least FORCED_BUSY of the time (a multisine 90 %; payout
 * pulses, periodic too when regular, a few per cent: their decays are
 * ERA's) */
#define FORCED_MIN_S 10.0
#define FORCED_MAX_S 300.0
#define FORCED_F_MAX 2.0
#define FORCED_BUSY 0.5

/* the payout's period over the segment (n samples at IMU_DT_S into u), 0: none */
static double payout_period(const flight_t *fl, const seg_t *g, size_t n, double *u)
{
    const series_t *s = &fl->in[TOW_IN_PAYOUT_RATE];
    if (g->decay || s->n < 2 || tow_sig_resample(s->t, s->v, s->n, g->s.t0_s, IMU_DT_S, s->gap_s, u, n) != 0) return 0;
    double top = 0;
    size_t busy = 0;
    for (size_t k = 0; k < n; ++k) top = fmax(top, fabs(u[k]));
    for (size_t k = 0; k < n; ++k) busy += fabs(u[k]) >= 0.1 * top;
    if (!(top > 0) || (double)busy < FORCED_BUSY * (double)n) return 0;
    return tow_frf_period(u, n, IMU_DT_S, FORCED_MIN_S, FORCED_MAX_S);
}

/* the forced response's modes of y (n x c) to u into g's (forced; where
 * there are none, why into g->forced_why); then y less its periodic part
 * (its mean over the whole periods after the first, at each phase), the
 * ambient motion SSI-cov reads as in any steady segment */
static void identify_forced(seg_t *g, const double *u, double *y, size_t n, int c)
{
    static tow_frf_t F;
    static tow_frf_fit_t fit;
    g->forced_lo_hz = g->forced_hi_hz = NAN;
    if (tow_frf_estimate(u, y, n, c, IMU_DT_S, g->period_s, FORCED_F_MAX, &F, g->forced_why,
                         sizeof g->forced_why) == 0) {
        g->forced_lo_hz = F.f_hz[0], g->forced_hi_hz = F.f_hz[F.n_lines - 1];
        if (tow_frf_fit(&F, &fit, g->forced_why, sizeof g->forced_why) == 0)
            for (int k = 0; k < fit.n_modes && g->n_modes < TOW_SSI_MAX_MODES; ++k) {
                g->mode[g->n_modes].m = fit.mode[k];
                g->mode[g->n_modes++].forced = 1;
            }
    }
    const size_t np = (size_t)llround(g->period_s / IMU_DT_S), periods = n / np - 1;
    for (int ch = 0; ch < c && periods > 0; ++ch)
        for (size_t j = 0; j < np; ++j) {
            double m = 0;
            for (size_t p = 1; p <= periods; ++p) m += y[(p * np + j) * (size_t)c + (size_t)ch];
            m /= (double)periods;
            for (size_t k = j; k < n; k += np) y[k * (size_t)c + (size_t)ch] -= m;
        }
}

/* after naming, in a forced segment: each mode of the plane of symmetry
 * inside the excited band read by the method that resolves it. The
 * forced response's lines are 1 / period apart and it resolves a mode as
 * wide as that (2 zeta f) or wider. SSI-cov's reading is dropped for a
 * mode of a name the forced response measured, and for one it could have
 * measured: as wide as the lines by its estimate, or, where the forced
 * response resolved a mode (its lines above the noise), by its interval's
 * upper bound. SSI-cov reads a heavily damped mode low, beside the light
 * wire's relaxation (docs/identification.md); where the forced response
 * resolved nothing its lines may hold noise alone, and SSI-cov's estimate
 * stands. A mode narrower falls between the lines and is SSI-cov's, as
 * are the modes outside the band, as in an ambient segment; except, where
 * the forced response resolved a mode, one whose half-power band (f +-
 * zeta f) holds a harmonic of the period: the periodic part taken out is
 * the mean over the periods, which takes 1 / periods of the noise at every
 * harmonic with it, and SSI-cov reads that comb as lightly damped poles
 * at the harmonics (as operational modal analysis drops poles at known
 * harmonics; docs/identification.md). */
static void prefer_forced(seg_t *g)
{
    if (!(g->period_s > 0) || !isfinite(g->forced_lo_hz)) return;
    int w = 0, resolved = 0;
    for (int k = 0; k < g->n_modes; ++k) resolved |= g->mode[k].forced;
    for (int k = 0; k < g->n_modes; ++k) {
        const idmode_t *x = &g->mode[k];
        int drop = 0;
        if (!x->forced && x->plane == 0) {
            const double zeta = resolved && isfinite(x->m.zeta_hi) ? x->m.zeta_hi : x->m.zeta;
            const int in_band = x->m.f_hz >= g->forced_lo_hz && x->m.f_hz <= g->forced_hi_hz;
            const double harmonic_hz = round(x->m.f_hz * g->period_s) / g->period_s;
            drop = in_band && (tow_frf_resolved(g->period_s, x->m.f_hz, zeta) ||
                               (resolved && fabs(x->m.f_hz - harmonic_hz) < x->m.zeta * x->m.f_hz));
            for (int j = 0; j < g->n_modes && !drop; ++j)
                drop = g->mode[j].forced && strcmp(x->name, "unmatched") != 0 && !strcmp(g->mode[j].name, x->name);
        }
        if (!drop) g->mode[w++] = g->mode[k];
    }
    g->n_modes = w;
}

/* one plane's identification (its channels, its predicted span [f_lo,
 * f_hi]) appended to g's modes, each tagged with the plane; g->used holds
 * the plane's channels kept. 1 when a mode was found, 0 when none, -1 out
 * of memory, -2 a channel has a gap */
static int identify_plane(const flight_t *fl, const args_t *a, seg_t *g, int plane, double f_lo, double f_hi)
{
    const size_t n = (size_t)floor((g->s.t1_s - g->s.t0_s) / IMU_DT_S);
    g->n_used = 0;
    for (int ch = 0; ch < N_CH; ++ch) g->used[ch] = channel_plane[ch] == plane && fl->in[channels[ch]].n >= 2;
    for (int ch = 0; ch < N_CH; ++ch) g->n_used += g->used[ch];
    if (g->n_used == 0 || !(f_hi > 0)) return 0;
    const size_t nc = n * (size_t)g->n_used;
    double lo = 0, hi = 0, split = 0;
    const int two = slow_band(g, plane, &lo, &hi, &split); /* each band decimates a copy of its own */
    double *y = malloc((two ? 2 : 1) * nc * sizeof(double)), *col = malloc(n * sizeof(double));
    const int c = y && col ? build_record(fl, g, n, y, col) : -1;
    int found = !y || !col ? -1 : c < 0 ? -2 : 0;
    if (c > 0) {
        const int first = g->n_modes;
        if (plane == 0 && (g->period_s = payout_period(fl, g, n, col)) > 0) identify_forced(g, col, y, n, c);
        const int n_forced = g->n_modes - first;
        if (two) memcpy(y + nc, y, n * (size_t)c * sizeof(double));
        found = identify_band(g, a, two ? y + nc : y, n, c, f_lo, f_hi, INFINITY, 0) == 0;
        if (two) {
            const int from = g->n_modes;
            if (identify_band(g, a, y, n, c, lo, hi, split, 1) == 0) {
                merge_slow(g, first + n_forced, from, split);
                found = 1;
            }
        }
        found |= n_forced > 0;
        for (int k = first; k < g->n_modes; ++k) g->mode[k].plane = plane;
    }
    free(y), free(col);
    return found;
}

static void identify(const flight_t *fl, const tow_config_t *cfg, const args_t *a, seg_t *g)
{
    double f_lo[N_PLANE], f_hi[N_PLANE];
    predict_all(cfg, a->segments, g, f_lo, f_hi);
    g->status = "ok";
    if (!(f_hi[0] > 0) && !(f_hi[1] > 0)) {
        g->status = "no mode predicted at these conditions";
        return;
    }
    int used[N_CH] = {0}, found = 0, gap = 0;
    g->n_modes = 0;
    /* a decay follows a payout pulse, which moves the body in the plane of symmetry alone */
    for (int plane = 0; plane < (g->decay ? 1 : N_PLANE); ++plane) {
        const int r = identify_plane(fl, a, g, plane, f_lo[plane], f_hi[plane]);
        if (r == -1) {
            g->status = "out of memory";
            return;
        }
        found |= r > 0, gap |= r == -2;
        for (int ch = 0; ch < N_CH; ++ch) used[ch] |= g->used[ch];
    }
    g->n_used = 0;
    for (int ch = 0; ch < N_CH; ++ch) g->n_used += g->used[ch] = used[ch];
    int any = 0;
    if (found) {
        name_modes(g);
        if (g->decay) gate_decay(g);
        prefer_forced(g);
        for (int k = 0; k < g->n_modes; ++k) any |= g->mode[k].m.status != TOW_SSI_SHORT;
    }
    g->status = any ? "ok" : gap ? "a channel has a gap" : "not enough data";
}

// ---- output ----

static const char *kind_word(const seg_t *g) { return g->decay ? "decay" : g->period_s > 0 ? "forced" : "ambient"; }

static const char *mode_status(const tow_ssi_mode_t *m)
{
    return m->status == TOW_SSI_SHORT ? "not enough data" : m->status == TOW_SSI_NARROW ? "narrower than the floor" : "ok";
}

static void csv_num(FILE *f, double v)
{
    if (isfinite(v))
        fprintf(f, ",%.6g", v);
    else
        fputc(',', f);
}

static void write_csv(FILE *f, const char *log, const seg_t *g, int ng)
{
    for (int i = 0; i < ng; ++i) {
        const seg_t *s = &g[i];
        for (int k = 0; k < (s->n_modes ? s->n_modes : 1); ++k) {
            const idmode_t *x = s->n_modes ? &s->mode[k] : NULL;
            fprintf(f, "%s,%d,%.3f,%.3f,%s", log, i + 1, s->s.t0_s, s->s.t1_s, kind_word(s));
            csv_num(f, s->s.cable_m), csv_num(f, s->s.tas_mps), csv_num(f, s->s.rho_kgm3);
            fprintf(f, ",%s,%s", s->status, x ? x->name : "");
            if (x) {
                const double v[8] = {x->m.f_hz, x->m.f_lo_hz, x->m.f_hi_hz, x->m.zeta, x->m.zeta_lo, x->m.zeta_hi,
                                     x->m.zeta_floor_cov, x->m.cycles};
                for (int j = 0; j < 8; ++j) csv_num(f, v[j]);
                fprintf(f, ",%s", mode_status(&x->m));
            } else {
                fputs(",,,,,,,,,", f);
            }
            for (int md = 0; md < TOW_MD_COUNT; ++md) {
                const tow_md_pred_t *p = x ? x->pred[md] : NULL;
                csv_num(f, p ? p->f_hz : NAN), csv_num(f, p ? p->zeta : NAN);
            }
            fputc('\n', f);
        }
    }
}

static void write_csv_header(FILE *f)
{
    fputs("log,segment,t0_s,t1_s,kind,cable_m,tas_mps,rho_kgm3,status,mode,f_hz,f_lo_hz,f_hi_hz,zeta,zeta_lo,"
          "zeta_hi,zeta_floor_cov,cycles,mode_status",
          f);
    for (int md = 0; md < TOW_MD_COUNT; ++md) fprintf(f, ",%s_f_hz,%s_zeta", tow_md_key[md], tow_md_key[md]);
    fputc('\n', f);
}

static void json_kv(FILE *f, const char *key, double v, const char *fmt, const char *sep)
{
    fprintf(f, "\"%s\": ", key);
    tow_json_num(f, fmt, v);
    fputs(sep, f);
}

static void write_json(FILE *f, const char *log, const char *cfg, const seg_t *g, int ng, const tow_vd_t *v)
{
    static const char *const chname[N_CH] = {"body_az_mps2", "body_q_radps", "body_ay_mps2", "body_r_radps", "tension_n"};
    fputs("{\"log\": ", f), tow_json_str(f, log), fputs(", \"config\": ", f), tow_json_str(f, cfg);
    fputs(", \"segments\": [", f);
    for (int i = 0; i < ng; ++i) {
        const seg_t *s = &g[i];
        fprintf(f, "%s\n  {", i ? "," : "");
        json_kv(f, "t0_s", s->s.t0_s, "%.3f", ", "), json_kv(f, "t1_s", s->s.t1_s, "%.3f", ", ");
        fprintf(f, "\"kind\": \"%s\", ", kind_word(s));
        json_kv(f, "cable_m", s->s.cable_m, "%.6g", ", "), json_kv(f, "tas_mps", s->s.tas_mps, "%.6g", ", ");
        json_kv(f, "rho_kgm3", s->s.rho_kgm3, "%.6g", ", ");
        fprintf(f, "\"isa_density\": %s, \"channels\": [", s->isa_rho ? "true" : "false");
        for (int ch = 0, first = 1; ch < N_CH; ++ch)
            if (s->used[ch]) fprintf(f, "%s\"%s\"", first ? "" : ", ", chname[ch]), first = 0;
        fputs("], \"status\": ", f), tow_json_str(f, s->status), fputs(", \"modes\": [", f);
        for (int k = 0; k < s->n_modes; ++k) {
            const idmode_t *x = &s->mode[k];
            fprintf(f, "%s\n    {\"name\": \"%s\", ", k ? "," : "", x->name);
            json_kv(f, "f_hz", x->m.f_hz, "%.6g", ", "), json_kv(f, "f_lo_hz", x->m.f_lo_hz, "%.6g", ", ");
            json_kv(f, "f_hi_hz", x->m.f_hi_hz, "%.6g", ", "), json_kv(f, "zeta", x->m.zeta, "%.6g", ", ");
            json_kv(f, "zeta_lo", x->m.zeta_lo, "%.6g", ", "), json_kv(f, "zeta_hi", x->m.zeta_hi, "%.6g", ", ");
            json_kv(f, "zeta_floor_cov", x->m.zeta_floor_cov, "%.6g", ", ");
            json_kv(f, "cycles", x->m.cycles, "%.6g", ", ");
            fprintf(f, "\"status\": \"%s\", \"predicted\": {", mode_status(&x->m));
            for (int md = 0; md < TOW_MD_COUNT; ++md) {
                fprintf(f, "%s\"%s\": ", md ? ", " : "", tow_md_key[md]);
                if (x->pred[md]) {
                    fputc('{', f);
                    json_kv(f, "f_hz", x->pred[md]->f_hz, "%.6g", ", ");
                    json_kv(f, "zeta", x->pred[md]->zeta, "%.6g", "}");
                } else {
                    fputs("null", f);
                }
            }
            fputs("}}", f);
        }
        fputs("]}", f);
    }
    fputs("],\n \"verdict\": {\"model\": ", f);
    tow_json_str(f, v->verdict);
    fputs(", \"drag_law\": ", f);
    if (v->best >= 0 && v->verdict == tow_md_key[v->best])
        tow_json_str(f, tow_md_drag_name(tow_md_drag[v->best]));
    else
        fputs("null", f);
    fputs(", \"chi2\": {", f);
    for (int md = 0; md < TOW_MD_COUNT; ++md) {
        fprintf(f, "%s\"%s\": ", md ? ", " : "", tow_md_key[md]);
        if (v->dof[md] > 0)
            fprintf(f, "{\"chi2\": %.6g, \"modes\": %d, \"limit99\": %.6g, \"compared_chi2\": %.6g}", v->chi2[md],
                    v->dof[md], v->limit99[md], v->chi2_compared[md]);
        else
            fputs("null", f);
    }
    fprintf(f, "}, \"compared_modes\": %d}}\n", v->compared);
}

// ---- plots ----

/* a measured mode for --plot */
typedef struct {
    const char *name;
    double cable_m, tas_mps, rho_kgm3, zeta, lo, hi;
} point_t;
static point_t *g_pts;
static int g_npts;

static const char *const plot_modes[] = {"pendulum", "bowing", "pitching", "lateral"};
#define N_PLOT_MODES 4 /* not the yawing mode: (61)'s alone, beside the pitching mode */

/* name's index in plot_modes, or N_PLOT_MODES: a mode the plot does not draw */
static int plot_mode_index(const char *name)
{
    int m = 0;
    while (m < N_PLOT_MODES && strcmp(name, plot_modes[m]) != 0) ++m;
    return m;
}
static const char *const model_colour[TOW_MD_COUNT] = {"#000000", "#808080", "#c00000", "#0050c0", "#e08000"};
static const char *const model_label[TOW_MD_COUNT] = {"paper (39), (61)", "lumped, quasi-static", "lumped, full drag",
                                                      "lumped, heavy wire", "lumped, heavy wire, full drag"};

/* a point for --plot, from a log's mode or a --plot-modes row; 0, or -1 out of memory */
static int plot_point_add(point_t pt)
{
    point_t *np = realloc(g_pts, (size_t)(g_npts + 1) * sizeof *np);
    if (!np) return -1;
    g_pts = np;
    g_pts[g_npts++] = pt;
    return 0;
}

/* csv_split: one CSV line split in place into at most cap fields (RFC
 * 4180: a quoted field may hold commas, a doubled quote is one); the
 * count, or -1 for an unterminated quote or more than cap fields */
static int csv_split(char *line, char **field, int cap)
{
    int n = 0;
    char *r = line, *w = line;
    for (;;) {
        if (n == cap) return -1;
        field[n++] = w;
        if (*r == '"') {
            for (++r;; ++r) {
                if (*r == '\0') return -1;
                if (*r == '"' && r[1] != '"') break;
                if (*r == '"') ++r;
                *w++ = *r;
            }
            ++r;
        }
        while (*r != ',' && *r != '\0') *w++ = *r++;
        const char end = *r;
        *w++ = '\0', ++r;
        if (end == '\0') return n;
    }
}

/* --plot-modes: the measured modes to plot from a CSV with towid's own
 * column names (its --csv, or tools/fleet_plot.sh's pooled table):
 * mode, cable_m, tas_mps, rho_kgm3, zeta, zeta_lo, zeta_hi, and
 * mode_status and kind if present. A row is a point as a log's mode is: a
 * mode --plot draws, with its interval, not "not enough data", not a
 * decay's; other rows are skipped. 0, or -1 said (a missing column, a
 * cell that is not a number) */
static int read_plot_modes(const char *path)
{
    static const char *const need[] = {"mode", "cable_m", "tas_mps", "rho_kgm3", "zeta", "zeta_lo", "zeta_hi",
                                       "mode_status", "kind"};
    enum { NEED = 9, MAXF = 64 };
    FILE *f = fopen(path, "r");
    if (!f) {
        fprintf(stderr, "%s: %s: %s\n", PROG, path, strerror(errno));
        return -1;
    }
    char line[4096], *fld[MAXF];
    int col[NEED], rc = 0, nf = 0;
    unsigned long lno = 1;
    if (!fgets(line, sizeof line, f) || (line[strcspn(line, "\r\n")] = '\0', nf = csv_split(line, fld, MAXF)) < 0) {
        fprintf(stderr, "%s: %s: no header line\n", PROG, path);
        fclose(f);
        return -1;
    }
    for (int k = 0; k < NEED; ++k) {
        col[k] = -1;
        for (int j = 0; j < nf; ++j)
            if (!strcmp(fld[j], need[k])) col[k] = j;
        if (k < NEED - 2 && col[k] < 0) {
            fprintf(stderr, "%s: %s: no column %s (towid --csv's names)\n", PROG, path, need[k]);
            rc = -1;
        }
    }
    while (rc == 0 && fgets(line, sizeof line, f)) {
        ++lno;
        line[strcspn(line, "\r\n")] = '\0';
        const int n = csv_split(line, fld, MAXF);
        if (n != nf) {
            fprintf(stderr, "%s: %s:%lu: %d fields, the header has %d\n", PROG, path, lno, n, nf);
            rc = -1;
            break;
        }
        const int m = plot_mode_index(fld[col[0]]);
        if (m == N_PLOT_MODES || (col[7] >= 0 && !strcmp(fld[col[7]], "not enough data")) ||
            (col[8] >= 0 && !strcmp(fld[col[8]], "decay")) || !*fld[col[5]])
            continue;
        double v[6];
        for (int k = 0; k < 6 && rc == 0; ++k) {
            char *end;
            v[k] = strtod(fld[col[k + 1]], &end);
            if (end == fld[col[k + 1]] || *end || !isfinite(v[k])) {
                fprintf(stderr, "%s: %s:%lu: %s: not a number: '%s'\n", PROG, path, lno, need[k + 1], fld[col[k + 1]]);
                rc = -1;
            }
        }
        if (rc != 0 || plot_point_add((point_t){plot_modes[m], v[0], v[1], v[2], v[3], v[4], v[5]}) != 0) {
            rc = -1;
            break;
        }
    }
    if (ferror(f)) fprintf(stderr, "%s: %s: %s\n", PROG, path, strerror(errno)), rc = -1;
    fclose(f);
    return rc;
}

/* the airspeed groups: the points' airspeeds within 5 % of a group's first */
static int tas_groups(double *grp, int cap)
{
    int n = 0;
    for (int i = 0; i < g_npts; ++i) {
        int k = 0;
        while (k < n && fabs(g_pts[i].tas_mps / grp[k] - 1) > 0.05) ++k;
        if (k == n && n < cap) grp[n++] = g_pts[i].tas_mps;
    }
    return n;
}

static int tas_group_of(const double *grp, int n, double tas)
{
    for (int k = 0; k < n; ++k)
        if (fabs(tas / grp[k] - 1) <= 0.05) return k;
    return -1;
}

/* the canvas of ng rows of panels: in pixels, the panels below the title
 * and one row of key (over no panel's points; plot_key), the room beside
 * and between them for the tics and labels; its height */
static double plot_canvas(FILE *f, const char *png, const char *body, int ng)
{
    const double w_px = 500.0 * N_PLOT_MODES, h_px = 420.0 * ng + 110;
    fprintf(f, "set terminal pngcairo size %.0f,%.0f font 'DejaVu Sans,11' background rgb 'white'\nset output ", w_px,
            h_px);
    tow_gp_str(f, png);
    fprintf(f, "\nset datafile missing '?'\nset multiplot layout %d,%d margins %.4f,%.4f,%.4f,%.4f spacing %.4f,%.4f title ",
            ng, N_PLOT_MODES, 80 / w_px, 1 - 20 / w_px, 60 / h_px, 1 - 110 / h_px, 110 / w_px, 100 / h_px);
    char title[160];
    snprintf(title, sizeof title, "%s%sdamping ratio against cable length: measured (90 %% intervals) and predicted",
             body, *body ? ": " : "");
    tow_gp_str(f, title);
    fputs(" noenhanced\nset grid\nset xlabel 'cable length (m)'\nset ylabel 'damping ratio'\nset yrange [0:*]\n"
          "unset key\n", f);
    return h_px;
}

/* the plot's key in one row across the canvas under its title, over no
 * panel: the models shown and the measured points, styled as in the panels */
static void plot_key(FILE *f, const int shown[TOW_MD_COUNT], double h_px)
{
    fprintf(f, "set lmargin at screen 0.02\nset rmargin at screen 0.98\nset tmargin at screen %.4f\n"
               "set bmargin at screen %.4f\nset key center center horizontal font ',10'\nunset border\nunset tics\n"
               "unset logscale x\nunset xlabel\nunset ylabel\nunset title\nunset grid\nset xrange [0:1]\n"
               "set yrange [0:1]\nplot -1 notitle", /* keyentry alone trips gnuplot 5.4's axis assertion */
            1 - 34 / h_px, 1 - 64 / h_px);
    for (int q = 1; q <= TOW_MD_COUNT; ++q) {
        const int md = q % TOW_MD_COUNT;
        if (shown[md])
            fprintf(f, ", keyentry w lines lw 2 %s lc rgb '%s' t '%s'", md == TOW_MD_PAPER ? "dt 2" : "",
                    model_colour[md], model_label[md]);
    }
    fputs(", keyentry w yerrorbars pt 7 ps 1.2 lc rgb '#00a000' t 'measured'\n", f);
}

/* --plot: rows the airspeed groups, columns the modes; each model's curve
 * at the group's airspeed and mean density over the segments' lengths,
 * the measured points with their 90 % intervals */
static int write_plot(const char *png, const tow_config_t *cfg, const char *body, int segments)
{
    double grp[4], lmin = INFINITY, lmax = 0;
    const int ng = tas_groups(grp, 4);
    for (int i = 0; i < g_npts; ++i) lmin = fmin(lmin, g_pts[i].cable_m), lmax = fmax(lmax, g_pts[i].cable_m);
    tow_gp_t gp;
    if (ng == 0) {
        fprintf(stderr, "%s: --plot: no measured mode to plot\n", PROG);
        return -1;
    }
    if (tow_gp_open(&gp, PROG) != 0) return -1;
    FILE *f = gp.f;
    const double h_px = plot_canvas(f, png, body, ng);
    int shown[TOW_MD_COUNT] = {0}; /* a model's curve in some panel */
    for (int k = 0; k < ng; ++k) {
        double rho = 0;
        int nr = 0;
        for (int i = 0; i < g_npts; ++i)
            if (tas_group_of(grp, ng, g_pts[i].tas_mps) == k) rho += g_pts[i].rho_kgm3, ++nr;
        rho /= nr;
        char name[32];
        snprintf(name, sizeof name, "curves%d.dat", k);
        FILE *c = tow_gp_data(&gp, name);
        if (!c) break;
        int drawn[TOW_MD_COUNT][N_PLOT_MODES] = {{0}}; /* a curve with a point: the lumped models have no lateral one */
        for (int j = 0; j <= 24; ++j) {
            const double L = 0.8 * lmin * pow(1.5 * lmax / (0.8 * lmin), j / 24.0);
            fprintf(c, "%.6g", L);
            for (int md = 0; md < TOW_MD_COUNT; ++md) {
                tow_md_pred_t p[TOW_MD_MAX];
                int np = 0;
                (void)tow_md_predict(cfg, (tow_md_model_t)md, L, grp[k], rho, segments, p, &np);
                for (int m = 0; m < N_PLOT_MODES; ++m) {
                    double z = NAN;
                    for (int q = 0; q < np; ++q)
                        if (!strcmp(p[q].name, plot_modes[m])) z = p[q].zeta;
                    isfinite(z) ? fprintf(c, " %.6g", z) : fputs(" ?", c);
                    drawn[md][m] |= isfinite(z);
                    shown[md] |= isfinite(z);
                }
            }
            fputc('\n', c);
        }
        fclose(c);
        for (int m = 0; m < N_PLOT_MODES; ++m) {
            snprintf(name, sizeof name, "pts%d_%d.dat", k, m);
            FILE *d = tow_gp_data(&gp, name);
            int any = 0;
            for (int i = 0; d && i < g_npts; ++i)
                if (tas_group_of(grp, ng, g_pts[i].tas_mps) == k && !strcmp(g_pts[i].name, plot_modes[m]))
                    fprintf(d, "%.6g %.6g %.6g %.6g\n", g_pts[i].cable_m, g_pts[i].zeta, g_pts[i].lo, g_pts[i].hi), any = 1;
            if (d) fclose(d);
            fprintf(f, "set title '%s, %.0f m/s'\nset logscale x\nplot ", plot_modes[m], grp[k]);
            for (int q = 1; q <= TOW_MD_COUNT; ++q) { /* the paper last, dashed over its lumped twin */
                const int md = q % TOW_MD_COUNT;
                if (!drawn[md][m]) continue;
                fprintf(f, "'%s/curves%d.dat' u 1:%d w lines lw 2 %s lc rgb '%s' notitle, ", gp.dir, k,
                        2 + md * N_PLOT_MODES + m, md == TOW_MD_PAPER ? "dt 2" : "", model_colour[md]);
            }
            if (any) /* gnuplot warns of an empty file: a panel without points has only the curves */
                fprintf(f, "'%s/pts%d_%d.dat' u 1:2:3:4 w yerrorbars pt 7 ps 1.2 lc rgb '#00a000' notitle\n", gp.dir,
                        k, m);
            else
                fputs("1/0 notitle\n", f);
        }
    }
    plot_key(f, shown, h_px);
    fputs("unset multiplot\n", f);
    if (tow_gp_run(&gp) != 0) return -1;
    fprintf(stderr, "%s: %s: %d measured modes, %d airspeed%s\n", PROG, png, g_npts, ng, ng > 1 ? "s" : "");
    return 0;
}

/* --stab-dir: the segment's stabilisation diagram; the identified modes as
 * vertical lines, the paper's predictions as dashed ones */
static int write_stab(const char *dir, const char *log, int idx, const seg_t *g)
{
    const char *base = strrchr(log, '/') ? strrchr(log, '/') + 1 : log;
    char png[512];
    snprintf(png, sizeof png, "%s/%s-seg%d.png", dir, base, idx);
    tow_gp_t gp;
    if (tow_gp_open(&gp, PROG) != 0) return -1;
    FILE *d = tow_gp_data(&gp, "poles.dat"), *f = gp.f;
    if (!d) return -1;
    for (int st = 0; st < 2; ++st) { /* index 0 the unstable poles, 1 the stable */
        int any = 0;
        for (int k = 0; k < g->n_poles; ++k)
            if (g->poles[k].stable == st) fprintf(d, "%.6g %d %.4g\n", g->poles[k].f_hz, g->poles[k].order, g->poles[k].zeta), any = 1;
        if (!any) fputs("? ? ?\n", d);
        fputs("\n\n", d);
    }
    fclose(d);
    fputs("set terminal pngcairo size 1000,640 font 'DejaVu Sans,11' background rgb 'white'\nset output ", f);
    tow_gp_str(f, png);
    fprintf(f, "\nset datafile missing '?'\nset logscale x\nset grid\nset xlabel 'frequency (Hz)'\n"
               "set ylabel 'model order'\nset key outside bottom center horizontal\nset title ");
    char title[400];
    snprintf(title, sizeof title, "%s segment %d: %.0f-%.0f s, %.0f m, %.1f m/s", base, idx, g->s.t0_s, g->s.t1_s,
             g->s.cable_m, g->s.tas_mps);
    tow_gp_str(f, title);
    fputs(" noenhanced\n", f); /* a log's name is text: its '_' no subscript */
    /* the lateral plane's in blue, labelled lower: its lateral mode lies beside the pendulum */
    static const char *const colour[N_PLANE] = {"#00a000", "#0050c0"};
    static const double label_y[N_PLANE] = {0.97, 0.92};
    for (int k = 0; k < g->n_modes; ++k) {
        const int pl = g->mode[k].plane;
        fprintf(f, "set arrow from %.6g, graph 0 to %.6g, graph 1 nohead lw 2 lc rgb '%s'\n"
                   "set label %d '%s' at %.6g, graph %.2f left offset 0.3,0 font ',9' tc rgb '%s'\n",
                g->mode[k].m.f_hz, g->mode[k].m.f_hz, colour[pl], k + 1, g->mode[k].name, g->mode[k].m.f_hz,
                label_y[pl], colour[pl]);
    }
    for (int k = 0; k < g->n_pred[TOW_MD_PAPER]; ++k)
        fprintf(f, "set arrow from %.6g, graph 0 to %.6g, graph 1 nohead dt 2 lc rgb '#000000'\n",
                g->pred[TOW_MD_PAPER][k].f_hz, g->pred[TOW_MD_PAPER][k].f_hz);
    fprintf(f, "plot '%s/poles.dat' index 0 u 1:2 w points pt 6 ps 0.8 lc rgb '#a0a0a0' t 'pole', "
               "'%s/poles.dat' index 1 u 1:2 w points pt 7 ps 0.9 lc rgb '#000000' t 'stable pole', "
               "1/0 w lines lw 2 lc rgb '%s' t 'identified', 1/0 w lines lw 2 lc rgb '%s' t 'identified, lateral', "
               "1/0 w lines dt 2 lc rgb '#000000' t 'paper (39), (61)'\n",
            gp.dir, gp.dir, colour[0], colour[1]);
    return tow_gp_run(&gp);
}

// ---- the program ----

static void usage(FILE *f)
{
    fprintf(f,
            "Usage: towid --config FILE [options] LOG...\n"
            "  or:  towid --config FILE --plot FILE.png --plot-modes CSV\n"
            "the body's modes measured from flight logs (any format towreplay reads), set beside each model's\n"
            "prediction, and the model the measured damping favours (docs/identification.md)\n"
            "  -c, --config FILE     the body and wire (towadvisor.ini(5)); required\n"
            "      --csv FILE        one row per segment and mode (default: stdout)\n"
            "      --json FILE       the segments, modes, predictions and verdict as JSON\n"
            "      --plot FILE.png   damping against cable length by mode and airspeed: measured (90 %% intervals)\n"
            "                        and each model's curve (one log: its segments; several: all of them)\n"
            "      --plot-modes CSV  measured modes for --plot from a CSV of towid --csv's columns (no LOG\n"
            "                        needed), e.g. a fleet's pooled table (tools/fleet_plot.sh)\n"
            "      --stab-dir DIR    one stabilisation diagram per segment, DIR/LOGNAME-segN.png (DIR made if missing)\n"
            "      --format NAME     the log format (default: detected from the content)\n"
            "      --min-segment S   shortest steady segment, s (default 120)\n"
            "      --band-cable F    a segment's cable length within max - min <= F x mean (default 0.02)\n"
            "      --band-tas F      the same for the airspeed (default 0.03)\n"
            "      --band-rho F      the same for the density (default 0.02)\n"
            "      --segments N      the lumped model's wire segments (default 40)\n"
            "      --bootstrap N     bootstrap replicates for the intervals (default 100; 0: none)\n"
            "  -h, --help            this help\n"
            "  -V, --version         the version\n"
            "exit: 0 done (\"not enough data\" included), 1 a log unreadable or an output unwritable, 2 usage,\n"
            "3 configuration\n");
}

static int parse_args(int argc, char **argv, args_t *a, int *done)
{
    enum { O_CSV = 256, O_JSON, O_FORMAT, O_MINSEG, O_BC, O_BT, O_BR, O_SEGS, O_BOOT, O_PLOT, O_STAB, O_PMODES };
    static const struct option opts[] = {
        {"config", required_argument, NULL, 'c'},  {"csv", required_argument, NULL, O_CSV},
        {"json", required_argument, NULL, O_JSON}, {"format", required_argument, NULL, O_FORMAT},
        {"min-segment", required_argument, NULL, O_MINSEG}, {"band-cable", required_argument, NULL, O_BC},
        {"band-tas", required_argument, NULL, O_BT}, {"band-rho", required_argument, NULL, O_BR},
        {"segments", required_argument, NULL, O_SEGS}, {"bootstrap", required_argument, NULL, O_BOOT},
        {"plot", required_argument, NULL, O_PLOT}, {"stab-dir", required_argument, NULL, O_STAB},
        {"plot-modes", required_argument, NULL, O_PMODES},
        {"help", no_argument, NULL, 'h'}, {"version", no_argument, NULL, 'V'}, {NULL, 0, NULL, 0}};
    memset(a, 0, sizeof *a);
    a->seg = (tow_segment_opt_t){0.02, 0.03, 0.02, 120.0};
    a->segments = 40, a->boot = 100;
    *done = 0;
    int c;
    double v;
    while ((c = getopt_long(argc, argv, "c:hV", opts, NULL)) != -1) {
        bool ok = true;
        switch (c) {
        case 'c': a->cfg_path = optarg; break;
        case O_CSV: a->csv = optarg; break;
        case O_JSON: a->json = optarg; break;
        case O_FORMAT: a->format = optarg; break;
        case O_PLOT: a->plot = optarg; break;
        case O_STAB: a->stab_dir = optarg; break;
        case O_PMODES: a->plot_modes = optarg; break;
        case O_MINSEG: ok = tow_cli_number(PROG, "--min-segment", optarg, 10, 1e6, &a->seg.min_s); break;
        case O_BC: ok = tow_cli_number(PROG, "--band-cable", optarg, 1e-4, 1, &a->seg.band_cable); break;
        case O_BT: ok = tow_cli_number(PROG, "--band-tas", optarg, 1e-4, 1, &a->seg.band_tas); break;
        case O_BR: ok = tow_cli_number(PROG, "--band-rho", optarg, 1e-4, 1, &a->seg.band_rho); break;
        case O_SEGS:
            ok = tow_cli_number(PROG, "--segments", optarg, 8, 200, &v) && v == floor(v);
            a->segments = (int)v;
            break;
        case O_BOOT:
            ok = tow_cli_number(PROG, "--bootstrap", optarg, 0, 10000, &v) && v == floor(v);
            a->boot = (int)v;
            break;
        case 'h': usage(stdout); *done = 1; return TOW_EXIT_OK;
        case 'V': tow_cli_version(PROG); *done = 1; return TOW_EXIT_OK;
        default: ok = false; break;
        }
        if (!ok) {
            usage(stderr);
            return TOW_EXIT_USAGE;
        }
    }
    if (!a->cfg_path || (optind >= argc && !a->plot_modes) || (a->plot_modes && !a->plot)) {
        fprintf(stderr, "%s: %s\n", PROG,
                !a->cfg_path ? "--config FILE is required" : a->plot_modes ? "--plot-modes needs --plot" : "no LOG given");
        usage(stderr);
        return TOW_EXIT_USAGE;
    }
    return TOW_EXIT_OK;
}

/* a segment where the paper's (39) names no bowing mode (a root real, the
 * others nearer the pendulum's and pitching's frequencies): said, as no
 * mode of it can be the bowing mode, whose damping the advice rests on */
static void say_no_bowing(const char *log, const seg_t *g, int idx)
{
    const int np = g->n_pred[TOW_MD_PAPER];
    for (int k = 0; k < np; ++k)
        if (!strcmp(g->pred[TOW_MD_PAPER][k].name, "bowing")) return;
    fprintf(stderr, "%s: %s: segment %d (%.0f m, %.0f m/s): the paper's sextic (39) names no bowing mode there (", PROG,
            log, idx, g->s.cable_m, g->s.tas_mps);
    for (int k = 0; k < np; ++k) fprintf(stderr, "%s%s", k ? ", " : "", g->pred[TOW_MD_PAPER][k].name);
    fprintf(stderr, "%s): no bowing damping measured in it\n", np ? "" : "no oscillatory root");
}

/* one log: read, segment, identify; its segments appended to the verdict's observations */
static int one_log(const char *log, const args_t *a, const tow_config_t *cfg, FILE *csv, FILE *json,
                   tow_vd_obs_t **obs, int *nobs)
{
    static flight_t fl;
    static seg_t g[MAX_SEG];
    char why[256];
    for (int i = 0; i < TOW_IN_COUNT; ++i) free(fl.in[i].t), free(fl.in[i].v);
    memset(&fl, 0, sizeof fl);
    for (int i = 0; i < MAX_SEG; ++i) free(g[i].poles), g[i].poles = NULL;
    if (read_log(log, a->format, cfg, &fl, why, sizeof why) != 0) {
        fprintf(stderr, "%s: %s: %s\n", PROG, log, why);
        return TOW_EXIT_RUNTIME;
    }
    int have = 0;
    for (int ch = 0; ch < N_CH; ++ch) have |= fl.in[channels[ch]].n >= 2;
    int ng = 0;
    if (!have) {
        fprintf(stderr, "%s: %s: no body IMU channel (1803-1806) and no tension: not enough data\n", PROG, log);
    } else if (fl.in[TOW_IN_CABLE].n < 2 || fl.in[TOW_IN_TAS].n < 2) {
        fprintf(stderr, "%s: %s: no cable length or airspeed: no condition to segment by: not enough data\n", PROG,
                log);
    } else {
        ng = segments_of(&fl, a, g, MAX_SEG);
        for (int i = 0; i < ng; ++i) {
            identify(&fl, cfg, a, &g[i]);
            say_no_bowing(log, &g[i], i + 1);
            if (g[i].forced_why[0])
                fprintf(stderr, "%s: %s: segment %d: its payout is periodic (%.1f s), but no forced response: %s\n",
                        PROG, log, i + 1, g[i].period_s, g[i].forced_why);
        }
        if (ng == 0)
            fprintf(stderr, "%s: %s: no steady segment of %.0f s or more: not enough data\n", PROG, log, a->seg.min_s);
    }
    write_csv(csv, log, g, ng);
    const int first = *nobs;
    for (int i = 0; i < ng; ++i)
        for (int k = 0; k < g[i].n_modes; ++k) {
            const idmode_t *x = &g[i].mode[k];
            /* the ambient segments' measured modes: a decay's interval is the fit's spread, and in
             * turbulence ERA fits the ambient motion as a decay (docs/identification.md) */
            if (g[i].decay || x->m.status == TOW_SSI_SHORT || !isfinite(x->m.zeta_lo) || !strcmp(x->name, "unmatched"))
                continue;
            if (a->plot && plot_mode_index(x->name) < N_PLOT_MODES && plot_point_add((point_t){x->name, g[i].s.cable_m, g[i].s.tas_mps, g[i].s.rho_kgm3, x->m.zeta,
                                                    x->m.zeta_lo, x->m.zeta_hi}) != 0)
                return TOW_EXIT_RUNTIME;
            tow_vd_obs_t *no = realloc(*obs, (size_t)(*nobs + 1) * sizeof **obs);
            if (!no) return TOW_EXIT_RUNTIME;
            *obs = no;
            tow_vd_obs_t *o = &(*obs)[(*nobs)++];
            o->zeta = x->m.zeta, o->zeta_lo = x->m.zeta_lo, o->zeta_hi = x->m.zeta_hi;
            for (int md = 0; md < TOW_VD_MODELS; ++md) o->pred[md] = x->pred[md] ? x->pred[md]->zeta : NAN;
        }
    if (json) {
        /* the verdict of this log alone */
        tow_vd_t v;
        tow_vd_decide(*obs ? *obs + first : NULL, *nobs - first, tow_md_key, tow_md_drag, &v);
        write_json(json, log, a->cfg_path, g, ng, &v);
    }
    int stab_rc = TOW_EXIT_OK;
    for (int i = 0; a->stab_dir && i < ng; ++i)
        if (g[i].n_poles > 0 && write_stab(a->stab_dir, log, i + 1, &g[i]) != 0) stab_rc = TOW_EXIT_RUNTIME;
    unsigned long long refused = 0;
    for (int i = 0; i < TOW_IN_COUNT; ++i) refused += fl.refused[i];
    fprintf(stderr, "%s: %s: %llu records (%llu malformed, %llu values refused: NaN, out of range, a bad type or "
            "service code), %d steady segments\n", PROG, log, fl.records, fl.bad, refused, ng);
    return stab_rc;
}

/* every log: the CSV (stdout or --csv), the JSON, the verdict over all of them on stderr */
static int all_logs(char **logs, int n, const args_t *a, const tow_config_t *cfg)
{
    int rc = TOW_EXIT_OK;
    FILE *csv = a->csv ? fopen(a->csv, "w") : stdout, *json = a->json ? fopen(a->json, "w") : NULL;
    if (!csv || (a->json && !json)) {
        fprintf(stderr, "%s: %s: %s\n", PROG, !csv ? a->csv : a->json, strerror(errno));
        if (csv && a->csv) fclose(csv);
        return TOW_EXIT_RUNTIME;
    }
    write_csv_header(csv);
    tow_vd_obs_t *obs = NULL;
    int nobs = 0;
    if (json && n > 1) fputs("[\n", json);
    for (int i = 0; i < n; ++i) {
        const int r1 = one_log(logs[i], a, cfg, csv, json, &obs, &nobs);
        if (r1 != TOW_EXIT_OK) rc = r1;
        if (json && n > 1 && i + 1 < n) fputs(",\n", json);
    }
    if (json && n > 1) fputs("]\n", json);
    tow_vd_t v;
    tow_vd_decide(obs, nobs, tow_md_key, tow_md_drag, &v);
    fprintf(stderr, "%s: verdict over %d measured modes (%d weighed: every model predicts them): %s", PROG, nobs,
            v.compared, v.verdict);
    for (int md = 0; md < TOW_MD_COUNT; ++md) {
        if (v.dof[md] == 0) continue;
        fprintf(stderr, "; %s chi2 %.3g (", tow_md_key[md], v.chi2_compared[md]);
        if (v.dof[md] != v.compared) fprintf(stderr, "on its %d: %.3g, ", v.dof[md], v.chi2[md]);
        fprintf(stderr, "99 %%: %.3g)", v.limit99[md]);
    }
    fputc('\n', stderr);
    free(obs);
    const int csv_err = a->csv ? fclose(csv) : fflush(stdout), json_err = json ? fclose(json) : 0;
    if (csv_err != 0 || json_err != 0) {
        fprintf(stderr, "%s: writing output: %s\n", PROG, strerror(errno));
        rc = TOW_EXIT_RUNTIME;
    }
    return rc;
}

int main(int argc, char **argv)
{
    args_t a;
    int done;
    int rc = parse_args(argc, argv, &a, &done);
    if (rc != TOW_EXIT_OK || done) return rc;
    tow_config_t cfg;
    char err[512];
    tow_ini_text_t text;
    if (tow_ini_load_text(a.cfg_path, &cfg, &text, err, sizeof err) != 0) {
        fprintf(stderr, "%s: %s\n", PROG, err);
        return TOW_EXIT_CONFIG;
    }
    const tow_cfg_err_t ce = tow_config_validate(&cfg);
    if (ce != TOW_CFG_OK) {
        fprintf(stderr, "%s: %s: %s\n", PROG, a.cfg_path, tow_config_error_text(ce));
        return TOW_EXIT_CONFIG;
    }
    struct stat st;
    if (a.stab_dir && ((mkdir(a.stab_dir, 0777) != 0 && errno != EEXIST) || stat(a.stab_dir, &st) != 0 ||
                       !S_ISDIR(st.st_mode))) { /* made if missing, as its files are */
        fprintf(stderr, "%s: --stab-dir %s: %s\n", PROG, a.stab_dir, errno != EEXIST ? strerror(errno) : "not a directory");
        return TOW_EXIT_RUNTIME;
    }
    if (optind < argc) rc = all_logs(argv + optind, argc - optind, &a, &cfg);
    if ((a.plot_modes && read_plot_modes(a.plot_modes) != 0) ||
        (a.plot && write_plot(a.plot, &cfg, text.body_name, a.segments) != 0))
        rc = TOW_EXIT_RUNTIME;
    free(g_pts);
    return rc;
}
