/* towreplay - replay a flight log through the firmware core (docs/programs.md).
 *
 *   towreplay --config FILE [-o OUT.csv] [--plot FILE.png] [--candump-out F]
 *             [--summary-json F] [--format NAME] [--strict] LOG
 *
 * LOG is read by the log format its first bytes show (tow_logrd.h; --format
 * overrides): a candump log (as `candump -l` writes and canplayer reads),
 * Vector ASC or BLF, PEAK TRC 1.1 or 2.1, python-can's SQLite, or a CSV
 * with a header (t_s and the inputs' columns, docs/programs.md); any of the streams
 * compressed with gzip or xz. Frames go
 * through tow_app, the code the daemon runs, which evaluates at the
 * configured rate in the log's own time (and on a change of command);
 * frames with one time stamp are taken together, then the tick. A CSV row
 * is one evaluation, after the row's values are set. The log is read,
 * parsed and its frames decoded on a second thread (tow_feed.h), in
 * order; this thread applies them (tow_app_rx_decoded).
 * Output: the advisory CSV (docs/interface.md) on stdout (or -o), a summary on stderr. t_s is
 * seconds since the log's first record. --candump-out writes the advisory
 * sets as the daemon would have sent them (frames 200-209, candump -l format).
 * --summary-json writes the summary as one JSON object (write_json).
 * Exit (tow_cli.h): 0; 1 a malformed record under --strict, an unreadable
 * log or an I/O error; 2 usage; 3 configuration error.
 */
#define _GNU_SOURCE
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "tow_advcsv.h"
#include "tow_app.h"
#include "tow_candump.h"
#include "tow_cli.h"
#include "tow_digest.h"
#include "tow_feed.h"
#include "tow_ini.h"
#include "tow_json.h"
#include "tow_logrd.h"

#define MAX_SHOWN 10 /* malformed lines printed; the rest only counted */

typedef struct {
    FILE *out, *plot;        /* CSV out; plot data (t, cable, s_min, s_max, command) */
    FILE *frames;            /* --candump-out: the advisory sets as frames */
    uint64_t t0_us;          /* log time of t = 0, for those frames */
    uint8_t code;            /* their message code (CSV logs; candump logs use tow_app's) */
    double t_prev;           /* time of the previous row */
    tow_cmd_t cmd_prev;
    bool have_prev;
    uint64_t rows;
    double time_in[TOW_CMD_COUNT];
    float worst_margin;
    double worst_t;
    double first_outside_t, time_outside;
    double ymax;
    double dt; /* evaluation period, the width of the command ribbon's boxes */
} sink_t;

static void emit(sink_t *s, double t, const tow_advisory_t *a, const tow_can_frame_t *set)
{
    tow_advcsv_write_row(s->out, t, a);
    if (s->frames) {
        tow_can_frame_t own[TOW_OUT_FRAMES];
        if (set == NULL) { /* CSV log: encode here, one message code per evaluation */
            tow_encode_advisory(a, 0x50u, s->code++, own);
            set = own;
        }
        uint64_t us = s->t0_us + (uint64_t)llround(t * 1e6);
        for (int i = 0; i < TOW_OUT_FRAMES; ++i) tow_candump_write(s->frames, us, "can0", &set[i]);
    }
    if (s->plot) {
        fprintf(s->plot, "%.3f %.7g %.7g %.7g %d\n", t, (double)a->cable_m,
                isfinite(a->s_min_m) ? (double)a->s_min_m : NAN,
                isfinite(a->s_max_m) ? (double)a->s_max_m : NAN, (int)a->command);
    }
    if (s->have_prev) {
        double dt = t - s->t_prev;
        s->time_in[s->cmd_prev] += dt;
    }
    bool valid = a->command != TOW_CMD_INVALID;
    bool outside = valid && (a->cable_m < a->s_min_m || a->cable_m > a->s_max_m || !(a->s_min_m <= a->s_max_m));
    if (outside && s->have_prev) s->time_outside += t - s->t_prev;
    if (outside && isnan(s->first_outside_t)) s->first_outside_t = t;
    if (valid && isfinite(a->margin) && a->margin < s->worst_margin) {
        s->worst_margin = a->margin;
        s->worst_t = t;
    }
    if (isfinite(a->cable_m) && a->cable_m > s->ymax) s->ymax = a->cable_m;
    if (isfinite(a->s_min_m) && a->s_min_m > s->ymax) s->ymax = a->s_min_m;
    s->t_prev = t;
    s->cmd_prev = a->command;
    s->have_prev = true;
    s->rows++;
}

