/* The FMI 2.0 Co-Simulation cycle of a host, in portable C99, for every platform the FMUs carry:
 * compiled natively, with mingw-w64 for Windows (run under wine) and with the aarch64 cross gcc
 * (run under qemu-user) by tests/platforms.rs, against the library packaged in the FMU.
 *
 *   instantiate (and a wrong GUID), set parameters (an enumeration among them, and a bad value),
 *   initialize, step OR3 for 0.1 s at 51.2 kHz reading sensor.ay, get/set and serialize/deserialize
 *   the FMU state (the replay must give the same bits), BearingElement's journal feedthrough and
 *   its directional derivative, the error paths (wrong state, bad step), reset, free.
 *
 * usage: platform_host LIBRARY RB_GUID BE_GUID SENSOR_AY.bin
 * SENSOR_AY.bin receives the 5120 sensor.ay samples as little-endian IEEE doubles, so that the
 * test compares platforms bit for bit. Prints "platform_host: N checks, M failed". */

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
typedef HMODULE library_t;
static library_t open_library(const char *path) { return LoadLibraryA(path); }
static void *symbol(library_t lib, const char *name) {
    FARPROC f = GetProcAddress(lib, name);
    void *p;
    memcpy(&p, &f, sizeof p);
    return p;
}
static void close_library(library_t lib) { FreeLibrary(lib); }
static const char *library_error(void) { return "LoadLibraryA failed"; }
#else
#include <dlfcn.h>
typedef void *library_t;
static library_t open_library(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *symbol(library_t lib, const char *name) { return dlsym(lib, name); }
static void close_library(library_t lib) { dlclose(lib); }
static const char *library_error(void) { return dlerror(); }
#endif

#include "fmi2FunctionTypes.h"
#include "vrs.h"

static int checks = 0;
static int failures = 0;
static char last_message[4096];

#define CHECK(cond)                                                                 \
    do {                                                                            \
        checks++;                                                                   \
        if (!(cond)) {                                                              \
            failures++;                                                             \
            fprintf(stderr, "platform_host.c:%d: CHECK failed: %s (last log: %s)\n", \
                    __LINE__, #cond, last_message);                                 \
        }                                                                           \
    } while (0)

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
}

static int logged(const char *needle) { return strstr(last_message, needle) != NULL; }

#define API(X)                                                                     \
    X(GetVersion) X(Instantiate) X(FreeInstance) X(SetupExperiment)                \
    X(EnterInitializationMode) X(ExitInitializationMode) X(Terminate) X(Reset)     \
    X(GetReal) X(SetReal) X(GetInteger) X(SetInteger) X(GetFMUstate)               \
    X(SetFMUstate) X(FreeFMUstate) X(SerializedFMUstateSize) X(SerializeFMUstate)  \
    X(DeSerializeFMUstate) X(GetDirectionalDerivative) X(DoStep)

#define DECLARE(name) static fmi2##name##TYPE *p_##name;
API(DECLARE)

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

#define RATE 51200
#define SAMPLES (RATE / 10)
static const fmi2Real H = 1.0 / RATE;

static fmi2Status step(fmi2Component c, long k) {
    fmi2Real t = (fmi2Real)k * H;
    return p_DoStep(c, t, (fmi2Real)(k + 1) * H - t, fmi2True);
}

static fmi2Real get1(fmi2Component c, fmi2ValueReference vr) {
    fmi2Real v = NAN;
    CHECK(p_GetReal(c, &vr, 1, &v) == fmi2OK);
    return v;
}

static void initialize(fmi2Component c) {
    CHECK(p_SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) == fmi2OK);
    CHECK(p_EnterInitializationMode(c) == fmi2OK);
    CHECK(p_ExitInitializationMode(c) == fmi2OK);
}

/* OR3 of the chapter's Table 3.2: outer-race spall, W = 1 mm, D = 0.75 mm. */
static void set_or3(fmi2Component c) {
    fmi2ValueReference ivr[2] = {VR_FAULT_LOCATION, VR_FAULT_PROFILE};
    fmi2Integer outer_race[2] = {1, 1}, bad_profile[2] = {1, 99};
    fmi2ValueReference rvr[2] = {VR_FAULT_WIDTH, VR_FAULT_DEPTH};
    fmi2Real spall[2] = {1.0e-3, 0.75e-3};
    CHECK(p_SetInteger(c, ivr, 2, bad_profile) == fmi2Error && logged("fault.profile"));
    CHECK(p_SetInteger(c, ivr, 2, outer_race) == fmi2OK);
    CHECK(p_SetReal(c, rvr, 2, spall) == fmi2OK);
}

static int write_samples(const char *path, const fmi2Real *x, size_t n) {
    FILE *f = fopen(path, "wb");
    size_t k;
    int ok;
    if (!f) return 0;
    /* little-endian on every platform the FMUs carry: the bytes are the doubles' own */
    for (k = 0, ok = 1; k < n && ok; k++) ok = fwrite(&x[k], sizeof x[k], 1, f) == 1;
    return fclose(f) == 0 && ok;
}

