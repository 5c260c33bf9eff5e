/* tests/c/harness.c as a simulation tool runs it: the FMU's binary loaded at
 * run time (LoadLibrary on Windows, dlopen elsewhere) from the folder an FMU
 * was unpacked into, every function resolved by name, instead of linked.
 * build/cross/test.sh compiles it with each platform's C compiler and runs
 * it on the binary of that platform from the packaged FMU: natively on
 * linux64, under wine on win64, under qemu-user on aarch64-linux.
 *
 * usage: fmu_loader LIBRARY GUID VR_P_AVG VR_M
 *
 * Prints "exports N of the FMI 2.0 functions" (every function of the
 * standard's fmi2Functions.h that the binary exports; each is required: the
 * framework exports all of them, Model Exchange's too, and a model without
 * Model Exchange refuses it in fmi2Instantiate), then what harness.c prints;
 * exits nonzero if a
 * required function is missing, the library does not load, or a check of
 * harness.c failed.
 *
 * How: the standard's header names each function through the macro
 * fmi2FullName. After the header, fmi2FullName is defined anew to read the
 * function from a table of pointers that this file fills at run time, so
 * that harness.c, included below, calls every function through the loaded
 * library, and its type checks (each of our function types against the
 * standard's) still apply: the table's entries have the standard's types. */

#include "fmi2Functions.h"
#include "fmu_framework.h"

#include <stdio.h>
#include <string.h>

#ifdef _WIN32
/* The kernel32 functions this needs, declared as Windows' headers declare
 * them: windows.h itself defines macros (TEXT among them) that harness.c
 * uses as names. */
typedef void (*kernel32_proc)(void);
__declspec(dllimport) void *__stdcall LoadLibraryA(const char *file);
__declspec(dllimport) kernel32_proc __stdcall GetProcAddress(void *module, const char *name);
__declspec(dllimport) unsigned long __stdcall GetLastError(void);
#else
#include <dlfcn.h>
#endif

/* Every function of FMI 2.0: X(name, required). */
#define FMI2_FUNCTIONS(X)                                                                                  \
    X(fmi2GetTypesPlatform, 1)                                                                             \
    X(fmi2GetVersion, 1)                                                                                   \
    X(fmi2SetDebugLogging, 1)                                                                              \
    X(fmi2Instantiate, 1)                                                                                  \
    X(fmi2FreeInstance, 1)                                                                                 \
    X(fmi2SetupExperiment, 1)                                                                              \
    X(fmi2EnterInitializationMode, 1)                                                                      \
    X(fmi2ExitInitializationMode, 1)                                                                       \
    X(fmi2Terminate, 1)                                                                                    \
    X(fmi2Reset, 1)                                                                                        \
    X(fmi2GetReal, 1)                                                                                      \
    X(fmi2GetInteger, 1)                                                                                   \
    X(fmi2GetBoolean, 1)                                                                                   \
    X(fmi2GetString, 1)                                                                                    \
    X(fmi2SetReal, 1)                                                                                      \
    X(fmi2SetInteger, 1)                                                                                   \
    X(fmi2SetBoolean, 1)                                                                                   \
    X(fmi2SetString, 1)                                                                                    \
    X(fmi2GetFMUstate, 1)                                                                                  \
    X(fmi2SetFMUstate, 1)                                                                                  \
    X(fmi2FreeFMUstate, 1)                                                                                 \
    X(fmi2SerializedFMUstateSize, 1)                                                                       \
    X(fmi2SerializeFMUstate, 1)                                                                            \
    X(fmi2DeSerializeFMUstate, 1)                                                                          \
    X(fmi2GetDirectionalDerivative, 1)                                                                     \
    X(fmi2EnterEventMode, 1)                                                                               \
    X(fmi2NewDiscreteStates, 1)                                                                            \
    X(fmi2EnterContinuousTimeMode, 1)                                                                      \
    X(fmi2CompletedIntegratorStep, 1)                                                                      \
    X(fmi2SetTime, 1)                                                                                      \
    X(fmi2SetContinuousStates, 1)                                                                          \
    X(fmi2GetDerivatives, 1)                                                                               \
    X(fmi2GetEventIndicators, 1)                                                                           \
    X(fmi2GetContinuousStates, 1)                                                                          \
    X(fmi2GetNominalsOfContinuousStates, 1)                                                                \
    X(fmi2SetRealInputDerivatives, 1)                                                                      \
    X(fmi2GetRealOutputDerivatives, 1)                                                                     \
    X(fmi2DoStep, 1)                                                                                       \
    X(fmi2CancelStep, 1)                                                                                   \
    X(fmi2GetStatus, 1)                                                                                    \
    X(fmi2GetRealStatus, 1)                                                                                \
    X(fmi2GetIntegerStatus, 1)                                                                             \
    X(fmi2GetBooleanStatus, 1)                                                                             \
    X(fmi2GetStringStatus, 1)

/* The table: one pointer of the standard's type per function. */
#define FIELD(name, required) name##TYPE *name;
static struct {
    FMI2_FUNCTIONS(FIELD)
} fmi2_loaded;
#undef FIELD

/* Loads `path` and fills the table; returns the number of required
 * functions that are missing, or -1 if the library does not load. */
static int load(const char *path) {
    int exported = 0, missing = 0;
#ifdef _WIN32
    void *library = LoadLibraryA(path);
    if (library == NULL) {
        printf("FAIL: LoadLibrary(%s): error %lu\n", path, (unsigned long)GetLastError());
        return -1;
    }
    /* GetProcAddress returns a function pointer: cast to the standard's type. */
#define RESOLVE(name, required) fmi2_loaded.name = (name##TYPE *)GetProcAddress(library, #name);
#else
    void *library = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (library == NULL) {
        printf("FAIL: dlopen(%s): %s\n", path, dlerror());
        return -1;
    }
    /* POSIX: a dlsym result is stored into the function pointer's bytes. */
#define RESOLVE(name, required)                                                                            \
    {                                                                                                      \
        void *symbol = dlsym(library, #name);                                                              \
        memcpy(&fmi2_loaded.name, &symbol, sizeof symbol);                                                 \
    }
#endif
#define COUNT(name, required)                                                                              \
    RESOLVE(name, required)                                                                                \
    if (fmi2_loaded.name != NULL) {                                                                        \
        exported++;                                                                                        \
    } else if (required) {                                                                                 \
        printf("FAIL: the binary exports no %s\n", #name);                                                 \
        missing++;                                                                                         \
    }
    FMI2_FUNCTIONS(COUNT)
#undef COUNT
#undef RESOLVE
    printf("exports %d of the FMI 2.0 functions\n", exported);
    /* The library stays loaded until the process ends, as in a tool. */
    return missing;
}

/* From here on every fmi2 function name is the loaded one. */
#undef fmi2FullName
#define fmi2FullName(name) (*fmi2_loaded.name)

#define main harness_main
#include "harness.c"
#undef main

int main(int argc, char **argv) {
    int missing;
    if (argc != 5) {
        fprintf(stderr, "usage: %s LIBRARY GUID VR_P_AVG VR_M\n", argv[0]);
        return 2;
    }
    missing = load(argv[1]);
    if (missing != 0) {
        return 1;
    }
    return harness_main(argc - 1, argv + 1);
}
