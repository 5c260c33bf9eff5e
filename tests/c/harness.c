/* C importer of the BallScrewEHSA FMU, built and run by
 * build/packager/tests/c_harness.rs.
 *
 * It includes the standard's fmi2Functions.h and the framework's generated
 * fmu_framework.h (the Rust function types of every export, which the export
 * macro checks each symbol against) together, and initialises a pointer of
 * each of our types with the standard's declaration of the function: with
 * -Werror a type of ours that differs from the standard's is a compile
 * error. It calls the library directly (linked, not loaded).
 *
 * usage: harness GUID VR_P_AVG VR_M
 * Prints "P_avg <value>" for the headline case (0..20 s at 1 ms), and
 * "FAIL: ..." for every failed check; exits nonzero if any check failed. */

#include "fmi2Functions.h"
#include "fmu_framework.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Each exported function's Rust type is the standard's. */
static void same_types(void) {
    rs_fmi2GetTypesPlatformTYPE gettypesplatform = fmi2GetTypesPlatform;
    (void)gettypesplatform;
    rs_fmi2GetVersionTYPE getversion = fmi2GetVersion;
    (void)getversion;
    rs_fmi2SetDebugLoggingTYPE setdebuglogging = fmi2SetDebugLogging;
    (void)setdebuglogging;
    rs_fmi2InstantiateTYPE instantiate = fmi2Instantiate;
    (void)instantiate;
    rs_fmi2FreeInstanceTYPE freeinstance = fmi2FreeInstance;
    (void)freeinstance;
    rs_fmi2SetupExperimentTYPE setupexperiment = fmi2SetupExperiment;
    (void)setupexperiment;
    rs_fmi2EnterInitializationModeTYPE enterinitializationmode = fmi2EnterInitializationMode;
    (void)enterinitializationmode;
    rs_fmi2ExitInitializationModeTYPE exitinitializationmode = fmi2ExitInitializationMode;
    (void)exitinitializationmode;
    rs_fmi2TerminateTYPE terminate = fmi2Terminate;
    (void)terminate;
    rs_fmi2ResetTYPE reset = fmi2Reset;
    (void)reset;
    rs_fmi2GetRealTYPE getreal = fmi2GetReal;
    (void)getreal;
    rs_fmi2GetIntegerTYPE getinteger = fmi2GetInteger;
    (void)getinteger;
    rs_fmi2GetBooleanTYPE getboolean = fmi2GetBoolean;
    (void)getboolean;
    rs_fmi2GetStringTYPE getstring = fmi2GetString;
    (void)getstring;
    rs_fmi2SetRealTYPE setreal = fmi2SetReal;
    (void)setreal;
    rs_fmi2SetIntegerTYPE setinteger = fmi2SetInteger;
    (void)setinteger;
    rs_fmi2SetBooleanTYPE setboolean = fmi2SetBoolean;
    (void)setboolean;
    rs_fmi2SetStringTYPE setstring = fmi2SetString;
    (void)setstring;
    rs_fmi2GetFMUstateTYPE getfmustate = fmi2GetFMUstate;
    (void)getfmustate;
    rs_fmi2SetFMUstateTYPE setfmustate = fmi2SetFMUstate;
    (void)setfmustate;
    rs_fmi2FreeFMUstateTYPE freefmustate = fmi2FreeFMUstate;
    (void)freefmustate;
    rs_fmi2SerializedFMUstateSizeTYPE serializedfmustatesize = fmi2SerializedFMUstateSize;
    (void)serializedfmustatesize;
    rs_fmi2SerializeFMUstateTYPE serializefmustate = fmi2SerializeFMUstate;
    (void)serializefmustate;
    rs_fmi2DeSerializeFMUstateTYPE deserializefmustate = fmi2DeSerializeFMUstate;
    (void)deserializefmustate;
    rs_fmi2GetDirectionalDerivativeTYPE getdirectionalderivative = fmi2GetDirectionalDerivative;
    (void)getdirectionalderivative;
    rs_fmi2SetRealInputDerivativesTYPE setrealinputderivatives = fmi2SetRealInputDerivatives;
    (void)setrealinputderivatives;
    rs_fmi2GetRealOutputDerivativesTYPE getrealoutputderivatives = fmi2GetRealOutputDerivatives;
    (void)getrealoutputderivatives;
    rs_fmi2DoStepTYPE dostep = fmi2DoStep;
    (void)dostep;
    rs_fmi2CancelStepTYPE cancelstep = fmi2CancelStep;
    (void)cancelstep;
    rs_fmi2GetStatusTYPE getstatus = fmi2GetStatus;
    (void)getstatus;
    rs_fmi2GetRealStatusTYPE getrealstatus = fmi2GetRealStatus;
    (void)getrealstatus;
    rs_fmi2GetIntegerStatusTYPE getintegerstatus = fmi2GetIntegerStatus;
    (void)getintegerstatus;
    rs_fmi2GetBooleanStatusTYPE getbooleanstatus = fmi2GetBooleanStatus;
    (void)getbooleanstatus;
    rs_fmi2GetStringStatusTYPE getstringstatus = fmi2GetStringStatus;
    (void)getstringstatus;
}

