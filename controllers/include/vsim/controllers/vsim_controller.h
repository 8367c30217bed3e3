/* vsim_controller.h - the C ABI of vsim controller plug-ins, version 1.
 *
 * A plug-in is a shared library (Linux: .so) that exports the functions declared below with
 * C linkage. vsim loads it with dlopen() when a controller file names it in a block
 *   {plugin: {library: path/to/libmine.so, parameters: {k: 2.5}, rate: 500}}
 * and runs it inside the simulation loop. This header is plain C99 and the whole contract;
 * a plug-in needs nothing else from vsim (no C++ ABI, no linking against vsim). See
 * docs/plugins.md for a walkthrough.
 *
 * Two forms:
 *  - continuous: states x (n_states >= 0) integrated by vsim in the same IDA problem as the
 *    vehicle, x' = derivatives(t, x, y), commands u = outputs(t, x, y);
 *  - sampled: at the sample instants t_k = t0 + k / sample_rate (k = 0, 1, ...) vsim stops the
 *    integration exactly at t_k, calls u_k = step(t_k, y(t_k)) and holds u_k until t_{k+1}
 *    (zero-order hold). The plug-in keeps its own discrete states in its instance.
 *
 * y are the measurements (the controller file's `inputs`, in order), u the commands (its
 * `outputs`, in order). Units are SI, signs those of the model outputs and inputs.
 *
 * Return codes: every function that can fail returns VSIM_CONTROLLER_OK (0) on success and a
 * non-zero code otherwise; on failure it may write a NUL-terminated message of at most
 * `message_size` bytes (terminator included) into `message`. vsim stops the run and reports
 * the message together with the plug-in's path. vsim also checks every number a plug-in returns
 * and stops the run if one is NaN or infinite.
 *
 * Ownership: every pointer argument is owned by vsim and valid only during the call, except the
 * instance (owned by the plug-in from create() to destroy()) and the name arrays of
 * vsim_controller_info (owned by the plug-in, valid until destroy()).
 *
 * Threading: vsim calls the functions of one instance from one thread at a time, never
 * concurrently. It may create several instances of the same plug-in (for example a scenario and
 * its `compare:` run) and use different instances from different threads, so a plug-in must not
 * keep mutable data in globals or statics.
 */
#ifndef VSIM_CONTROLLER_H
#define VSIM_CONTROLLER_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The ABI version this header describes. vsim refuses a plug-in whose
 * vsim_controller_abi_version() returns another number. Incremented on any incompatible change
 * of a struct or function below. */
#define VSIM_CONTROLLER_ABI_VERSION 1u

/* Size of the message buffers vsim passes (bytes, including the terminating NUL). */
#define VSIM_CONTROLLER_MESSAGE_SIZE 1024

/* Return codes. Any non-zero value is an error; these two are the documented ones. */
#define VSIM_CONTROLLER_OK 0
#define VSIM_CONTROLLER_ERROR 1

/* Marks the exported functions: default visibility even when the plug-in is compiled with
 * -fvisibility=hidden. */
#if defined(_WIN32)
#define VSIM_CONTROLLER_EXPORT __declspec(dllexport)
#elif defined(__GNUC__)
#define VSIM_CONTROLLER_EXPORT __attribute__((visibility("default")))
#else
#define VSIM_CONTROLLER_EXPORT
#endif

/* One entry of the controller file's `parameters:` mapping. `value` is the number (expressions
 * "${...}" evaluated with the controller's and the model's parameters), or NaN when the entry is
 * not a number; `text` is the entry as written in the file (never NULL). */
typedef struct vsim_controller_parameter {
  const char* name;
  double value;
  const char* text;
} vsim_controller_parameter;

/* What an instance is. vsim fills `sample_rate` from the block's `rate:` (0 when absent) and
 * zeroes everything else before create(); create() fills the rest. */
