/* What the C test hosts share (tests/c_host/host.c, platform_host.c): loading the library on
 * POSIX and Windows, every fmi2 function resolved by name, a logger as hosts write it (the
 * message is a printf format), CHECK, and the 51.2 kHz communication grid.
 * Single translation unit per host: everything here is static. */
#ifndef BEARING_FMU_HOST_SUPPORT_H
#define BEARING_FMU_HOST_SUPPORT_H

#include "host_common.h"

#include "fmi2FunctionTypes.h"

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    char text[2048];
    va_list args;
    (void)env;
    va_start(args, message);
    vsnprintf(text, sizeof text, message, args);
    va_end(args);
    snprintf(last_message, sizeof last_message, "[%s|%d|%s] %s", name ? name : "?", (int)status,
             category ? category : "?", text);
    messages++;
}

#define API(X)                                                                     \
    X(GetTypesPlatform) X(GetVersion) X(SetDebugLogging) X(Instantiate)            \
    X(FreeInstance) X(SetupExperiment) X(EnterInitializationMode)                 \
    X(ExitInitializationMode) X(Terminate) X(Reset) X(GetReal) X(GetInteger)       \
    X(GetBoolean) X(GetString) X(SetReal) X(SetInteger) X(SetBoolean) X(SetString) \
    X(GetFMUstate) X(SetFMUstate) X(FreeFMUstate) X(SerializedFMUstateSize)        \
    X(SerializeFMUstate) X(DeSerializeFMUstate) X(GetDirectionalDerivative)        \
    X(SetRealInputDerivatives) X(GetRealOutputDerivatives) X(DoStep) X(CancelStep) \
    X(GetStatus) X(GetRealStatus) X(GetIntegerStatus) X(GetBooleanStatus)          \
    X(GetStringStatus)

#define DECLARE(name) static fmi2##name##TYPE *p_##name;
API(DECLARE)

/* Resolves every fmi2 function; returns how many are missing (each named on stderr). */
static int load(library_t lib) {
    int missing = 0;
    void *sym;
#define RESOLVE(name)                                                              \
    sym = symbol(lib, "fmi2" #name);                                               \
    if (!sym) {                                                                    \
        fprintf(stderr, "missing symbol fmi2%s\n", #name);                         \
        missing++;                                                                 \
    }                                                                              \
    memcpy(&p_##name, &sym, sizeof sym);
    API(RESOLVE)
    return missing;
}

static const fmi2CallbackFunctions callbacks = {logger, NULL, NULL, NULL, NULL};

static const fmi2Real H = 1.0 / 51200.0;

/* the communication grid a host uses: t_k = k*h */
static fmi2Status step(fmi2Component c, long k) {
    fmi2Real t = (fmi2Real)k * H;
    return p_DoStep(c, t, (fmi2Real)(k + 1) * H - t, fmi2True);
}

static fmi2Real get1(fmi2Component c, fmi2ValueReference vr) {
    fmi2Real v = NAN;
    CHECK(p_GetReal(c, &vr, 1, &v) == fmi2OK);
    return v;
}

/* start at 0, stop time 1 s */
static void initialize(fmi2Component c) {
    CHECK(p_SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, 1.0) == fmi2OK);
    CHECK(p_EnterInitializationMode(c) == fmi2OK);
    CHECK(p_ExitInitializationMode(c) == fmi2OK);
}

#endif
