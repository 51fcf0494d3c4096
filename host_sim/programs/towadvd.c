/* towadvd - the flight-computer daemon (docs/programs.md).
 *
 *   towadvd --iface IFACE --config FILE [--node-id N] [--quiet]
 *
 * Reads the docs/interface.md input frames from a SocketCAN interface (raw socket,
 * receive filter on the input ids, error frames on, kernel time stamps),
 * runs the firmware core (tow_app) and sends the advisory set at the
 * configured rate and on a change of command. Logs to stderr. Survives the
 * interface going down (reports it, keeps evaluating, resumes when it is
 * up), bus errors and bursts; bad frames are counted and never stop it.
 * SIGUSR1 prints the counters; SIGINT / SIGTERM print them and exit 0.
 * SIGHUP reloads FILE: the new file is read and validated first; on any
 * error the configuration in force stays and the error is logged (with its
 * FILE:LINE); otherwise it is in force from the next set, and the sets,
 * their schedule and message codes run on without a gap (tow_app_reconfigure).
 * Under systemd (Type=notify): READY=1 once the interface is open,
 * RELOADING=1 / READY=1 around a reload, STOPPING=1, and WATCHDOG=1 from the
 * loop every quarter of WatchdogSec, so a loop that hangs stops the pings
 * (libsystemd's sd_notify; without NOTIFY_SOCKET they do nothing).
 * Exit 1: cannot open the interface; 2: usage; 3: configuration error.
 * Memory is fixed after start-up: one static tow_app_t, no allocation.
 */
#define _GNU_SOURCE
#include <errno.h>
#include <getopt.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <systemd/sd-daemon.h>

#include "hal_socketcan.h"
#include "tow_cli.h"
#include "tow_table.h"
#include "tow_ini.h"
#include "tow_loop.h"

static volatile sig_atomic_t stop_sig, dump_req, reload_req;
static struct timespec t_start;

static void on_signal(int s)
{
    if (s == SIGUSR1)
        dump_req = 1;
    else if (s == SIGHUP)
        reload_req = 1;
    else
        stop_sig = s;
}

static uint32_t mono_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (uint32_t)((t.tv_sec - t_start.tv_sec) * 1000 + (t.tv_nsec - t_start.tv_nsec) / 1000000);
}

