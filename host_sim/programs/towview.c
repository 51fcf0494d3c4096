/* towview - the operator display (docs/interface.md): reads the bus like any display
 * unit (the advisory sets 200-209 and the inputs it shows), or plays a
 * candump log as if it were the bus, and serves a live web page.
 *
 *   towview --http ADDR:PORT (--iface IFACE | --log FILE [--speed X] [--loop])
 *           [--config FILE] [--units si|aviation] [--stale-ms N] [--share DIR]
 *
 * A separate process: a fault in it never touches the advisor. HTTP is
 * Debian's libmicrohttpd, one thread per connection (a slow or stalled
 * browser holds only its own thread; its events are skipped to the newest,
 * never queued), GET and HEAD only, a fixed connection limit (and one per
 * address, so that a host holding connections idle or feeding them a byte
 * at a time cannot lock others out), an idle timeout, a bounded request. The web files are read from the share directory at start-up
 * and served from memory; Chart.js from Debian's libjs-chart.js. Fixed
 * memory after start-up.
 * Exit: 0 on SIGINT/SIGTERM; 1 runtime error; 2 usage; 3 configuration.
 */
#define _GNU_SOURCE
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <microhttpd.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include <arpa/inet.h>
#include <netinet/in.h>

#include "hal_socketcan.h"
#include "tow_app.h"
#include "tow_cli.h"
#include "tow_display.h"
#include "tow_ini.h"
#include "tow_logrd.h"

#define MAX_CONN 32         /* connections at once; more are refused */
#define MAX_PER_IP 8        /* from one address: a misbehaving host holds at most these */
#define CONN_TIMEOUT_S 10   /* idle connections (slowloris) are closed */
#define CONN_MEM (16 * 1024) /* per-connection pool: a longer request line or header is refused */
#define EV_RING 64          /* events kept for slow readers */
#define FILE_MAX (1 << 20)

/* ---- table of contents ---- */
static void usage(FILE *f);
static uint64_t now_us(void);
static void publish(double t_log_s);
static void *bus_thread(void *arg);
static void *log_thread(void *arg);
static enum MHD_Result handler(void *cls, struct MHD_Connection *c, const char *url, const char *method,
                               const char *version, const char *upload, size_t *upload_size, void **con_cls);

typedef struct {
    const char *path, *type;
    char *data;
    size_t len;
} file_t;

static struct {
    /* options */
    const char *iface, *log, *cfg_path, *units, *share, *chartjs;
    double speed;
    bool loop;
    uint32_t stale_ms;
    tow_config_t cfg;
    bool have_cfg;
    /* the state, under mu */
    pthread_mutex_t mu;
    pthread_cond_t cv;
    tow_display_t disp;
    /* the sets published, kept as sets: each event's JSON is made when it
     * is sent, so its age and state are the set's at that moment (a page
     * that connects late must see how old the last set is) */
    struct ev {
        tow_dset_t set;
        double t_log_s; /* the log's time of the set (NaN: from the bus) */
    } ev[EV_RING];
    uint64_t ev_seq;          /* events published; event n is ev[n % EV_RING] */
    volatile sig_atomic_t stop;
    /* served files */
    file_t files[4];
    /* SSE readers: a fixed pool */
    struct sse {
        bool used;
        uint64_t seq;  /* the next event this reader is to be sent */
        bool greeted;  /* sent its first event: the state at the moment it connected */
    } sse[MAX_CONN];
} G = {.speed = 1.0, .units = "si", .chartjs = "/usr/share/javascript/chart.js/chart.min.js"};

static char page_cfg[512]; /* /api/config */

