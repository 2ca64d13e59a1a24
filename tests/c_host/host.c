/* A hand-written FMI 2.0 Co-Simulation host in C99: loads the bearing-fmu library with dlopen,
 * runs two instances, gets/sets values, serializes FMU states, and calls functions in wrong
 * states, with NULL pointers and with bad values. Every call must return the documented status
 * and the process must not crash.
 *
 * usage: host LIBRARY.so ROLLING_BEARING_GUID BEARING_ELEMENT_GUID
 * The value references come from vrs.h, generated from the variable table by the Rust test. */

#include "bearing_fmu.h"
#include "host_support.h"
#include "vrs.h"

int main(int argc, char **argv) {
    library_t lib;
    fmi2Component rig, element, bad;
    fmi2FMUstate state = NULL, restored = NULL;
    size_t size = 0;
    char *bytes;
    fmi2Real first[50], again[50];
    long k;

    if (argc != 4) {
        fprintf(stderr, "usage: host LIBRARY.so RB_GUID BE_GUID\n");
        return 2;
    }
    lib = open_library(argv[1]);
    if (!lib) {
        fprintf(stderr, "cannot load %s: %s\n", argv[1], library_error());
        return 2;
    }
    CHECK(load(lib) == 0);
    CHECK(strcmp(p_GetVersion(), "2.0") == 0);
    CHECK(strcmp(p_GetTypesPlatform(), fmi2TypesPlatform) == 0);

    /* ---- instantiation: wrong GUID, empty name, wrong type, no callbacks ---- */
    messages = 0;
    bad = p_Instantiate("x", fmi2CoSimulation, "{00000000-0000-0000-0000-000000000000}", NULL, &callbacks, fmi2False, fmi2False);
    CHECK(bad == NULL && messages == 1 && logged("unknown GUID"));
    CHECK(p_Instantiate("", fmi2CoSimulation, argv[2], NULL, &callbacks, fmi2False, fmi2False) == NULL);
    CHECK(logged("instanceName"));
    CHECK(p_Instantiate(NULL, fmi2CoSimulation, argv[2], NULL, &callbacks, fmi2False, fmi2False) == NULL);
    CHECK(p_Instantiate("x", fmi2ModelExchange, argv[2], NULL, &callbacks, fmi2False, fmi2False) == NULL);
    CHECK(logged("Co-Simulation only"));
    CHECK(p_Instantiate("x", fmi2CoSimulation, NULL, NULL, &callbacks, fmi2False, fmi2False) == NULL);
    CHECK(p_Instantiate("x", fmi2CoSimulation, argv[2], NULL, NULL, fmi2False, fmi2False) == NULL);

    rig = p_Instantiate("rig 100%", fmi2CoSimulation, argv[2], "file:///tmp", &callbacks, fmi2False, fmi2True);
    element = p_Instantiate("element", fmi2CoSimulation, argv[3], NULL, &callbacks, fmi2False, fmi2False);
    CHECK(rig != NULL && element != NULL);
    if (!rig || !element) return 1;

    /* ---- wrong states ---- */
    CHECK(step(rig, 0) == fmi2Error && logged("illegal call sequence"));
    CHECK(p_ExitInitializationMode(rig) == fmi2Error);
    CHECK(p_Terminate(rig) == fmi2Error);
    {
        fmi2ValueReference vr = VR_SENSOR_AY;
        fmi2Real v;
        CHECK(p_GetReal(rig, &vr, 1, &v) == fmi2Error && logged("illegal call sequence"));
    }
    CHECK(p_CancelStep(rig) == fmi2Error);

    /* ---- parameters before initialization; bad values rejected ---- */
    {
        fmi2ValueReference vr[2] = {VR_FAULT_LOCATION, VR_FAULT_PROFILE};
        fmi2Integer v[2] = {1, 2}, wrong[2] = {1, 99};
        fmi2ValueReference rvr = VR_LOAD_Y;
        fmi2Real nan = NAN, load = 60.0;
        CHECK(p_SetInteger(rig, vr, 2, wrong) == fmi2Error && logged("fault.profile"));
        CHECK(p_SetInteger(rig, vr, 2, v) == fmi2OK);
        CHECK(p_SetReal(rig, &rvr, 1, &nan) == fmi2Error);
        CHECK(p_SetReal(rig, &rvr, 1, &load) == fmi2OK);
        CHECK(p_SetReal(rig, NULL, 1, &load) == fmi2Error);
        CHECK(p_SetReal(rig, &rvr, 1, NULL) == fmi2Error);
        CHECK(p_SetReal(rig, NULL, 0, NULL) == fmi2OK);
        CHECK(p_SetReal(NULL, &rvr, 1, &load) == fmi2Error);
        CHECK(p_SetupExperiment(rig, fmi2True, 2.0, 0.0, fmi2False, 0.0) == fmi2Error && logged("tolerance"));
    }

    initialize(rig);
    initialize(element);
    CHECK(fabs(get1(rig, VR_LOAD_Y) - 60.0) == 0.0);
    CHECK(get1(rig, VR_CONTACT_STIFFNESS_USED) > 1e9);

    /* ---- after initialization: fixed parameters are no longer settable ---- */
    {
        fmi2ValueReference vr = VR_FAULT_LOCATION;
        fmi2Integer v = 2, got = -1;
        CHECK(p_SetInteger(rig, &vr, 1, &v) == fmi2Error && logged("fault.location"));
        CHECK(p_GetInteger(rig, &vr, 1, &got) == fmi2OK && got == 1);
        CHECK(p_GetInteger(rig, &vr, 1, NULL) == fmi2Error);
    }

    /* ---- stepping both instances ---- */
    for (k = 0; k < 100; k++) {
        CHECK(step(rig, k) == fmi2OK);
        CHECK(step(element, k) == fmi2OK);
    }
    CHECK(isfinite(get1(rig, VR_SENSOR_AY)));
    {
        fmi2Real t = -1.0;
        CHECK(p_GetRealStatus(rig, fmi2LastSuccessfulTime, &t) == fmi2OK && fabs(t - 100 * H) < 1e-12);
        CHECK(p_GetRealStatus(rig, fmi2LastSuccessfulTime, NULL) == fmi2Error);
    }
    /* bad steps: wrong time, h <= 0, NaN; the instance stays usable */
    CHECK(p_DoStep(rig, 0.5, H, fmi2True) == fmi2Error && logged("differs"));
    CHECK(p_DoStep(rig, 100 * H, 0.0, fmi2True) == fmi2Error);
    CHECK(p_DoStep(rig, 100 * H, -H, fmi2True) == fmi2Error);
    CHECK(p_DoStep(rig, 100 * H, NAN, fmi2True) == fmi2Error);
    CHECK(p_DoStep(rig, 100 * H, 2.0, fmi2True) == fmi2Error && logged("stop time"));

    /* BearingElement: the journal force follows the journal position at once (feedthrough) */
    {
        fmi2ValueReference vr = VR_JOURNAL_Y, fy = VR_JOURNAL_FY, known = VR_JOURNAL_Y;
        fmi2Real before = get1(element, VR_JOURNAL_FY), y = 3e-6, d = 1.0, dfy = 0.0;
        CHECK(p_SetReal(element, &vr, 1, &y) == fmi2OK);
        CHECK(get1(element, VR_JOURNAL_FY) < before);
        CHECK(p_GetDirectionalDerivative(element, &fy, 1, &known, 1, &d, &dfy) == fmi2OK && dfy < 0.0);
        CHECK(p_GetDirectionalDerivative(element, &fy, 1, &known, 1, &d, NULL) == fmi2Error);
        CHECK(p_GetDirectionalDerivative(rig, &fy, 1, &known, 1, &d, &dfy) == fmi2Error);
    }

    /* ---- FMU state: serialize, continue, deserialize, replay bit for bit ---- */
    CHECK(p_GetFMUstate(rig, &state) == fmi2OK && state != NULL);
    CHECK(p_SerializedFMUstateSize(rig, state, &size) == fmi2OK && size > 32);
    bytes = malloc(size);
    CHECK(p_SerializeFMUstate(rig, state, bytes, size) == fmi2OK);
    CHECK(p_SerializeFMUstate(rig, state, bytes, 8) == fmi2Error && logged("too small"));
    CHECK(p_FreeFMUstate(rig, &state) == fmi2OK && state == NULL);
    for (k = 100; k < 150; k++) {
        CHECK(step(rig, k) == fmi2OK);
        first[k - 100] = get1(rig, VR_SENSOR_AY);
    }
    CHECK(p_DeSerializeFMUstate(rig, bytes, size, &restored) == fmi2OK);
    CHECK(p_SetFMUstate(rig, restored) == fmi2OK);
    for (k = 100; k < 150; k++) {
        CHECK(step(rig, k) == fmi2OK);
        again[k - 100] = get1(rig, VR_SENSOR_AY);
    }
    CHECK(memcmp(first, again, sizeof first) == 0);
    /* garbled, truncated, foreign */
    {
        fmi2FMUstate none = NULL;
        bytes[size / 2] ^= 0x20;
        CHECK(p_DeSerializeFMUstate(rig, bytes, size, &none) == fmi2Error && none == NULL && logged("corrupted"));
        bytes[size / 2] ^= 0x20;
        CHECK(p_DeSerializeFMUstate(rig, bytes, size - 1, &none) == fmi2Error && logged("truncated"));
        CHECK(p_DeSerializeFMUstate(rig, bytes, 3, &none) == fmi2Error);
        CHECK(p_DeSerializeFMUstate(rig, NULL, size, &none) == fmi2Error);
        CHECK(p_DeSerializeFMUstate(element, bytes, size, &none) == fmi2Error && logged("another model"));
        CHECK(p_SetFMUstate(element, restored) == fmi2Error);
        CHECK(p_GetFMUstate(rig, NULL) == fmi2Error);
        CHECK(p_SetFMUstate(rig, NULL) == fmi2Error);
    }
    CHECK(p_FreeFMUstate(rig, &restored) == fmi2OK && restored == NULL);
    free(bytes);

    /* ---- unsupported functions: fmi2Error with a reason ---- */
    {
        fmi2ValueReference vr = VR_LOAD_Y;
        fmi2Integer order = 1;
        fmi2Real v = 0.0;
        fmi2Status st;
        fmi2String s = NULL;
        fmi2Boolean b = fmi2True;
        CHECK(p_SetRealInputDerivatives(rig, &vr, 1, &order, &v) == fmi2Error && logged("canInterpolateInputs"));
        CHECK(p_GetRealOutputDerivatives(rig, &vr, 1, &order, &v) == fmi2Error && logged("maxOutputDerivativeOrder"));
        CHECK(p_GetStatus(rig, fmi2DoStepStatus, &st) == fmi2Error && logged("fmi2Pending"));
        CHECK(p_GetStringStatus(rig, fmi2PendingStatus, &s) == fmi2Error);
        CHECK(p_GetBooleanStatus(rig, fmi2Terminated, &b) == fmi2OK && b == fmi2False);
        CHECK(p_GetBoolean(rig, &vr, 1, &b) == fmi2Error);
        CHECK(p_GetString(rig, &vr, 1, &s) == fmi2Error);
    }

    /* ---- logging control ---- */
    {
        fmi2String cats[2] = {"logEvents", "logStatusError"};
        fmi2String unknown[1] = {"100% unknown"};
        CHECK(p_SetDebugLogging(rig, fmi2True, 2, cats) == fmi2OK);
        CHECK(p_SetDebugLogging(rig, fmi2True, 1, unknown) == fmi2Error && logged("\"100% unknown\""));
        CHECK(p_SetDebugLogging(rig, fmi2True, 1, NULL) == fmi2Error);
    }

    /* ---- end of the run: terminate, reset, run again, free ---- */
    CHECK(p_Terminate(rig) == fmi2OK);
    CHECK(step(rig, 150) == fmi2Error);
    CHECK(p_Reset(rig) == fmi2OK);
    initialize(rig);
    CHECK(step(rig, 0) == fmi2OK);
    CHECK(p_Terminate(element) == fmi2OK);
    p_FreeInstance(rig);
    p_FreeInstance(element);
    p_FreeInstance(NULL);

    printf("c_host: %d checks, %d failed\n", checks, failures);
    close_library(lib);
    return failures == 0 ? 0 : 1;
}
