/* The FMI 3.0 Co-Simulation cycle of a host, in portable C99, against the official
 * fmi3FunctionTypes.h: the cycle of platform_host.c (FMI 2) in FMI 3's words, compiled natively,
 * with mingw-w64 (run under wine) and with the aarch64 cross gcc (run under qemu-user) by
 * tests/suite/platforms.rs and tests/suite/fmi3_host.rs, against the library packaged in the FMI 3 FMU.
 *
 *   every fmi3 function resolved; instantiate (and a wrong token, and Model Exchange refused);
 *   Configuration Mode for the structural parameter bearing.n_balls; set parameters (an
 *   enumeration through Int64 among them, and a bad value); initialize; step OR3 for 0.1 s at
 *   51.2 kHz reading sensor.ay; the per-ball arrays (one value per ball, the wrong count
 *   refused, their sum the contact force); get/set and serialize/deserialize the FMU state (the
 *   replay must give the same bits); BearingElement's journal feedthrough with its directional
 *   and adjoint derivatives; the error paths (wrong state, bad step); terminate, reset, free.
 *
 * usage: platform_host3 LIBRARY RB_TOKEN BE_TOKEN SENSOR_AY.bin
 * SENSOR_AY.bin receives the 5120 sensor.ay samples as little-endian IEEE doubles (the same file
 * platform_host.c writes, so that the test compares the two standards bit for bit).
 * Prints "platform_host3: N checks, M failed". */

#include "host_common.h"
#include "vrs.h"

#include "fmi3FunctionTypes.h"

#define RATE 51200
#define SAMPLES (RATE / 10)
#define BALLS 12

static void logger(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category,
                   fmi3String message) {
    (void)env;
    /* FMI 3 messages are plain text, not printf formats */
    snprintf(last_message, sizeof last_message, "[%d|%s] %s", (int)status,
             category ? category : "?", message ? message : "");
    messages++;
}

#define API(X)                                                                              \
    X(GetVersion) X(SetDebugLogging) X(InstantiateModelExchange) X(InstantiateCoSimulation)  \
    X(InstantiateScheduledExecution) X(FreeInstance) X(EnterInitializationMode)             \
    X(ExitInitializationMode) X(EnterEventMode) X(Terminate) X(Reset) X(GetFloat32)         \
    X(GetFloat64) X(GetInt8) X(GetUInt8) X(GetInt16) X(GetUInt16) X(GetInt32) X(GetUInt32)  \
    X(GetInt64) X(GetUInt64) X(GetBoolean) X(GetString) X(GetBinary) X(GetClock)            \
    X(SetFloat32) X(SetFloat64) X(SetInt8) X(SetUInt8) X(SetInt16) X(SetUInt16) X(SetInt32) \
    X(SetUInt32) X(SetInt64) X(SetUInt64) X(SetBoolean) X(SetString) X(SetBinary)           \
    X(SetClock) X(GetNumberOfVariableDependencies) X(GetVariableDependencies)               \
    X(GetFMUState) X(SetFMUState) X(FreeFMUState) X(SerializedFMUStateSize)                 \
    X(SerializeFMUState) X(DeserializeFMUState) X(GetDirectionalDerivative)                 \
    X(GetAdjointDerivative) X(EnterConfigurationMode) X(ExitConfigurationMode)              \
    X(GetIntervalDecimal) X(GetIntervalFraction) X(GetShiftDecimal) X(GetShiftFraction)     \
    X(SetIntervalDecimal) X(SetIntervalFraction) X(SetShiftDecimal) X(SetShiftFraction)     \
    X(EvaluateDiscreteStates) X(UpdateDiscreteStates) X(EnterContinuousTimeMode)            \
    X(CompletedIntegratorStep) X(SetTime) X(SetContinuousStates)                            \
    X(GetContinuousStateDerivatives) X(GetEventIndicators) X(GetContinuousStates)           \
    X(GetNominalsOfContinuousStates) X(GetNumberOfEventIndicators)                          \
    X(GetNumberOfContinuousStates) X(EnterStepMode) X(GetOutputDerivatives) X(DoStep)       \
    X(ActivateModelPartition)

#define DECLARE(name) static fmi3##name##TYPE *p_##name;
API(DECLARE)