static void usage(FILE *f)
{
    fprintf(f,
            "Usage: towview --http ADDR:PORT (--iface IFACE | --log FILE [--speed X] [--loop]) [options]\n"
            "The operator display: a live web page of the advisory on the bus (or a candump log played as the bus).\n"
            "      --http ADDR:PORT  where to serve; an empty ADDR (:8080) is 127.0.0.1; required\n"
            "  -i, --iface IFACE     listen on this SocketCAN interface\n"
            "      --log FILE        play this candump log as the bus instead\n"
            "      --speed X         play the log at X times real time (default 1)\n"
            "      --loop            start the log again at its end (default: stop)\n"
            "  -c, --config FILE     configuration: the drum length for the gauge, stale_ms, and the\n"
            "                        advisor for a log that holds no advisory frames (default: none)\n"
            "      --units si|aviation  the page's first units (default si)\n"
            "      --stale-ms N      no set for N ms: the page shows NO DATA (default: the config's\n"
            "                        stale_ms, else 2000)\n"
            "      --share DIR       the web files (default: ./web)\n"
            "      --chartjs FILE    Chart.js (default /usr/share/javascript/chart.js/chart.min.js)\n"
            "  -h, --help            this text\n"
            "  -V, --version         the version and the wire table's CRC\n");
}

static uint64_t now_us(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    return (uint64_t)ts.tv_sec * 1000000u + (uint64_t)ts.tv_nsec / 1000u;
}

/* a set completed (under mu): into the event ring, readers woken */
static void publish(double t_log_s)
{
    struct ev *e = &G.ev[G.ev_seq % EV_RING];
    e->set = G.disp.last;
    e->t_log_s = t_log_s;
    G.ev_seq++;
    pthread_cond_broadcast(&G.cv);
}

/* the SSE message of event e at now (under mu): "data: {the /api/state object}\n\n"
 * with the set's age and state as of now, and t_log_s where the set came
 * from a log; e NULL: the display's state with no set (nodata). The length,
 * or -1 when buf is too small. */
static int render_event(const struct ev *e, uint64_t now, char *buf, size_t len)
{
    const int head = snprintf(buf, len, "data: ");
    if (head < 0 || (size_t)head >= len) return -1;
    int n = tow_display_json(&G.disp, e ? &e->set : &tow_dset_none, now, G.stale_ms, buf + head, len - (size_t)head - 40);
    if (n <= 0) return -1;
    n += head;
    if (e && e->t_log_s == e->t_log_s) n += snprintf(buf + n - 1, len - (size_t)n + 1, ",\"t_log_s\":%.3f}", e->t_log_s) - 1;
    n += snprintf(buf + n, len - (size_t)n, "\n\n");
    return n;
}

static void heard(const tow_can_frame_t *f, uint64_t t_us, double t_log_s)
{
    pthread_mutex_lock(&G.mu);
    if (tow_display_frame(&G.disp, f, t_us)) publish(t_log_s);
    pthread_mutex_unlock(&G.mu);
}

/* ---- the bus ---- */

static void *bus_thread(void *arg)
{
    hal_socketcan_t *sc = arg;
    while (!G.stop) {
        tow_can_frame_t f;
        uint64_t t = 0;
        int r = sc->base.recv(&sc->base, &f, 200, &t);
        if (r == 1) heard(&f, t ? t : now_us(), NAN);
        if (r < 0 && r != -EINTR) usleep(100000); /* interface down: keep trying */
    }
    return NULL;
}

/* ---- a log played as the bus ---- */

/* sleep until wall time t (us); false when stopping */
static bool sleep_until(uint64_t t)
{
    for (;;) {
        const uint64_t n = now_us();
        if (G.stop) return false;
        if (n >= t) return true;
        usleep((useconds_t)((t - n > 50000u) ? 50000u : t - n));
    }
}

/* whether the log holds advisory frames (then they are shown as heard) */
static int log_has_sets(const char *path, bool *has)
{
    static tow_logrd_t rd;
    tow_rec_t rec;
    char why[256];
    FILE *f = fopen(path, "r");
    *has = false;
    if (f == NULL || tow_logrd_open(&rd, f, path, "candump", why, sizeof why) != 0) {
        if (f) fclose(f);
        return -1;
    }
    while (!*has && tow_logrd_next(&rd, &rec)) {
        *has = rec.kind == TOW_REC_FRAME && rec.frame.id >= TOW_ID_S_MIN && rec.frame.id <= TOW_ID_P_A;
    }
    tow_logrd_close(&rd);
    fclose(f);
    return 0;
}

