// lib/vsim-mpi.so: the MPI calls of a distributed sweep (mpi_module_abi.h), loaded by
// `vsim sweep` only when an MPI launcher started it (docs/sweeps.md, "MPI").
// The C API only: Open MPI's and MPICH's mpi.h otherwise bring the deprecated C++ bindings,
// which need libmpi_cxx.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <cstdio>
#include <ctime>

#include "mpi_module_abi.h"

namespace {

int init(int* rank, int* size, char* error, int error_size) {
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
    std::snprintf(error, static_cast<std::size_t>(error_size), "MPI_Init_thread failed");
    return 1;
  }
  if (provided < MPI_THREAD_FUNNELED) {
    std::snprintf(error, static_cast<std::size_t>(error_size),
                  "the MPI library does not allow threads (MPI_THREAD_FUNNELED)");
    return 1;
  }
  MPI_Comm_rank(MPI_COMM_WORLD, rank);
  MPI_Comm_size(MPI_COMM_WORLD, size);
  return 0;
}

int send(int to, int tag, const void* data, long size) {
  return MPI_Send(data, static_cast<int>(size), MPI_BYTE, to, tag, MPI_COMM_WORLD) != MPI_SUCCESS;
}

int probe(int* from, int* tag, long* size) {
  // MPI_Probe busy-waits in Open MPI: a coordinating rank 0 would take a core from the case
  // running beside it. Poll instead, sleeping 10 us at first and up to 250 us when idle longer
  // (a case's result then waits at most a quarter of a millisecond for its reply).
  long sleep_ns = 10000;
  for (;;) {
    int flag = 0;
    MPI_Status st;
    if (MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st) != MPI_SUCCESS)
      return 1;
    if (flag) {
      int count = 0;
      MPI_Get_count(&st, MPI_BYTE, &count);
      *from = st.MPI_SOURCE;
      *tag = st.MPI_TAG;
      *size = count;
      return 0;
    }
    const timespec ts{0, sleep_ns};
    nanosleep(&ts, nullptr);
    if (sleep_ns < 250000) sleep_ns = sleep_ns * 2 > 250000 ? 250000 : sleep_ns * 2;
  }
}

int receive(int from, int tag, void* data, long size) {
  return MPI_Recv(data, static_cast<int>(size), MPI_BYTE, from, tag, MPI_COMM_WORLD,
                  MPI_STATUS_IGNORE) != MPI_SUCCESS;
}

void finalize() {
  MPI_Finalize();
}

void abort_all(int status) {
  MPI_Abort(MPI_COMM_WORLD, status);
}

const vsim_mpi kMpi = {VSIM_MPI_ABI_VERSION, init, send, probe, receive, finalize, abort_all};

}  // namespace

extern "C" __attribute__((visibility("default"))) const vsim_mpi* vsim_mpi_get(void) {
  return &kMpi;
}