static void progress(long done, long total, int *shown)
{
    int pct = total > 0 ? (int)(100.0 * done / total) : 100;
    if (pct == *shown) return;
    *shown = pct;
    int bar = pct / 2;
    fprintf(stderr, "\r[%-50.*s] %3d%%", bar, "##################################################", pct);
    if (pct >= 100) fputc('\n', stderr);
}

static int make_plot(const char *png, const char *data, const sink_t *s, const char *title)
{
    char script[] = "/tmp/towreplay-plot-XXXXXX";
    int fd = mkstemp(script);
    if (fd < 0) return -1;
    FILE *g = fdopen(fd, "w");
    double y = s->ymax > 0 ? s->ymax * 1.25 : 100.0;
    /* the command as a ribbon above the lengths (full-height shading under the
     * band made both unreadable); the band filled between s_min and s_max */
    double lo = y * 1.03, hi = y * 1.10;
    fprintf(g,
            "set terminal pngcairo size 1400,720 font 'DejaVu Sans,11'\n"
            "set output '%s'\n"
            "set title \"towadvisor replay: %s\" noenhanced\n"
            "set xlabel 'time since start of log (s)'\n"
            "set ylabel 'cable length (m)'\n"
            "set yrange [0:%g]\n"
            "set ytics 0,%g,%g\n"
            "set grid\n"
            "set key outside right top\n"
            "set datafile missing 'nan'\n"
            "set label 1 'command' at graph 0.005, first %g left font ',10'\n"
            "dt = %g\n"
            "rib(k) = ($5==k) ? %g : NaN\n"
            "plot '%s' u 1:3:4 w filledcurves fs transparent solid 0.35 noborder lc rgb '#a6d96a' t 'advised band s\\_min .. s\\_max', \\\n"
            "  '' u 1:3 w lines lw 2 lc rgb '#d62728' t 's\\_min: shortest safe payout (m)', \\\n"
            "  '' u 1:4 w lines lw 2 lc rgb '#1f4e9a' t 's\\_max: longest allowed payout (m)', \\\n"
            "  '' u 1:2 w lines lw 2.5 lc rgb 'black' t 'cable paid out (m)', \\\n"
            "  '' u 1:(rib(1)):1:($1+dt):(%g):(%g) w boxxyerror fs solid 1.0 noborder lc rgb '#ff9900' t 'PAY\\_OUT', \\\n"
            "  '' u 1:(rib(2)):1:($1+dt):(%g):(%g) w boxxyerror fs solid 1.0 noborder lc rgb '#2ca02c' t 'HOLD', \\\n"
            "  '' u 1:(rib(3)):1:($1+dt):(%g):(%g) w boxxyerror fs solid 1.0 noborder lc rgb '#1f77b4' t 'REEL\\_IN', \\\n"
            "  '' u 1:(rib(4)):1:($1+dt):(%g):(%g) w boxxyerror fs solid 1.0 noborder lc rgb '#d62728' t 'NO\\_SAFE\\_RANGE', \\\n"
            "  '' u 1:(rib(0)):1:($1+dt):(%g):(%g) w boxxyerror fs solid 1.0 noborder lc rgb '#7f7f7f' t 'INVALID'\n",
            png, title, hi * 1.02, y > 400 ? 100.0 : 50.0, y, hi + (hi - lo) * 0.6, s->dt, 0.5 * (lo + hi),
            data, lo, hi, lo, hi, lo, hi, lo, hi, lo, hi);
    fclose(g);
    char cmd[512];
    snprintf(cmd, sizeof cmd, "gnuplot '%s'", script);
    int rc = system(cmd);
    unlink(script);
    return rc == 0 ? 0 : -1;
}

