/* Sky-hook damping through a Sharp actuator, as a vsim controller plug-in (continuous form).
 *
 * The ideal sky-hook damper pushes on the sprung mass with F = -c_sky * zs_dot. On the quarter
 * car the actuator sits in series with the strut spring k, so an extension e adds k * e to the
 * strut force pushing the sprung mass up: the command u = -(c_sky / k) * v approximates the
 * sky-hook force up to the actuator's bandwidth. The measured velocity is smoothed by a
 * first-order low-pass filter with time constant tau (the plug-in's one state x):
 *
 *   x' = (zs_dot - x) / tau,   u = -(c_sky / k) * x          (tau > 0: one state, no feedthrough)
 *   u  = -(c_sky / k) * zs_dot                                 (tau = 0: no state, feedthrough)
 *
 * i.e. the transfer function u/zs_dot = -(c_sky / k) / (tau s + 1).
 *
 * Parameters: c_sky (N s/m, >= 0, required), k (N/m, > 0, required), tau (s, >= 0, default 0).
 * Input: the sprung-mass velocity zs_dot (m/s). Output: the actuator command u (m).
 *
 * Build: gcc -shared -fPIC -O2 -I<vsim>/controllers/include skyhook.c -o skyhook.so
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vsim/controllers/vsim_controller.h"

typedef struct skyhook {
  double gain; /* c_sky / k */
  double tau;
} skyhook;

static const char* const input_names[] = {"zs_dot"};
static const char* const output_names[] = {"u"};
static const char* const state_names[] = {"zs_dot_filtered"};

VSIM_CONTROLLER_EXPORT uint32_t vsim_controller_abi_version(void) {
  return VSIM_CONTROLLER_ABI_VERSION;
}

VSIM_CONTROLLER_EXPORT int vsim_controller_create(const vsim_controller_parameter* parameters,
                                                  int32_t n_parameters, vsim_controller_info* info,
                                                  void** instance, char* message,
                                                  size_t message_size) {
  double c_sky = NAN, k = NAN, tau = 0.0;
  int32_t i;
  skyhook* s;
  for (i = 0; i < n_parameters; ++i) {
    const vsim_controller_parameter* p = &parameters[i];
    if (strcmp(p->name, "c_sky") == 0) {
      c_sky = p->value;
    } else if (strcmp(p->name, "k") == 0) {
      k = p->value;
    } else if (strcmp(p->name, "tau") == 0) {
      tau = p->value;
    } else {
      snprintf(message, message_size, "unknown parameter '%s'; expected c_sky, k, tau", p->name);
      return VSIM_CONTROLLER_ERROR;
    }
  }
  if (!(c_sky >= 0.0)) {
    snprintf(message, message_size, "parameter c_sky (N s/m) missing or negative; expected >= 0");
    return VSIM_CONTROLLER_ERROR;
  }
  if (!(k > 0.0)) {
    snprintf(message, message_size, "parameter k (N/m) missing or not positive; expected > 0");
    return VSIM_CONTROLLER_ERROR;
  }
  if (!(tau >= 0.0) || !isfinite(tau)) {
    snprintf(message, message_size, "parameter tau = %g s; expected >= 0", tau);
    return VSIM_CONTROLLER_ERROR;
  }
  if (info->sample_rate != 0.0) {
    snprintf(message, message_size, "sky-hook is a continuous controller; remove 'rate:'");
    return VSIM_CONTROLLER_ERROR;
  }
  s = (skyhook*)malloc(sizeof *s);
  if (!s) {
    snprintf(message, message_size, "out of memory");
    return VSIM_CONTROLLER_ERROR;
  }
  s->gain = c_sky / k;
  s->tau = tau;
  info->n_inputs = 1;
  info->n_outputs = 1;
  info->n_states = tau > 0.0 ? 1 : 0;
  info->direct_feedthrough = tau > 0.0 ? 0 : 1;
  info->input_names = input_names;
  info->output_names = output_names;
  info->state_names = tau > 0.0 ? state_names : NULL;
  *instance = s;
  return VSIM_CONTROLLER_OK;
}

VSIM_CONTROLLER_EXPORT void vsim_controller_destroy(void* instance) {
  free(instance);
}

/* The filter starts settled on the initial velocity. */
VSIM_CONTROLLER_EXPORT int vsim_controller_initial_states(void* instance, double t0,
                                                          const double* y0, double* x0,
                                                          char* message, size_t message_size) {
  (void)instance;
  (void)t0;
  (void)message;
  (void)message_size;
  x0[0] = y0[0];
  return VSIM_CONTROLLER_OK;
}

VSIM_CONTROLLER_EXPORT int vsim_controller_derivatives(void* instance, double t, const double* x,
                                                       const double* y, double* xdot, char* message,
                                                       size_t message_size) {
  const skyhook* s = (const skyhook*)instance;
  (void)t;
  (void)message;
  (void)message_size;
  xdot[0] = (y[0] - x[0]) / s->tau;
  return VSIM_CONTROLLER_OK;
}

VSIM_CONTROLLER_EXPORT int vsim_controller_outputs(void* instance, double t, const double* x,
                                                   const double* y, double* u, char* message,
                                                   size_t message_size) {
  const skyhook* s = (const skyhook*)instance;
  (void)t;
  (void)message;
  (void)message_size;
  u[0] = -s->gain * (s->tau > 0.0 ? x[0] : y[0]);
  return VSIM_CONTROLLER_OK;
}
