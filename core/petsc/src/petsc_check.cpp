// SPDX-License-Identifier: BSD-3-Clause
#include "clumpflow/core/petsc_check.hpp"

#include <string_view>

#include "clumpflow/core/input_error.hpp"

namespace clumpflow {
namespace {

std::string first_message;  ///< the message of the error where it was raised (PETSC_ERROR_INITIAL)

PetscErrorCode keep_first_message(MPI_Comm, int, const char*, const char*, PetscErrorCode code, PetscErrorType type, const char* message,
                                  void*) {
  if (type == PETSC_ERROR_INITIAL) first_message = message ? message : "";
  return code;
}

}  // namespace

void record_petsc_errors() { PetscPushErrorHandler(keep_first_message, nullptr); }

void petsc_check(PetscErrorCode code, const char* call) {
  if (code == 0) return;
  const char* text = nullptr;
  PetscErrorMessage(code, &text, nullptr);
  const std::string detail = first_message.empty() ? std::string() : " (" + first_message + ")";
  first_message.clear();
  const bool reading_options = std::string_view(call).find("SetFromOptions") != std::string_view::npos;
  if (reading_options && (code == PETSC_ERR_ARG_OUTOFRANGE || code == PETSC_ERR_ARG_WRONG || code == PETSC_ERR_ARG_UNKNOWN_TYPE)) {
    throw_input_error("command line", "PETSc options", std::string(text ? text : "unreadable") + detail,
                      "values the PETSc options accept (docs/flow.md and docs/ibm.md list the solver options)");
  }
  throw PetscFailure(std::string("PETSc error in ") + call + ": " + (text ? text : "unknown error") + detail);
}

}  // namespace clumpflow