typedef struct {
    const char *cfg, *out, *plot, *log, *frames, *format, *json;
    bool strict;
} args_t;

static void usage(FILE *f)
{
    fprintf(f,
            "Usage: towreplay --config FILE [options] LOG\n"
            "Replays a flight log (LOG, or - for stdin) through the advisor; the advisory CSV on stdout.\n"
            "  -c, --config FILE       configuration (INI, README: Configuration); required\n"
            "  -o, --output FILE       advisory CSV to FILE (default: stdout)\n"
            "  -p, --plot FILE.png     plot of cable length against the advised band (default: none)\n"
            "      --candump-out FILE  the advisory sets as candump frames (default: none)\n"
            "      --summary-json FILE  the summary as JSON, for fleet analysis (default: none)\n"
            "  -f, --format NAME       log format, one of: %s (default: detected from the content)\n"
            "      --strict            stop at the first malformed record, exit 1 (default: skip and count)\n"
            "  -h, --help              this text\n"
            "  -V, --version           the version and the wire table's CRC\n",
            tow_logrd_names());
}

/* the command line into *a; TOW_EXIT_OK to go on, else the exit code */
static int parse_args(int argc, char **argv, args_t *a, bool *done)
{
    enum { OPT_CANDUMP_OUT = 256, OPT_STRICT, OPT_JSON };
    static const struct option opts[] = {
        {"config", required_argument, 0, 'c'}, {"output", required_argument, 0, 'o'},
        {"plot", required_argument, 0, 'p'},   {"candump-out", required_argument, 0, OPT_CANDUMP_OUT},
        {"format", required_argument, 0, 'f'}, {"strict", no_argument, 0, OPT_STRICT},
        {"summary-json", required_argument, 0, OPT_JSON},
        {"help", no_argument, 0, 'h'},         {"version", no_argument, 0, 'V'},
        {0, 0, 0, 0}};
    int c;
    memset(a, 0, sizeof *a);
    *done = false;
    opterr = 0;
    while ((c = getopt_long(argc, argv, ":c:o:p:f:hV", opts, NULL)) != -1) {
        switch (c) {
        case 'c': a->cfg = optarg; break;
        case 'o': a->out = optarg; break;
        case 'p': a->plot = optarg; break;
        case 'f': a->format = optarg; break;
        case OPT_CANDUMP_OUT: a->frames = optarg; break;
        case OPT_STRICT: a->strict = true; break;
        case OPT_JSON: a->json = optarg; break;
        case 'h': usage(stdout); *done = true; return TOW_EXIT_OK;
        case 'V': tow_cli_version("towreplay"); *done = true; return TOW_EXIT_OK;
        case ':':
            fprintf(stderr, "towreplay: option '%s' needs a value\n", argv[optind - 1]);
            usage(stderr);
            return TOW_EXIT_USAGE;
        default:
            fprintf(stderr, "towreplay: unknown option '%s'\n", argv[optind - 1]);
            usage(stderr);
            return TOW_EXIT_USAGE;
        }
    }
    if (optind < argc) a->log = argv[optind++];
    if (optind < argc) {
        fprintf(stderr, "towreplay: more than one LOG given\n");
        return TOW_EXIT_USAGE;
    }
    if (a->cfg == NULL || a->log == NULL) {
        usage(stderr);
        return TOW_EXIT_USAGE;
    }
    return TOW_EXIT_OK;
}

