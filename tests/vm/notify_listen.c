/* notify_listen - systemd's side of sd_notify, stood in for in the vcan
 * test (issue 18): the daemon's READY / RELOADING / WATCHDOG / STOPPING
 * messages with the time they came, as systemd would see them.
 *
 *   notify_listen PATH            bind a datagram socket at PATH; print
 *                                 "SECONDS MESSAGE" (CLOCK_MONOTONIC, the
 *                                 message's newlines as '|') per datagram
 *                                 until SIGTERM
 *   notify_listen --send PATH T   send T there (the scenario's markers)
 */
#define _GNU_SOURCE
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <time.h>
#include <unistd.h>

int main(int argc, char **argv)
{
    struct sockaddr_un a;
    char buf[4096];
    int s = socket(AF_UNIX, SOCK_DGRAM, 0);
    if (argc < 2 || s < 0) return 2;
    memset(&a, 0, sizeof a);
    a.sun_family = AF_UNIX;
    if (strcmp(argv[1], "--send") == 0) {
        if (argc != 4) return 2;
        snprintf(a.sun_path, sizeof a.sun_path, "%s", argv[2]);
        return sendto(s, argv[3], strlen(argv[3]), 0, (struct sockaddr *)&a, sizeof a) < 0 ? 1 : 0;
    }
    snprintf(a.sun_path, sizeof a.sun_path, "%s", argv[1]);
    unlink(argv[1]);
    if (bind(s, (struct sockaddr *)&a, sizeof a) != 0) return 1;
    setvbuf(stdout, NULL, _IOLBF, 0);
    for (;;) {
        const ssize_t n = recv(s, buf, sizeof buf - 1, 0);
        struct timespec t;
        if (n < 0) continue;
        buf[n] = '\0';
        for (ssize_t i = 0; i < n; ++i)
            if (buf[i] == '\n') buf[i] = '|';
        clock_gettime(CLOCK_MONOTONIC, &t);
        printf("%.3f %s\n", (double)t.tv_sec + 1e-9 * (double)t.tv_nsec, buf);
    }
}
