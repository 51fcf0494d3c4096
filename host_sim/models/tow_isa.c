/* tow_isa.c - ICAO troposphere (see tow_isa.h). */
#include "tow_isa.h"

#include <math.h>

#define ISA_T0_K 288.15
#define ISA_P0_HPA 1013.25
#define ISA_LAPSE_KPM 0.0065
#define ISA_G0 9.80665

int tow_isa(double h_m, double *p_hpa, double *t_k)
{
    if (!(h_m >= TOW_ISA_H_MIN_M && h_m <= TOW_ISA_H_MAX_M)) {
        *p_hpa = *t_k = NAN;
        return -1;
    }
    *t_k = ISA_T0_K - ISA_LAPSE_KPM * h_m;
    *p_hpa = ISA_P0_HPA * pow(*t_k / ISA_T0_K, ISA_G0 / (TOW_ISA_R_AIR * ISA_LAPSE_KPM));
    return 0;
}
