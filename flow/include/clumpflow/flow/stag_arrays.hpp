// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// @brief Scoped access to the entries of a DMStag global vector through a ghosted local copy:
/// DMStagVecGetArray only takes local vectors. A reader scatters global -> local (ghosts filled);
/// a writer collects into a local copy and, when it goes out of scope, inserts the owned entries
/// back (local -> global). Indexing is array[k][j][i][slot], global indices.
#include <petscdmstag.h>

#include "clumpflow/core/petsc_check.hpp"

namespace clumpflow::flow {

class StagArrayRead {
 public:
  StagArrayRead(DM dm, Vec global) : dm_(dm) {
    CLUMPFLOW_PETSC(DMGetLocalVector(dm_, &local_));
    CLUMPFLOW_PETSC(DMGlobalToLocalBegin(dm_, global, INSERT_VALUES, local_));
    CLUMPFLOW_PETSC(DMGlobalToLocalEnd(dm_, global, INSERT_VALUES, local_));
    CLUMPFLOW_PETSC(DMStagVecGetArrayRead(dm_, local_, &array_));
  }
  ~StagArrayRead() {
    DMStagVecRestoreArrayRead(dm_, local_, &array_);
    DMRestoreLocalVector(dm_, &local_);
  }
  StagArrayRead(const StagArrayRead&) = delete;
  StagArrayRead& operator=(const StagArrayRead&) = delete;
  [[nodiscard]] const PetscScalar* const* const* const* get() const { return array_; }

 private:
  DM dm_;
  Vec local_ = nullptr;
  const PetscScalar* const* const* const* array_ = nullptr;
};

class StagArrayWrite {
 public:
  StagArrayWrite(DM dm, Vec global) : dm_(dm), global_(global) {
    CLUMPFLOW_PETSC(DMGetLocalVector(dm_, &local_));
    CLUMPFLOW_PETSC(DMGlobalToLocalBegin(dm_, global_, INSERT_VALUES, local_));
    CLUMPFLOW_PETSC(DMGlobalToLocalEnd(dm_, global_, INSERT_VALUES, local_));
    CLUMPFLOW_PETSC(DMStagVecGetArray(dm_, local_, &array_));
  }
  ~StagArrayWrite() {
    DMStagVecRestoreArray(dm_, local_, &array_);
    DMLocalToGlobal(dm_, local_, INSERT_VALUES, global_);
    DMRestoreLocalVector(dm_, &local_);
  }
  StagArrayWrite(const StagArrayWrite&) = delete;
  StagArrayWrite& operator=(const StagArrayWrite&) = delete;
  [[nodiscard]] PetscScalar**** get() const { return array_; }

 private:
  DM dm_;
  Vec global_;
  Vec local_ = nullptr;
  PetscScalar**** array_ = nullptr;
};

}  // namespace clumpflow::flow
