/* towreplay - replay a flight log through the firmware core (SPEC 5).
 *
 *   towreplay --config FILE [-o OUT.csv] [--plot FILE.png] [--candump-out F] [--strict] LOG
 *
 * LOG is a candump log (as `candump -l` writes and canplayer reads) or a
 * CSV with a header (t_s,cable_m,tas_mps[,p_static_hpa,sat_k,
 * radio_height_m,tension_n,payout_rate_mps]); the first line tells which.
 * candump: frames go through tow_app, the code the daemon runs, which
 * evaluates at the configured rate in the log's own time (and on a change of
 * command); frames with one time stamp are taken together, then the tick.
 * CSV: one evaluation per row, after the row's values are set. The log is
 * read, its candump lines parsed and their frames decoded on a second thread
 * (tow_feed.h), in order; this thread applies them (tow_app_rx_decoded).
 * Output: the SPEC 5 CSV on stdout (or -o), a summary on stderr. t_s is
 * seconds since the log's first record. --candump-out writes the advisory
 * sets as the daemon would have sent them (frames 200-206, candump -l format).
 * Exit: 0; 1 a malformed line under --strict, or I/O error; 2 usage;
 * 3 configuration error.
 */
#define _GNU_SOURCE
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "tow_app.h"
#include "tow_feed.h"
#include "tow_ini.h"
#include "tow_log.h"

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
    tow_log_write_row(s->out, t, a);
    if (s->frames) {
        tow_can_frame_t own[TOW_OUT_FRAMES];
        if (set == NULL) { /* CSV log: encode here, one message code per evaluation */
            tow_encode_advisory(a, 0x50u, s->code++, own);
            set = own;
        }
        uint64_t us = s->t0_us + (uint64_t)llround(t * 1e6);
        for (int i = 0; i < TOW_OUT_FRAMES; ++i) tow_log_write_candump(s->frames, us, "can0", &set[i]);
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

static void usage(void)
{
    fprintf(stderr, "usage: towreplay --config FILE [-o OUT.csv] [--plot FILE.png] [--candump-out FILE]\n"
                    "                 [--strict] LOG\n");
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

int main(int argc, char **argv)
{
    const char *cfgpath = NULL, *outpath = NULL, *plotpath = NULL, *logpath = NULL, *framepath = NULL;
    bool strict = false;
    for (int i = 1; i < argc; ++i) {
        if (!strcmp(argv[i], "--config") && i + 1 < argc) {
            cfgpath = argv[++i];
        } else if (!strcmp(argv[i], "-o") && i + 1 < argc) {
            outpath = argv[++i];
        } else if (!strcmp(argv[i], "--plot") && i + 1 < argc) {
            plotpath = argv[++i];
        } else if (!strcmp(argv[i], "--candump-out") && i + 1 < argc) {
            framepath = argv[++i];
        } else if (!strcmp(argv[i], "--strict")) {
            strict = true;
        } else if (!strcmp(argv[i], "-h") || !strcmp(argv[i], "--help")) {
            usage();
            return 0;
        } else if (argv[i][0] == '-' && argv[i][1] != '\0') {
            fprintf(stderr, "towreplay: unknown option '%s'\n", argv[i]);
            usage();
            return 2;
        } else if (logpath == NULL) {
            logpath = argv[i];
        } else {
            fprintf(stderr, "towreplay: more than one LOG given\n");
            return 2;
        }
    }
    if (cfgpath == NULL || logpath == NULL) {
        usage();
        return 2;
    }
    tow_config_t cfg;
    char err[512];
    if (tow_ini_load(cfgpath, &cfg, err, sizeof err) != 0) {
        fprintf(stderr, "towreplay: %s\n", err);
        return 3;
    }
    FILE *in = strcmp(logpath, "-") ? fopen(logpath, "r") : stdin;
    if (in == NULL) {
        fprintf(stderr, "towreplay: %s: %s\n", logpath, strerror(errno));
        return 1;
    }
    struct stat stt;
    long total = (in != stdin && fstat(fileno(in), &stt) == 0) ? (long)stt.st_size : 0;
    bool bar = isatty(2) && total > (4L << 20);
    int shown = -1;

    sink_t sk = {0};
    sk.worst_margin = INFINITY;
    sk.first_outside_t = NAN;
    sk.out = stdout;
    if (outpath && (sk.out = fopen(outpath, "w")) == NULL) {
        fprintf(stderr, "towreplay: %s: %s\n", outpath, strerror(errno));
        return 1;
    }
    char plotdata[] = "/tmp/towreplay-data-XXXXXX";
    if (plotpath) {
        int fd = mkstemp(plotdata);
        if (fd < 0 || (sk.plot = fdopen(fd, "w")) == NULL) {
            fprintf(stderr, "towreplay: cannot create plot data: %s\n", strerror(errno));
            return 1;
        }
    }
    if (framepath && (sk.frames = fopen(framepath, "w")) == NULL) {
        fprintf(stderr, "towreplay: %s: %s\n", framepath, strerror(errno));
        return 1;
    }
    static char outbuf[1 << 16];
    setvbuf(sk.out, outbuf, _IOFBF, sizeof outbuf);
    tow_log_write_header(sk.out);

    static tow_app_t app; /* the daemon's state, fixed size */
    tow_cfg_err_t cerr;
    if (tow_app_init(&app, &cfg, 0x50u, &cerr) != TOW_OK) {
        fprintf(stderr, "towreplay: configuration: %s\n", tow_config_error_text(cerr));
        return 3;
    }
    tow_adv_t *adv = &app.adv;
    sk.dt = 1.0 / cfg.rate_hz;

    static tow_feed_t feed; /* the log, read and parsed on a second thread; fixed size */
    const tow_feed_rec_t *rec;
    const char *line;
    size_t len;
    long lineno = 0, bad = 0, other = 0, records = 0;
    int mode = 0; /* 0 undecided, 1 candump, 2 csv */
    tow_csv_header_t hdr;
    uint64_t t0_us = 0, group_us = 0;
    bool have_group = false;
    double t0_s = 0;
    tow_can_frame_t outf[TOW_OUT_FRAMES];
    int rc = 0;

    if (tow_feed_start(&feed, in) != 0) {
        fprintf(stderr, "towreplay: cannot start the reader thread\n");
        return 1;
    }
    while ((rec = tow_feed_next(&feed, &line)) != NULL) {
        lineno = rec->lineno;
        len = rec->len;
        if (rec->too_long) {
            snprintf(err, sizeof err, "line longer than %d characters", TOW_LINE_MAX);
            goto malformed;
        }
        if (bar && (lineno & 0x3FFF) == 0) progress((long)tow_feed_offset(&feed), total, &shown);
        if (len == 0) continue;
        if (mode == 0) {
            if (line[0] == '(') {
                mode = 1;
            } else {
                mode = 2;
                if (tow_log_csv_header(line, &hdr, err, sizeof err) != 0) {
                    fprintf(stderr, "%s:%ld: %s\n", logpath, lineno, err);
                    tow_feed_stop(&feed);
                    return 1; /* without a header nothing can be read */
                }
                continue;
            }
        }
        if (mode == 1) {
            uint64_t t_us = rec->t_us;
            const tow_rx_dec_t *dec = &rec->dec;
            tow_cd_t k = (tow_cd_t)rec->kind;
            if (!rec->parsed) {
                tow_can_frame_t f;
                k = tow_log_parse_candump(line, &t_us, &f, err, sizeof err); /* not '(': refused */
                dec = NULL;
            } else if (k == TOW_CD_BAD) {
                snprintf(err, sizeof err, "%s", tow_feed_reason(&feed, rec));
            }
            if (k == TOW_CD_BAD) goto malformed;
            if (records == 0) t0_us = sk.t0_us = t_us;
            if (t_us < t0_us || (have_group && t_us < group_us)) {
                snprintf(err, sizeof err, "time stamp goes backwards");
                goto malformed;
            }
            ++records;
            if (k == TOW_CD_OTHER) {
                ++other;
                continue;
            }
            if (!have_group || t_us != group_us) {
                /* the previous group is complete: its tick, then the schedule up to now */
                uint32_t now = (uint32_t)((t_us - t0_us) / 1000u);
                if (have_group) {
                    uint32_t g = (uint32_t)((group_us - t0_us) / 1000u);
                    if (tow_app_tick(&app, g, outf) > 0) emit(&sk, g / 1000.0, &app.last, outf);
                    while (tow_app_ms_to_next(&app, g) > 0 &&
                           (int32_t)(now - (g + tow_app_ms_to_next(&app, g))) > 0) {
                        g += tow_app_ms_to_next(&app, g);
                        if (tow_app_tick(&app, g, outf) > 0) emit(&sk, g / 1000.0, &app.last, outf);
                    }
                }
                group_us = t_us;
                have_group = true;
            }
            (void)tow_app_rx_decoded(&app, dec, (uint32_t)((t_us - t0_us) / 1000u));
        } else {
            tow_csv_row_t r;
            if (tow_log_csv_row(line, &hdr, &r, err, sizeof err) != 0) goto malformed;
            if (records == 0) {
                t0_s = r.t_s;
                sk.t0_us = (uint64_t)llround(fmax(r.t_s, 0.0) * 1e6);
            }
            if (r.t_s < t0_s || (sk.have_prev && r.t_s - t0_s < sk.t_prev)) {
                snprintf(err, sizeof err, "t_s goes backwards");
                goto malformed;
            }
            ++records;
            double ts = r.t_s - t0_s;
            uint32_t t = (uint32_t)llround(ts * 1000.0);
            for (int i = 0; i < TOW_IN_COUNT; ++i) {
                if (!isnan(r.v[C_IN0 + i])) (void)tow_adv_set_input(adv, (tow_input_t)i, r.v[C_IN0 + i], t);
            }
            tow_advisory_t a;
            (void)tow_adv_update(adv, t, &a);
            emit(&sk, ts, &a, NULL);
        }
        continue;
    malformed:
        ++bad;
        if (strict) {
            fprintf(stderr, "%s:%ld: %s (--strict: stopping)\n", logpath, lineno, err);
            rc = 1;
            break;
        }
        if (bad <= MAX_SHOWN) fprintf(stderr, "%s:%ld: %s (skipped)\n", logpath, lineno, err);
    }
    tow_feed_stop(&feed);
    if (mode == 1 && have_group && rc == 0) {
        uint32_t g = (uint32_t)((group_us - t0_us) / 1000u);
        if (tow_app_tick(&app, g, outf) > 0) emit(&sk, g / 1000.0, &app.last, outf);
    }
    if (bar) progress(total, total, &shown);
    if (ferror(in)) {
        fprintf(stderr, "towreplay: %s: read error\n", logpath);
        rc = 1;
    }
    if (in != stdin) fclose(in);
    if (sk.frames && fclose(sk.frames) != 0) {
        fprintf(stderr, "towreplay: writing %s: %s\n", framepath, strerror(errno));
        rc = 1;
    }
    if (fflush(sk.out) != 0 || (outpath && fclose(sk.out) != 0)) {
        fprintf(stderr, "towreplay: writing output: %s\n", strerror(errno));
        rc = 1;
    }

    /* summary */
    double dur = sk.have_prev ? sk.t_prev : 0.0;
    fprintf(stderr, "towreplay summary: %s (%s)\n", logpath, mode == 1 ? "candump" : "CSV");
    fprintf(stderr, "  lines %ld, records %ld, malformed and skipped %ld, not ours (29-bit/RTR/FD) %ld\n",
            lineno, records, bad, other);
    if (mode == 1) {
        const tow_rx_state_t *x = &app.rx;
        fprintf(stderr,
                "  frames: used %u, unknown id %u, wrong DLC %u, wrong type %u, service code %u, "
                "repeated code %u, NaN/Inf %u, out of range %u; message codes lost %u\n",
                x->count[TOW_RX_OK], x->count[TOW_RX_UNKNOWN_ID], x->count[TOW_RX_BAD_DLC],
                x->count[TOW_RX_BAD_TYPE], x->count[TOW_RX_BAD_SERVICE], x->count[TOW_RX_REPEAT],
                x->count[TOW_RX_NOT_FINITE], x->count[TOW_RX_RANGE], x->gaps);
        fprintf(stderr, "  advisory sets: %u (%u on a change of command)\n", app.sets_sent, app.sets_on_change);
    }
    fprintf(stderr, "  duration %.1f s, %llu evaluations\n", dur, (unsigned long long)sk.rows);
    fprintf(stderr, "  time in command:");
    for (int c = 0; c < TOW_CMD_COUNT; ++c) {
        fprintf(stderr, " %s %.1f s (%.0f%%)%s", tow_cmd_name((tow_cmd_t)c), sk.time_in[c],
                dur > 0 ? 100.0 * sk.time_in[c] / dur : 0.0, c + 1 < TOW_CMD_COUNT ? "," : "\n");
    }
    if (isfinite(sk.worst_margin)) {
        fprintf(stderr, "  worst margin %.3f at t = %.1f s\n", (double)sk.worst_margin, sk.worst_t);
    } else {
        fprintf(stderr, "  worst margin: none (no valid evaluation inside the tables)\n");
    }
    if (isnan(sk.first_outside_t)) {
        fprintf(stderr, "  cable always inside the band\n");
    } else {
        fprintf(stderr, "  first outside the band at t = %.1f s; %.1f s outside in all\n", sk.first_outside_t,
                sk.time_outside);
    }
    if (plotpath) {
        fclose(sk.plot);
        if (make_plot(plotpath, plotdata, &sk, logpath) != 0) {
            fprintf(stderr, "towreplay: gnuplot failed; no plot written\n");
            rc = rc ? rc : 1;
        } else {
            fprintf(stderr, "  plot: %s\n", plotpath);
        }
        unlink(plotdata);
    }
    return rc;
}