#define STEP 1e-3
#define STEPS_20S 20000
#define HALF 10000
#define MAX_MESSAGES 64
#define TEXT 1024

static int failures = 0;

#define CHECK(cond, ...)                                                                                   \
    do {                                                                                                   \
        if (!(cond)) {                                                                                     \
            failures++;                                                                                    \
            printf("FAIL (line %d): ", __LINE__);                                                          \
            printf(__VA_ARGS__);                                                                           \
            printf("\n");                                                                                  \
        }                                                                                                  \
    } while (0)

/* What the logger received. */
typedef struct {
    fmi2ComponentEnvironment environment;
    char instance[TEXT];
    fmi2Status status;
    char category[TEXT];
    char text[TEXT];
} Message;

static Message messages[MAX_MESSAGES];
static int n_messages = 0;
static int dropped = 0;

/* One environment per instance; the logger must get back the one given. */
typedef struct {
    const char *label;
    int calls;
} Environment;

static void copy(char *to, const char *from) {
    if (from == NULL) {
        strcpy(to, "(NULL)");
    } else {
        strncpy(to, from, TEXT - 1);
        to[TEXT - 1] = '\0';
    }
}

static void logger(fmi2ComponentEnvironment environment, fmi2String instanceName, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    Message *m;
    va_list args;
    if (environment != NULL) {
        ((Environment *)environment)->calls++;
    }
    if (n_messages == MAX_MESSAGES) {
        dropped++;
        return;
    }
    m = &messages[n_messages++];
    m->environment = environment;
    copy(m->instance, instanceName);
    m->status = status;
    copy(m->category, category);
    if (message == NULL) {
        strcpy(m->text, "(NULL format)");
    } else {
        va_start(args, message);
        vsnprintf(m->text, TEXT, message, args);
        va_end(args);
    }
    printf("log: [%s] %s status=%d: %s\n", m->instance, m->category, (int)m->status, m->text);
}

static const Message *last_message(void) {
    return n_messages > 0 ? &messages[n_messages - 1] : NULL;
}

/* Steps from `from` to `to` (step counts) at 1 ms. */
static fmi2Status run(fmi2Component c, int from, int to) {
    int i;
    for (i = from; i < to; i++) {
        fmi2Status s = fmi2DoStep(c, i * STEP, STEP, fmi2True);
        if (s != fmi2OK) {
            printf("FAIL: fmi2DoStep at t = %g returned %d\n", i * STEP, (int)s);
            failures++;
            return s;
        }
    }
    return fmi2OK;
}

/* "<label>_bits <the 64 bits of x in hex>": how build/cross/test.sh compares
 * the platforms' results, bit for bit, without any printf's rounding. */
static void print_bits(const char *label, fmi2Real x) {
    unsigned long long bits;
    memcpy(&bits, &x, sizeof bits);
    printf("%s_bits %08lx%08lx\n", label, (unsigned long)(bits >> 32), (unsigned long)(bits & 0xffffffffUL));
}