/* the replay's state beside the sink: the app, the schedule, the counts */
typedef struct {
    tow_app_t app; /* the daemon's state, fixed size */
    sink_t sk;
    long long pos;    /* where the last record stood */
    long records, bad, other;
    uint64_t t0_us;
    uint64_t t_last_us;    /* the last record's time stamp */
    tow_ini_text_t text;   /* the configuration's text keys ([body] name) */
    tow_app_clock_t clock; /* the daemon's schedule over the log's frames (tow_app_feed) */
    double t0_s;
} replay_t;

static void on_set(void *ctx, uint32_t t_ms, const tow_app_t *app, const tow_can_frame_t set[TOW_OUT_FRAMES])
{
    emit(&((replay_t *)ctx)->sk, t_ms / 1000.0, &app->last, set);
}

/* a frame (or a record not ours) at t_us; NULL why when it was taken */
static const char *on_frame(replay_t *r, const tow_rec_t *rec)
{
    const uint64_t t_us = rec->t_us;
    if (r->records == 0) r->t0_us = r->sk.t0_us = t_us;
    if (t_us < r->t0_us || (r->clock.have_group && t_us - r->t0_us < r->clock.group_us))
        return "time stamp goes backwards";
    ++r->records;
    r->t_last_us = t_us;
    if (rec->kind == TOW_REC_OTHER) {
        ++r->other;
        return NULL;
    }
    tow_app_feed(&r->app, &r->clock, &rec->u.dec, t_us - r->t0_us, on_set, r);
    return NULL;
}

/* a row of inputs: one evaluation */
static const char *on_row(replay_t *r, const tow_rec_t *rec)
{
    tow_advisory_t a;
    double ts;
    uint32_t t;
    if (r->records == 0) {
        r->t0_s = rec->t_s;
        r->sk.t0_us = rec->t_us;
    }
    if (rec->t_s < r->t0_s || (r->sk.have_prev && rec->t_s - r->t0_s < r->sk.t_prev)) return "t_s goes backwards";
    ++r->records;
    r->t_last_us = rec->t_us;
    ts = rec->t_s - r->t0_s;
    t = (uint32_t)llround(ts * 1000.0);
    for (int i = 0; i < TOW_IN_COUNT; ++i) {
        if (!isnan(rec->u.in[i])) (void)tow_adv_set_input(&r->app.adv, (tow_input_t)i, rec->u.in[i], t);
    }
    (void)tow_adv_update(&r->app.adv, t, &a);
    emit(&r->sk, ts, &a, NULL);
    return NULL;
}

