/* A minimal FMI 2.0 Co-Simulation host in C99: loads RollingBearing's library from the FMU,
 * simulates the OR3 outer-race fault for 0.5 s at 51.2 kHz and prints the RMS of the
 * accelerometer signal and the ball pass frequency.
 *
 * Build and run from the repository root (README "Use the FMUs from C"):
 *   unzip -o -q target/fmu/RollingBearing.fmu binaries/linux64/RollingBearing.so -d out/RollingBearing
 *   gcc -std=c99 -Wall -I include examples/c_host/or3_host.c -o out/or3_host -ldl -lm
 *   out/or3_host out/RollingBearing/binaries/linux64/RollingBearing.so
 *
 * include/ holds the official FMI 2.0 headers (fmi2FunctionTypes.h declares the function types
 * used below). The value references are those of modelDescription/RollingBearing.xml. */

#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>

#include "fmi2FunctionTypes.h"

#define GUID "{8c4e0f4a-3b9e-4c61-9d52-6a1f2b7e0c01}" /* RollingBearing */
/* value references (modelDescription/RollingBearing.xml) */
#define VR_FAULT_LOCATION 19 /* Integer: 1 = outer_race */
#define VR_FAULT_WIDTH 20    /* Real, m */
#define VR_FAULT_DEPTH 21    /* Real, m */
#define VR_SENSOR_AY 207     /* Real, m/s2: the accelerometer */
#define VR_FREQ_BPFO 214     /* Real, Hz */

/* the FMU reports errors through this callback; its message is a printf format */
static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    va_list args;
    (void)env;
    va_start(args, message);
    fprintf(stderr, "[%s %s %d] ", instance, category, (int)status);
    vfprintf(stderr, message, args);
    fprintf(stderr, "\n");
    va_end(args);
}

int main(int argc, char **argv) {
    const fmi2CallbackFunctions callbacks = {logger, NULL, NULL, NULL, NULL};
    const double h = 1.0 / 51200.0; /* communication step: the 51.2 kHz sample rate */
    const long steps = 25600;        /* 0.5 s */
    const long skip = 2560;          /* the first 0.05 s: the start-up transient */
    double sum_sq = 0.0;
    void *lib;
    if (argc != 2) {
        fprintf(stderr, "usage: %s path/to/RollingBearing.so\n", argv[0]);
        return 2;
    }
    lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "cannot load %s: %s\n", argv[1], dlerror());
        return 2;
    }
    /* each function by name; the types come from fmi2FunctionTypes.h */
    fmi2InstantiateTYPE *instantiate = (fmi2InstantiateTYPE *)dlsym(lib, "fmi2Instantiate");
    fmi2SetupExperimentTYPE *setup = (fmi2SetupExperimentTYPE *)dlsym(lib, "fmi2SetupExperiment");
    fmi2EnterInitializationModeTYPE *enter_init =
        (fmi2EnterInitializationModeTYPE *)dlsym(lib, "fmi2EnterInitializationMode");
    fmi2ExitInitializationModeTYPE *exit_init =
        (fmi2ExitInitializationModeTYPE *)dlsym(lib, "fmi2ExitInitializationMode");
    fmi2SetIntegerTYPE *set_integer = (fmi2SetIntegerTYPE *)dlsym(lib, "fmi2SetInteger");
    fmi2SetRealTYPE *set_real = (fmi2SetRealTYPE *)dlsym(lib, "fmi2SetReal");
    fmi2GetRealTYPE *get_real = (fmi2GetRealTYPE *)dlsym(lib, "fmi2GetReal");
    fmi2DoStepTYPE *do_step = (fmi2DoStepTYPE *)dlsym(lib, "fmi2DoStep");
    fmi2TerminateTYPE *terminate = (fmi2TerminateTYPE *)dlsym(lib, "fmi2Terminate");
    fmi2FreeInstanceTYPE *free_instance = (fmi2FreeInstanceTYPE *)dlsym(lib, "fmi2FreeInstance");
    if (!instantiate || !setup || !enter_init || !exit_init || !set_integer || !set_real ||
        !get_real || !do_step || !terminate || !free_instance) {
        fprintf(stderr, "%s lacks an fmi2 function\n", argv[1]);
        return 2;
    }

    /* README: begin */
    fmi2Component c = instantiate("rig", fmi2CoSimulation, GUID, NULL, &callbacks, fmi2False, fmi2False);
    if (!c) return 1;
    /* parameters before initialization: the OR3 case, a 1 mm x 0.75 mm outer-race spall */
    const fmi2ValueReference fault_vr[1] = {VR_FAULT_LOCATION};
    const fmi2Integer outer_race[1] = {1};
    const fmi2ValueReference size_vr[2] = {VR_FAULT_WIDTH, VR_FAULT_DEPTH};
    const fmi2Real size[2] = {1.0e-3, 0.75e-3};
    if (set_integer(c, fault_vr, 1, outer_race) != fmi2OK || set_real(c, size_vr, 2, size) != fmi2OK)
        return 1;
    /* no tolerance of ours (the FMU's 5e-7 applies), start at 0, stop time 0.5 s */
    if (setup(c, fmi2False, 0.0, 0.0, fmi2True, steps * h) != fmi2OK) return 1;
    if (enter_init(c) != fmi2OK || exit_init(c) != fmi2OK) return 1;

    const fmi2ValueReference out_vr[2] = {VR_SENSOR_AY, VR_FREQ_BPFO};
    fmi2Real out[2];
    for (long k = 0; k < steps; k++) {
        /* step onto the grid t_k = k h (not a running sum of h) */
        if (do_step(c, k * h, (k + 1) * h - k * h, fmi2True) != fmi2OK) return 1;
        if (get_real(c, out_vr, 2, out) != fmi2OK) return 1;
        if (k + 1 > skip) sum_sq += out[0] * out[0];
    }
    printf("sensor.ay RMS over 0.05-0.5 s: %.17g m/s2\n", sqrt(sum_sq / (steps - skip)));
    printf("freq.bpfo: %.6g Hz\n", out[1]);
    terminate(c);
    free_instance(c);
    /* README: end */
    dlclose(lib);
    return 0;
}