/* log playback with the advisor: one tick of tow_app at log time g ms,
 * at its own wall time; the sets it sends are heard like frames */
static tow_app_t app;
static uint64_t play_t0;

static bool tick_at(uint32_t g)
{
    tow_can_frame_t out[TOW_OUT_FRAMES];
    if (!sleep_until(play_t0 + (uint64_t)((double)g * 1000.0 / G.speed))) return false;
    if (tow_app_tick(&app, g, out) > 0) {
        const uint64_t t = now_us();
        pthread_mutex_lock(&G.mu);
        for (int k = 0; k < TOW_OUT_FRAMES; ++k) {
            if (tow_display_frame(&G.disp, &out[k], t)) publish((double)g / 1000.0);
        }
        pthread_mutex_unlock(&G.mu);
    }
    return true;
}

/* the schedule up to log time t_ms, as the daemon (and towreplay) runs it:
 * the previous group's tick, then every tick due before t_ms */
static bool ticks_before(uint32_t group, uint32_t t_ms)
{
    uint32_t g = group;
    bool ok = tick_at(g);
    while (ok && tow_app_ms_to_next(&app, g) > 0 && (int32_t)(t_ms - (g + tow_app_ms_to_next(&app, g))) > 0) {
        g += tow_app_ms_to_next(&app, g);
        ok = tick_at(g);
    }
    return ok;
}

static void *log_thread(void *arg)
{
    static tow_logrd_t rd;
    const bool advise = !*(bool *)arg && G.have_cfg;
    do {
        char why[256];
        tow_rec_t rec;
        FILE *f = fopen(G.log, "r");
        uint64_t t0_log = 0;
        uint32_t group = 0;
        bool first = true, have_group = false, ok = true;
        if (f == NULL || tow_logrd_open(&rd, f, G.log, "candump", why, sizeof why) != 0 ||
            (advise && tow_app_init(&app, &G.cfg, 0x50u, NULL) != TOW_OK)) {
            fprintf(stderr, "towview: %s: cannot play\n", G.log);
            if (f) fclose(f);
            break;
        }
        play_t0 = now_us();
        while (ok && !G.stop && tow_logrd_next(&rd, &rec)) {
            if (rec.kind != TOW_REC_FRAME) continue;
            if (first) t0_log = rec.t_us, first = false;
            const uint64_t dt_log = rec.t_us - t0_log;
            const uint32_t t_ms = (uint32_t)(dt_log / 1000u);
            if (advise && (!have_group || t_ms != group)) {
                if (have_group) ok = ticks_before(group, t_ms);
                group = t_ms;
                have_group = true;
            }
            if (!ok || !sleep_until(play_t0 + (uint64_t)((double)dt_log / G.speed))) break;
            heard(&rec.frame, now_us(), advise ? NAN : (double)t_ms / 1000.0);
            if (advise) (void)tow_app_rx_decoded(&app, &rec.u.dec, t_ms);
        }
        if (advise && have_group && ok) (void)tick_at(group);
        tow_logrd_close(&rd);
        fclose(f);
    } while (G.loop && !G.stop);
    return NULL;
}

/* ---- HTTP ---- */

static enum MHD_Result reply(struct MHD_Connection *c, unsigned status, const char *type, const char *body,
                             size_t len, enum MHD_ResponseMemoryMode mode)
{
    struct MHD_Response *r = MHD_create_response_from_buffer(len, (void *)body, mode);
    enum MHD_Result ok;
    if (r == NULL) return MHD_NO;
    MHD_add_response_header(r, "Content-Type", type);
    MHD_add_response_header(r, "Cache-Control", "no-store");
    if (status == MHD_HTTP_METHOD_NOT_ALLOWED) MHD_add_response_header(r, "Allow", "GET, HEAD");
    ok = MHD_queue_response(c, status, r);
    MHD_destroy_response(r);
    return ok;
}

static enum MHD_Result text(struct MHD_Connection *c, unsigned status, const char *msg)
{
    return reply(c, status, "text/plain; charset=utf-8", msg, strlen(msg), MHD_RESPMEM_PERSISTENT);
}

