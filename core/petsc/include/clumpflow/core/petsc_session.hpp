// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief PETSc (and MPI) for the length of one command; the extra command-line words become PETSc options.
#include <petscsys.h>

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <string>
#include <vector>

#include "clumpflow/core/input_error.hpp"
#include "clumpflow/core/petsc_check.hpp"

namespace clumpflow {

/// PETSc reads nan and inf as numbers and a solver then fails many steps later: they are bad input (exit 2) here.
inline void refuse_non_finite_petsc_values(const std::vector<std::string>& petsc_arguments) {
  for (std::size_t k = 1; k < petsc_arguments.size(); ++k) {
    std::string word = petsc_arguments[k];
    std::transform(word.begin(), word.end(), word.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (!word.empty() && (word[0] == '+' || word[0] == '-')) word.erase(0, 1);
    if (word == "nan" || word == "inf" || word == "infinity") {
      throw_input_error("command line", petsc_arguments[k - 1], petsc_arguments[k], "a finite number (PETSc options take no nan or inf)");
    }
  }
}

/// An option no solver read is bad input (a misspelt -ibm_pressure_ksp_typ would otherwise be ignored): call once
/// every solver of the run has read its options. `expected` ends the message ("a PETSc option this run uses ...").
inline void refuse_unused_petsc_options(const std::string& expected) {
  PetscInt count = 0;
  char** names = nullptr;
  char** values = nullptr;
  CLUMPFLOW_PETSC(PetscOptionsLeftGet(nullptr, &count, &names, &values));
  std::string name, value;
  if (count > 0) name = names[0], value = values[0] ? values[0] : "";
  CLUMPFLOW_PETSC(PetscOptionsLeftRestore(nullptr, &count, &names, &values));
  if (!name.empty()) throw_input_error("command line", "-" + name, value, expected);
}

/// Every PETSc option in force, as PETSc prints them (for summary.json).
inline std::string petsc_options_used() {
  char* all = nullptr;
  CLUMPFLOW_PETSC(PetscOptionsGetAll(nullptr, &all));
  std::string text = all ? all : "";
  CLUMPFLOW_PETSC(PetscFree(all));
  return text;
}

class PetscSession {
 public:
  explicit PetscSession(const std::vector<std::string>& petsc_arguments) {
    refuse_non_finite_petsc_values(petsc_arguments);
    words_.push_back("clumpflow");
    for (const auto& word : petsc_arguments) words_.push_back(word);
    for (auto& word : words_) pointers_.push_back(word.data());
    pointers_.push_back(nullptr);
    int argc = static_cast<int>(words_.size());
    char** argv = pointers_.data();
    if (PetscInitialize(&argc, &argv, nullptr, nullptr) != 0) throw std::runtime_error("PETSc failed to initialise");
    record_petsc_errors();
  }
  ~PetscSession() { PetscFinalize(); }
  PetscSession(const PetscSession&) = delete;
  PetscSession& operator=(const PetscSession&) = delete;

 private:
  std::vector<std::string> words_;
  std::vector<char*> pointers_;
};

}  // namespace clumpflow
