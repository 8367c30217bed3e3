/* The MPI module lib/vsim-mpi.so (docs/sweeps.md, "MPI"): the few MPI calls a distributed
 * `vsim sweep` needs, behind a plain C table, so that the vsim program neither links nor loads
 * Open MPI unless it was started by mpirun or srun (its start-up time stays that of a program
 * without MPI). The module links only libmpi; messages are bytes. */
#ifndef VSIM_APP_MPI_MODULE_ABI_H
#define VSIM_APP_MPI_MODULE_ABI_H

#ifdef __cplusplus
extern "C" {
#endif

#define VSIM_MPI_ABI_VERSION 1

typedef struct vsim_mpi {
  int abi_version; /* VSIM_MPI_ABI_VERSION */
  /* MPI_Init_thread (MPI_THREAD_FUNNELED: only the calling thread makes MPI calls). Returns 0,
   * or non-zero with a message in `error`. */
  int (*init)(int* rank, int* size, char* error, int error_size);
  /* A blocking send of `size` bytes with `tag` to rank `to`; 0 on success. */
  int (*send)(int to, int tag, const void* data, long size);
  /* Waits for the next message from any rank (polling with short sleeps, so a waiting rank
   * does not spin a core its threads need) and sets its sender, tag and size; 0 on success. */
  int (*probe)(int* from, int* tag, long* size);
  /* Receives the message `probe` announced into `data` (`size` bytes); 0 on success. */
  int (*receive)(int from, int tag, void* data, long size);
  void (*finalize)(void);
  void (*abort)(int status);
} vsim_mpi;

/* The module exports this function. */
const vsim_mpi* vsim_mpi_get(void);

#ifdef __cplusplus
}
#endif

#endif