static void summary(const replay_t *r, const args_t *a, const tow_logrd_t *rd)
{
    const sink_t *sk = &r->sk;
    const double dur = sk->have_prev ? sk->t_prev : 0.0;
    const bool frames = rd->fmt != &tow_fmt_csv;
    char label[64];
    fprintf(stderr, "towreplay summary: %s (%s)\n", a->log, tow_logrd_label(rd, label, sizeof label));
    if (strcmp(rd->fmt->pos_unit, "byte") == 0) {
        fprintf(stderr, "  bytes %lld, records %ld, malformed and skipped %ld, not ours (29-bit/RTR/FD/error) %ld",
                tow_logrd_offset(rd), r->records, r->bad, r->other);
    } else {
        fprintf(stderr, "  %ss %lld, records %ld, malformed and skipped %ld, not ours (29-bit/RTR/FD/error) %ld",
                rd->fmt->pos_unit, r->pos, r->records, r->bad, r->other);
    }
    if (rd->skipped > 0) fprintf(stderr, ", other objects %llu", rd->skipped);
    fputc('\n', stderr);
    if (frames) {
        const tow_rx_state_t *x = &r->app.rx;
        fprintf(stderr,
                "  frames: used %u, unknown id %u, wrong DLC %u, wrong type %u, service code %u, "
                "repeated code %u, NaN/Inf %u, out of range %u, foreign node %u, two sources %u; "
                "message codes lost %u\n",
                x->count[TOW_RX_OK], x->count[TOW_RX_UNKNOWN_ID], x->count[TOW_RX_BAD_DLC],
                x->count[TOW_RX_BAD_TYPE], x->count[TOW_RX_BAD_SERVICE], x->count[TOW_RX_REPEAT],
                x->count[TOW_RX_NOT_FINITE], x->count[TOW_RX_RANGE], x->count[TOW_RX_FOREIGN],
                x->count[TOW_RX_CONFLICT], x->gaps);
        for (uint32_t k = 0; k < x->n_foreign; ++k)
            fprintf(stderr, "  foreign node %u sent %s (id %u): %u frames%s\n", (unsigned)x->foreign[k].node,
                    tow_inputs[x->foreign[k].which].csv, (unsigned)tow_inputs[x->foreign[k].which].can_id,
                    (unsigned)x->foreign[k].count, x->foreign[k].conflict ? ", a second source" : ", ignored");
        if (x->foreign_unlisted)
            fprintf(stderr, "  %u more frames from further foreign (input, node) pairs\n", (unsigned)x->foreign_unlisted);
        fprintf(stderr, "  advisory sets: %u (%u on a change of command)\n", r->app.sets_sent,
                r->app.sets_on_change);
        const tow_watch_t *w = &r->app.watch;
        if (w->samples > 0u) {
            fprintf(stderr,
                    "  damping watch: %u samples, %u estimates of %u fits (%u of them the energy's decay, the band"
                    " moved %u times), now %s; reset by:",
                    (unsigned)w->samples, (unsigned)w->estimates, (unsigned)w->fits, (unsigned)w->env_estimates,
                    (unsigned)w->relocks, tow_watch_reason_name(w->reason));
            unsigned any = 0;
            for (int k = 0; k < TOW_WATCH_REASONS; ++k) {
                if (w->resets[k]) {
                    fprintf(stderr, " %s %u", tow_watch_reason_name((tow_watch_reason_t)k), (unsigned)w->resets[k]);
                    any++;
                }
            }
            fprintf(stderr, "%s\n", any ? "" : " nothing");
        }
    }
    fprintf(stderr, "  duration %.1f s, %llu evaluations\n", dur, (unsigned long long)sk->rows);
    fprintf(stderr, "  time in command:");
    for (int c = 0; c < TOW_CMD_COUNT; ++c) {
        fprintf(stderr, " %s %.1f s (%.0f%%)%s", tow_cmd_name((tow_cmd_t)c), sk->time_in[c],
                dur > 0 ? 100.0 * sk->time_in[c] / dur : 0.0, c + 1 < TOW_CMD_COUNT ? "," : "\n");
    }
    if (isfinite(sk->worst_margin)) {
        fprintf(stderr, "  worst margin %.3f at t = %.1f s\n", (double)sk->worst_margin, sk->worst_t);
    } else {
        fprintf(stderr, "  worst margin: none (no valid evaluation inside the tables)\n");
    }
    if (isnan(sk->first_outside_t)) {
        fprintf(stderr, "  cable always inside the band\n");
    } else {
        fprintf(stderr, "  first outside the band at t = %.1f s; %.1f s outside in all\n", sk->first_outside_t,
                sk->time_outside);
    }
}

static FILE *open_w(const char *path)
{
    FILE *f = fopen(path, "w");
    if (f == NULL) fprintf(stderr, "towreplay: %s: %s\n", path, strerror(errno));
    return f;
}

/* where a record stands: FILE:LINE, FILE@OFFSET (binary), FILE:row N */
static const char *where(const args_t *a, const tow_logrd_t *rd, long long pos)
{
    static char buf[600];
    const char *u = rd->fmt->pos_unit;
    snprintf(buf, sizeof buf, strcmp(u, "byte") == 0 ? "%s@%lld" : strcmp(u, "row") == 0 ? "%s:row %lld" : "%s:%lld",
             a->log, pos);
    return buf;
}

/* ---- the summary as JSON (--summary-json): one object, a fleet's row ---- */

/* a number (seconds to the microsecond; other values to 9 digits, a
 * float's every bit), or null when it is not one */