/* an SSE reader's next bytes: first the state at the moment it connected
 * (the latest set with its age, or nodata when none has been heard: a page
 * reconnecting to a restarted towview must not keep its old set), with a
 * reconnection delay of 500 ms; then each new event, or a keepalive comment
 * after a second without one; a reader behind by half the ring skips to
 * the newest (dropped, never queued) */
static ssize_t sse_read(void *cls, uint64_t pos, char *buf, size_t max)
{
    struct sse *s = cls;
    ssize_t n = 0;
    struct timespec until;
    (void)pos;
    clock_gettime(CLOCK_REALTIME, &until);
    until.tv_sec += 1;
    pthread_mutex_lock(&G.mu);
    if (!s->greeted) {
        const int k = snprintf(buf, max, "retry: 500\n");
        const int e = render_event(G.ev_seq ? &G.ev[(G.ev_seq - 1) % EV_RING] : NULL, now_us(), buf + k, max - (size_t)k);
        s->greeted = true;
        s->seq = G.ev_seq;
        pthread_mutex_unlock(&G.mu);
        return e > 0 ? (ssize_t)(k + e) : MHD_CONTENT_READER_END_WITH_ERROR;
    }
    while (!G.stop && G.ev_seq == s->seq && pthread_cond_timedwait(&G.cv, &G.mu, &until) == 0) {
    }
    if (G.stop) {
        n = MHD_CONTENT_READER_END_OF_STREAM;
    } else if (G.ev_seq == s->seq) {
        n = snprintf(buf, max, ": keepalive\n\n");
    } else {
        if (G.ev_seq - s->seq > EV_RING / 2) s->seq = G.ev_seq - 1; /* behind: the newest only */
        n = render_event(&G.ev[s->seq % EV_RING], now_us(), buf, max);
        s->seq++;
        if (n < 0) n = MHD_CONTENT_READER_END_WITH_ERROR;
    }
    pthread_mutex_unlock(&G.mu);
    return n;
}

static void sse_free(void *cls)
{
    struct sse *s = cls;
    pthread_mutex_lock(&G.mu);
    s->used = false;
    pthread_mutex_unlock(&G.mu);
}

static enum MHD_Result events(struct MHD_Connection *c)
{
    struct sse *s = NULL;
    struct MHD_Response *r;
    enum MHD_Result ok;
    pthread_mutex_lock(&G.mu);
    for (int i = 0; i < MAX_CONN && s == NULL; ++i) {
        if (!G.sse[i].used) {
            s = &G.sse[i];
            s->used = true;
            s->greeted = false; /* the state at once (sse_read) */
            s->seq = G.ev_seq;
        }
    }
    pthread_mutex_unlock(&G.mu);
    if (s == NULL) return text(c, MHD_HTTP_SERVICE_UNAVAILABLE, "too many event readers\n");
    r = MHD_create_response_from_callback(MHD_SIZE_UNKNOWN, 2048, sse_read, s, sse_free);
    if (r == NULL) {
        sse_free(s);
        return MHD_NO;
    }
    MHD_add_response_header(r, "Content-Type", "text/event-stream");
    MHD_add_response_header(r, "Cache-Control", "no-store");
    ok = MHD_queue_response(c, MHD_HTTP_OK, r);
    MHD_destroy_response(r);
    return ok;
}

