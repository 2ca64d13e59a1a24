/* Benchmark host: one RollingBearing instance for DURATION s with 1/51200 s communication steps,
 * setting the inputs and reading every output at each step, as a recording co-simulation master
 * does (with the word `sensor` after the duration: reading sensor.ay only, as a host recording
 * the vibration does). Prints the elapsed wall time of the stepping loop and a checksum of the
 * outputs.
 *
 * usage: fmu_c_host LIBRARY.so GUID DURATION_S [sensor] */

#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bearing_fmu.h"
#include "vrs.h"

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    (void)env;
    (void)category;
    fprintf(stderr, "[%s %d] %s\n", name, (int)status, message);
}

#define RESOLVE(var, name)                                                         \
    do {                                                                           \
        void *sym = dlsym(lib, name);                                              \
        if (!sym) {                                                                \
            fprintf(stderr, "missing %s\n", name);                                 \
            return 2;                                                              \
        }                                                                          \
        memcpy(&var, &sym, sizeof sym);                                            \
    } while (0)

static double now(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int main(int argc, char **argv) {
    static const fmi2CallbackFunctions callbacks = {logger, NULL, NULL, NULL, NULL};
    const fmi2ValueReference in_vr[3] = {VR_SHAFT_SPEED, VR_LOAD_X, VR_LOAD_Y};
    const fmi2ValueReference out_vr[16] = {
        VR_INNER_X, VR_INNER_Y, VR_OUTER_X, VR_OUTER_Y, VR_RESONATOR_X, VR_RESONATOR_Y,
        VR_SENSOR_AX, VR_SENSOR_AY, VR_CONTACT_FX, VR_CONTACT_FY, VR_CONTACT_MAX_BALL_LOAD,
        VR_CAGE_ANGLE, VR_FREQ_FTF, VR_FREQ_BPFO, VR_FREQ_BPFI, VR_FREQ_BSF};
    const fmi2ValueReference balls_vr = VR_CONTACT_LOADED_BALLS;
    const fmi2Real h = 1.0 / 51200.0;
    fmi2Real in[3] = {157.07963267948966, 0.0, 50.0}, out[16], checksum = 0.0, t0;
    fmi2Integer balls;
    fmi2InstantiateTYPE *instantiate;
    fmi2SetupExperimentTYPE *setup;
    fmi2EnterInitializationModeTYPE *enter;
    fmi2ExitInitializationModeTYPE *exit_init;
    fmi2SetRealTYPE *set_real;
    fmi2GetRealTYPE *get_real;
    fmi2GetIntegerTYPE *get_integer;
    fmi2DoStepTYPE *do_step;
    fmi2TerminateTYPE *terminate;
    fmi2FreeInstanceTYPE *free_instance;
    fmi2Component c;
    void *lib;
    long k, n;
    int i, sensor_only;

    sensor_only = argc == 5 && strcmp(argv[4], "sensor") == 0;
    if (argc != 4 && !sensor_only) {
        fprintf(stderr, "usage: fmu_c_host LIBRARY.so GUID DURATION_S [sensor]\n");
        return 2;
    }
    lib = dlopen(argv[1], RTLD_NOW);
    if (!lib) {
        fprintf(stderr, "%s\n", dlerror());
        return 2;
    }
    RESOLVE(instantiate, "fmi2Instantiate");
    RESOLVE(setup, "fmi2SetupExperiment");
    RESOLVE(enter, "fmi2EnterInitializationMode");
    RESOLVE(exit_init, "fmi2ExitInitializationMode");
    RESOLVE(set_real, "fmi2SetReal");
    RESOLVE(get_real, "fmi2GetReal");
    RESOLVE(get_integer, "fmi2GetInteger");
    RESOLVE(do_step, "fmi2DoStep");
    RESOLVE(terminate, "fmi2Terminate");
    RESOLVE(free_instance, "fmi2FreeInstance");

    n = (long)(atof(argv[3]) * 51200.0 + 0.5);
    t0 = now();
    c = instantiate("bench", fmi2CoSimulation, argv[2], NULL, &callbacks, fmi2False, fmi2False);
    if (!c || setup(c, fmi2False, 0.0, 0.0, fmi2True, (fmi2Real)n * h) != fmi2OK || enter(c) != fmi2OK ||
        exit_init(c) != fmi2OK) {
        return 1;
    }
    for (k = 0; k < n; k++) {
        fmi2Real t = (fmi2Real)k * h;
        if (set_real(c, in_vr, 3, in) != fmi2OK || do_step(c, t, (fmi2Real)(k + 1) * h - t, fmi2True) != fmi2OK) {
            fprintf(stderr, "failed at step %ld\n", k);
            return 1;
        }
        if (sensor_only) {
            if (get_real(c, &out_vr[7], 1, out) != fmi2OK) return 1;
            checksum += out[0];
            continue;
        }
        if (get_real(c, out_vr, 16, out) != fmi2OK || get_integer(c, &balls_vr, 1, &balls) != fmi2OK) {
            fprintf(stderr, "failed at step %ld\n", k);
            return 1;
        }
        for (i = 0; i < 16; i++) checksum += out[i];
        checksum += balls;
    }
    terminate(c);
    free_instance(c);
    printf("steps %ld elapsed_s %.6f checksum %.17g\n", n, now() - t0, checksum);
    dlclose(lib);
    return 0;
}