static fmi2Real get_real(fmi2Component c, fmi2ValueReference vr) {
    fmi2Real value = -12345.0;
    fmi2Status s = fmi2GetReal(c, &vr, 1, &value);
    CHECK(s == fmi2OK, "fmi2GetReal(vr %u) returned %d", (unsigned)vr, (int)s);
    return value;
}

static fmi2Real fmu_time(fmi2Component c) {
    fmi2Real t = -1.0;
    fmi2Status s = fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &t);
    CHECK(s == fmi2OK, "fmi2GetRealStatus(fmi2LastSuccessfulTime) returned %d", (int)s);
    return t;
}

static fmi2Component instantiate(const char *name, const char *guid, Environment *environment) {
    fmi2CallbackFunctions functions;
    fmi2Component c;
    functions.logger = logger;
    functions.allocateMemory = calloc;
    functions.freeMemory = free;
    functions.stepFinished = NULL;
    functions.componentEnvironment = environment;
    c = fmi2Instantiate(name, fmi2CoSimulation, guid, "file:///tmp/BallScrewEHSA/resources", &functions, fmi2False,
                        fmi2False);
    /* The callbacks were on the stack: the FMU must have copied them. */
    memset(&functions, 0, sizeof functions);
    return c;
}

static int initialize(fmi2Component c) {
    return fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, 20.0) == fmi2OK &&
           fmi2EnterInitializationMode(c) == fmi2OK && fmi2ExitInitializationMode(c) == fmi2OK;
}

