// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief Turns a PETSc error code into a C++ exception naming the call, so solver failures reach
/// the command line as one clear line instead of PETSc's abort.
#include <petscsys.h>

#include <stdexcept>
#include <string>

namespace clumpflow {

class PetscFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Throws PetscFailure with PETSc's message for a non-zero code. An option value PETSc cannot read, met while a
/// solver reads its options (an *SetFromOptions call: "-ibm_pressure_ksp_rtol abc"), is bad input: InputError.
void petsc_check(PetscErrorCode code, const char* call);

/// From here on PETSc's errors are not printed as a traceback: their first message is kept and petsc_check puts it
/// into the one line the command prints (call once, after PetscInitialize).
void record_petsc_errors();

}  // namespace clumpflow

/// Wrap every PETSc call: CLUMPFLOW_PETSC(KSPSolve(ksp, b, x));
#define CLUMPFLOW_PETSC(call) ::clumpflow::petsc_check((call), #call)