int main(int argc, char **argv) {
    library_t lib;
    fmi2Component rig, element;
    fmi2FMUstate state = NULL, restored = NULL;
    size_t size = 0;
    char *bytes;
    static fmi2Real ay[SAMPLES];
    fmi2Real first[50], again[50];
    long k;

    if (argc != 5) {
        fprintf(stderr, "usage: platform_host LIBRARY RB_GUID BE_GUID SENSOR_AY.bin\n");
        return 2;
    }
    lib = open_library(argv[1]);
    if (!lib) {
        fprintf(stderr, "cannot load %s: %s\n", argv[1], library_error());
        return 2;
    }
    if (load(lib) != 0) return 2;
    CHECK(strcmp(p_GetVersion(), "2.0") == 0);

    CHECK(p_Instantiate("x", fmi2CoSimulation, "{00000000-0000-0000-0000-000000000000}", NULL,
                        &callbacks, fmi2False, fmi2False) == NULL && logged("unknown GUID"));
    rig = p_Instantiate("rig", fmi2CoSimulation, argv[2], NULL, &callbacks, fmi2False, fmi2False);
    element = p_Instantiate("element", fmi2CoSimulation, argv[3], NULL, &callbacks, fmi2False, fmi2False);
    CHECK(rig != NULL && element != NULL);
    if (!rig || !element) return 1;

    /* a call in the wrong state */
    CHECK(step(rig, 0) == fmi2Error && logged("illegal call sequence"));

    set_or3(rig);
    initialize(rig);
    initialize(element);

    for (k = 0; k < SAMPLES; k++) {
        CHECK(step(rig, k) == fmi2OK);
        ay[k] = get1(rig, VR_SENSOR_AY);
    }
    CHECK(isfinite(ay[SAMPLES - 1]) && fabs(ay[SAMPLES - 1]) > 0.0);
    CHECK(write_samples(argv[4], ay, SAMPLES));

    /* bad steps: the wrong time, h <= 0; the instance stays usable */
    CHECK(p_DoStep(rig, 0.5, H, fmi2True) == fmi2Error && logged("differs"));
    CHECK(p_DoStep(rig, SAMPLES * H, -H, fmi2True) == fmi2Error);

    /* FMU state: serialize, continue, deserialize, replay bit for bit */
    CHECK(p_GetFMUstate(rig, &state) == fmi2OK && state != NULL);
    CHECK(p_SerializedFMUstateSize(rig, state, &size) == fmi2OK && size > 32);
    bytes = malloc(size);
    CHECK(bytes != NULL);
    if (!bytes) return 1;
    CHECK(p_SerializeFMUstate(rig, state, bytes, size) == fmi2OK);
    CHECK(p_FreeFMUstate(rig, &state) == fmi2OK && state == NULL);
    for (k = 0; k < 50; k++) {
        CHECK(step(rig, SAMPLES + k) == fmi2OK);
        first[k] = get1(rig, VR_SENSOR_AY);
    }
    CHECK(p_DeSerializeFMUstate(rig, bytes, size, &restored) == fmi2OK);
    CHECK(p_SetFMUstate(rig, restored) == fmi2OK);
    for (k = 0; k < 50; k++) {
        CHECK(step(rig, SAMPLES + k) == fmi2OK);
        again[k] = get1(rig, VR_SENSOR_AY);
    }
    CHECK(memcmp(first, again, sizeof first) == 0);
    bytes[size / 2] ^= 0x20;
    {
        fmi2FMUstate none = NULL;
        CHECK(p_DeSerializeFMUstate(rig, bytes, size, &none) == fmi2Error && none == NULL);
    }
    CHECK(p_FreeFMUstate(rig, &restored) == fmi2OK);
    free(bytes);

    /* BearingElement: the journal force follows the journal at once, with its derivative */
    {
        fmi2ValueReference y = VR_JOURNAL_Y, fy = VR_JOURNAL_FY;
        fmi2Real before, journal = 3e-6, seed = 1.0, dfy = 0.0;
        for (k = 0; k < 100; k++) CHECK(step(element, k) == fmi2OK);
        before = get1(element, VR_JOURNAL_FY);
        CHECK(p_SetReal(element, &y, 1, &journal) == fmi2OK);
        CHECK(get1(element, VR_JOURNAL_FY) < before);
        CHECK(p_GetDirectionalDerivative(element, &fy, 1, &y, 1, &seed, &dfy) == fmi2OK && dfy < 0.0);
    }

    /* the end of a run: terminate, reset, run again, free */
    CHECK(p_Terminate(rig) == fmi2OK);
    CHECK(step(rig, SAMPLES + 50) == fmi2Error);
    CHECK(p_Reset(rig) == fmi2OK);
    initialize(rig);
    CHECK(step(rig, 0) == fmi2OK);
    p_FreeInstance(rig);
    p_FreeInstance(element);

    printf("platform_host: %d checks, %d failed\n", checks, failures);
    close_library(lib);
    return failures == 0 ? 0 : 1;
}