static void json_num(FILE *f, const char *key, double v, bool more)
{
    const size_t n = strlen(key);
    fprintf(f, "  \"%s\": ", key);
    tow_json_num(f, n > 2 && strcmp(key + n - 2, "_s") == 0 ? "%.6f" : "%.9g", v);
    fputs(more ? ",\n" : "\n", f);
}

/* the summary's facts as JSON: the keys are the README's (Fleet analysis) */
static int write_json(const char *path, const replay_t *r, const args_t *a, const tow_logrd_t *rd, int rc)
{
    const sink_t *sk = &r->sk;
    const tow_rx_state_t *x = &r->app.rx;
    char sha[TOW_SHA256_HEX], label[64];
    FILE *f = fopen(path, "w");
    if (f == NULL) {
        fprintf(stderr, "towreplay: %s: %s\n", path, strerror(errno));
        return TOW_EXIT_RUNTIME;
    }
    if (tow_sha256_file(a->cfg, sha) != 0) sha[0] = '\0';
    fputs("{\n  \"log\": ", f);
    tow_json_str(f, a->log);
    fputs(",\n  \"format\": ", f);
    tow_json_str(f, tow_logrd_label(rd, label, sizeof label));
    fputs(",\n  \"body\": ", f);
    tow_json_str(f, r->text.body_name);
    fputs(",\n  \"config\": ", f);
    tow_json_str(f, a->cfg);
    fputs(",\n  \"config_sha256\": ", f);
    tow_json_str(f, sha);
    fprintf(f, ",\n  \"exit_code\": %d,\n", rc);
    json_num(f, "first_time_s", r->records > 0 ? (double)sk->t0_us / 1e6 : NAN, true);
    json_num(f, "last_time_s", r->records > 0 ? (double)r->t_last_us / 1e6 : NAN, true);
    json_num(f, "duration_s", sk->have_prev ? sk->t_prev : 0.0, true);
    fprintf(f, "  \"evaluations\": %llu,\n  \"time_in_s\": {", (unsigned long long)sk->rows);
    for (int c = 0; c < TOW_CMD_COUNT; ++c)
        fprintf(f, "%s\"%s\": %.6f", c ? ", " : "", tow_cmd_name((tow_cmd_t)c), sk->time_in[c]);
    fputs("},\n", f);
    json_num(f, "worst_margin", isfinite(sk->worst_margin) ? (double)sk->worst_margin : NAN, true);
    json_num(f, "worst_margin_t_s", isfinite(sk->worst_margin) ? sk->worst_t : NAN, true);
    json_num(f, "time_outside_s", sk->time_outside, true);
    json_num(f, "first_outside_t_s", sk->first_outside_t, true);
    fprintf(f,
            "  \"counters\": {\"records\": %ld, \"malformed\": %ld, \"not_ours\": %ld, \"other_objects\": %llu, "
            "\"frames_used\": %u, \"unknown_id\": %u, \"wrong_dlc\": %u, \"wrong_type\": %u, \"service_code\": %u, "
            "\"repeated_code\": %u, \"not_finite\": %u, \"out_of_range\": %u, \"foreign_node\": %u, "
            "\"two_sources\": %u, \"message_codes_lost\": %u, \"advisory_sets\": %u, \"sets_on_change\": %u},\n",
            r->records, r->bad, r->other, rd->skipped, x->count[TOW_RX_OK], x->count[TOW_RX_UNKNOWN_ID],
            x->count[TOW_RX_BAD_DLC], x->count[TOW_RX_BAD_TYPE], x->count[TOW_RX_BAD_SERVICE],
            x->count[TOW_RX_REPEAT], x->count[TOW_RX_NOT_FINITE], x->count[TOW_RX_RANGE], x->count[TOW_RX_FOREIGN],
            x->count[TOW_RX_CONFLICT], x->gaps, r->app.sets_sent, r->app.sets_on_change);
    fputs("  \"foreign_nodes\": [", f);
    for (uint32_t k = 0; k < x->n_foreign; ++k)
        fprintf(f, "%s{\"node\": %u, \"input\": \"%s\", \"id\": %u, \"frames\": %u, \"second_source\": %s}",
                k ? ", " : "", (unsigned)x->foreign[k].node, tow_inputs[x->foreign[k].which].csv,
                (unsigned)tow_inputs[x->foreign[k].which].can_id, (unsigned)x->foreign[k].count,
                x->foreign[k].conflict ? "true" : "false");
    fprintf(f, "],\n  \"bit_failed\": %s\n}\n", r->app.adv.bit.failed ? "true" : "false");
    if (fclose(f) != 0) {
        fprintf(stderr, "towreplay: writing %s: %s\n", path, strerror(errno));
        return TOW_EXIT_RUNTIME;
    }
    return TOW_EXIT_OK;
}

