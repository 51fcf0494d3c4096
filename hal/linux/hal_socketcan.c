/* hal_socketcan.c - SocketCAN raw socket driver (see hal_socketcan.h). */
#define _GNU_SOURCE
#include "hal_socketcan.h"

#include <errno.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <stdio.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#ifndef SO_RXQ_OVFL
#define SO_RXQ_OVFL 40
#endif

static int sc_send(hal_can_t *b, const tow_can_frame_t *f)
{
    hal_socketcan_t *h = (hal_socketcan_t *)b;
    struct can_frame cf;
    memset(&cf, 0, sizeof cf);
    cf.can_id = f->id & CAN_SFF_MASK;
    cf.can_dlc = f->dlc;
    memcpy(cf.data, f->data, sizeof cf.data);
    ssize_t n = write(h->fd, &cf, sizeof cf);
    if (n != (ssize_t)sizeof cf) {
        int e = (n < 0) ? errno : EIO;
        b->stats.tx_dropped++;
        return -e;
    }
    b->stats.tx_frames++;
    return 0;
}

static int sc_recv(hal_can_t *b, tow_can_frame_t *f, int timeout_ms, uint64_t *t_us)
{
    hal_socketcan_t *h = (hal_socketcan_t *)b;
    struct pollfd p = {h->fd, POLLIN, 0};
    for (;;) {
        int r = poll(&p, 1, timeout_ms);
        if (r < 0) return -errno;
        if (r == 0) return 0;
        struct can_frame cf;
        struct iovec iov = {&cf, sizeof cf};
        char ctrl[CMSG_SPACE(sizeof(struct timeval)) + CMSG_SPACE(sizeof(uint32_t))];
        struct msghdr m;
        memset(&m, 0, sizeof m);
        m.msg_iov = &iov;
        m.msg_iovlen = 1;
        m.msg_control = ctrl;
        m.msg_controllen = sizeof ctrl;
        ssize_t n = recvmsg(h->fd, &m, MSG_DONTWAIT);
        if (n < 0) {
            if (errno == EAGAIN) continue;
            if (errno == ENETDOWN) b->stats.down_events++;
            return -errno;
        }
        if (n != (ssize_t)sizeof cf) continue; /* not a classic frame: ignore */
        *t_us = 0;
        for (struct cmsghdr *c = CMSG_FIRSTHDR(&m); c; c = CMSG_NXTHDR(&m, c)) {
            if (c->cmsg_level != SOL_SOCKET) continue;
            if (c->cmsg_type == SO_TIMESTAMP) {
                struct timeval tv;
                memcpy(&tv, CMSG_DATA(c), sizeof tv);
                *t_us = (uint64_t)tv.tv_sec * 1000000u + (uint64_t)tv.tv_usec;
            } else if (c->cmsg_type == SO_RXQ_OVFL) {
                uint32_t drops;
                memcpy(&drops, CMSG_DATA(c), sizeof drops);
                b->stats.rx_overflows += drops - h->last_ovfl; /* cumulative in the kernel */
                h->last_ovfl = drops;
            }
        }
        if (cf.can_id & CAN_ERR_FLAG) {
            b->stats.rx_error_frames++;
            continue;
        }
        if (cf.can_id & (CAN_EFF_FLAG | CAN_RTR_FLAG)) continue; /* the filter passes neither */
        f->id = cf.can_id & CAN_SFF_MASK;
        f->dlc = cf.can_dlc > 8 ? 8 : cf.can_dlc;
        memcpy(f->data, cf.data, sizeof f->data);
        b->stats.rx_frames++;
        return 1;
    }
}

static int sc_is_up(hal_can_t *b)
{
    hal_socketcan_t *h = (hal_socketcan_t *)b;
    struct ifreq ifr;
    memset(&ifr, 0, sizeof ifr);
    snprintf(ifr.ifr_name, sizeof ifr.ifr_name, "%s", h->iface);
    if (ioctl(h->fd, SIOCGIFFLAGS, &ifr) < 0) return -errno;
    return (ifr.ifr_flags & IFF_UP) && (ifr.ifr_flags & IFF_RUNNING) ? 1 : 0;
}

int hal_socketcan_open(hal_socketcan_t *h, const char *iface, const uint32_t *ids, size_t nids,
                       char *msg, size_t msglen)
{
    memset(h, 0, sizeof *h);
    h->fd = -1;
    h->base.send = sc_send;
    h->base.recv = sc_recv;
    h->base.is_up = sc_is_up;
    if (strlen(iface) >= sizeof h->iface || nids > 32) {
        snprintf(msg, msglen, "interface name too long or too many ids");
        return -EINVAL;
    }
    memcpy(h->iface, iface, strlen(iface) + 1); /* length checked above */
    int fd = socket(PF_CAN, SOCK_RAW, CAN_RAW);
    if (fd < 0) {
        int e = errno;
        snprintf(msg, msglen, "socket(PF_CAN, SOCK_RAW, CAN_RAW): %s (no SocketCAN in this kernel?)", strerror(e));
        return -e;
    }
    struct ifreq ifr;
    memset(&ifr, 0, sizeof ifr);
    snprintf(ifr.ifr_name, sizeof ifr.ifr_name, "%s", iface);
    if (ioctl(fd, SIOCGIFINDEX, &ifr) < 0) {
        int e = errno;
        snprintf(msg, msglen, "no such interface %s: %s", iface, strerror(e));
        close(fd);
        return -e;
    }
    h->ifindex = ifr.ifr_ifindex;
    struct can_filter flt[32];
    for (size_t i = 0; i < nids; ++i) {
        flt[i].can_id = ids[i];
        flt[i].can_mask = CAN_SFF_MASK | CAN_EFF_FLAG | CAN_RTR_FLAG; /* exactly this 11-bit data frame */
    }
    can_err_mask_t em = CAN_ERR_MASK; /* every error class */
    int on = 1;
    struct {
        int level, opt;
        const void *v;
        socklen_t len;
        const char *what;
    } opts[] = {
        {SOL_CAN_RAW, CAN_RAW_FILTER, flt, (socklen_t)(nids * sizeof flt[0]), "CAN_RAW_FILTER"},
        {SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &em, sizeof em, "CAN_RAW_ERR_FILTER"},
        {SOL_SOCKET, SO_TIMESTAMP, &on, sizeof on, "SO_TIMESTAMP"},
        {SOL_SOCKET, SO_RXQ_OVFL, &on, sizeof on, "SO_RXQ_OVFL"},
    };
    for (size_t i = 0; i < sizeof opts / sizeof opts[0]; ++i) {
        if (setsockopt(fd, opts[i].level, opts[i].opt, opts[i].v, opts[i].len) < 0) {
            int e = errno;
            snprintf(msg, msglen, "setsockopt %s: %s", opts[i].what, strerror(e));
            close(fd);
            return -e;
        }
    }
    struct sockaddr_can addr;
    memset(&addr, 0, sizeof addr);
    addr.can_family = AF_CAN;
    addr.can_ifindex = h->ifindex;
    if (bind(fd, (struct sockaddr *)&addr, sizeof addr) < 0) {
        int e = errno;
        snprintf(msg, msglen, "bind to %s: %s", iface, strerror(e));
        close(fd);
        return -e;
    }
    h->fd = fd;
    return 0;
}

void hal_socketcan_close(hal_socketcan_t *h)
{
    if (h->fd >= 0) close(h->fd);
    h->fd = -1;
}
