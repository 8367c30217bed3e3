/* Test plug-in: exports the ABI version but not vsim_controller_create. */
#include "vsim/controllers/vsim_controller.h"

VSIM_CONTROLLER_EXPORT uint32_t vsim_controller_abi_version(void) {
  return VSIM_CONTROLLER_ABI_VERSION;
}
VSIM_CONTROLLER_EXPORT void vsim_controller_destroy(void* instance) {
  (void)instance;
}
