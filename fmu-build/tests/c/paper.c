/* The paper's eight runs (PR, RN, ND, DS with and without the robot) through an FMU binary
 * loaded by name, as an importer does: dlopen on Linux, LoadLibrary on Windows. Prints one line
 * per run with the outcome at full precision, so that two platforms can be compared.
 * Usage: paper BINARY GUID RESOURCE_URI */
#include <stdio.h>
#include <stdlib.h>
#include "fmi2_exports.h"
#include "fmi2_pointers.h"
#ifdef _WIN32
#include <windows.h>
#define LOAD(p) ((void *)LoadLibraryA(p))
#define SYM(h, n) ((void *)GetProcAddress((HMODULE)(h), n))
#else
#include <dlfcn.h>
#define LOAD(p) dlopen(p, RTLD_NOW | RTLD_LOCAL)
#define SYM(h, n) dlsym(h, n)
#endif


int main(int argc, char **argv) {
    if (argc != 4) { fprintf(stderr, "usage: paper BINARY GUID RESOURCE_URI\n"); return 2; }
    void *lib = LOAD(argv[1]);
    if (!lib) { printf("cannot load %s\n", argv[1]); return 3; }
    Instantiate instantiate = (Instantiate)SYM(lib, "fmi2Instantiate");
    Setup setup = (Setup)SYM(lib, "fmi2SetupExperiment");
    Simple enter = (Simple)SYM(lib, "fmi2EnterInitializationMode");
    Simple exit_init = (Simple)SYM(lib, "fmi2ExitInitializationMode");
    Simple terminate = (Simple)SYM(lib, "fmi2Terminate");
    SetReal set_real = (SetReal)SYM(lib, "fmi2SetReal");
    GetReal get_real = (GetReal)SYM(lib, "fmi2GetReal");
    SetBoolean set_boolean = (SetBoolean)SYM(lib, "fmi2SetBoolean");
    GetInteger get_integer = (GetInteger)SYM(lib, "fmi2GetInteger");
    GetBoolean get_boolean = (GetBoolean)SYM(lib, "fmi2GetBoolean");
    DoStep do_step = (DoStep)SYM(lib, "fmi2DoStep");
    FreeInstance free_instance = (FreeInstance)SYM(lib, "fmi2FreeInstance");
    if (!instantiate || !do_step || !free_instance) { printf("missing exports\n"); return 4; }
    const char *names[4] = {"PR", "RN", "ND", "DS"};
    const double phi0_deg[4] = {90.0, 82.0, 76.3, 70.4};
    fmi2CallbackFunctions cb = {logger, NULL, NULL, NULL, NULL};
    fmi2ValueReference vr_phi0 = 14, vr_robot = 30, vr_out[2] = {200, 214}, vr_int[3] = {220, 222, 223},
                       vr_skip = 231;
    for (int p = 0; p < 4; p++) {
        for (int robot = 1; robot >= 0; robot--) {
            fmi2Component c = instantiate("paper", fmi2CoSimulation, argv[2], argv[3], &cb, 0, 0);
            if (!c) { printf("instantiate failed\n"); return 5; }
            fmi2Real phi0 = phi0_deg[p] * 3.14159265358979323846 / 180.0;
            fmi2Boolean attached = robot;
            if (setup(c, 0, 0.0, 0.0, 0, 0.0) || set_real(c, &vr_phi0, 1, &phi0) ||
                set_boolean(c, &vr_robot, 1, &attached) || enter(c) || exit_init(c)) {
                printf("set-up failed\n");
                return 6;
            }
            for (int k = 0; k < 1500; k++)
                if (do_step(c, k * 1e-3, 1e-3, 1) != fmi2OK) { printf("step failed\n"); return 7; }
            fmi2Real out[2];
            fmi2Integer ints[3];
            fmi2Boolean skip;
            get_real(c, vr_out, 2, out);
            get_integer(c, vr_int, 3, ints);
            get_boolean(c, &vr_skip, 1, &skip);
            printf("%s robot=%d gear=%d skip=%d limit_hits=%d lock_hits=%d phi1=%.17g settle=%.17g\n",
                   names[p], robot, ints[0], skip, ints[1], ints[2], out[0], out[1]);
            terminate(c);
            free_instance(c);
        }
    }
    return 0;
}
