/* A C99 host for the memory and concurrency checks: run it under valgrind (tests/suite/c_host_memory.rs).
 *
 * usage: stress LIBRARY.so RB_GUID BE_GUID MODE N
 *   cycles N      N instantiate / initialize / step / get / FMU-state / error / free cycles,
 *                 alternating the two models (valgrind then counts leaks and invalid accesses)
 *   interleave N  two RollingBearing instances stepped alternately for N steps must give
 *                 exactly (bit for bit) the outputs of one instance stepped alone
 *   threads N     N threads, each stepping its own instance 400 steps, must all give exactly the
 *                 outputs of one instance stepped alone on the main thread
 * Prints "stress MODE: N ... ok" and exits 0, or names the first difference and exits 1. */

#define _POSIX_C_SOURCE 200809L
#include <dlfcn.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bearing_fmu.h"
#include "vrs.h"

static fmi2InstantiateTYPE *p_Instantiate;
static fmi2FreeInstanceTYPE *p_FreeInstance;
static fmi2SetupExperimentTYPE *p_SetupExperiment;
static fmi2EnterInitializationModeTYPE *p_EnterInitializationMode;
static fmi2ExitInitializationModeTYPE *p_ExitInitializationMode;
static fmi2TerminateTYPE *p_Terminate;
static fmi2ResetTYPE *p_Reset;
static fmi2GetRealTYPE *p_GetReal;
static fmi2SetRealTYPE *p_SetReal;
static fmi2SetIntegerTYPE *p_SetInteger;
static fmi2DoStepTYPE *p_DoStep;
static fmi2GetFMUstateTYPE *p_GetFMUstate;
static fmi2SetFMUstateTYPE *p_SetFMUstate;
static fmi2FreeFMUstateTYPE *p_FreeFMUstate;
static fmi2SerializedFMUstateSizeTYPE *p_SerializedFMUstateSize;
static fmi2SerializeFMUstateTYPE *p_SerializeFMUstate;
static fmi2DeSerializeFMUstateTYPE *p_DeSerializeFMUstate;

static int resolve(void *lib, const char *name, void *slot) {
    void *sym = dlsym(lib, name);
    if (!sym) {
        fprintf(stderr, "missing symbol %s\n", name);
        return 1;
    }
    memcpy(slot, &sym, sizeof sym);
    return 0;
}

static int load(void *lib) {
    return resolve(lib, "fmi2Instantiate", &p_Instantiate) +
           resolve(lib, "fmi2FreeInstance", &p_FreeInstance) +
           resolve(lib, "fmi2SetupExperiment", &p_SetupExperiment) +
           resolve(lib, "fmi2EnterInitializationMode", &p_EnterInitializationMode) +
           resolve(lib, "fmi2ExitInitializationMode", &p_ExitInitializationMode) +
           resolve(lib, "fmi2Terminate", &p_Terminate) + resolve(lib, "fmi2Reset", &p_Reset) +
           resolve(lib, "fmi2GetReal", &p_GetReal) + resolve(lib, "fmi2SetReal", &p_SetReal) +
           resolve(lib, "fmi2SetInteger", &p_SetInteger) + resolve(lib, "fmi2DoStep", &p_DoStep) +
           resolve(lib, "fmi2GetFMUstate", &p_GetFMUstate) +
           resolve(lib, "fmi2SetFMUstate", &p_SetFMUstate) +
           resolve(lib, "fmi2FreeFMUstate", &p_FreeFMUstate) +
           resolve(lib, "fmi2SerializedFMUstateSize", &p_SerializedFMUstateSize) +
           resolve(lib, "fmi2SerializeFMUstate", &p_SerializeFMUstate) +
           resolve(lib, "fmi2DeSerializeFMUstate", &p_DeSerializeFMUstate);
}

/* The logger counts messages; hosts format them, which exercises the message strings. */
static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    char text[512];
    (void)status;
    snprintf(text, sizeof text, "%s %s %s", name ? name : "", category ? category : "",
             message ? message : "");
    if (env) (*(long *)env)++;
}

static const char *guid[2];
static const fmi2Real H = 1.0 / 51200.0;

static fmi2Status step(fmi2Component c, long k) {
    fmi2Real t = (fmi2Real)k * H;
    return p_DoStep(c, t, (fmi2Real)(k + 1) * H - t, fmi2True);
}

