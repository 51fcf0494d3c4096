/* slcan_node.c - an SLCAN adapter on a pseudo-terminal or a socket, for the
 * real peers' tests: with no --listen the host's side of the line is the
 * pty's slave, whose path is the first line on stdout (python-can,
 * tests/host/test_slcan.sh); with --listen PATH it is the one client of a
 * Unix socket at PATH (a VM's serial port, where Linux's slcan driver is
 * the host: tests/vm/test_slcan.sh). This side runs
 * hal/tow_slcan.c byte by byte, sends back each line's reply, and, as its
 * "bus", answers every frame put on it with the same frame, its id one
 * higher (the kind's largest id wraps to 0), encoded as a frame received.
 * When the host has gone (EIO, end of file) or after --seconds S, the
 * counters and the events as one line of JSON on stdout, and exit 0.
 * --record FILE: each frame put on the bus, a line "ID#DATA" as candump -L
 * writes it (ID 3 hex digits, or 8 for a 29-bit one; DATA 2 a byte; a
 * remote frame "ID#R" and its DLC).
 *   slcan_node [--seconds S] [--listen PATH] [--record FILE]
 */
#define _DEFAULT_SOURCE /* cfmakeraw */
#define _XOPEN_SOURCE 600
#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#include "tow_slcan.h"

static int put(int fd, const char *p, size_t n)
{
    while (n > 0) {
        const ssize_t w = write(fd, p, n);
        if (w < 0 && errno == EINTR) continue;
        if (w < 0) return -1;
        p += w, n -= (size_t)w;
    }
    return 0;
}

/* the pty: its master, the slave's path printed (raw, as a serial port) */
static int open_pty(void)
{
    const int m = posix_openpt(O_RDWR | O_NOCTTY);
    if (m < 0 || grantpt(m) != 0 || unlockpt(m) != 0) {
        perror("slcan_node: pty");
        return -1;
    }
    const char *slave = ptsname(m);
    const int sfd = open(slave, O_RDWR | O_NOCTTY);
    struct termios tio;
    if (sfd < 0 || tcgetattr(sfd, &tio) != 0) {
        perror("slcan_node: slave");
        return -1;
    }
    cfmakeraw(&tio); /* no CR to NL, no echo */
    (void)tcsetattr(sfd, TCSANOW, &tio);
    printf("%s\n", slave);
    fflush(stdout);
    close(sfd); /* the peer opens it; EIO here once it has closed it again */
    return m;
}

/* a Unix socket at path: its first client */
static int open_listen(const char *path, double seconds)
{
    struct sockaddr_un a;
    memset(&a, 0, sizeof a);
    a.sun_family = AF_UNIX;
    if (strlen(path) >= sizeof a.sun_path) {
        fprintf(stderr, "slcan_node: %s: path too long\n", path);
        return -1;
    }
    strcpy(a.sun_path, path);
    const int l = socket(AF_UNIX, SOCK_STREAM, 0);
    if (l < 0 || bind(l, (struct sockaddr *)&a, sizeof a) != 0 || listen(l, 1) != 0) {
        perror("slcan_node: listen");
        return -1;
    }
    printf("%s\n", path);
    fflush(stdout);
    struct pollfd p = {l, POLLIN, 0};
    if (poll(&p, 1, (int)(seconds * 1000)) != 1) {
        fprintf(stderr, "slcan_node: %s: no client within %.0f s\n", path, seconds);
        return -1;
    }
    const int c = accept(l, NULL, NULL);
    close(l);
    return c;
}

int main(int argc, char **argv)
{
    double seconds = 60;
    const char *listen_path = NULL, *record = NULL;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (!strcmp(argv[i], "--seconds")) seconds = atof(argv[i + 1]);
        else if (!strcmp(argv[i], "--listen")) listen_path = argv[i + 1];
        else if (!strcmp(argv[i], "--record")) record = argv[i + 1];
    }
    const int m = listen_path ? open_listen(listen_path, seconds) : open_pty();
    if (m < 0) return 1;
    FILE *rec = record ? fopen(record, "w") : NULL;
    if (record && !rec) {
        perror(record);
        return 1;
    }
    tow_slcan_t s;
    tow_slcan_init(&s);
    unsigned long events[TOW_SLCAN_OVERFLOW + 1] = {0}, echoed = 0;
    int opened = 0;
    const time_t end = time(NULL) + (time_t)seconds;
    while (time(NULL) < end) {
        struct pollfd p = {m, POLLIN, 0};
        const int r = poll(&p, 1, 200);
        if (r < 0 && errno == EINTR) continue;
        if (r <= 0) continue;
        if ((p.revents & POLLHUP) && !(p.revents & POLLIN)) { /* what the peer wrote last is read first */
            if (opened) break; /* the peer came and went */
            usleep(20000);     /* not opened yet: the hang-up of no slave at all */
            continue;
        }
        unsigned char buf[256];
        const ssize_t n = read(m, buf, sizeof buf);
        if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
        if (n <= 0) break;
        opened = 1;
        for (ssize_t i = 0; i < n; ++i) {
            const tow_slcan_event_t e = tow_slcan_take(&s, buf[i]);
            if (e == TOW_SLCAN_NONE) continue;
            ++events[e];
            if (put(m, s.reply, s.reply_len) != 0) goto done;
            if (e != TOW_SLCAN_FRAME) continue;
            if (rec) {
                const tow_slcan_frame_t *g = &s.frame;
                fprintf(rec, (g->flags & TOW_SLCAN_EXT) ? "%08X#" : "%03X#", (unsigned)g->id);
                if (g->flags & TOW_SLCAN_RTR) fprintf(rec, "R%u", (unsigned)g->dlc);
                for (int k = 0; !(g->flags & TOW_SLCAN_RTR) && k < g->dlc; ++k) fprintf(rec, "%02X", g->data[k]);
                fputc('\n', rec);
            }
            tow_slcan_frame_t f = s.frame;
            f.id = f.id == ((f.flags & TOW_SLCAN_EXT) ? 0x1FFFFFFFu : 0x7FFu) ? 0 : f.id + 1;
            char line[TOW_SLCAN_OUT_MAX];
            const int len = tow_slcan_encode(&f, line);
            if (len > 0 && put(m, line, (size_t)len) == 0) ++echoed;
        }
    }
done:
    if (rec) fclose(rec);
    printf("{\"lines\": %u, \"frames\": %u, \"refused\": %u, \"malformed\": %u, \"overflows\": %u, \"echoed\": %lu, "
           "\"opens\": %lu, \"closes\": %lu, \"bitrates\": %lu, \"queries\": %lu, \"bitrate_bps\": %u, \"open\": %d}\n",
           s.stats.lines, s.stats.frames, s.stats.refused, s.stats.malformed, s.stats.overflows, echoed,
           events[TOW_SLCAN_OPEN], events[TOW_SLCAN_CLOSE], events[TOW_SLCAN_BITRATE], events[TOW_SLCAN_QUERY],
           s.bitrate_bps, s.open);
    return 0;
}