/* the signature is libmicrohttpd's MHD_AccessHandlerCallback */
static enum MHD_Result handler(void *cls, struct MHD_Connection *c, const char *url, const char *method,
                               const char *version, const char *upload,
                               size_t *upload_size, // NOLINT(readability-non-const-parameter)
                               void **con_cls)
{
    (void)cls, (void)version, (void)upload, (void)upload_size, (void)con_cls;
    if (strcmp(method, "GET") != 0 && strcmp(method, "HEAD") != 0) {
        return text(c, MHD_HTTP_METHOD_NOT_ALLOWED, "GET and HEAD only\n");
    }
    for (size_t i = 0; i < sizeof G.files / sizeof G.files[0]; ++i) {
        if (G.files[i].path && strcmp(url, G.files[i].path) == 0) {
            return reply(c, MHD_HTTP_OK, G.files[i].type, G.files[i].data, G.files[i].len, MHD_RESPMEM_PERSISTENT);
        }
    }
    if (strcmp(url, "/api/config") == 0) {
        return reply(c, MHD_HTTP_OK, "application/json", page_cfg, strlen(page_cfg), MHD_RESPMEM_PERSISTENT);
    }
    if (strcmp(url, "/events") == 0) return events(c);
    const bool state = strcmp(url, "/api/state") == 0;
    if (state || strcmp(url, "/api/history") == 0) {
        double secs = 600.0;
        const char *q = MHD_lookup_connection_value(c, MHD_GET_ARGUMENT_KIND, "seconds");
        if (q != NULL) {
            char *e;
            secs = strtod(q, &e);
            if (e == q || *e != '\0' || !(secs > 0.0 && secs <= 900.0)) {
                return text(c, MHD_HTTP_BAD_REQUEST, "seconds must be a number in (0, 900]\n");
            }
        }
        /* on this connection's own thread's stack (a thread per connection),
         * rendered under the lock and copied out by MHD */
        char b[8192 + 9000 * 48];
        pthread_mutex_lock(&G.mu);
        const int n = state ? tow_display_json(&G.disp, &G.disp.last, now_us(), G.stale_ms, b, 8192)
                                      : tow_display_history_json(&G.disp, now_us(), secs, b, sizeof b);
        pthread_mutex_unlock(&G.mu);
        if (n < 0) return text(c, MHD_HTTP_INTERNAL_SERVER_ERROR, "too large\n");
        return reply(c, MHD_HTTP_OK, "application/json", b, (size_t)n, MHD_RESPMEM_MUST_COPY);
    }
    return text(c, MHD_HTTP_NOT_FOUND, "not found\n");
}

/* ---- start-up ---- */

static int load_file(file_t *f, const char *url, const char *path, const char *type)
{
    FILE *in = fopen(path, "rb");
    f->path = url;
    f->type = type;
    f->data = malloc(FILE_MAX);
    if (in == NULL || f->data == NULL) {
        fprintf(stderr, "towview: %s: %s\n", path, strerror(errno));
        if (in) fclose(in);
        return -1;
    }
    f->len = fread(f->data, 1, FILE_MAX, in);
    const bool whole = f->len < FILE_MAX && !ferror(in);
    fclose(in);
    if (!whole) fprintf(stderr, "towview: %s: unreadable or over %d bytes\n", path, FILE_MAX);
    return whole ? 0 : -1;
}

static void on_signal(int s)
{
    (void)s;
    G.stop = 1;
}

/* ---- start-up ---- */

/* the options into G and *http, *stale (NAN: the config's): -1 to go on,
 * else the exit code */
