/* The FMI 2.0 Co-Simulation cycle of a host, in portable C99, for every platform the FMUs carry:
 * compiled natively, with mingw-w64 for Windows (run under wine) and with the aarch64 cross gcc
 * (run under qemu-user) by tests/suite/platforms.rs, against the library packaged in the FMU.
 *
 *   instantiate (and a wrong GUID), set parameters (an enumeration among them, and a bad value),
 *   initialize, step OR3 for 0.1 s at 51.2 kHz reading sensor.ay, get/set and serialize/deserialize
 *   the FMU state (the replay must give the same bits), BearingElement's journal feedthrough and
 *   its directional derivative, the error paths (wrong state, bad step), reset, free.
 *
 * usage: platform_host LIBRARY RB_GUID BE_GUID SENSOR_AY.bin
 * SENSOR_AY.bin receives the 5120 sensor.ay samples as little-endian IEEE doubles, so that the
 * test compares platforms bit for bit. Prints "platform_host: N checks, M failed". */

#include "host_support.h"
#include "vrs.h"

#define RATE 51200
#define SAMPLES (RATE / 10)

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
