/* A sampled PI controller as a vsim controller plug-in (sampled form, zero-order hold).
 *
 * At every sample instant t_k = t0 + k T (T = 1 / rate, the block's `rate:`, required) it reads
 * the measurement y_k and sets the command held until t_{k+1}:
 *
 *   e_k = r - y_k,   I_k = I_{k-1} + T e_k  (I_{-1} = 0),   u_k = kp e_k + ki I_k
 *
 * optionally clipped to [-u_max, u_max] (the integrator then stops accumulating: anti-windup by
 * conditional integration).
 *
 * Parameters: kp, ki (required; units of u per unit of y, and per unit of y and second),
 * r (setpoint, default 0), u_max (> 0, default: no limit).
 * One input (the measurement), one output (the command).
 *
 * Build: gcc -shared -fPIC -O2 -I<vsim>/controllers/include sampled_pi.c -o sampled_pi.so
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vsim/controllers/vsim_controller.h"

typedef struct sampled_pi {
  double kp, ki, r, u_max, T;
  double integral; /* I_{k-1} */
} sampled_pi;

VSIM_CONTROLLER_EXPORT uint32_t vsim_controller_abi_version(void) {
  return VSIM_CONTROLLER_ABI_VERSION;
}

VSIM_CONTROLLER_EXPORT int vsim_controller_create(const vsim_controller_parameter* parameters,
                                                  int32_t n_parameters, vsim_controller_info* info,
                                                  void** instance, char* message,
                                                  size_t message_size) {
  double kp = NAN, ki = NAN, r = 0.0, u_max = INFINITY;
  int32_t i;
  sampled_pi* c;
  for (i = 0; i < n_parameters; ++i) {
    const vsim_controller_parameter* p = &parameters[i];
    if (strcmp(p->name, "kp") == 0) {
      kp = p->value;
    } else if (strcmp(p->name, "ki") == 0) {
      ki = p->value;
    } else if (strcmp(p->name, "r") == 0) {
      r = p->value;
    } else if (strcmp(p->name, "u_max") == 0) {
      u_max = p->value;
    } else {
      snprintf(message, message_size, "unknown parameter '%s'; expected kp, ki, r, u_max", p->name);
      return VSIM_CONTROLLER_ERROR;
    }
  }
  if (!isfinite(kp) || !isfinite(ki)) {
    snprintf(message, message_size, "parameters kp and ki are required (finite numbers)");
    return VSIM_CONTROLLER_ERROR;
  }
  if (!isfinite(r) || !(u_max > 0.0)) {
    snprintf(message, message_size, "r must be finite and u_max > 0");
    return VSIM_CONTROLLER_ERROR;
  }
  if (!(info->sample_rate > 0.0)) {
    snprintf(message, message_size, "a sampled controller: give the block a 'rate:' in Hz");
    return VSIM_CONTROLLER_ERROR;
  }
  c = (sampled_pi*)malloc(sizeof *c);
  if (!c) {
    snprintf(message, message_size, "out of memory");
    return VSIM_CONTROLLER_ERROR;
  }
  c->kp = kp;
  c->ki = ki;
  c->r = r;
  c->u_max = u_max;
  c->T = 1.0 / info->sample_rate;
  c->integral = 0.0;
  info->n_inputs = 1;
  info->n_outputs = 1;
  info->n_states = 0;
  *instance = c;
  return VSIM_CONTROLLER_OK;
}

VSIM_CONTROLLER_EXPORT void vsim_controller_destroy(void* instance) {
  free(instance);
}

VSIM_CONTROLLER_EXPORT int vsim_controller_step(void* instance, double t, const double* y,
                                                double* u, char* message, size_t message_size) {
  sampled_pi* c = (sampled_pi*)instance;
  const double e = c->r - y[0];
  const double integral = c->integral + c->T * e;
  double cmd = c->kp * e + c->ki * integral;
  (void)t;
  (void)message;
  (void)message_size;
  if (cmd > c->u_max) {
    cmd = c->u_max;
  } else if (cmd < -c->u_max) {
    cmd = -c->u_max;
  } else {
    c->integral = integral; /* integrate only while not saturated */
  }
  u[0] = cmd;
  return VSIM_CONTROLLER_OK;
}
