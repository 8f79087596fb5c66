/* evtorque_fmu.c: FMI 2.0 co-simulation interface around an evtorque C export (written for
 * evtorque; the interface follows the FMI 2.0 standard, declarations in fmi2_api.h).
 *
 * Variables: value references 0 .. EVT_FMU_N_INPUTS - 1 are the model's inputs (Real, start values
 * EVT_FMU_INPUT_STARTS: 0, a road friction 1, a dry road),
 * EVT_FMU_N_INPUTS is its output. The model is a sampled system with sample time
 * EVT_FMU_SAMPLE_TIME_S: fmi2DoStep(t, h) with h = k * sample time (k >= 1) runs k samples with
 * the inputs held at the values set before the call; the output after the step is the model's
 * output of the last of them. Any other step size is refused with fmi2Error and a logger message.
 *
 * Warm start: fmi2ExitInitializationMode starts the model from the inputs set by then (at
 * instantiation every input is at its start value), as if the car had been held there: the model
 * runs with those inputs held until its output settles (at most SETTLE_SAMPLES samples), then its
 * history is filled as the C export's warm function fills it, with the held inputs and the settled
 * output (the consistent output), which is the output after initialization. An FMU started
 * mid-drive so starts in the state the drive is in, not at rest.
 *
 * Everything an instance needs is in its struct (allocated with the environment's
 * allocateMemory): no global state, so any number of instances run side by side.
 *
 * evtorque_fmu_config.h (generated at export) includes the model's header and defines
 * EVT_FMU_GUID, EVT_FMU_N_INPUTS, EVT_FMU_WINDOW, EVT_FMU_SAMPLE_TIME_S, EVT_FMU_STATE,
 * EVT_FMU_INIT, EVT_FMU_WARM, EVT_FMU_STEP, EVT_FMU_VARIABLE_NAMES and EVT_FMU_INPUT_STARTS.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "fmi2_api.h"
#include "evtorque_fmu_config.h"

#define STEP_TOLERANCE 1e-9 /* relative: a step is k sample times within this */
/* The warm start's settling: at most this many samples, until the output changes by no more than
 * SETTLE_TOLERANCE * (1 + |y|) from one sample to the next (ident.fmu.settled_output mirrors it). */
#define SETTLE_SAMPLES 20000
#define SETTLE_TOLERANCE 1e-12

typedef enum { MODE_INSTANTIATED, MODE_INITIALIZATION, MODE_STEP_COMPLETE, MODE_TERMINATED,
               MODE_ERROR } fmu_mode;

typedef struct {
    EVT_FMU_STATE model; /* the model's own history */
    double u[EVT_FMU_N_INPUTS];
    double y;
    double start_time_s;
    double steps; /* samples run since initialization (a double: never overflows in practice) */
    fmu_mode mode;
    int logging_on;
    char *name;
    fmi2CallbackLogger logger;
    fmi2CallbackFreeMemory free_memory;
    fmi2ComponentEnvironment environment;
} instance;

static const char *const variable_names[EVT_FMU_N_INPUTS + 1] = EVT_FMU_VARIABLE_NAMES;
static const double input_starts[EVT_FMU_N_INPUTS] = EVT_FMU_INPUT_STARTS;

/* A message to the environment's logger. The logger takes a printf format, so the formatted text
 * is passed with its '%' doubled. Errors always go out, other messages only with logging on. */
static void say(const instance *c, fmi2Status status, const char *fmt, ...)
{
    char text[512], escaped[1024];
    size_t i, j = 0;
    va_list args;
    if (c == NULL || c->logger == NULL || (status < fmi2Discard && !c->logging_on)) return;
    va_start(args, fmt);
    vsnprintf(text, sizeof text, fmt, args);
    va_end(args);
    for (i = 0; text[i] != '\0' && j + 2 < sizeof escaped; ++i) {
        if (text[i] == '%') escaped[j++] = '%';
        escaped[j++] = text[i];
    }
    escaped[j] = '\0';
    c->logger(c->environment, c->name, status,
              status >= fmi2Discard ? "logStatusError" : "logAll", escaped);
}

static fmi2Status fail(instance *c, const char *fmt, const char *function, const char *detail)
{
    say(c, fmi2Error, fmt, function, detail);
    c->mode = MODE_ERROR;
    return fmi2Error;
}