int main(int argc, char **argv) {
    same_types();
    const char *guid;
    fmi2ValueReference vr_p_avg, vr_m;
    Environment env_a = {"A", 0}, env_b = {"B", 0}, env_c = {"C", 0};
    char name_a[64], name_b[64];
    fmi2Component a, b, c;
    fmi2FMUstate at_10 = NULL, restored = NULL, in_c = NULL, kept;
    fmi2Real p_avg, again;
    size_t size = 0;
    fmi2Byte *bytes;
    const Message *m;
    int before;

    if (argc != 4) {
        fprintf(stderr, "usage: %s GUID VR_P_AVG VR_M\n", argv[0]);
        return 2;
    }
    guid = argv[1];
    vr_p_avg = (fmi2ValueReference)strtoul(argv[2], NULL, 10);
    vr_m = (fmi2ValueReference)strtoul(argv[3], NULL, 10);

    CHECK(strcmp(fmi2GetVersion(), fmi2Version) == 0, "fmi2GetVersion() = \"%s\"", fmi2GetVersion());
    CHECK(strcmp(fmi2GetTypesPlatform(), fmi2TypesPlatform) == 0, "fmi2GetTypesPlatform() = \"%s\"",
          fmi2GetTypesPlatform());

    /* A wrong GUID is refused with a message. */
    before = n_messages;
    c = instantiate("wrong-guid", "{00000000-0000-0000-0000-000000000000}", &env_c);
    CHECK(c == NULL, "fmi2Instantiate accepted a wrong GUID");
    CHECK(n_messages == before + 1 && strstr(last_message()->text, "GUID") != NULL,
          "no message about the wrong GUID");

    /* The headline case: 0..20 s at 1 ms, with an FMU state saved at 10 s. */
    strcpy(name_a, "harness-A");
    a = instantiate(name_a, guid, &env_a);
    if (a == NULL) {
        printf("FAIL: fmi2Instantiate(\"%s\", GUID %s) returned NULL\n", name_a, guid);
        return 1;
    }
    if (!initialize(a)) {
        printf("FAIL: initialization of A\n");
        return 1;
    }
    run(a, 0, HALF);
    CHECK(fmi2GetFMUstate(a, &at_10) == fmi2OK && at_10 != NULL, "fmi2GetFMUstate");
    run(a, HALF, STEPS_20S);
    p_avg = get_real(a, vr_p_avg);
    printf("P_avg %.10f\n", p_avg);
    print_bits("P_avg", p_avg);
    CHECK(fmu_time(a) > 19.999 && fmu_time(a) < 20.001, "time after 20000 steps: %.17g", fmu_time(a));

    /* Back to 10 s and on again: bit-identical. */
    CHECK(fmi2SetFMUstate(a, at_10) == fmi2OK, "fmi2SetFMUstate");
    CHECK(fmu_time(a) > 9.999 && fmu_time(a) < 10.001, "time after fmi2SetFMUstate: %.17g", fmu_time(a));
    run(a, HALF, STEPS_20S);
    again = get_real(a, vr_p_avg);
    CHECK(again == p_avg, "P_avg after fmi2SetFMUstate and 10 s more: %.17g, not %.17g", again, p_avg);

    /* Serialize the 10-s state, deserialize it, restore it. */
    CHECK(fmi2SerializedFMUstateSize(a, at_10, &size) == fmi2OK && size > 0, "fmi2SerializedFMUstateSize");
    bytes = malloc(size);
    if (bytes == NULL) {
        printf("FAIL: malloc(%lu)\n", (unsigned long)size);
        return 1;
    }
    CHECK(fmi2SerializeFMUstate(a, at_10, bytes, size) == fmi2OK, "fmi2SerializeFMUstate");
    before = n_messages;
    CHECK(fmi2SerializeFMUstate(a, at_10, bytes, size - 1) == fmi2Error, "a too small size was accepted");
    CHECK(n_messages == before + 1 && strstr(last_message()->text, "size") != NULL, "no message about the size");
    /* That error put A in the Error state, which a state restores. */
    CHECK(fmi2DeSerializeFMUstate(a, bytes, size, &restored) == fmi2OK && restored != NULL,
          "fmi2DeSerializeFMUstate");
    CHECK(fmi2SetFMUstate(a, restored) == fmi2OK, "fmi2SetFMUstate of a deserialized state");
    CHECK(fmu_time(a) > 9.999 && fmu_time(a) < 10.001, "time of the deserialized state: %.17g", fmu_time(a));
    run(a, HALF, STEPS_20S);
    again = get_real(a, vr_p_avg);
    CHECK(again == p_avg, "P_avg after deserialization and 10 s more: %.17g, not %.17g", again, p_avg);

    /* Getting into an existing state overwrites it in place. */
    kept = restored;
    CHECK(fmi2GetFMUstate(a, &restored) == fmi2OK && restored == kept, "fmi2GetFMUstate into an existing state");
    CHECK(fmi2SetFMUstate(a, at_10) == fmi2OK && fmu_time(a) < 10.001, "fmi2SetFMUstate back to 10 s");
    CHECK(fmi2SetFMUstate(a, restored) == fmi2OK && fmu_time(a) > 19.999, "the state was not overwritten");

    CHECK(fmi2FreeFMUstate(a, &restored) == fmi2OK && restored == NULL, "fmi2FreeFMUstate");
    CHECK(fmi2FreeFMUstate(a, &at_10) == fmi2OK && at_10 == NULL, "fmi2FreeFMUstate");
    CHECK(fmi2FreeFMUstate(a, &at_10) == fmi2OK, "fmi2FreeFMUstate of NULL");
    CHECK(fmi2Terminate(a) == fmi2OK, "fmi2Terminate");

    /* The same bytes in another instance continue there identically. */
    c = instantiate("harness-C", guid, &env_c);
    CHECK(c != NULL, "fmi2Instantiate C");
    if (c != NULL) {
        CHECK(fmi2DeSerializeFMUstate(c, bytes, size, &in_c) == fmi2OK, "fmi2DeSerializeFMUstate in C");
        CHECK(fmi2SetFMUstate(c, in_c) == fmi2OK, "fmi2SetFMUstate in C");
        run(c, HALF, STEPS_20S);
        again = get_real(c, vr_p_avg);
        CHECK(again == p_avg, "P_avg in C: %.17g, not %.17g", again, p_avg);
        /* A state of C is not one of A. */
        before = n_messages;
        CHECK(fmi2SetFMUstate(a, in_c) == fmi2Error, "A accepted a state of C");
        CHECK(n_messages == before + 1, "no message for a foreign state");
        CHECK(fmi2FreeFMUstate(c, &in_c) == fmi2OK && in_c == NULL, "fmi2FreeFMUstate in C");
        fmi2FreeInstance(c);
    }
    free(bytes);
    fmi2FreeInstance(a);

    /* B: its name buffer is overwritten after fmi2Instantiate; messages keep
     * the name it had. */
    strcpy(name_b, "harness-B");
    b = instantiate(name_b, guid, &env_b);
    CHECK(b != NULL, "fmi2Instantiate B");
    if (b == NULL) {
        return 1;
    }
    memset(name_b, 'X', sizeof name_b - 1);
    name_b[sizeof name_b - 1] = '\0';

    /* m = -1 is refused with a message naming m and -1, and not applied. */
    {
        const fmi2Real minus_one = -1.0;
        fmi2Real mass;
        before = n_messages;
        CHECK(fmi2SetReal(b, &vr_m, 1, &minus_one) == fmi2Error, "fmi2SetReal(m = -1) was not refused");
        m = last_message();
        CHECK(n_messages == before + 1, "%d messages for fmi2SetReal(m = -1), not 1", n_messages - before);
        if (n_messages == before + 1) {
            CHECK(strstr(m->text, "m = -1") != NULL, "the message is \"%s\"", m->text);
            CHECK(m->status == fmi2Error, "status %d", (int)m->status);
            CHECK(strcmp(m->category, "logStatusError") == 0, "category %s", m->category);
            CHECK(strcmp(m->instance, "harness-B") == 0, "instance name \"%s\" in the message", m->instance);
            CHECK(m->environment == &env_b, "environment %p, not %p", m->environment, (void *)&env_b);
        }
        mass = get_real(b, vr_m);
        CHECK(mass == 24.0, "m = %g after the refused fmi2SetReal", mass);
    }

    /* A '%' in a logged text reaches the importer as text, not as format. */
    {
        fmi2String categories[1];
        categories[0] = "100%s%n";
        before = n_messages;
        CHECK(fmi2SetDebugLogging(b, fmi2True, 1, categories) == fmi2Error,
              "an unknown category was accepted");
        m = last_message();
        CHECK(n_messages == before + 1, "%d messages for the unknown category, not 1", n_messages - before);
        if (n_messages == before + 1) {
            CHECK(strstr(m->text, "\"100%s%n\"") != NULL, "the message is \"%s\"", m->text);
            CHECK(strcmp(m->instance, "harness-B") == 0, "instance name \"%s\" in the message", m->instance);
        }
    }

    /* Reset leaves the Error state; B runs the headline case too. */
    CHECK(fmi2Reset(b) == fmi2OK, "fmi2Reset of B");
    CHECK(initialize(b), "initialize B");
    run(b, 0, STEPS_20S);
    again = get_real(b, vr_p_avg);
    CHECK(again == p_avg, "P_avg of B: %.17g, not %.17g", again, p_avg);
    fmi2FreeInstance(b);

    /* Every message went to the environment of its instance. */
    {
        int i;
        for (i = 0; i < n_messages; i++) {
            const Message *x = &messages[i];
            const Environment *expected = strcmp(x->instance, "harness-A") == 0   ? &env_a
                                          : strcmp(x->instance, "harness-B") == 0 ? &env_b
                                                                                  : &env_c;
            CHECK(x->environment == expected, "message %d of [%s] got environment %p", i, x->instance,
                  x->environment);
        }
        CHECK(env_a.calls + env_b.calls + env_c.calls == n_messages + dropped, "logger calls");
        CHECK(dropped == 0, "%d messages dropped", dropped);
    }

    if (failures != 0) {
        printf("%d checks failed\n", failures);
        return 1;
    }
    printf("all checks passed (%d messages logged)\n", n_messages);
    return 0;
}