/* Resolves every fmi3 function; returns how many are missing (each named on stderr). */
static int load(library_t lib) {
    int missing = 0;
    void *sym;
#define RESOLVE(name)                                                              \
    sym = symbol(lib, "fmi3" #name);                                               \
    if (!sym) {                                                                    \
        fprintf(stderr, "missing symbol fmi3%s\n", #name);                         \
        missing++;                                                                 \
    }                                                                              \
    memcpy(&p_##name, &sym, sizeof sym);
    API(RESOLVE)
    return missing;
}

static const fmi3Float64 H = 1.0 / 51200.0;

static fmi3Instance instantiate(const char *name, const char *token) {
    return p_InstantiateCoSimulation(name, token, NULL, fmi3False, fmi3False, fmi3False,
                                     fmi3False, NULL, 0, NULL, logger, NULL);
}

/* the communication grid a host uses: t_k = k*h */
static fmi3Status step(fmi3Instance c, long k) {
    fmi3Float64 t = (fmi3Float64)k * H, last = -1.0;
    fmi3Boolean event = fmi3True, terminate = fmi3True, early = fmi3True;
    fmi3Status s = p_DoStep(c, t, (fmi3Float64)(k + 1) * H - t, fmi3True, &event, &terminate,
                            &early, &last);
    if (s == fmi3OK) CHECK(!event && !terminate && !early && last == (fmi3Float64)(k + 1) * H);
    return s;
}

static fmi3Float64 get1(fmi3Instance c, fmi3ValueReference vr) {
    fmi3Float64 v = NAN;
    CHECK(p_GetFloat64(c, &vr, 1, &v, 1) == fmi3OK);
    return v;
}

/* start at 0, stop time 1 s */
static void initialize(fmi3Instance c) {
    CHECK(p_EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3True, 1.0) == fmi3OK);
    CHECK(p_ExitInitializationMode(c) == fmi3OK);
}

/* OR3 of the chapter's Table 3.2: outer-race spall, W = 1 mm, D = 0.75 mm. */
static void set_or3(fmi3Instance c) {
    fmi3ValueReference ivr[2] = {VR_FAULT_LOCATION, VR_FAULT_PROFILE};
    fmi3Int64 outer_race[2] = {1, 1}, bad_profile[2] = {1, 99};
    fmi3Int32 as_int32[2] = {1, 1};
    fmi3ValueReference rvr[2] = {VR_FAULT_WIDTH, VR_FAULT_DEPTH};
    fmi3Float64 spall[2] = {1.0e-3, 0.75e-3};
    CHECK(p_SetInt64(c, ivr, 2, bad_profile, 2) == fmi3Error && logged("fault.profile"));
    CHECK(p_SetInt32(c, ivr, 2, as_int32, 2) == fmi3Error && logged("Int64"));
    CHECK(p_SetInt64(c, ivr, 2, outer_race, 2) == fmi3OK);
    CHECK(p_SetFloat64(c, rvr, 2, spall, 2) == fmi3OK);
}

/* The structural parameter: readable and settable in Configuration Mode only. */
static void configure(fmi3Instance c) {
    fmi3ValueReference n = VR_BEARING_N_BALLS;
    fmi3UInt64 balls = 0, twelve = BALLS;
    CHECK(p_SetUInt64(c, &n, 1, &twelve, 1) == fmi3Error && logged("Configuration Mode"));
    CHECK(p_EnterConfigurationMode(c) == fmi3OK);
    CHECK(p_GetUInt64(c, &n, 1, &balls, 1) == fmi3OK && balls == BALLS);
    CHECK(p_SetUInt64(c, &n, 1, &twelve, 1) == fmi3OK);
    CHECK(p_ExitConfigurationMode(c) == fmi3OK);
}

static int write_samples(const char *path, const fmi3Float64 *x, size_t n) {
    FILE *f = fopen(path, "wb");
    size_t k;
    int ok;
    if (!f) return 0;
    /* little-endian on every platform the FMUs carry: the bytes are the doubles' own */
    for (k = 0, ok = 1; k < n && ok; k++) ok = fwrite(&x[k], sizeof x[k], 1, f) == 1;
    return fclose(f) == 0 && ok;
}

/* The per-ball arrays: 12 values each; the contact force is the sum of the ball loads along
 * the balls' directions. */
static void per_ball(fmi3Instance c) {
    fmi3ValueReference vrs[2] = {VR_BALL_LOAD, VR_BALL_ANGLE}, fy = VR_CONTACT_FY;
    fmi3Float64 values[2 * BALLS], sum = 0.0, force;
    int j;
    CHECK(p_GetFloat64(c, vrs, 2, values, 2 * BALLS - 1) == fmi3Error && logged("nValues"));
    CHECK(p_GetFloat64(c, vrs, 2, values, 2 * BALLS) == fmi3OK);
    for (j = 0; j < BALLS; j++) sum += values[j] * sin(values[BALLS + j]);
    CHECK(p_GetFloat64(c, &fy, 1, &force, 1) == fmi3OK);
    CHECK(fabs(sum - force) <= 1e-9 * fabs(force) + 1e-9);
}

int main(int argc, char **argv) {
    library_t lib;
    fmi3Instance rig, element;
    fmi3FMUState state = NULL, restored = NULL;
    size_t size = 0;
    fmi3Byte *bytes;
    static fmi3Float64 ay[SAMPLES];
    fmi3Float64 first[50], again[50];
    long k;

    if (argc != 5) {
        fprintf(stderr, "usage: platform_host3 LIBRARY RB_TOKEN BE_TOKEN SENSOR_AY.bin\n");
        return 2;
    }
    lib = open_library(argv[1]);
    if (!lib) {
        fprintf(stderr, "cannot load %s: %s\n", argv[1], library_error());
        return 2;
    }
    CHECK(load(lib) == 0);
    if (failures) return 2;
    CHECK(strcmp(p_GetVersion(), "3.0") == 0);

    CHECK(instantiate("x", "{00000000-0000-0000-0000-000000000000}") == NULL &&
          logged("unknown instantiationToken"));
    CHECK(p_InstantiateModelExchange("me", argv[2], NULL, fmi3False, fmi3False, NULL, logger) ==
              NULL && logged("Co-Simulation only"));
    rig = instantiate("rig", argv[2]);
    element = instantiate("element", argv[3]);
    CHECK(rig != NULL && element != NULL);
    if (!rig || !element) return 1;

    /* a call in the wrong state */
    CHECK(step(rig, 0) == fmi3Error && logged("illegal call sequence"));

    configure(rig);
    set_or3(rig);
    initialize(rig);
    initialize(element);

    for (k = 0; k < SAMPLES; k++) {
        CHECK(step(rig, k) == fmi3OK);
        ay[k] = get1(rig, VR_SENSOR_AY);
    }
    CHECK(isfinite(ay[SAMPLES - 1]) && fabs(ay[SAMPLES - 1]) > 0.0);
    CHECK(write_samples(argv[4], ay, SAMPLES));
    CHECK(get1(rig, 0) == SAMPLES * H); /* time, the independent variable */
    per_ball(rig);

    /* bad steps: the wrong time, h <= 0; the instance stays usable */
    CHECK(p_DoStep(rig, 0.5, H, fmi3True, NULL, NULL, NULL, NULL) == fmi3Error && logged("differs"));
    CHECK(p_DoStep(rig, SAMPLES * H, -H, fmi3True, NULL, NULL, NULL, NULL) == fmi3Error);
    CHECK(p_EnterStepMode(rig) == fmi3Error && logged("illegal call sequence"));

    /* FMU state: serialize, continue, deserialize, replay bit for bit */
    CHECK(p_GetFMUState(rig, &state) == fmi3OK && state != NULL);
    CHECK(p_SerializedFMUStateSize(rig, state, &size) == fmi3OK && size > 32);
    bytes = malloc(size);
    CHECK(bytes != NULL);
    if (!bytes) return 1;
    CHECK(p_SerializeFMUState(rig, state, bytes, size) == fmi3OK);
    CHECK(p_FreeFMUState(rig, &state) == fmi3OK && state == NULL);
    for (k = 0; k < 50; k++) {
        CHECK(step(rig, SAMPLES + k) == fmi3OK);
        first[k] = get1(rig, VR_SENSOR_AY);
    }
    CHECK(p_DeserializeFMUState(rig, bytes, size, &restored) == fmi3OK);
    CHECK(p_SetFMUState(rig, restored) == fmi3OK);
    for (k = 0; k < 50; k++) {
        CHECK(step(rig, SAMPLES + k) == fmi3OK);
        again[k] = get1(rig, VR_SENSOR_AY);
    }
    CHECK(memcmp(first, again, sizeof first) == 0);
    bytes[size / 2] ^= 0x20;
    {
        fmi3FMUState none = NULL;
        CHECK(p_DeserializeFMUState(rig, bytes, size, &none) == fmi3Error && none == NULL);
    }
    CHECK(p_FreeFMUState(rig, &restored) == fmi3OK);
    free(bytes);

    /* BearingElement: the journal force follows the journal at once, with its derivatives */
    {
        fmi3ValueReference y = VR_JOURNAL_Y, fy = VR_JOURNAL_FY;
        fmi3Float64 before, journal = 3e-6, seed = 1.0, dfy = 0.0, adjoint = 0.0;
        size_t n = 0;
        for (k = 0; k < 100; k++) CHECK(step(element, k) == fmi3OK);
        before = get1(element, VR_JOURNAL_FY);
        CHECK(p_SetFloat64(element, &y, 1, &journal, 1) == fmi3OK);
        CHECK(get1(element, VR_JOURNAL_FY) < before);
        CHECK(p_GetDirectionalDerivative(element, &fy, 1, &y, 1, &seed, 1, &dfy, 1) == fmi3OK &&
              dfy < 0.0);
        CHECK(p_GetAdjointDerivative(element, &fy, 1, &y, 1, &seed, 1, &adjoint, 1) == fmi3OK &&
              adjoint == dfy);
        CHECK(p_GetNumberOfVariableDependencies(element, fy, &n) == fmi3OK && n == 2);
    }

    /* the end of a run: terminate, reset, run again, free */
    CHECK(p_Terminate(rig) == fmi3OK);
    CHECK(step(rig, SAMPLES + 50) == fmi3Error);
    CHECK(p_Reset(rig) == fmi3OK);
    initialize(rig);
    CHECK(step(rig, 0) == fmi3OK);
    p_FreeInstance(rig);
    p_FreeInstance(element);

    printf("platform_host3: %d checks, %d failed\n", checks, failures);
    close_library(lib);
    return failures == 0 ? 0 : 1;
}