static const char *mode_name(fmu_mode mode)
{
    switch (mode) {
    case MODE_INSTANTIATED: return "instantiated";
    case MODE_INITIALIZATION: return "initialization mode";
    case MODE_STEP_COMPLETE: return "step mode";
    case MODE_TERMINATED: return "terminated";
    default: return "error";
    }
}

/* 1 if the call is allowed in the current mode, else log and move to the error mode */
static int allowed(instance *c, const char *function, unsigned modes)
{
    if (modes & (1u << c->mode)) return 1;
    fail(c, "%s: not allowed in %s", function, mode_name(c->mode));
    return 0;
}

#define IN(mode) (1u << (mode))

/* Inputs at their start values, the model's history at rest until the warm start. */
static void start_at_rest(instance *c)
{
    int j;
    EVT_FMU_INIT(&c->model);
    for (j = 0; j < EVT_FMU_N_INPUTS; ++j) c->u[j] = input_starts[j];
    c->y = 0.0;
    c->start_time_s = 0.0;
    c->steps = 0.0;
    c->mode = MODE_INSTANTIATED;
}

/* The warm start (see the top of this file): settle at the held inputs, then fill the history with
 * them and the settled output. Returns the number of samples it took to settle. */
static long start_from_inputs(instance *c)
{
    double y = 0.0, last = 0.0;
    long i;
    int j;
    EVT_FMU_INIT(&c->model);
    for (j = 0; j < EVT_FMU_WINDOW; ++j) EVT_FMU_WARM(&c->model, c->u, 0.0);
    for (i = 0; i < SETTLE_SAMPLES; ++i) {
        y = EVT_FMU_STEP(&c->model, c->u);
        if (!isfinite(y)) break;
        if (i > 0 && fabs(y - last) <= SETTLE_TOLERANCE * (1.0 + fabs(y))) break;
        last = y;
    }
    if (!isfinite(y)) {
        say(c, fmi2Warning, "fmi2ExitInitializationMode: the model does not settle at the inputs given "
            "(its output is not finite); starting from the output %g", last);
        y = last;
    }
    EVT_FMU_INIT(&c->model);
    for (j = 0; j < EVT_FMU_WINDOW; ++j) EVT_FMU_WARM(&c->model, c->u, y);
    c->y = y;
    return i + 1;
}

/* ---- common functions -------------------------------------------------------------------- */
const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }

const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component component, fmi2Boolean loggingOn,
                               size_t nCategories, const fmi2String categories[])
{
    instance *c = (instance *)component;
    size_t i;
    if (c == NULL) return fmi2Error;
    for (i = 0; i < nCategories; ++i) {
        if (categories[i] == NULL || (strcmp(categories[i], "logStatusError") != 0
                                      && strcmp(categories[i], "logAll") != 0))
            return fail(c, "%s: unknown log category '%s'; expected logStatusError or logAll",
                        "fmi2SetDebugLogging", categories[i] ? categories[i] : "(null)");
    }
    c->logging_on = loggingOn ? 1 : 0;
    return fmi2OK;
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation,
                              const fmi2CallbackFunctions *functions, fmi2Boolean visible,
                              fmi2Boolean loggingOn)
{
    instance probe, *c;
    const char *name = instanceName ? instanceName : "";
    size_t length = strlen(name);
    (void)fmuResourceLocation;
    (void)visible;
    if (functions == NULL || functions->allocateMemory == NULL || functions->freeMemory == NULL)
        return NULL; /* the standard requires both; nothing to log with */
    memset(&probe, 0, sizeof probe);
    probe.logger = functions->logger;
    probe.environment = functions->componentEnvironment;
    probe.name = (char *)name;
    if (fmuType != fmi2CoSimulation) {
        say(&probe, fmi2Error, "fmi2Instantiate: fmuType %d; this FMU is co-simulation only",
            (int)fmuType);
        return NULL;
    }
    if (fmuGUID == NULL || strcmp(fmuGUID, EVT_FMU_GUID) != 0) {
        say(&probe, fmi2Error, "fmi2Instantiate: GUID %s; expected %s (modelDescription.xml of "
            "another FMU?)", fmuGUID ? fmuGUID : "(null)", EVT_FMU_GUID);
        return NULL;
    }
    c = (instance *)functions->allocateMemory(1, sizeof *c);
    if (c == NULL) return NULL;
    memset(c, 0, sizeof *c);
    c->name = (char *)functions->allocateMemory(length + 1, 1);
    if (c->name == NULL) {
        functions->freeMemory(c);
        return NULL;
    }
    memcpy(c->name, name, length + 1);
    c->logger = functions->logger;
    c->free_memory = functions->freeMemory;
    c->environment = functions->componentEnvironment;
    c->logging_on = loggingOn ? 1 : 0;
    start_at_rest(c);
    say(c, fmi2OK, "fmi2Instantiate: %d inputs, sample time %.17g s", EVT_FMU_N_INPUTS,
        EVT_FMU_SAMPLE_TIME_S);
    return c;
}