static int parse_args(int argc, char **argv, const char **http, double *stale)
{
    enum { O_HTTP = 256, O_LOG, O_SPEED, O_LOOP, O_UNITS, O_STALE, O_SHARE, O_CHARTJS };
    static const struct option opts[] = {
        {"http", required_argument, 0, O_HTTP},   {"iface", required_argument, 0, 'i'},
        {"log", required_argument, 0, O_LOG},     {"speed", required_argument, 0, O_SPEED},
        {"loop", no_argument, 0, O_LOOP},         {"config", required_argument, 0, 'c'},
        {"units", required_argument, 0, O_UNITS}, {"stale-ms", required_argument, 0, O_STALE},
        {"share", required_argument, 0, O_SHARE}, {"chartjs", required_argument, 0, O_CHARTJS},
        {"help", no_argument, 0, 'h'},            {"version", no_argument, 0, 'V'},
        {0, 0, 0, 0}};
    double v;
    int c;
    *http = NULL;
    *stale = NAN;
    G.share = "web";
    opterr = 0;
    while ((c = getopt_long(argc, argv, ":i:c:hV", opts, NULL)) != -1) {
        switch (c) {
        case O_HTTP: *http = optarg; break;
        case 'i': G.iface = optarg; break;
        case O_LOG: G.log = optarg; break;
        case O_SPEED:
            if (!tow_cli_number("towview", "--speed", optarg, 0.01, 1000.0, &G.speed)) return TOW_EXIT_USAGE;
            break;
        case O_LOOP: G.loop = true; break;
        case 'c': G.cfg_path = optarg; break;
        case O_UNITS: G.units = optarg; break;
        case O_STALE:
            if (!tow_cli_number("towview", "--stale-ms", optarg, 1.0, 600000.0, &v)) return TOW_EXIT_USAGE;
            *stale = v;
            break;
        case O_SHARE: G.share = optarg; break;
        case O_CHARTJS: G.chartjs = optarg; break;
        case 'h': usage(stdout); return TOW_EXIT_OK;
        case 'V': tow_cli_version("towview"); return TOW_EXIT_OK;
        default:
            fprintf(stderr, "towview: bad option '%s'\n", argv[optind - 1]);
            usage(stderr);
            return TOW_EXIT_USAGE;
        }
    }
    if (*http == NULL || (G.iface == NULL) == (G.log == NULL) || optind < argc ||
        (strcmp(G.units, "si") != 0 && strcmp(G.units, "aviation") != 0)) {
        usage(stderr);
        return TOW_EXIT_USAGE;
    }
    return -1;
}

/* --http ADDR:PORT (an empty ADDR: 127.0.0.1) into *sa and addr: 0, or -1 (said) */
static int parse_http(const char *http, struct sockaddr_in *sa, char addr[64], long *port)
{
    const char *colon = strrchr(http, ':');
    char *pe;
    snprintf(addr, 64, "127.0.0.1");
    *port = colon ? strtol(colon + 1, &pe, 10) : -1;
    if (colon == NULL || *pe != '\0' || *port <= 0 || *port > 65535 || (size_t)(colon - http) >= 64) {
        fprintf(stderr, "towview: --http wants ADDR:PORT\n");
        return -1;
    }
    if (colon > http) {
        memcpy(addr, http, (size_t)(colon - http));
        addr[colon - http] = '\0';
    }
    memset(sa, 0, sizeof *sa);
    sa->sin_family = AF_INET;
    sa->sin_port = htons((uint16_t)*port);
    if (inet_pton(AF_INET, addr, &sa->sin_addr) != 1) {
        fprintf(stderr, "towview: %s: not an IPv4 address\n", addr);
        return -1;
    }
    return 0;
}

/* the configuration (if any), the page's settings and the files served:
 * -1 to go on, else the exit code */
static int load(double stale)
{
    if (G.cfg_path) {
        char err[512];
        if (tow_ini_load(G.cfg_path, &G.cfg, err, sizeof err) != 0) {
            fprintf(stderr, "towview: %s\n", err);
            return TOW_EXIT_CONFIG;
        }
        G.have_cfg = true;
    }
    G.stale_ms = (uint32_t)(stale == stale ? stale : (G.have_cfg ? (double)G.cfg.stale_ms : 2000.0));
    snprintf(page_cfg, sizeof page_cfg, "{\"units\":\"%s\",\"stale_ms\":%u,\"drum_length_m\":%.7g,\"speed\":%g}",
             G.units, (unsigned)G.stale_ms, G.have_cfg ? (double)G.cfg.drum_length_m : 1000.0, G.log ? G.speed : 1.0);
    char p[4096];
    const struct {
        const char *url, *name, *type;
    } web[] = {{"/", "index.html", "text/html; charset=utf-8"},
               {"/towview.js", "towview.js", "text/javascript"},
               {"/towview.css", "towview.css", "text/css"}};
    for (size_t i = 0; i < 3; ++i) {
        snprintf(p, sizeof p, "%s/%s", G.share, web[i].name);
        if (load_file(&G.files[i], web[i].url, p, web[i].type) != 0) return TOW_EXIT_RUNTIME;
    }
    if (load_file(&G.files[3], "/js/chart.js", G.chartjs, "text/javascript") != 0) return TOW_EXIT_RUNTIME;
    return -1;
}

