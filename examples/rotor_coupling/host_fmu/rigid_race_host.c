/* RigidRaceHost: the chapter's inner race + shaft as an FMI 2.0 Co-Simulation FMU, so that an
 * FMU-only master (libcosimpy) can couple it to BearingElement.
 *
 *   m x'' + c x' + k x = load_x + fx,   m y'' + c y' + k y = load_y + fy
 *
 * Inputs fx, fy (N, the bearing's force on the journal = BearingElement's journal.fx/fy), held
 * over a communication step; outputs x, y (m), vx, vy (m/s). Each step is integrated with RK4 on
 * 16 sub-steps (the host's own mode is slow: sqrt(k/m) = 312 rad/s; the error left is the
 * coupling's). Parameters: mass, stiffness, damping, load_x, load_y, x0, y0 (start at rest).
 *
 * Build: see build_host_fmu.py (cc -shared -fPIC -I <fmi2 headers>). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"

#define GUID "{5b0f2c8e-7d1a-4e3b-9c61-2f4a8d0e6b17}"

enum { VR_MASS, VR_STIFF, VR_DAMP, VR_LOADX, VR_LOADY, VR_X0, VR_Y0, VR_FX, VR_FY, VR_X, VR_Y, VR_VX, VR_VY, NVR };

typedef struct {
    double v[NVR];
    double t;
    const fmi2CallbackFunctions *cb;
    char name[64];
} Host;

static void deriv(const Host *h, const double s[4], double d[4]) {
    const double m = h->v[VR_MASS], k = h->v[VR_STIFF], c = h->v[VR_DAMP];
    d[0] = s[2];
    d[1] = s[3];
    d[2] = (h->v[VR_LOADX] + h->v[VR_FX] - c * s[2] - k * s[0]) / m;
    d[3] = (h->v[VR_LOADY] + h->v[VR_FY] - c * s[3] - k * s[1]) / m;
}

static void rk4(Host *h, double dt) {
    double s[4] = {h->v[VR_X], h->v[VR_Y], h->v[VR_VX], h->v[VR_VY]};
    const int n = 16;
    const double e = dt / n;
    for (int i = 0; i < n; i++) {
        double k1[4], k2[4], k3[4], k4[4], tmp[4];
        deriv(h, s, k1);
        for (int j = 0; j < 4; j++) tmp[j] = s[j] + 0.5 * e * k1[j];
        deriv(h, tmp, k2);
        for (int j = 0; j < 4; j++) tmp[j] = s[j] + 0.5 * e * k2[j];
        deriv(h, tmp, k3);
        for (int j = 0; j < 4; j++) tmp[j] = s[j] + e * k3[j];
        deriv(h, tmp, k4);
        for (int j = 0; j < 4; j++) s[j] += e / 6.0 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    }
    h->v[VR_X] = s[0];
    h->v[VR_Y] = s[1];
    h->v[VR_VX] = s[2];
    h->v[VR_VY] = s[3];
}

#define EXPORT __attribute__((visibility("default")))

EXPORT const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
EXPORT const char *fmi2GetVersion(void) { return fmi2Version; }

EXPORT fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String res,
                                     const fmi2CallbackFunctions *cb, fmi2Boolean vis, fmi2Boolean log) {
    (void)res; (void)vis; (void)log;
    if (type != fmi2CoSimulation || guid == NULL || strcmp(guid, GUID) != 0) return NULL;
    Host *h = calloc(1, sizeof(Host));
    if (!h) return NULL;
    h->cb = cb;
    snprintf(h->name, sizeof h->name, "%s", name ? name : "host");
    h->v[VR_MASS] = 1.507;
    h->v[VR_STIFF] = 1.47e5;
    h->v[VR_DAMP] = 1376.8;
    h->v[VR_LOADY] = 50.0;
    return h;
}

EXPORT void fmi2FreeInstance(fmi2Component c) { free(c); }
EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t n, const fmi2String cat[]) {
    (void)c; (void)on; (void)n; (void)cat;
    return fmi2OK;
}
EXPORT fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean tdef, fmi2Real tol, fmi2Real t0,
                                      fmi2Boolean sdef, fmi2Real t1) {
    (void)tdef; (void)tol; (void)sdef; (void)t1;
    ((Host *)c)->t = t0;
    return fmi2OK;
}
EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component c) { (void)c; return fmi2OK; }
EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    Host *h = c;
    h->v[VR_X] = h->v[VR_X0];
    h->v[VR_Y] = h->v[VR_Y0];
    h->v[VR_VX] = h->v[VR_VY] = 0.0;
    return fmi2OK;
}
EXPORT fmi2Status fmi2Terminate(fmi2Component c) { (void)c; return fmi2OK; }
EXPORT fmi2Status fmi2Reset(fmi2Component c) {
    Host *h = c;
    memset(h->v, 0, sizeof h->v);
    h->v[VR_MASS] = 1.507;
    h->v[VR_STIFF] = 1.47e5;
    h->v[VR_DAMP] = 1376.8;
    h->v[VR_LOADY] = 50.0;
    return fmi2OK;
}

EXPORT fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real v[]) {
    Host *h = c;
    for (size_t i = 0; i < n; i++) {
        if (vr[i] >= NVR) return fmi2Error;
        v[i] = h->v[vr[i]];
    }
    return fmi2OK;
}
EXPORT fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real v[]) {
    Host *h = c;
    for (size_t i = 0; i < n; i++) {
        if (vr[i] >= NVR || vr[i] >= VR_X) return fmi2Error; /* outputs cannot be set */
        h->v[vr[i]] = v[i];
        if (vr[i] == VR_X0) h->v[VR_X] = v[i]; /* the outputs start at rest at (x0, y0) */
        if (vr[i] == VR_Y0) h->v[VR_Y] = v[i];
    }
    return fmi2OK;
}
EXPORT fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer v[]) {
    (void)c; (void)vr; (void)v;
    return n ? fmi2Error : fmi2OK;
}
EXPORT fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer v[]) {
    (void)c; (void)vr; (void)v;
    return n ? fmi2Error : fmi2OK;
}
EXPORT fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean v[]) {
    (void)c; (void)vr; (void)v;
    return n ? fmi2Error : fmi2OK;
}
EXPORT fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean v[]) {
    (void)c; (void)vr; (void)v;
    return n ? fmi2Error : fmi2OK;
}
EXPORT fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String v[]) {
    (void)c; (void)vr; (void)v;
    return n ? fmi2Error : fmi2OK;
}
EXPORT fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String v[]) {
    (void)c; (void)vr; (void)v;
    return n ? fmi2Error : fmi2OK;
}
EXPORT fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *s) { (void)c; (void)s; return fmi2Error; }
EXPORT fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s) { (void)c; (void)s; return fmi2Error; }
EXPORT fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *s) { (void)c; (void)s; return fmi2Error; }
EXPORT fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t *n) {
    (void)c; (void)s; (void)n;
    return fmi2Error;
}
EXPORT fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte b[], size_t n) {
    (void)c; (void)s; (void)b; (void)n;
    return fmi2Error;
}
EXPORT fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte b[], size_t n, fmi2FMUstate *s) {
    (void)c; (void)b; (void)n; (void)s;
    return fmi2Error;
}
EXPORT fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference u[], size_t nu,
                                               const fmi2ValueReference z[], size_t nz, const fmi2Real dz[],
                                               fmi2Real du[]) {
    (void)c; (void)u; (void)nu; (void)z; (void)nz; (void)dz; (void)du;
    return fmi2Error;
}
EXPORT fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                              const fmi2Integer o[], const fmi2Real v[]) {
    (void)c; (void)vr; (void)n; (void)o; (void)v;
    return fmi2Error;
}
EXPORT fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                               const fmi2Integer o[], fmi2Real v[]) {
    (void)c; (void)vr; (void)n; (void)o; (void)v;
    return fmi2Error;
}
EXPORT fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real dt, fmi2Boolean noSet) {
    (void)noSet;
    Host *h = c;
    if (!(dt > 0)) return fmi2Error;
    rk4(h, dt);
    h->t = t + dt;
    return fmi2OK;
}
EXPORT fmi2Status fmi2CancelStep(fmi2Component c) { (void)c; return fmi2Error; }
EXPORT fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind k, fmi2Status *v) {
    (void)c; (void)k; (void)v;
    return fmi2Error;
}
EXPORT fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind k, fmi2Real *v) {
    Host *h = c;
    if (k != fmi2LastSuccessfulTime) return fmi2Error;
    *v = h->t;
    return fmi2OK;
}
EXPORT fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind k, fmi2Integer *v) {
    (void)c; (void)k; (void)v;
    return fmi2Error;
}
EXPORT fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind k, fmi2Boolean *v) {
    (void)c; (void)k; (void)v;
    return fmi2Error;
}
EXPORT fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind k, fmi2String *v) {
    (void)c; (void)k; (void)v;
    return fmi2Error;
}