void fmi2FreeInstance(fmi2Component component)
{
    instance *c = (instance *)component;
    if (c == NULL) return;
    c->free_memory(c->name);
    c->free_memory(c);
}

fmi2Status fmi2SetupExperiment(fmi2Component component, fmi2Boolean toleranceDefined,
                               fmi2Real tolerance, fmi2Real startTime,
                               fmi2Boolean stopTimeDefined, fmi2Real stopTime)
{
    instance *c = (instance *)component;
    (void)toleranceDefined;
    (void)tolerance; /* a discrete-time model: nothing to solve */
    (void)stopTimeDefined;
    (void)stopTime;
    if (c == NULL) return fmi2Error;
    if (!allowed(c, "fmi2SetupExperiment", IN(MODE_INSTANTIATED))) return fmi2Error;
    if (!isfinite(startTime)) return fail(c, "%s: startTime %s; expected a finite time",
                                          "fmi2SetupExperiment", "not finite");
    c->start_time_s = startTime;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component component)
{
    instance *c = (instance *)component;
    if (c == NULL) return fmi2Error;
    if (!allowed(c, "fmi2EnterInitializationMode", IN(MODE_INSTANTIATED))) return fmi2Error;
    c->mode = MODE_INITIALIZATION;
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component component)
{
    instance *c = (instance *)component;
    long samples;
    if (c == NULL) return fmi2Error;
    if (!allowed(c, "fmi2ExitInitializationMode", IN(MODE_INITIALIZATION))) return fmi2Error;
    samples = start_from_inputs(c);
    c->mode = MODE_STEP_COMPLETE;
    say(c, fmi2OK, "fmi2ExitInitializationMode: warm start at the inputs given, output %.17g after "
        "%ld samples held, t = %.17g s", c->y, samples, c->start_time_s);
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component component)
{
    instance *c = (instance *)component;
    if (c == NULL) return fmi2Error;
    if (!allowed(c, "fmi2Terminate", IN(MODE_STEP_COMPLETE) | IN(MODE_ERROR))) return fmi2Error;
    c->mode = MODE_TERMINATED;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component component)
{
    instance *c = (instance *)component;
    if (c == NULL) return fmi2Error;
    start_at_rest(c);
    say(c, fmi2OK, "fmi2Reset: inputs at their start values; the warm start follows the next initialization");
    return fmi2OK;
}

/* ---- values ------------------------------------------------------------------------------ */
fmi2Status fmi2GetReal(fmi2Component component, const fmi2ValueReference vr[], size_t nvr,
                       fmi2Real value[])
{
    instance *c = (instance *)component;
    size_t i;
    char detail[64];
    if (c == NULL) return fmi2Error;
    if (nvr == 0) return fmi2OK;
    if (!allowed(c, "fmi2GetReal", IN(MODE_INITIALIZATION) | IN(MODE_STEP_COMPLETE)
                 | IN(MODE_TERMINATED) | IN(MODE_ERROR)))
        return fmi2Error;
    for (i = 0; i < nvr; ++i) {
        if (vr[i] < EVT_FMU_N_INPUTS) {
            value[i] = c->u[vr[i]];
        } else if (vr[i] == EVT_FMU_N_INPUTS) {
            value[i] = c->y;
        } else {
            snprintf(detail, sizeof detail, "%u", vr[i]);
            return fail(c, "%s: no Real variable with value reference %s", "fmi2GetReal", detail);
        }
    }
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component component, const fmi2ValueReference vr[], size_t nvr,
                       const fmi2Real value[])
{
    instance *c = (instance *)component;
    size_t i;
    char detail[96];
    if (c == NULL) return fmi2Error;
    if (nvr == 0) return fmi2OK;
    if (!allowed(c, "fmi2SetReal", IN(MODE_INSTANTIATED) | IN(MODE_INITIALIZATION)
                 | IN(MODE_STEP_COMPLETE)))
        return fmi2Error;
    for (i = 0; i < nvr; ++i) {
        if (vr[i] == EVT_FMU_N_INPUTS)
            return fail(c, "%s: %s is the output; expected an input", "fmi2SetReal",
                        variable_names[EVT_FMU_N_INPUTS]);
        if (vr[i] > EVT_FMU_N_INPUTS) {
            snprintf(detail, sizeof detail, "%u", vr[i]);
            return fail(c, "%s: no Real variable with value reference %s", "fmi2SetReal", detail);
        }
        if (!isfinite(value[i]))
            return fail(c, "%s: %s is not finite; expected a finite value", "fmi2SetReal",
                        variable_names[vr[i]]);
    }
    for (i = 0; i < nvr; ++i) c->u[vr[i]] = value[i];
    return fmi2OK;
}

