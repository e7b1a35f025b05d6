/* C smoke test: compiled against the cbindgen header of the exported ABI, linked to the cdylib.
 * Instantiates the FMU, runs the ND process for 1 s at 1 ms steps, and checks the gear-skip. */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include "fmi2_exports.h"

static int errors_logged = 0;

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category,
                   fmi2String message, ...) {
    va_list ap;
    (void)env;
    va_start(ap, message);
    printf("[%s %d %s] ", name, status, category);
    vprintf(message, ap);
    printf("\n");
    va_end(ap);
    if (status >= 3) errors_logged++;
}

int main(int argc, char **argv) {
    if (argc != 3) { fprintf(stderr, "usage: smoke GUID RESOURCE_URI\n"); return 2; }
    fmi2CallbackFunctions cb = { logger, NULL, NULL, NULL, NULL };
    if (strcmp(fmi2GetVersion(), "2.0") != 0 || strcmp(fmi2GetTypesPlatform(), "default") != 0) return 3;
    fmi2Component c = fmi2Instantiate("smoke", 1, argv[1], argv[2], &cb, 0, 0);
    if (!c) return 4;
    fmi2ValueReference phi0 = 14, phi1 = 200, gear = 220, skip = 231;
    fmi2Real nd = 76.3 * 3.14159265358979323846 / 180.0;
    if (fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) != 0) return 5;
    if (fmi2SetReal(c, &phi0, 1, &nd) != 0) return 6;
    if (fmi2EnterInitializationMode(c) != 0 || fmi2ExitInitializationMode(c) != 0) return 7;
    for (int k = 0; k < 1000; k++) {
        if (fmi2DoStep(c, k * 1e-3, 1e-3, 1) != 0) return 8;
    }
    fmi2Real q = 0; fmi2Integer g = -1; fmi2Boolean s = 0;
    fmi2GetReal(c, &phi1, 1, &q);
    fmi2GetInteger(c, &gear, 1, &g);
    fmi2GetBoolean(c, &skip, 1, &s);
    printf("phi1 = %.6f rad, gear = %d, gear_skip = %d\n", q, g, s);
    /* a bad call: an error with a message through the variadic logger, and the instance survives */
    if (fmi2DoStep(c, 0.5, 1e-3, 1) != 3 || errors_logged != 1) return 9;
    if (fmi2DoStep(c, 1.0, 1e-3, 1) != 0) return 10;
    fmi2Terminate(c);
    fmi2FreeInstance(c);
    return (g == 4 && s) ? 0 : 11;
}
