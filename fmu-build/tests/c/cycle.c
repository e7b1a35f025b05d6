/* The real-time step cycle of an importer through an FMU binary loaded with dlopen, under the
 * malloc counter of alloc_counter.c: each cycle sets the inputs (fmi2SetReal, fmi2SetBoolean),
 * steps (fmi2DoStep) and reads the outputs (fmi2GetReal, fmi2GetInteger, fmi2GetBoolean).
 * Prints the allocations counted over all cycles.
 * Usage: cycle BINARY GUID RESOURCE_URI|- robot VR_PHI0 VR_X VR_Y VR_LOCKED VR_PHI1 VR_JOINT VR_TORQUE VR_GEAR VR_SETTLED
 *        cycle BINARY GUID RESOURCE_URI|- controller VR_TORQUE VR_PHI1 VR_JOINT VR_X VR_Y VR_STAGE VR_LOCKED */
#include <dlfcn.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "fmi2_exports.h"
#include "fmi2_pointers.h"

void alloc_counter_start(void);
long alloc_counter_stop(void);


#define DEG (3.14159265358979323846 / 180.0)
#define CHECK(call) do { if ((call) != fmi2OK) { printf("failed: %s\n", #call); return 1; } } while (0)

int main(int argc, char **argv) {
    if (argc < 5) { fprintf(stderr, "usage: see the file\n"); return 2; }
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) { printf("cannot load %s\n", argv[1]); return 3; }
    Instantiate instantiate = (Instantiate)dlsym(lib, "fmi2Instantiate");
    Setup setup = (Setup)dlsym(lib, "fmi2SetupExperiment");
    Simple enter = (Simple)dlsym(lib, "fmi2EnterInitializationMode");
    Simple exit_init = (Simple)dlsym(lib, "fmi2ExitInitializationMode");
    SetReal set_real = (SetReal)dlsym(lib, "fmi2SetReal");
    GetReal get_real = (GetReal)dlsym(lib, "fmi2GetReal");
    SetBoolean set_boolean = (SetBoolean)dlsym(lib, "fmi2SetBoolean");
    GetInteger get_integer = (GetInteger)dlsym(lib, "fmi2GetInteger");
    GetBoolean get_boolean = (GetBoolean)dlsym(lib, "fmi2GetBoolean");
    DoStep do_step = (DoStep)dlsym(lib, "fmi2DoStep");
    FreeInstance free_instance = (FreeInstance)dlsym(lib, "fmi2FreeInstance");
    fmi2CallbackFunctions cb = {logger, NULL, NULL, NULL, NULL};
    const char *uri = strcmp(argv[3], "-") == 0 ? NULL : argv[3];
    /* the counter sees the library's allocations: instantiation makes some */
    alloc_counter_start();
    fmi2Component c = instantiate("cycle", fmi2CoSimulation, argv[2], uri, &cb, 0, 0);
    printf("instantiation: %ld allocations\n", alloc_counter_stop());
    if (!c) { printf("instantiate failed\n"); return 4; }
    fmi2ValueReference v[9];
    int robot = strcmp(argv[4], "robot") == 0;
    int nv = robot ? 9 : 7;
    if (argc != 5 + nv) { fprintf(stderr, "expected %d value references\n", nv); return 2; }
    for (int i = 0; i < nv; i++) v[i] = (fmi2ValueReference)atoi(argv[5 + i]);
    CHECK(setup(c, 0, 0.0, 0.0, 0, 0.0));
    if (robot) {
        fmi2Real phi0 = 78.0 * DEG;
        CHECK(set_real(c, &v[0], 1, &phi0));
    }
    CHECK(enter(c));
    CHECK(exit_init(c));
    long total = 0;
    int cycles = robot ? 1500 : 600;
    fmi2Real reals[3];
    fmi2Integer ints[1];
    fmi2Boolean bools[1];
    for (int k = 0; k < cycles; k++) {
        double t = k * 1e-3;
        alloc_counter_start();
        if (robot) {
            /* push from 78 deg toward 76.3 deg for 0.2 s (the rod holds the lever), then lock */
            double q = (78.0 - fmin(1.7 * t / 0.2, 1.7)) * DEG;
            fmi2Real xy[2] = {0.6779 / tan(q), 0.0};
            fmi2Boolean locked = t >= 0.2;
            CHECK(set_real(c, &v[1], 2, xy));
            CHECK(set_boolean(c, &v[3], 1, &locked));
            CHECK(do_step(c, t, 1e-3, 1));
            CHECK(get_real(c, &v[4], 3, reals));
            CHECK(get_integer(c, &v[7], 1, ints));
            CHECK(get_boolean(c, &v[8], 1, bools));
        } else {
            fmi2Real sensors[3] = {t < 0.4 ? -2.0 : 0.5, (94.0 - 5.0 * t) * DEG, 180.0 * DEG};
            CHECK(set_real(c, &v[0], 3, sensors));
            CHECK(do_step(c, t, 1e-3, 1));
            CHECK(get_real(c, &v[3], 2, reals));
            CHECK(get_integer(c, &v[5], 1, ints));
            CHECK(get_boolean(c, &v[6], 1, bools));
        }
        total += alloc_counter_stop();
    }
    printf("%s: %ld allocations in %d cycles, final integer output %d\n", argv[4], total, cycles, ints[0]);
    free_instance(c);
    return 0;
}