static fmi2Status no_variables(fmi2Component component, size_t nvr, const char *function)
{
    instance *c = (instance *)component;
    if (c == NULL) return fmi2Error;
    if (nvr == 0) return fmi2OK;
    return fail(c, "%s: this FMU has no %s variables", function,
                strstr(function, "Integer") ? "Integer"
                : strstr(function, "Boolean") ? "Boolean" : "String");
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Integer value[])
{
    (void)vr;
    (void)value;
    return no_variables(c, nvr, "fmi2GetInteger");
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Boolean value[])
{
    (void)vr;
    (void)value;
    return no_variables(c, nvr, "fmi2GetBoolean");
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         fmi2String value[])
{
    (void)vr;
    (void)value;
    return no_variables(c, nvr, "fmi2GetString");
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Integer value[])
{
    (void)vr;
    (void)value;
    return no_variables(c, nvr, "fmi2SetInteger");
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Boolean value[])
{
    (void)vr;
    (void)value;
    return no_variables(c, nvr, "fmi2SetBoolean");
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         const fmi2String value[])
{
    (void)vr;
    (void)value;
    return no_variables(c, nvr, "fmi2SetString");
}

/* ---- what this FMU does not support (its modelDescription.xml says so) ------------------- */
static fmi2Status unsupported(fmi2Component component, const char *function, const char *flag)
{
    instance *c = (instance *)component;
    if (c == NULL) return fmi2Error;
    return fail(c, "%s: not supported (%s in modelDescription.xml)", function, flag);
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *FMUstate)
{
    (void)FMUstate;
    return unsupported(c, "fmi2GetFMUstate", "canGetAndSetFMUstate=false");
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate)
{
    (void)FMUstate;
    return unsupported(c, "fmi2SetFMUstate", "canGetAndSetFMUstate=false");
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *FMUstate)
{
    (void)FMUstate;
    return unsupported(c, "fmi2FreeFMUstate", "canGetAndSetFMUstate=false");
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate FMUstate, size_t *size)
{
    (void)FMUstate;
    (void)size;
    return unsupported(c, "fmi2SerializedFMUstateSize", "canSerializeFMUstate=false");
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate FMUstate,
                                 fmi2Byte serializedState[], size_t size)
{
    (void)FMUstate;
    (void)serializedState;
    (void)size;
    return unsupported(c, "fmi2SerializeFMUstate", "canSerializeFMUstate=false");
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[],
                                   size_t size, fmi2FMUstate *FMUstate)
{
    (void)serializedState;
    (void)size;
    (void)FMUstate;
    return unsupported(c, "fmi2DeSerializeFMUstate", "canSerializeFMUstate=false");
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown_ref[],
                                        size_t nUnknown, const fmi2ValueReference vKnown_ref[],
                                        size_t nKnown, const fmi2Real dvKnown[],
                                        fmi2Real dvUnknown[])
{
    (void)vUnknown_ref;
    (void)nUnknown;
    (void)vKnown_ref;
    (void)nKnown;
    (void)dvKnown;
    (void)dvUnknown;
    return unsupported(c, "fmi2GetDirectionalDerivative", "providesDirectionalDerivative=false");
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[])
{
    (void)vr;
    (void)nvr;
    (void)order;
    (void)value;
    return unsupported(c, "fmi2SetRealInputDerivatives", "canInterpolateInputs=false");
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[],
                                        size_t nvr, const fmi2Integer order[], fmi2Real value[])
{
    (void)vr;
    (void)nvr;
    (void)order;
    (void)value;
    return unsupported(c, "fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder=0");
}

