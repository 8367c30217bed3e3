/* Test plug-in: a continuous gain u = g y (one input, one output, no states, feedthrough) that
 * returns NaN (parameter mode = 0) or +Inf (mode = 1) from t >= t_bad on, and a continuous
 * integrator variant (parameter states = 1) whose derivative goes NaN instead. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vsim/controllers/vsim_controller.h"

typedef struct bad {
  double g, t_bad, mode, states;
} bad;

VSIM_CONTROLLER_EXPORT uint32_t vsim_controller_abi_version(void) {
  return VSIM_CONTROLLER_ABI_VERSION;
}

VSIM_CONTROLLER_EXPORT int vsim_controller_create(const vsim_controller_parameter* parameters,
                                                  int32_t n_parameters, vsim_controller_info* info,
                                                  void** instance, char* message,
                                                  size_t message_size) {
  bad* b = (bad*)malloc(sizeof *b);
  int32_t i;
  if (!b) return VSIM_CONTROLLER_ERROR;
  b->g = 0.0;
  b->t_bad = 0.0;
  b->mode = 0.0;
  b->states = 0.0;
  for (i = 0; i < n_parameters; ++i) {
    if (strcmp(parameters[i].name, "g") == 0)
      b->g = parameters[i].value;
    else if (strcmp(parameters[i].name, "t_bad") == 0)
      b->t_bad = parameters[i].value;
    else if (strcmp(parameters[i].name, "mode") == 0)
      b->mode = parameters[i].value;
    else if (strcmp(parameters[i].name, "states") == 0)
      b->states = parameters[i].value;
    else {
      snprintf(message, message_size, "unknown parameter '%s'", parameters[i].name);
      free(b);
      return VSIM_CONTROLLER_ERROR;
    }
  }
  info->n_inputs = 1;
  info->n_outputs = 1;
  info->n_states = b->states > 0.0 ? 1 : 0;
  info->direct_feedthrough = 1;
  *instance = b;
  return VSIM_CONTROLLER_OK;
}

VSIM_CONTROLLER_EXPORT void vsim_controller_destroy(void* instance) {
  free(instance);
}

static double bad_value(const bad* b) {
  return b->mode > 0.0 ? INFINITY : NAN;
}

VSIM_CONTROLLER_EXPORT int vsim_controller_derivatives(void* instance, double t, const double* x,
                                                       const double* y, double* xdot, char* message,
                                                       size_t message_size) {
  const bad* b = (const bad*)instance;
  (void)x;
  (void)message;
  (void)message_size;
  xdot[0] = t >= b->t_bad ? bad_value(b) : y[0];
  return VSIM_CONTROLLER_OK;
}

VSIM_CONTROLLER_EXPORT int vsim_controller_outputs(void* instance, double t, const double* x,
                                                   const double* y, double* u, char* message,
                                                   size_t message_size) {
  const bad* b = (const bad*)instance;
  (void)message;
  (void)message_size;
  if (b->states > 0.0)
    u[0] = b->g * x[0];
  else
    u[0] = t >= b->t_bad ? bad_value(b) : b->g * y[0];
  return VSIM_CONTROLLER_OK;
}