/* every record of the log through the app; the exit code */
static int replay(replay_t *r, const args_t *a, tow_logrd_t *rd, long total)
{
    static tow_feed_t feed; /* the log, read and parsed on a second thread; fixed size */
    const tow_feed_rec_t *fr;
    const bool bar = isatty(2) && total > (4L << 20);
    int shown = -1, rc = TOW_EXIT_OK;
    if (tow_feed_start(&feed, rd) != 0) {
        fprintf(stderr, "towreplay: cannot start the reader thread\n");
        return TOW_EXIT_RUNTIME;
    }
    while ((fr = tow_feed_next(&feed)) != NULL) {
        const tow_rec_t *rec = &fr->rec;
        const char *why = NULL;
        r->pos = rec->pos;
        if (bar && (rec->pos & 0x3FFF) == 0) progress((long)tow_feed_offset(&feed), total, &shown);
        switch (rec->kind) {
        case TOW_REC_FRAME:
        case TOW_REC_OTHER: why = on_frame(r, rec); break;
        case TOW_REC_ROW: why = on_row(r, rec); break;
        case TOW_REC_BAD: why = tow_feed_reason(&feed, fr); break;
        case TOW_REC_NONE:
        default: break;
        }
        if (why == NULL) continue;
        if (rec->fatal) {
            fprintf(stderr, "%s: %s\n", where(a, rd, rec->pos), why);
            tow_feed_stop(&feed);
            return TOW_EXIT_RUNTIME;
        }
        ++r->bad;
        if (a->strict) {
            fprintf(stderr, "%s: %s (--strict: stopping)\n", where(a, rd, rec->pos), why);
            rc = TOW_EXIT_RUNTIME;
            break;
        }
        if (r->bad <= MAX_SHOWN) fprintf(stderr, "%s: %s (skipped)\n", where(a, rd, rec->pos), why);
    }
    tow_feed_stop(&feed);
    if (rc == TOW_EXIT_OK) tow_app_feed_end(&r->app, &r->clock, on_set, r);
    if (bar) progress(total, total, &shown);
    return rc;
}

/* the advisory CSV (its header written), the frames and the plot's data
 * file (its name made from plotdata): 0, or -1 (said) */
static int open_sinks(sink_t *sk, const args_t *a, const tow_config_t *cfg, char *plotdata)
{
    static char outbuf[1 << 16];
    sk->worst_margin = INFINITY;
    sk->first_outside_t = NAN;
    sk->out = a->out ? open_w(a->out) : stdout;
    sk->dt = 1.0 / cfg->rate_hz;
    if (sk->out == NULL || (a->frames && (sk->frames = open_w(a->frames)) == NULL)) return -1;
    if (a->plot) {
        int fd = mkstemp(plotdata);
        if (fd < 0 || (sk->plot = fdopen(fd, "w")) == NULL) {
            fprintf(stderr, "towreplay: cannot create plot data: %s\n", strerror(errno));
            return -1;
        }
    }
    setvbuf(sk->out, outbuf, _IOFBF, sizeof outbuf);
    tow_advcsv_write_header(sk->out);
    return 0;
}