/* the bus (a socket with the inputs' and the advisory's ids) or the log: 0, or -1 (said) */
static int open_source(hal_socketcan_t *sc, bool *sets_in_log)
{
    if (G.iface) {
        uint32_t ids[TOW_IN_COUNT + TOW_OUT_FRAMES];
        char err[256];
        int n = 0;
        for (int i = 0; i < TOW_IN_COUNT; ++i) ids[n++] = tow_inputs[i].can_id;
#define TOW_X_OUT(name, id, ...) ids[n++] = id;
        TOW_OUTPUT_LIST(TOW_X_OUT)
#undef TOW_X_OUT
        if (hal_socketcan_open(sc, G.iface, ids, (size_t)n, err, sizeof err) != 0) {
            fprintf(stderr, "towview: %s\n", err);
            return -1;
        }
    } else if (log_has_sets(G.log, sets_in_log) != 0) {
        fprintf(stderr, "towview: %s: not a candump log that can be read\n", G.log);
        return -1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    static hal_socketcan_t sc;
    static bool sets_in_log;
    const char *http;
    double stale;
    char addr[64];
    long port;
    struct sockaddr_in sa;
    int rc = parse_args(argc, argv, &http, &stale);
    if (rc >= 0) return rc;
    if (parse_http(http, &sa, addr, &port) != 0) return TOW_EXIT_USAGE;
    if ((rc = load(stale)) >= 0) return rc;
    tow_display_init(&G.disp);
    pthread_mutex_init(&G.mu, NULL);
    pthread_cond_init(&G.cv, NULL);
    if (open_source(&sc, &sets_in_log) != 0) return TOW_EXIT_RUNTIME;
    struct MHD_Daemon *d = MHD_start_daemon(
        MHD_USE_THREAD_PER_CONNECTION | MHD_USE_INTERNAL_POLLING_THREAD | MHD_USE_ITC | MHD_USE_ERROR_LOG, 0, NULL,
        NULL, handler, NULL, MHD_OPTION_SOCK_ADDR, (struct sockaddr *)&sa, MHD_OPTION_CONNECTION_LIMIT,
        (unsigned)MAX_CONN, MHD_OPTION_PER_IP_CONNECTION_LIMIT, (unsigned)MAX_PER_IP, MHD_OPTION_CONNECTION_TIMEOUT,
        (unsigned)CONN_TIMEOUT_S, MHD_OPTION_CONNECTION_MEMORY_LIMIT, (size_t)CONN_MEM,
        /* a restarted towview (systemd's Restart=) binds its port at once, TIME_WAIT or not */
        MHD_OPTION_LISTENING_ADDRESS_REUSE, (unsigned)1, MHD_OPTION_END);
    if (d == NULL) {
        fprintf(stderr, "towview: cannot serve on %s:%ld\n", addr, port);
        return TOW_EXIT_RUNTIME;
    }
    struct sigaction sg;
    memset(&sg, 0, sizeof sg);
    sg.sa_handler = on_signal;
    sigaction(SIGINT, &sg, NULL);
    sigaction(SIGTERM, &sg, NULL);
    signal(SIGPIPE, SIG_IGN);
    fprintf(stderr, "towview: serving http://%s:%ld/ from %s%s\n", addr, port, G.iface ? G.iface : G.log,
            (G.log && !sets_in_log && G.have_cfg) ? " (advising: the log holds no advisory frames)" : "");
    pthread_t th;
    pthread_create(&th, NULL, G.iface ? bus_thread : log_thread, G.iface ? (void *)&sc : (void *)&sets_in_log);
    while (!G.stop) pause();
    pthread_mutex_lock(&G.mu);
    pthread_cond_broadcast(&G.cv);
    pthread_mutex_unlock(&G.mu);
    pthread_join(th, NULL);
    MHD_stop_daemon(d);
    fprintf(stderr, "towview: %llu sets shown, %u incomplete\n", (unsigned long long)G.disp.sets, G.disp.incomplete);
    return TOW_EXIT_OK;
}
