/* Test plug-in: built for a (future) ABI version 999. */
#include "vsim/controllers/vsim_controller.h"

VSIM_CONTROLLER_EXPORT uint32_t vsim_controller_abi_version(void) {
  return 999u;
}