typedef struct vsim_controller_info {
  int32_t n_inputs;  /* size of y: must equal the number of the controller file's `inputs` */
  int32_t n_outputs; /* size of u: must equal the number of its `outputs` */
  int32_t n_states;  /* continuous states x (continuous form only; 0 for a sampled plug-in) */
  /* 1 when outputs() depends on y (not only on x and t), 0 otherwise. A controller without
   * direct feedthrough cannot form an algebraic loop with measured accelerations. Continuous
   * form only; a sampled plug-in never feeds through (its commands are held). */
  int32_t direct_feedthrough;
  /* Hz. 0: continuous form. > 0: sampled form. If the block gives `rate:`, create() may leave it
   * or reject it but not change it; if not, create() may state its own rate. */
  double sample_rate;
  /* Optional names (NULL, or arrays of n_inputs / n_outputs / n_states strings) used in messages
   * and as the names of the states in outputs; owned by the plug-in until destroy(). */
  const char* const* input_names;
  const char* const* output_names;
  const char* const* state_names;
} vsim_controller_info;

/* ---- Exported functions ------------------------------------------------------------------ */

/* Required. Returns VSIM_CONTROLLER_ABI_VERSION as the plug-in saw it when it was compiled. Called
 * first, before anything else; must not fail. */
VSIM_CONTROLLER_EXPORT uint32_t vsim_controller_abi_version(void);

/* Required. Creates an instance from the parameters (n_parameters entries, in file order; names
 * are unique) and fills *info. On success sets *instance (may be any non-NULL pointer the plug-in
 * chooses) and returns VSIM_CONTROLLER_OK. On failure (unknown or missing parameter, value out of
 * range, unsupported rate, out of memory) returns non-zero with a message; vsim then does not call
 * destroy(). */
VSIM_CONTROLLER_EXPORT int vsim_controller_create(const vsim_controller_parameter* parameters,
                                                  int32_t n_parameters, vsim_controller_info* info,
                                                  void** instance, char* message,
                                                  size_t message_size);

/* Required. Frees an instance. Called exactly once for every successful create(), also when the
 * run fails. */
VSIM_CONTROLLER_EXPORT void vsim_controller_destroy(void* instance);

/* Optional (continuous form with n_states > 0). The states at the start of the run, given the
 * measurements y0 there (taken with the controller states at zero). Without this function the
 * states start at zero. */
VSIM_CONTROLLER_EXPORT int vsim_controller_initial_states(void* instance, double t0,
                                                          const double* y0, double* x0,
                                                          char* message, size_t message_size);

/* Continuous form: required when n_states > 0. Writes x' (n_states) for time t, states x
 * (n_states) and measurements y (n_inputs). Called from inside the integrator, many times per
 * step, at trial values that may be rejected and at times that need not increase: it must be a
 * pure function of its arguments (no changes to the instance). */
VSIM_CONTROLLER_EXPORT int vsim_controller_derivatives(void* instance, double t, const double* x,
                                                       const double* y, double* xdot, char* message,
                                                       size_t message_size);

/* Continuous form: required. Writes the commands u (n_outputs) for t, x and y; the same rules as
 * derivatives(). With direct_feedthrough = 0 the result must not depend on y. */
VSIM_CONTROLLER_EXPORT int vsim_controller_outputs(void* instance, double t, const double* x,
                                                   const double* y, double* u, char* message,
                                                   size_t message_size);

/* Sampled form: required. Called once per sample instant t_k, in increasing order, with the
 * measurements y(t_k) (taken while the previous command is still held); writes the command u_k
 * (n_outputs) that vsim holds on [t_k, t_{k+1}). May update the instance (discrete states).
 * Before the first call (at t0) the held command is zero. */
VSIM_CONTROLLER_EXPORT int vsim_controller_step(void* instance, double t, const double* y,
                                                double* u, char* message, size_t message_size);

/* Function pointer types of the exports, for hosts that look them up with dlsym(). */
typedef uint32_t (*vsim_controller_abi_version_fn)(void);
typedef int (*vsim_controller_create_fn)(const vsim_controller_parameter*, int32_t,
                                         vsim_controller_info*, void**, char*, size_t);
typedef void (*vsim_controller_destroy_fn)(void*);
typedef int (*vsim_controller_initial_states_fn)(void*, double, const double*, double*, char*,
                                                 size_t);
typedef int (*vsim_controller_derivatives_fn)(void*, double, const double*, const double*, double*,
                                              char*, size_t);
typedef int (*vsim_controller_outputs_fn)(void*, double, const double*, const double*, double*,
                                          char*, size_t);
typedef int (*vsim_controller_step_fn)(void*, double, const double*, double*, char*, size_t);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* VSIM_CONTROLLER_H */