fmi2Status fmi2CancelStep(fmi2Component c)
{
    return unsupported(c, "fmi2CancelStep", "canRunAsynchronuously=false");
}

/* ---- stepping ------------------------------------------------------------------------------ */
fmi2Status fmi2DoStep(fmi2Component component, fmi2Real currentCommunicationPoint,
                      fmi2Real communicationStepSize, fmi2Boolean noSetFMUStatePriorToCurrentPoint)
{
    instance *c = (instance *)component;
    const double ts = EVT_FMU_SAMPLE_TIME_S;
    double k, now;
    long i, n;
    (void)noSetFMUStatePriorToCurrentPoint;
    if (c == NULL) return fmi2Error;
    if (!allowed(c, "fmi2DoStep", IN(MODE_STEP_COMPLETE))) return fmi2Error;
    k = floor(communicationStepSize / ts + 0.5);
    if (!(k >= 1.0) || !isfinite(k)
        || fabs(communicationStepSize - k * ts) > STEP_TOLERANCE * communicationStepSize) {
        say(c, fmi2Error, "fmi2DoStep: communicationStepSize %.17g s is not a multiple of the "
            "sample time; expected k * %.17g s with an integer k >= 1", communicationStepSize, ts);
        c->mode = MODE_ERROR;
        return fmi2Error;
    }
    now = c->start_time_s + c->steps * ts;
    if (fabs(currentCommunicationPoint - now) > STEP_TOLERANCE * (fabs(now) > ts ? fabs(now) : ts)) {
        say(c, fmi2Error, "fmi2DoStep: currentCommunicationPoint %.17g s; expected %.17g s, where "
            "the last step ended (no going back: canGetAndSetFMUstate=false)",
            currentCommunicationPoint, now);
        c->mode = MODE_ERROR;
        return fmi2Error;
    }
    n = (long)k;
    for (i = 0; i < n; ++i) {
        c->y = EVT_FMU_STEP(&c->model, c->u);
        /* the free run diverged (the network's own output, y_hist[0], is what a hold within the
         * envelope would hide): no number to hand on, and none after it */
        if (!isfinite(c->y) || !isfinite(c->model.y_hist[0])) {
            say(c, fmi2Error, "fmi2DoStep: the model's free run diverged at t = %.17g s (the network's "
                "output is not finite); expected a model that is stable at these inputs: the unit stops here",
                now + (double)i * ts);
            c->steps += (double)i;
            c->mode = MODE_ERROR;
            return fmi2Error;
        }
    }
    c->steps += k;
    return fmi2OK;
}

fmi2Status fmi2GetStatus(fmi2Component component, const fmi2StatusKind s, fmi2Status *value)
{
    instance *c = (instance *)component;
    (void)value;
    if (c == NULL) return fmi2Error;
    say(c, fmi2Warning, "fmi2GetStatus: status kind %d not available (doStep never returns "
        "fmi2Pending)", (int)s);
    return fmi2Discard;
}

fmi2Status fmi2GetRealStatus(fmi2Component component, const fmi2StatusKind s, fmi2Real *value)
{
    instance *c = (instance *)component;
    if (c == NULL) return fmi2Error;
    if (s == fmi2LastSuccessfulTime && value != NULL) {
        *value = c->start_time_s + c->steps * EVT_FMU_SAMPLE_TIME_S;
        return fmi2OK;
    }
    return fmi2Discard;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component component, const fmi2StatusKind s,
                                fmi2Integer *value)
{
    (void)s;
    (void)value;
    return component == NULL ? fmi2Error : fmi2Discard;
}

fmi2Status fmi2GetBooleanStatus(fmi2Component component, const fmi2StatusKind s,
                                fmi2Boolean *value)
{
    if (component == NULL) return fmi2Error;
    if (s == fmi2Terminated && value != NULL) {
        *value = fmi2False; /* the model never asks to end the simulation */
        return fmi2OK;
    }
    return fmi2Discard;
}

fmi2Status fmi2GetStringStatus(fmi2Component component, const fmi2StatusKind s, fmi2String *value)
{
    (void)s;
    (void)value;
    return component == NULL ? fmi2Error : fmi2Discard;
}