/* the plot from its data file, which is removed: 0, or -1 (said) */
static int close_plot(sink_t *sk, const args_t *a, const char *plotdata)
{
    int rc = 0;
    fclose(sk->plot);
    if (make_plot(a->plot, plotdata, sk, a->log) != 0) {
        fprintf(stderr, "towreplay: gnuplot failed; no plot written\n");
        rc = -1;
    } else {
        fprintf(stderr, "  plot: %s\n", a->plot);
    }
    unlink(plotdata);
    return rc;
}

int main(int argc, char **argv)
{
    static replay_t r;
    static tow_logrd_t rd;
    args_t a;
    bool done;
    tow_config_t cfg;
    tow_cfg_err_t cerr;
    char err[512], plotdata[] = "/tmp/towreplay-data-XXXXXX";
    struct stat stt;
    int rc = parse_args(argc, argv, &a, &done);
    if (rc != TOW_EXIT_OK || done) return rc;
    if (tow_ini_load_text(a.cfg, &cfg, &r.text, err, sizeof err) != 0) {
        fprintf(stderr, "towreplay: %s\n", err);
        return TOW_EXIT_CONFIG;
    }
    if (tow_app_init(&r.app, &cfg, 0x50u, &cerr) != TOW_OK) {
        fprintf(stderr, "towreplay: configuration: %s\n", tow_config_error_text(cerr));
        return TOW_EXIT_CONFIG;
    }
    /* the built-in test ran whole at init (tow_adv_init); its continuous
     * slices, a third of a replay's work, are the flight computer's */
    r.app.bit_slice_bytes = 0u;
    if (r.app.adv.bit.failed) tow_cli_bit_failed("towreplay"); /* every advisory INVALID, flag 20 */
    FILE *in = strcmp(a.log, "-") ? fopen(a.log, "r") : stdin;
    if (in == NULL) {
        fprintf(stderr, "towreplay: %s: %s\n", a.log, strerror(errno));
        return TOW_EXIT_RUNTIME;
    }
    if (tow_logrd_open(&rd, in, in != stdin ? a.log : NULL, a.format, err, sizeof err) != 0) {
        fprintf(stderr, "towreplay: %s: %s\n", a.log, err);
        return a.format != NULL ? TOW_EXIT_USAGE : TOW_EXIT_RUNTIME;
    }
    const long total = (in != stdin && fstat(fileno(in), &stt) == 0) ? (long)stt.st_size : 0;
    sink_t *sk = &r.sk;
    if (open_sinks(sk, &a, &cfg, plotdata) != 0) return TOW_EXIT_RUNTIME;

    rc = replay(&r, &a, &rd, total);
    if (rc == TOW_EXIT_RUNTIME && r.records == 0 && r.bad == 0) return rc; /* an unreadable log: said */
    if (ferror(rd.f) || ferror(in)) {
        fprintf(stderr, "towreplay: %s: %s\n", a.log, tow_logrd_read_error(&rd));
        rc = TOW_EXIT_RUNTIME;
    }
    if (sk->frames && fclose(sk->frames) != 0) {
        fprintf(stderr, "towreplay: writing %s: %s\n", a.frames, strerror(errno));
        rc = TOW_EXIT_RUNTIME;
    }
    if (fflush(sk->out) != 0 || (a.out && fclose(sk->out) != 0)) {
        fprintf(stderr, "towreplay: writing output: %s\n", strerror(errno));
        rc = TOW_EXIT_RUNTIME;
    }
    summary(&r, &a, &rd);
    if (rc == TOW_EXIT_OK && r.app.adv.bit.failed) rc = TOW_EXIT_BIT;
    if (a.json != NULL && write_json(a.json, &r, &a, &rd, rc) != TOW_EXIT_OK && rc == TOW_EXIT_OK) rc = TOW_EXIT_RUNTIME;
    tow_logrd_close(&rd);
    if (in != stdin) fclose(in);
    if (a.plot && close_plot(sk, &a, plotdata) != 0) rc = rc ? rc : TOW_EXIT_RUNTIME;
    return rc;
}
