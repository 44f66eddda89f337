// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief File-system work of a parallel run (preparing its output folder, ...) done once, on rank 0 of a shared file
/// system, with its failure shared: every rank throws what rank 0 threw (an InputError as an InputError, anything else
/// as std::runtime_error with the same message), so no rank is left waiting for the others. Collective on `comm`.
#include <mpi.h>

#include <exception>
#include <stdexcept>
#include <string>

#include "clumpflow/core/input_error.hpp"
#include "clumpflow/core/petsc_check.hpp"

namespace clumpflow {

template <class Work>
void on_root_for_all(MPI_Comm comm, Work&& work) {
  int rank = 0;
  CLUMPFLOW_PETSC(MPI_Comm_rank(comm, &rank));
  int failure = 0;  // 0: none, 1: bad input, 2: another error
  std::string message;
  if (rank == 0) {
    try {
      work();
    } catch (const InputError& error) {
      failure = 1, message = error.what();
    } catch (const std::exception& error) {
      failure = 2, message = error.what();
    }
  }
  CLUMPFLOW_PETSC(MPI_Bcast(&failure, 1, MPI_INT, 0, comm));
  if (failure == 0) return;
  int length = static_cast<int>(message.size());
  CLUMPFLOW_PETSC(MPI_Bcast(&length, 1, MPI_INT, 0, comm));
  message.resize(static_cast<std::size_t>(length));
  CLUMPFLOW_PETSC(MPI_Bcast(message.data(), length, MPI_CHAR, 0, comm));
  if (failure == 1) throw InputError(message);
  throw std::runtime_error(message);
}

}  // namespace clumpflow
