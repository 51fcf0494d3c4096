/* tow_table.h - wire coefficient tables over (phi, sigma) and their lookup.
 *
 * The generated tables (tow_wire_table.c, made by towgen, host_sim/programs/towgen.c) hold five
 * functions of the wire coefficients of R&M 1312 on a grid that is uniform
 * in phi and in ln(sigma):
 *   TOW_Q_A1 ln a1, TOW_Q_B2 ln b2, TOW_Q_P ln P, TOW_Q_B ln B, and
 *   TOW_Q_T  t = p / (p + q) = p / (B - A), as it is.
 * Logarithms because a1, b2, P, B follow power laws in sigma (b2 ~ 12 /
 * sigma^3 for short wires): ln f is smooth, so a 4x4-point Lagrange cubic
 * reaches 1e-5 relative where the raw values would not. p changes sign
 * (b1 < 0 for long wires above phi ~ 12 deg), so it is carried as the
 * bounded fraction t. The rest is derived without cancellation:
 * A = P / B, p = t (B - A), q = (1 - t)(B - A), a2 b1 = p q, and beta in
 * closed form (asinh(sigma + tan phi) - asinh(tan phi), eq (5)).
 * Where p (or q) passes through zero its error is judged against B - A,
 * since a relative error has no meaning at a zero.
 *
 * Envelope: phi in [0, 60] deg, sigma in [0.3, 300]. Outside it the lookup
 * returns a status and leaves the output as NaN; it never clamps.
 */
#ifndef TOW_TABLE_H
#define TOW_TABLE_H

#include "tow_port.h"

/* Grid: the generator reads these, so changing them and running
 * `make tables` is the whole of a grid change. The table reaches one or two
 * steps beyond the envelope (phi to 64 deg, sigma one step below and two
 * above) so the interpolation stencil stays centred up to the envelope's
 * edges and the columns split into whole blocks of TOW_BLK. */
#define TOW_TBL_NP 33                     /* phi rows: 0 .. 64 deg */
#define TOW_TBL_PHI_STEP_DEG 2.0f
#define TOW_TBL_PHI_MAX_DEG 60.0f         /* envelope */
#define TOW_TBL_NU 40                     /* ln(sigma) columns: a multiple of TOW_BLK */
#define TOW_TBL_SIGMA_LO 0.3f             /* envelope */
#define TOW_TBL_SIGMA_HI 300.0f
#define TOW_TBL_PER_DECADE 12             /* columns per decade of sigma */
#define TOW_TBL_PAD_U 1                   /* columns below SIGMA_LO (two lie above SIGMA_HI) */
#define TOW_TBL_NQ 5

enum { TOW_Q_A1 = 0, TOW_Q_B2 = 1, TOW_Q_P = 2, TOW_Q_B = 3, TOW_Q_T = 4 };
/* the four logarithms come first: one run of four exponentials */
typedef char tow_q_logs_first[(TOW_Q_A1 == 0 && TOW_Q_B2 == 1 && TOW_Q_P == 2 && TOW_Q_B == 3) ? 1 : -1];

/* ln(sigma) of column 0 and the column step (natural log units). */
#define TOW_TBL_DU (0.19188209108283716f)  /* ln(10) / 12 */
#define TOW_TBL_U0 (-1.3958548954087733f)  /* ln 0.3 - DU */

/* The generated table (in flash on the target), laid out [phi][q][sigma] so
 * TOW_BLK neighbouring columns of one quantity are one contiguous run: the
 * scans and lookups work on blocks of four columns, which the host
 * compiler turns into packed SIMD and the Cortex-M4F runs as plain loads.
 * The scans read these smooth scaled values, not raw ones: raw values
 * interpolate far worse along phi near 60 deg on short wires
 * (docs/design.md, The core). */
#define TOW_BLK 4
extern const float tow_wire_tbl[TOW_TBL_NP][TOW_TBL_NQ][TOW_TBL_NU];
typedef char tow_nu_blocks[(TOW_TBL_NU % TOW_BLK == 0) ? 1 : -1];

/* The CRC-32 towgen recorded for the table it wrote (tow_wire_table.c). */
extern const uint32_t tow_wire_tbl_crc32;

/* tow_crc32: CRC-32 (IEEE 802.3, the zlib / PNG one: reflected, polynomial
 * 0xEDB88320, initial and final XOR 0xFFFFFFFF) of n bytes at p, continued
 * from crc (0 to start). Four bits a step from a 16-entry table (64 bytes
 * of flash; about 12 instructions a byte). NULL p gives crc unchanged. */
uint32_t tow_crc32(uint32_t crc, const void *p, size_t n);
/* tow_table_crc32: tow_crc32 of the wire table's bytes (as stored: the
 * target and the host are both little-endian IEEE single), the table's
 * identity for --version and a built-in test. O(size of the table). */
uint32_t tow_table_crc32(void);

/* Column range of the envelope, sigma = SIGMA_LO at COL_LO and SIGMA_HI at COL_HI. */
#define TOW_TBL_COL_LO TOW_TBL_PAD_U
#define TOW_TBL_COL_HI (TOW_TBL_PAD_U + 3 * TOW_TBL_PER_DECADE)

/* Wire coefficients at one (phi, sigma); all non-dimensional. */
typedef struct {
    float a1, b2, ab;   /* a1, b2 and the product a2 b1 (either sign) */
    float P, A, B;      /* (23), (27) */
    float p, q;         /* (47) */
    float beta;         /* b/c */
} tow_wire_t;

/* Interpolation weights along phi, computed once and reused for many
 * sigma columns (the scans in tow_search.c). */
typedef struct {
    int32_t row0;  /* first of the four rows of the stencil */
    float w[4];
} tow_phi_w_t;