static int fail(const char *what, long i) {
    fprintf(stderr, "stress: %s (iteration %ld)\n", what, i);
    return 1;
}

/* An initialized OR3 RollingBearing with slip on: the model's most branchy path. */
static fmi2Component new_rig(const char *name, fmi2CallbackFunctions *cb) {
    fmi2Component c = p_Instantiate(name, fmi2CoSimulation, guid[0], NULL, cb, fmi2False, fmi2False);
    fmi2ValueReference ivr[2] = {VR_FAULT_LOCATION, VR_FAULT_PROFILE};
    fmi2Integer ival[2] = {1, 1};
    fmi2ValueReference rvr[2] = {VR_FAULT_WIDTH, VR_FAULT_DEPTH};
    fmi2Real rval[2] = {1.0e-3, 0.75e-3};
    if (!c) return NULL;
    if (p_SetInteger(c, ivr, 2, ival) != fmi2OK || p_SetReal(c, rvr, 2, rval) != fmi2OK ||
        p_SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) != fmi2OK ||
        p_EnterInitializationMode(c) != fmi2OK || p_ExitInitializationMode(c) != fmi2OK) {
        p_FreeInstance(c);
        return NULL;
    }
    return c;
}

static int cycles(long n) {
    long i, messages = 0;
    fmi2CallbackFunctions cb = {logger, NULL, NULL, NULL, NULL};
    cb.componentEnvironment = &messages;
    for (i = 0; i < n; i++) {
        int kind = (int)(i % 2);
        fmi2Component c = p_Instantiate("cycle", fmi2CoSimulation, guid[kind], NULL, &cb, fmi2False, fmi2False);
        fmi2FMUstate s = NULL, copy = NULL;
        fmi2ValueReference vr = VR_SENSOR_AY, bad_vr = 999999;
        fmi2Real v = 0.0, nan = 0.0 / 0.0;
        size_t size = 0;
        char *bytes;
        long k;
        if (!c) return fail("instantiate", i);
        if (p_SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) != fmi2OK ||
            p_EnterInitializationMode(c) != fmi2OK || p_ExitInitializationMode(c) != fmi2OK)
            return fail("initialize", i);
        for (k = 0; k < 3; k++)
            if (step(c, k) != fmi2OK) return fail("step", i);
        if (p_GetReal(c, &vr, 1, &v) != fmi2OK) return fail("get", i);
        /* error paths allocate their messages too */
        if (p_GetReal(c, &bad_vr, 1, &v) != fmi2Error) return fail("bad vr accepted", i);
        if (p_SetReal(c, &vr, 1, &nan) != fmi2Error) return fail("output set accepted", i);
        /* FMU state: get, serialize, deserialize, restore, free */
        if (p_GetFMUstate(c, &s) != fmi2OK || p_SerializedFMUstateSize(c, s, &size) != fmi2OK)
            return fail("get state", i);
        bytes = malloc(size);
        if (!bytes || p_SerializeFMUstate(c, s, bytes, size) != fmi2OK ||
            p_DeSerializeFMUstate(c, bytes, size, &copy) != fmi2OK || p_SetFMUstate(c, copy) != fmi2OK)
            return fail("state round trip", i);
        /* a truncated buffer is an error, not a leak */
        if (p_DeSerializeFMUstate(c, bytes, size / 2, &s) != fmi2Error) return fail("truncated state", i);
        free(bytes);
        if (step(c, 3) != fmi2OK) return fail("step after restore", i);
        if (p_FreeFMUstate(c, &copy) != fmi2OK) return fail("free state", i);
        /* every tenth cycle leaves one state for fmi2FreeInstance to free */
        if (i % 10 != 0 && p_FreeFMUstate(c, &s) != fmi2OK) return fail("free state", i);
        if (i % 3 == 0) {
            if (p_Reset(c) != fmi2OK) return fail("reset", i);
        } else if (p_Terminate(c) != fmi2OK) {
            return fail("terminate", i);
        }
        p_FreeInstance(c);
    }
    printf("stress cycles: %ld cycles, %ld log messages, ok\n", n, messages);
    return 0;
}

#define OUTPUTS 6
static const fmi2ValueReference output_vrs[OUTPUTS] = {VR_SENSOR_AX, VR_SENSOR_AY, VR_INNER_X,
                                                       VR_INNER_Y, VR_CONTACT_FX, VR_CONTACT_FY};

