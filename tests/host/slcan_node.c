/* slcan_node.c - an SLCAN adapter on a pseudo-terminal, for the real
 * peers' tests (tests/host/test_slcan.sh): the host's side of the line is
 * the pty's slave, whose path is the first line on stdout; this side runs
 * hal/tow_slcan.c byte by byte, sends back each line's reply, and, as its
 * "bus", answers every frame put on it with the same frame, its id one
 * higher (the kind's largest id wraps to 0), encoded as a frame received.
 * When the slave is closed (EIO) or after --seconds S, the counters and the
 * events as one line of JSON on stdout, and exit 0.
 *   slcan_node [--seconds S]
 */
#define _DEFAULT_SOURCE /* cfmakeraw */
#define _XOPEN_SOURCE 600
#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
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

int main(int argc, char **argv)
{
    double seconds = 60;
    if (argc == 3 && !strcmp(argv[1], "--seconds")) seconds = atof(argv[2]);
    const int m = posix_openpt(O_RDWR | O_NOCTTY);
    if (m < 0 || grantpt(m) != 0 || unlockpt(m) != 0) {
        perror("slcan_node: pty");
        return 1;
    }
    const char *slave = ptsname(m);
    /* raw on the slave, as a serial port: no CR to NL, no echo */
    const int sfd = open(slave, O_RDWR | O_NOCTTY);
    struct termios tio;
    if (sfd < 0 || tcgetattr(sfd, &tio) != 0) {
        perror("slcan_node: slave");
        return 1;
    }
    cfmakeraw(&tio);
    (void)tcsetattr(sfd, TCSANOW, &tio);
    printf("%s\n", slave);
    fflush(stdout);
    close(sfd); /* the peer opens it; EIO here once it has closed it again */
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
            tow_slcan_frame_t f = s.frame;
            f.id = f.id == ((f.flags & TOW_SLCAN_EXT) ? 0x1FFFFFFFu : 0x7FFu) ? 0 : f.id + 1;
            char line[TOW_SLCAN_OUT_MAX];
            const int len = tow_slcan_encode(&f, line);
            if (len > 0 && put(m, line, (size_t)len) == 0) ++echoed;
        }
    }
done:
    printf("{\"lines\": %u, \"frames\": %u, \"refused\": %u, \"malformed\": %u, \"overflows\": %u, \"echoed\": %lu, "
           "\"opens\": %lu, \"closes\": %lu, \"bitrates\": %lu, \"queries\": %lu, \"bitrate_bps\": %u, \"open\": %d}\n",
           s.stats.lines, s.stats.frames, s.stats.refused, s.stats.malformed, s.stats.overflows, echoed,
           events[TOW_SLCAN_OPEN], events[TOW_SLCAN_CLOSE], events[TOW_SLCAN_BITRATE], events[TOW_SLCAN_QUERY],
           s.bitrate_bps, s.open);
    return 0;
}