/* tow_table_phi_weights
 * phi_rad: wire angle at the body, radians, valid [0, 60 deg].
 * Returns TOW_OK; TOW_ERR_ARG for NULL or NaN/Inf; TOW_ERR_PHI outside the
 * envelope (out is then untouched). O(1). */
TOW_CHECKRETURN tow_status_t tow_table_phi_weights(float phi_rad, tow_phi_w_t *out);

/* tow_table_column
 * The five tabulated functions (ln a1, ln b2, ln P, ln B, t) at sigma column
 * col (0 <= col < TOW_TBL_NU), interpolated along phi with pw. col out of
 * range returns TOW_ERR_RANGE and fills g with NaN. O(20). */
tow_status_t tow_table_column(const tow_phi_w_t *pw, int32_t col, float g[TOW_TBL_NQ]);

/* tow_table_block
 * The five tabulated functions at the TOW_BLK columns col0 .. col0 + 3,
 * interpolated along phi with pw: g[q][k] is quantity q at column col0 + k.
 * 0 <= col0 <= TOW_TBL_NU - TOW_BLK, else TOW_ERR_RANGE with g all NaN;
 * TOW_ERR_ARG for NULL. O(80) multiply-adds (20 packed on the host). */
tow_status_t tow_table_block(const tow_phi_w_t *pw, int32_t col0, float g[TOW_TBL_NQ][TOW_BLK]);

/* tow_table_cell
 * Cubic interpolation along ln(sigma) inside a 4-column stencil g4 as
 * tow_table_block gives it; x in [0, 3] is the position from the first
 * column (x in [1, 2] for the centre cell). The result is derived into *w
 * as tow_wire_derive does (beta untouched); TOW_ERR_ARG for NULL or x
 * outside [0, 3]. g4 is only read (not const: C99 cannot pass a
 * float[N][4] as const float[N][4]). */
TOW_CHECKRETURN tow_status_t tow_table_cell(float g4[TOW_TBL_NQ][TOW_BLK], float x, tow_wire_t *w);

/* tow_table_sigma_of_col: sigma at a column (exp(U0 + col DU)); NaN outside. */
float tow_table_sigma_of_col(int32_t col);

/* tow_lagrange4: the four cubic Lagrange weights at position x (0 <= x <= 3)
 * from the first node of a 4-node stencil. O(1). */
void tow_lagrange4(float x, float w[4]);
/* The same weights, inline, into w[0], w[stride], w[2 stride], w[3 stride]:
 * the scan's lane loops use them with the lanes contiguous (so they
 * vectorise) and tow_lagrange4 is this with stride 1. */
static inline void tow_lagrange4_inline(float x, float *w, ptrdiff_t stride)
{
    const float x1 = x - 1.0f, x2 = x - 2.0f, x3 = x - 3.0f;
    w[0] = -x1 * x2 * x3 * (1.0f / 6.0f);
    w[stride] = x * x2 * x3 * 0.5f;
    w[2 * stride] = -x * x1 * x3 * 0.5f;
    w[3 * stride] = x * x1 * x2 * (1.0f / 6.0f);
}

/* tow_table_lookup
 * phi_rad in [0, 60 deg], sigma in [TOW_TBL_SIGMA_LO, TOW_TBL_SIGMA_HI].
 * Fills every field of *out except beta, which is left NaN: callers that
 * need it have tan phi and call tow_beta_of_sigma (two asinhf) themselves.
 * Returns TOW_OK; TOW_ERR_ARG (NULL, NaN or Inf), TOW_ERR_PHI,
 * TOW_ERR_SIGMA_LOW or TOW_ERR_SIGMA_HIGH, in that order of checking; on any
 * error every field of *out is NaN. O(80) multiply-adds, 4 expf, 1 logf. */
TOW_CHECKRETURN tow_status_t tow_table_lookup(float phi_rad, float sigma, tow_wire_t *out);

/* tow_table_lookup_bt
 * B and t = p / (p + q) only (what RHS(51) needs), same checks and
 * interpolation as tow_table_lookup. grad may be NULL; otherwise it gets
 * the slopes of the same interpolating cubics: grad[0] d(ln B)/d(phi) and
 * grad[2] dt/d(phi), per radian; grad[1] d(ln B)/d(ln sigma) and grad[3]
 * dt/d(ln sigma). Returns TOW_OK, or tow_table_lookup's error codes with
 * every output NaN (TOW_ERR_ARG for NULL b_out or t_out).
 * O(32) multiply-adds and 1 expf, with grad O(80). */
TOW_CHECKRETURN tow_status_t tow_table_lookup_bt(float phi_rad, float sigma, float *b_out, float *t_out,
                                 float grad[4]);

/* tow_wire_derive
 * From the five tabulated functions g[] (as tow_table_column returns them)
 * fills a1, b2, P, B, A, p, q, ab of *w (beta is left as it is).
 * Returns TOW_ERR_RANGE (those fields NaN) if the values are not a
 * possible wire (B <= A, t outside [-1, 1], a logarithm NaN or beyond
 * +-80: the table's lie within +-40). O(1), one run of 4 expf. */
TOW_CHECKRETURN tow_status_t tow_wire_derive(const float g[TOW_TBL_NQ], tow_wire_t *w);

/* tow_beta_of_sigma: beta = asinh(sigma + tan phi) - asinh(tan phi), eq (5).
 * NaN for sigma <= 0 or non-finite arguments. */
float tow_beta_of_sigma(float tan_phi, float sigma);

/* tow_sigma_of_beta: eq (8), sigma = (sinh beta + (cosh beta - 1) sin phi) / cos phi.
 * NaN for beta < 0 or non-finite arguments. */
float tow_sigma_of_beta(float sin_phi, float cos_phi, float beta);

#endif
