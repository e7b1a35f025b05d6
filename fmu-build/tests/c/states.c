/* Under valgrind memcheck: instantiate, run ND, save, serialize, deserialize and restore FMU
 * states, leave one state for fmi2FreeInstance to free, terminate and free, 50 times. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include "fmi2_exports.h"

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category,
                   fmi2String message, ...) {
    (void)env; (void)name; (void)category;
    if (status >= 3) {
        va_list ap;
        va_start(ap, message);
        vprintf(message, ap);
        printf("\n");
        va_end(ap);
    }
}

#define CHECK(call) do { if ((call) != fmi2OK) { printf("failed: %s\n", #call); return 1; } } while (0)

int main(int argc, char **argv) {
    if (argc != 3) { fprintf(stderr, "usage: states GUID RESOURCE_URI\n"); return 2; }
    fmi2CallbackFunctions cb = { logger, NULL, NULL, NULL, NULL };
    fmi2ValueReference phi0 = 14, phi1 = 200;
    fmi2Real nd = 76.3 * 3.14159265358979323846 / 180.0;
    for (int round = 0; round < 50; round++) {
        fmi2Component c = fmi2Instantiate("states", fmi2CoSimulation, argv[1], argv[2], &cb, 0, 0);
        if (!c) return 3;
        CHECK(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0));
        CHECK(fmi2SetReal(c, &phi0, 1, &nd));
        CHECK(fmi2EnterInitializationMode(c));
        CHECK(fmi2ExitInitializationMode(c));
        double t = 0.0;
        for (int k = 0; k < 200; k++, t += 1e-3) CHECK(fmi2DoStep(c, t, 1e-3, 1));
        fmi2FMUstate s = NULL, restored = NULL, left = NULL;
        CHECK(fmi2GetFMUstate(c, &s));
        size_t n = 0;
        CHECK(fmi2SerializedFMUstateSize(c, s, &n));
        fmi2Byte *buf = malloc(n);
        CHECK(fmi2SerializeFMUstate(c, s, buf, n));
        CHECK(fmi2DeSerializeFMUstate(c, buf, n, &restored));
        free(buf);
        for (int k = 0; k < 50; k++, t += 1e-3) CHECK(fmi2DoStep(c, t, 1e-3, 1));
        CHECK(fmi2SetFMUstate(c, restored));
        fmi2Real a = 0, b = 0;
        CHECK(fmi2GetReal(c, &phi1, 1, &a));
        CHECK(fmi2SetFMUstate(c, s));
        CHECK(fmi2GetReal(c, &phi1, 1, &b));
        if (a != b) { printf("restored states differ: %.17g %.17g\n", a, b); return 4; }
        CHECK(fmi2FreeFMUstate(c, &s));
        CHECK(fmi2FreeFMUstate(c, &restored));
        CHECK(fmi2GetFMUstate(c, &left)); /* left for fmi2FreeInstance */
        /* a freed handle is refused, not read */
        if (fmi2SetFMUstate(c, s) != fmi2Error) return 5;
        CHECK(fmi2Terminate(c));
        fmi2FreeInstance(c);
    }
    printf("50 rounds done\n");
    return 0;
}
