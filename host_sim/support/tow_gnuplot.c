/* tow_gnuplot.c - one gnuplot run (tow_gnuplot.h). */
#define _GNU_SOURCE
#include "tow_gnuplot.h"

#include <dirent.h>
#include <errno.h>
#include <spawn.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

extern char **environ;

int tow_gp_open(tow_gp_t *g, const char *prog)
{
    g->prog = prog;
    snprintf(g->dir, sizeof g->dir, "/tmp/%s-XXXXXX", prog);
    if (mkdtemp(g->dir) == NULL) {
        fprintf(stderr, "%s: cannot make a temporary directory: %s\n", prog, strerror(errno));
        return -1;
    }
    snprintf(g->path, sizeof g->path, "%s/plot.gp", g->dir);
    g->f = fopen(g->path, "w");
    if (g->f == NULL) {
        fprintf(stderr, "%s: %s: %s\n", prog, g->path, strerror(errno));
        rmdir(g->dir);
        return -1;
    }
    return 0;
}

FILE *tow_gp_data(const tow_gp_t *g, const char *name)
{
    char path[192];
    snprintf(path, sizeof path, "%s/%s", g->dir, name);
    return fopen(path, "w");
}

int tow_gp_run(tow_gp_t *g)
{
    int status = 0;
    pid_t pid;
    char *argv[] = {(char *)"gnuplot", g->path, NULL};
    if (!(fclose(g->f) == 0 && posix_spawnp(&pid, "gnuplot", NULL, NULL, argv, environ) == 0 &&
          waitpid(pid, &status, 0) == pid && WIFEXITED(status) && WEXITSTATUS(status) == 0)) {
        fprintf(stderr, "%s: gnuplot failed (script kept: %s)\n", g->prog, g->path);
        return -1;
    }
    DIR *d = opendir(g->dir);
    if (d != NULL) {
        const struct dirent *e;
        char path[512];
        while ((e = readdir(d)) != NULL) {
            if (e->d_name[0] == '.') continue;
            snprintf(path, sizeof path, "%s/%s", g->dir, e->d_name);
            unlink(path);
        }
        closedir(d);
    }
    rmdir(g->dir);
    return 0;
}

void tow_gp_str(FILE *f, const char *s)
{
    fputc('\'', f);
    for (; *s; ++s) {
        if (*s == '\'') fputc('\'', f);
        fputc(*s, f);
    }
    fputc('\'', f);
}
