/* tow_verdict.h - which model the measured damping favours: per measured
 * mode and model the distance of the measured damping from the prediction
 * in units of its interval (the 90 % interval's half on the prediction's
 * side, / 1.645: one standard deviation), and per model the chi-square of
 * those distances. Two sums per model:
 * - over every mode it predicts (chi2, dof): how well it fits on its own;
 * - over the modes every compared model predicts (chi2_compared, compared):
 *   the models weighed on the same measurements. A mode only some models
 *   predict (a heavy wire's own mode beside the body) cannot weigh between
 *   a model that predicts it and one that does not, so it stays out.
 * The verdict:
 * - "not enough data" when no mode is predicted by every compared model,
 *   or when the best model on those modes (after the next rule) and another of a different
 *   family (family[]: towid's are the drag laws, tow_md_drag: the paper,
 *   the lumped quasi-static light wire and the heavy wire share one, full
 *   drag with a light or heavy wire the other) are closer than TOW_VD_SEPARATE; within a family the best is
 *   named, and the chi-squares say how far the others are;
 * - where the best model's chi-square over every mode it predicts is above
 *   the 99 % point for that many (Wilson and Hilferty's approximation), the
 *   best on the compared modes of the others of its family whose own is
 *   not, and whose chi2_compared is not above the compared modes' 99 %
 *   point, takes its place (a family's models share the plane of symmetry's
 *   drag law and differ in modes only some predict: the paper's lateral
 *   ones, a heavy wire's own); "neither" when there is none;
 * - else the best model's key. Another family is never named in its
 *   place: that would be a drag law the compared modes did not favour. */
#ifndef TOW_VERDICT_H
#define TOW_VERDICT_H

#define TOW_VD_MODELS 5 /* towid's: tow_modes.h's TOW_MD_COUNT */
#define TOW_VD_SEPARATE 6.63 /* chi-square difference, one degree of freedom at 99 % */

typedef struct {
    double zeta, zeta_lo, zeta_hi;    /* the measurement and its 90 % interval */
    double pred[TOW_VD_MODELS];       /* each model's damping (NaN: none) */
} tow_vd_obs_t;

typedef struct {
    double chi2[TOW_VD_MODELS];       /* over every mode the model predicts */
    int dof[TOW_VD_MODELS];           /* how many */
    double limit99[TOW_VD_MODELS];    /* the 99 % point for that many */
    double chi2_compared[TOW_VD_MODELS]; /* over the modes every compared model predicts */
    int compared;                     /* how many */
    int best;                         /* -1: none */
    const char *verdict;              /* a key, "neither" or "not enough data" */
} tow_vd_t;

/* the distance of one measurement from one prediction, in standard deviations */
double tow_vd_distance(const tow_vd_obs_t *o, double pred);

/* the chi-square 99 % point for k degrees of freedom (k >= 1) */
double tow_vd_chi2_99(int k);

/* tow_vd_decide: over obs[0 .. n-1]; keys[m] names model m (a model with
 * keys[m] NULL is not compared), family[m] its family. Sets *v. */
void tow_vd_decide(const tow_vd_obs_t *obs, int n, const char *const keys[TOW_VD_MODELS],
                   const int family[TOW_VD_MODELS], tow_vd_t *v);

#endif
