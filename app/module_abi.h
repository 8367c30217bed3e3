/* The entry points of a vsim command module: a shared library that the vsim program loads only
 * for the commands that need it, so that the others do not load its libraries (the renderer
 * module carries OSMesa with LLVM, assimp and libpng). Plain C: the program and the module each
 * link their own copy of the vsim libraries and pass only strings across. */
#ifndef VSIM_APP_MODULE_ABI_H
#define VSIM_APP_MODULE_ABI_H

#ifdef __cplusplus
extern "C" {
#endif

#define VSIM_MODULE_ABI_VERSION 1

typedef struct vsim_module {
  int abi_version; /* VSIM_MODULE_ABI_VERSION */
  /* Runs `vsim COMMAND ...` (argv[1] is the command) for a command of this module; prints its
   * own output and errors (one line on stderr) and returns the exit status. */
  int (*main)(int argc, char** argv);
  /* After `vsim run`: writes the plots: and render: outputs of the scenario file for its run
   * directories (main run first), printing "written: PATH" for each file; errors as in main.
   * Returns the exit status. May be null for a module without it. */
  int (*scenario_outputs)(const char* scenario_file, int n_dirs, const char* const* dirs);
} vsim_module;

/* Every module exports this function. */
const vsim_module* vsim_module_get(void);

#ifdef __cplusplus
}
#endif

#endif