static int record(fmi2Component c, long k, fmi2Real *out) {
    return step(c, k) == fmi2OK && p_GetReal(c, output_vrs, OUTPUTS, out + k * OUTPUTS) == fmi2OK;
}

/* Outputs of one instance stepped alone for n steps (n*OUTPUTS values), or NULL. */
static fmi2Real *alone(long n) {
    fmi2CallbackFunctions cb = {logger, NULL, NULL, NULL, NULL};
    fmi2Component c = new_rig("alone", &cb);
    fmi2Real *out = malloc(sizeof(fmi2Real) * (size_t)(n * OUTPUTS));
    long k;
    if (!c || !out) return NULL;
    for (k = 0; k < n; k++)
        if (!record(c, k, out)) return NULL;
    p_FreeInstance(c);
    return out;
}

static int interleave(long n) {
    fmi2CallbackFunctions cb = {logger, NULL, NULL, NULL, NULL};
    fmi2Real *ref = alone(n);
    fmi2Real *a = malloc(sizeof(fmi2Real) * (size_t)(n * OUTPUTS));
    fmi2Real *b = malloc(sizeof(fmi2Real) * (size_t)(n * OUTPUTS));
    fmi2Component ca = new_rig("a", &cb), cbb = new_rig("b", &cb);
    long k;
    if (!ref || !a || !b || !ca || !cbb) return fail("setup", 0);
    for (k = 0; k < n; k++)
        if (!record(ca, k, a) || !record(cbb, k, b)) return fail("step", k);
    p_FreeInstance(ca);
    p_FreeInstance(cbb);
    for (k = 0; k < n * OUTPUTS; k++)
        if (memcmp(&a[k], &ref[k], sizeof(fmi2Real)) || memcmp(&b[k], &ref[k], sizeof(fmi2Real)))
            return fail("interleaved instances differ from one alone", k / OUTPUTS);
    printf("stress interleave: %ld steps x %d outputs, bit-identical, ok\n", n, OUTPUTS);
    free(ref);
    free(a);
    free(b);
    return 0;
}

#define THREAD_STEPS 400
struct job {
    fmi2Real out[THREAD_STEPS * OUTPUTS];
    int ok;
};

static void *run_job(void *arg) {
    struct job *job = arg;
    fmi2CallbackFunctions cb = {logger, NULL, NULL, NULL, NULL};
    fmi2Component c = new_rig("thread", &cb);
    long k;
    job->ok = c != NULL;
    for (k = 0; job->ok && k < THREAD_STEPS; k++) job->ok = record(c, k, job->out);
    if (c) p_FreeInstance(c);
    return NULL;
}

static int threads(long n) {
    fmi2Real *ref = alone(THREAD_STEPS);
    struct job *jobs = calloc((size_t)n, sizeof *jobs);
    pthread_t *ids = calloc((size_t)n, sizeof *ids);
    long i;
    if (!ref || !jobs || !ids) return fail("setup", 0);
    for (i = 0; i < n; i++)
        if (pthread_create(&ids[i], NULL, run_job, &jobs[i])) return fail("pthread_create", i);
    for (i = 0; i < n; i++) pthread_join(ids[i], NULL);
    for (i = 0; i < n; i++) {
        if (!jobs[i].ok) return fail("a thread's instance failed", i);
        if (memcmp(jobs[i].out, ref, sizeof jobs[i].out))
            return fail("a thread's outputs differ from one instance alone", i);
    }
    printf("stress threads: %ld threads x %d steps, bit-identical, ok\n", n, THREAD_STEPS);
    free(ref);
    free(jobs);
    free(ids);
    return 0;
}

int main(int argc, char **argv) {
    void *lib;
    long n;
    int rc;
    if (argc != 6) {
        fprintf(stderr, "usage: stress LIBRARY.so RB_GUID BE_GUID cycles|interleave|threads N\n");
        return 2;
    }
    guid[0] = argv[2];
    guid[1] = argv[3];
    n = strtol(argv[5], NULL, 10);
    lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "dlopen: %s\n", dlerror());
        return 2;
    }
    if (load(lib)) return 2;
    if (!strcmp(argv[4], "cycles")) rc = cycles(n);
    else if (!strcmp(argv[4], "interleave")) rc = interleave(n);
    else if (!strcmp(argv[4], "threads")) rc = threads(n);
    else {
        fprintf(stderr, "unknown mode %s\n", argv[4]);
        rc = 2;
    }
    dlclose(lib);
    return rc;
}
