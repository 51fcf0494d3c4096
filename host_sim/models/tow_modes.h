/* tow_modes.h - the oscillatory modes each model predicts for the body at
 * one flight condition (cable length, airspeed, density), in seconds:
 * frequency and damping ratio, named as tow_lm_name_modes names them.
 * What towid sets beside each measured mode (SPEC's flight-test
 * identification): the paper ((39), the quasi-static light wire), the
 * lumped model with quasi-static drag and a light wire, with full drag and
 * a light wire, and with quasi-static drag and the configuration's heavy
 * wire (its weight and its inertia; only where the wire has mass), and
 * with full drag and that heavy wire.
 * Host code: double, allocates per call (the lumped model's). */
#ifndef TOW_MODES_H
#define TOW_MODES_H

#include <complex.h>

#include "tow_config.h"
#include "tow_lumped.h"

typedef enum {
    TOW_MD_PAPER = 0,       /* sextic (39) */
    TOW_MD_LUMPED_QS,       /* lumped, quasi-static drag, light wire */
    TOW_MD_LUMPED_FULL,     /* lumped, full drag, light wire */
    TOW_MD_HEAVY,           /* lumped, quasi-static drag, the config's wire mass */
    TOW_MD_HEAVY_FULL,      /* lumped, full drag, the config's wire mass */
    TOW_MD_COUNT
} tow_md_model_t;

/* the JSON keys of SPEC's "predicted" object, by model */
extern const char *const tow_md_key[TOW_MD_COUNT];
/* each model's drag law (TOW_LM_QUASI_STATIC or TOW_LM_FULL): the verdict's families */
extern const int tow_md_drag[TOW_MD_COUNT];
/* the drag laws' names in the verdict ("quasi-static", "full") */
const char *tow_md_drag_name(int drag);

#define TOW_MD_MAX 8 /* modes a model predicts at most (three, and a heavy wire's mixed ones) */

typedef struct {
    const char *name; /* "pendulum", "bowing", "pitching", "body" (a heavy wire's mixed body mode) */
    double f_hz, zeta;
} tow_md_pred_t;

/* tow_md_predict: the body's oscillatory modes by model at (cable_m,
 * tas_mps, rho_kgm3) with `segments` wire segments, into out[0 .. *n-1].
 * Returns 0; 1 when the model does not apply (TOW_MD_HEAVY and a wire
 * without mass; *n = 0); -1 when the model fails there (no steady shape,
 * LAPACK; *n = 0). A mode the model does not have is simply absent. */
int tow_md_predict(const tow_config_t *cfg, tow_md_model_t model, double cable_m, double tas_mps, double rho_kgm3,
                   int segments, tow_md_pred_t out[TOW_MD_MAX], int *n);

/* tow_md_name_roots: the body's oscillatory modes among the eigenvalues
 * lam[0 .. cnt-1] (tau units) of model m at cable_m, with their body
 * shares (used for quasi-static drag, as tow_lm_name_modes does), into
 * out[0 .. *n-1]; lam NULL: sextic (39)'s own. 0, or -1 (LAPACK, memory). */
int tow_md_name_roots(const tow_lm_t *m, double cable_m, const double complex *lam, const double *share, int cnt,
                      tow_md_pred_t out[TOW_MD_MAX], int *n);

#endif