static void logf_(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static void logf_(const char *fmt, ...)
{
    va_list ap;
    fprintf(stderr, "towadvd %9.3f: ", mono_ms() / 1000.0);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
}

/* SIGHUP: the file again, in force only when it loads and validates whole */
static void reload(tow_app_t *app, const char *path, tow_config_t *cfg, int node)
{
    static tow_config_t next;
    char err[512];
    tow_cfg_err_t ce;
    (void)sd_notify(0, "RELOADING=1");
    if (tow_ini_load(path, &next, err, sizeof err) != 0) {
        logf_("reload refused: %s; the configuration in force stays", err);
    } else if (tow_app_reconfigure(app, &next, &ce) != TOW_OK) {
        logf_("reload refused: %s: %s; the configuration in force stays", path, tow_config_error_text(ce));
    } else {
        *cfg = next;
        logf_("reloaded %s: %.1f Hz, margin %.3f%s", path, (double)cfg->rate_hz, (double)cfg->margin,
              (cfg->node_id > 0.0f && (int)cfg->node_id != node) ? " (node_id is not reloaded: restart for it)" : "");
    }
    (void)sd_notify(0, "READY=1");
}

static void dump(const tow_app_t *app, const hal_can_t *can, const tow_loop_stats_t *st, const char *why)
{
    const tow_rx_state_t *x = &app->rx;
    logf_("%s: rx used %u unknown_id %u bad_dlc %u bad_type %u bad_service %u repeat %u nan %u range %u"
          " foreign %u conflict %u gaps %u;"
          " sets %u (on change %u) failed %u; driver rx %u tx %u tx_dropped %u overflows %u error_frames %u down %u",
          why, x->count[TOW_RX_OK], x->count[TOW_RX_UNKNOWN_ID], x->count[TOW_RX_BAD_DLC], x->count[TOW_RX_BAD_TYPE],
          x->count[TOW_RX_BAD_SERVICE], x->count[TOW_RX_REPEAT], x->count[TOW_RX_NOT_FINITE], x->count[TOW_RX_RANGE],
          x->count[TOW_RX_FOREIGN], x->count[TOW_RX_CONFLICT], x->gaps, st->sets_sent, app->sets_on_change, st->sets_failed, can->stats.rx_frames, can->stats.tx_frames,
          can->stats.tx_dropped, can->stats.rx_overflows, can->stats.rx_error_frames, can->stats.down_events);
}

static void usage(FILE *f)
{
    fprintf(f, "Usage: towadvd --iface IFACE --config FILE [--node-id N] [--quiet]\n"
               "The flight-computer daemon: reads the inputs on a SocketCAN interface, sends the advisory sets.\n"
               "  -i, --iface IFACE   SocketCAN interface (can0, vcan0); required\n"
               "  -c, --config FILE   configuration (INI); required\n"
               "  -n, --node-id N     CANaerospace node-ID of our frames, 0..255 (default: [can] node_id, else 0x50)\n"
               "  -q, --quiet         log only errors (default: also start, stop and command changes)\n"
               "  -h, --help          this text\n"
               "  -V, --version       the version and the wire table's CRC\n");
}

/* ---- the daemon's state and its steps ---- */

typedef struct {
    const char *iface, *cfgp;
    int node, quiet; /* node -1: the config's node_id, else 0x50 */
} args_t;

typedef struct {
    tow_app_t app;
    tow_config_t cfg;
    hal_socketcan_t sc;
    tow_loop_stats_t st;
    int was_down, bit_logged;
    tow_cmd_t last_cmd;
    uint32_t next_link_check, foreign_logged;
    int wd_on;
    uint32_t wd_ms, wd_next; /* the watchdog: a ping every wd_ms, the next at wd_next */
} daemon_t;

/* the command line into *a: -1 to go on, else the exit code */
static int parse_args(int argc, char **argv, args_t *a)
{
    static const struct option opts[] = {
        {"iface", required_argument, 0, 'i'}, {"config", required_argument, 0, 'c'},
        {"node-id", required_argument, 0, 'n'}, {"quiet", no_argument, 0, 'q'},
        {"help", no_argument, 0, 'h'}, {"version", no_argument, 0, 'V'}, {0, 0, 0, 0}};
    int c;
    a->iface = a->cfgp = NULL;
    a->node = -1;
    a->quiet = 0;
    opterr = 0;
    while ((c = getopt_long(argc, argv, ":i:c:n:qhV", opts, NULL)) != -1) {
        char *e;
        long v;
        switch (c) {
        case 'i': a->iface = optarg; break;
        case 'c': a->cfgp = optarg; break;
        case 'n':
            v = strtol(optarg, &e, 0);
            if (*optarg == '\0' || *e || v < 0 || v > 255) {
                fprintf(stderr, "towadvd: --node-id must be 0..255\n");
                return TOW_EXIT_USAGE;
            }
            a->node = (int)v;
            break;
        case 'q': a->quiet = 1; break;
        case 'h': usage(stdout); return TOW_EXIT_OK;
        case 'V': tow_cli_version("towadvd"); return TOW_EXIT_OK;
        default: usage(stderr); return TOW_EXIT_USAGE;
        }
    }
    if (!a->iface || !a->cfgp || optind < argc) {
        usage(stderr);
        return TOW_EXIT_USAGE;
    }
    return -1;
}

/* the configuration, the core and the socket: -1 to go on, else the exit code */
static int start(daemon_t *d, args_t *a)
{
    char err[512];
    if (tow_ini_load(a->cfgp, &d->cfg, err, sizeof err) != 0) {
        fprintf(stderr, "towadvd: %s\n", err);
        return TOW_EXIT_CONFIG;
    }
    if (a->node < 0) a->node = d->cfg.node_id > 0.0f ? (int)d->cfg.node_id : 0x50;
    tow_cfg_err_t ce;
    if (tow_app_init(&d->app, &d->cfg, (uint8_t)a->node, &ce) != TOW_OK) {
        fprintf(stderr, "towadvd: %s: %s\n", a->cfgp, tow_config_error_text(ce));
        return TOW_EXIT_CONFIG;
    }
    uint32_t ids[TOW_IN_COUNT]; /* the receive filter: every input's id */
    for (int i = 0; i < TOW_IN_COUNT; ++i) ids[i] = tow_inputs[i].can_id;
    if (hal_socketcan_open(&d->sc, a->iface, ids, sizeof ids / sizeof ids[0], err, sizeof err) != 0) {
        fprintf(stderr, "towadvd: %s\n", err);
        return TOW_EXIT_RUNTIME;
    }
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal; /* no SA_RESTART: poll returns EINTR and the loop looks */
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    sigaction(SIGUSR1, &sa, NULL);
    sigaction(SIGHUP, &sa, NULL);
    logf_("started on %s, config %s, %.1f Hz, node-ID %d", a->iface, a->cfgp, (double)d->cfg.rate_hz, a->node);
    /* the watchdog: a ping every quarter of WatchdogSec, from the loop
     * itself (systemd asks for half; a quarter leaves the loop's own poll
     * wait of up to 200 ms inside that half) */
    uint64_t wd_usec = 0;
    d->wd_on = sd_watchdog_enabled(0, &wd_usec) > 0 && wd_usec >= 4000u;
    d->wd_ms = d->wd_on ? (uint32_t)(wd_usec / 4000u) : 0u;
    d->wd_next = 0;
    if (d->wd_on) logf_("watchdog on: a ping every %u ms", (unsigned)d->wd_ms);
    (void)sd_notifyf(0, "READY=1\nSTATUS=advising on %s at %.1f Hz", a->iface, (double)d->cfg.rate_hz);
    d->last_cmd = TOW_CMD_COUNT;
    return -1;
}

/* the link going down and coming back, once each */
static void watch_link(daemon_t *d, const char *iface)
{
    if (d->st.link_down && !d->was_down) {
        d->was_down = 1;
        logf_("interface %s is down: evaluating on, sets not sent", iface);
    }
    const uint32_t now = mono_ms();
    if (d->was_down && (int32_t)(now - d->next_link_check) >= 0) {
        d->next_link_check = now + 100;
        if (d->sc.base.is_up(&d->sc.base) == 1) {
            d->was_down = 0;
            d->st.link_down = 0;
            logf_("interface %s is up again: sending", iface);
        }
    }
}

/* what the log says once: the built-in test's failure, each new foreign
 * (input, node), each change of command */
static void log_news(daemon_t *d, int quiet)
{
    if (d->app.adv.bit.failed && !d->bit_logged) {
        d->bit_logged = 1;
        logf_("built-in test FAILED (wire table CRC-32 %08x, recorded %08x; or the configuration changed in "
              "memory): broadcasting INVALID with flag 20",
              (unsigned)tow_table_crc32(), (unsigned)tow_wire_tbl_crc32);
    }
    for (; d->foreign_logged < d->app.rx.n_foreign; ++d->foreign_logged) {
        const tow_rx_state_t *x = &d->app.rx;
        const int w = x->foreign[d->foreign_logged].which;
        const unsigned who = (unsigned)x->foreign[d->foreign_logged].node;
        if (x->foreign[d->foreign_logged].conflict) {
            logf_("node %u also sends %s (id %u), taken from node %u: a conflict, %s INVALID until one node "
                  "is alone for %.0f ms",
                  who, tow_inputs[w].csv, (unsigned)tow_inputs[w].can_id, (unsigned)x->src[w].node,
                  tow_inputs[w].csv, (double)d->cfg.stale_ms);
        } else {
            logf_("node %u sends %s (id %u), bound to node %.0f: ignored", who, tow_inputs[w].csv,
                  (unsigned)tow_inputs[w].can_id, (double)d->cfg.node_in[w]);
        }
    }
    if (!quiet && d->app.last.command != d->last_cmd && d->app.sets_sent > 0) {
        d->last_cmd = d->app.last.command;
        logf_("command %s (flags 0x%06x, s %.1f m, s_min %.1f m, s_max %.1f m)", tow_cmd_name(d->last_cmd),
              (unsigned)d->app.last.flags, (double)d->app.last.cable_m, (double)d->app.last.s_min_m,
              (double)d->app.last.s_max_m);
    }
}

/* one pass of the loop: receive and advise, the watchdog, a reload, errors */
static void step(daemon_t *d, const args_t *a)
{
    /* poll waits at most 200 ms, or less under a short WatchdogSec */
    const int wait_ms = (d->wd_on && d->wd_ms < 400u) ? (int)(d->wd_ms / 2u + 1u) : 200;
    int r = tow_loop_once(&d->app, &d->sc.base, mono_ms, wait_ms, &d->st);
    if (d->wd_on && (int32_t)(mono_ms() - d->wd_next) >= 0) {
        d->wd_next = mono_ms() + d->wd_ms;
        (void)sd_notify(0, "WATCHDOG=1");
    }
    if (reload_req) {
        reload_req = 0;
        reload(&d->app, a->cfgp, &d->cfg, a->node);
    }
    if (r < 0 && r != -EINTR && r != -ENETDOWN && r != -EAGAIN) logf_("receive error: %s (continuing)", strerror(-r));
    if (r < 0 && r != -EINTR) {
        /* a socket that keeps reporting an error must not spin the CPU:
         * wait a little (well under a period) before trying again */
        const struct timespec pause = {0, 20 * 1000000L};
        nanosleep(&pause, NULL);
    }
    watch_link(d, a->iface);
    log_news(d, a->quiet);
    if (dump_req) {
        dump_req = 0;
        dump(&d->app, &d->sc.base, &d->st, "counters");
    }
}

int main(int argc, char **argv)
{
    static daemon_t d; /* fixed memory: the core, the configuration, the socket */
    args_t a;
    int rc = parse_args(argc, argv, &a);
    if (rc >= 0) return rc;
    clock_gettime(CLOCK_MONOTONIC, &t_start);
    rc = start(&d, &a);
    if (rc >= 0) return rc;
    while (!stop_sig) step(&d, &a);
    (void)sd_notify(0, "STOPPING=1");
    dump(&d.app, &d.sc.base, &d.st, stop_sig == SIGINT ? "SIGINT, exiting" : "SIGTERM, exiting");
    hal_socketcan_close(&d.sc);
    return TOW_EXIT_OK;
}
