/* Test plug-in: a sampled controller whose step() fails with a message from t >= 0.01 s on. */
#include <stdio.h>
#include <stdlib.h>

#include "vsim/controllers/vsim_controller.h"

VSIM_CONTROLLER_EXPORT uint32_t vsim_controller_abi_version(void) {
  return VSIM_CONTROLLER_ABI_VERSION;
}

VSIM_CONTROLLER_EXPORT int vsim_controller_create(const vsim_controller_parameter* parameters,
                                                  int32_t n_parameters, vsim_controller_info* info,
                                                  void** instance, char* message,
                                                  size_t message_size) {
  static int token;
  (void)parameters;
  (void)n_parameters;
  (void)message;
  (void)message_size;
  info->n_inputs = 1;
  info->n_outputs = 1;
  if (info->sample_rate == 0.0) info->sample_rate = 100.0;
  *instance = &token;
  return VSIM_CONTROLLER_OK;
}

VSIM_CONTROLLER_EXPORT void vsim_controller_destroy(void* instance) {
  (void)instance;
}

VSIM_CONTROLLER_EXPORT int vsim_controller_step(void* instance, double t, const double* y,
                                                double* u, char* message, size_t message_size) {
  (void)instance;
  if (t >= 0.01 - 1e-12) {
    snprintf(message, message_size, "sensor out of range (y = %g)", y[0]);
    return 7;
  }
  u[0] = 0.0;
  return VSIM_CONTROLLER_OK;
}
