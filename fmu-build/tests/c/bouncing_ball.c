/* BouncingBall through the generated header: Co-Simulation at 10 ms to 3 s, printing
 * "t h v" at every communication point, then the same run through a saved and restored FMU
 * state. Arguments: GUID, resource URI (or "-" for NULL: the model reads no resources). */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include "fmi2_exports.h"

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category,
                   fmi2String message, ...) {
    (void)env; (void)name; (void)category; (void)status;
    va_list ap;
    va_start(ap, message);
    printf("log: ");
    vprintf(message, ap);
    printf("\n");
    va_end(ap);
}

#define CHECK(call) do { if ((call) != fmi2OK) { printf("failed: %s\n", #call); return 1; } } while (0)

int main(int argc, char **argv) {
    if (argc != 3) { fprintf(stderr, "usage: bouncing_ball GUID RESOURCE_URI|-\n"); return 2; }
    fmi2CallbackFunctions cb = { logger, NULL, NULL, NULL, NULL };
    const char *uri = strcmp(argv[2], "-") == 0 ? NULL : argv[2];
    fmi2Component c = fmi2Instantiate("ball", fmi2CoSimulation, argv[1], uri, &cb, 0, 0);
    if (!c) return 3;
    fmi2ValueReference vrs[2] = { 1, 3 }; /* h, v */
    CHECK(fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, 3.0));
    CHECK(fmi2EnterInitializationMode(c));
    CHECK(fmi2ExitInitializationMode(c));
    fmi2FMUstate start = NULL;
    CHECK(fmi2GetFMUstate(c, &start));
    for (int pass = 0; pass < 2; pass++) {
        for (int k = 1; k <= 300; k++) {
            CHECK(fmi2DoStep(c, (k - 1) * 0.01, 0.01, 1));
            fmi2Real hv[2];
            CHECK(fmi2GetReal(c, vrs, 2, hv));
            printf("%d %.3f %.17g %.17g\n", pass, k * 0.01, hv[0], hv[1]);
        }
        CHECK(fmi2SetFMUstate(c, start));
    }
    CHECK(fmi2FreeFMUstate(c, &start));
    CHECK(fmi2Terminate(c));
    fmi2FreeInstance(c);
    return 0;
}
